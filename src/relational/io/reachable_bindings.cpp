#include "reachable_bindings.h"

namespace nidplan::relational::io {

ReachableBindings::ReachableBindings(std::vector<std::vector<ObjectIndex>> candidates,
                                     std::vector<Anchor> anchors, std::size_t object_count)
    : candidates_(std::move(candidates)), anchors_(std::move(anchors)) {
  for (const std::vector<ObjectIndex>& c : candidates_) {
    std::vector<char> allowed(object_count, 0);
    for (ObjectIndex o : c)
      allowed[o] = 1;
    allowed_.push_back(std::move(allowed));
  }
}

void ReachableBindings::forEach(
    const std::vector<std::vector<GroundAtom>>& facts,
    const std::function<void(const std::vector<ObjectIndex>&)>& visit) const {
  std::vector<ObjectIndex> args(candidates_.size(), kUnbound);
  join(0, facts, args, visit);
}

// Anchor by anchor: each reached atom of its predicate that agrees with the parameters bound so
// far binds the ones it names; the atoms appended during the loop wait for a later call.
void ReachableBindings::join(
    std::size_t anchor, const std::vector<std::vector<GroundAtom>>& facts,
    std::vector<ObjectIndex>& args,
    const std::function<void(const std::vector<ObjectIndex>&)>& visit) const {
  if (anchor == anchors_.size()) {
    fillFree(0, args, visit);
    return;
  }
  const Anchor& a = anchors_[anchor];
  if (a.predicate >= facts.size())
    return;
  const std::size_t n = facts[a.predicate].size();
  std::vector<int> bound_here;
  for (std::size_t i = 0; i < n; ++i) {
    const GroundAtom atom = facts[a.predicate][i];
    bool fits = true;
    bound_here.clear();
    for (std::size_t k = 0; k < a.args.size() && fits; ++k) {
      const ObjectIndex o = atomArg(atom, static_cast<int>(k));
      const AnchorArg& t = a.args[k];
      if (!t.parameter) {
        fits = o == t.index;
      } else if (args[t.index] != kUnbound) {
        fits = args[t.index] == o;
      } else if (allowed_[t.index][o]) {
        args[t.index] = o;
        bound_here.push_back(t.index);
      } else {
        fits = false;
      }
    }
    if (fits)
      join(anchor + 1, facts, args, visit);
    for (int k : bound_here)
      args[k] = kUnbound;
  }
}

// The parameters no anchor names take every object of their type.
void ReachableBindings::fillFree(
    std::size_t k, std::vector<ObjectIndex>& args,
    const std::function<void(const std::vector<ObjectIndex>&)>& visit) const {
  if (k == args.size()) {
    visit(args);
    return;
  }
  if (args[k] != kUnbound) {
    fillFree(k + 1, args, visit);
    return;
  }
  for (ObjectIndex o : candidates_[k]) {
    args[k] = o;
    fillFree(k + 1, args, visit);
  }
  args[k] = kUnbound;
}

}  // namespace nidplan::relational::io
