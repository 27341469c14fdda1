#pragma once
// The bindings of an action's parameters that its positive precondition atoms allow over the
// atoms reached so far (private to relational/io): the join a relaxed-reachability grounder
// (Hoffmann & Nebel 2001, FF's grounding) makes instead of enumerating every typed tuple.

#include <functional>
#include <vector>

#include "nidplan/relational/literal.h"

namespace nidplan::relational::io {

/// One argument of an anchor atom: an action parameter (by position) or a constant object.
struct AnchorArg {
  bool parameter = true;
  int index = 0;  // the parameter's position, or the constant's object index
};

/// A positive atom the precondition requires (a conjunct of its top-level conjunction).
struct Anchor {
  SymbolId predicate = 0;  // as atoms carry it (the converter's predicate index)
  std::vector<AnchorArg> args;
};

class ReachableBindings {
 public:
  /// `candidates[k]`: the objects parameter k may take (its type), for `object_count` objects.
  ReachableBindings(std::vector<std::vector<ObjectIndex>> candidates, std::vector<Anchor> anchors,
                    std::size_t object_count);

  /// Calls visit(arguments) for each binding under which every anchor is one of `facts` (the
  /// reached atoms, by predicate); the parameters no anchor binds take every candidate.
  /// `facts` may grow while visit runs: what is appended then is seen in a later call.
  void forEach(const std::vector<std::vector<GroundAtom>>& facts,
               const std::function<void(const std::vector<ObjectIndex>&)>& visit) const;

 private:
  void join(std::size_t anchor, const std::vector<std::vector<GroundAtom>>& facts,
            std::vector<ObjectIndex>& args,
            const std::function<void(const std::vector<ObjectIndex>&)>& visit) const;
  void fillFree(std::size_t k, std::vector<ObjectIndex>& args,
                const std::function<void(const std::vector<ObjectIndex>&)>& visit) const;

  std::vector<std::vector<ObjectIndex>> candidates_;
  std::vector<std::vector<char>> allowed_;  // per parameter, per object
  std::vector<Anchor> anchors_;
};

}  // namespace nidplan::relational::io
