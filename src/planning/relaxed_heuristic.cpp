#include "nidplan/planning/relaxed_heuristic.h"

#include <algorithm>
#include <functional>
#include <queue>

#include "nidplan/planning/grounding.h"
#include "nidplan/relational/derivation.h"

namespace nidplan::planning {

using namespace relational;

std::uint32_t RelaxedHeuristic::freshAtomId() {
  ops_needing_.emplace_back();
  return atom_count_++;
}

std::uint32_t RelaxedHeuristic::atomId(GroundAtom a) {
  auto it = ids_.find(a);
  if (it != ids_.end())
    return it->second;
  const std::uint32_t id = freshAtomId();
  ids_.emplace(a, id);
  return id;
}

std::uint32_t RelaxedHeuristic::negatedAtomId(GroundAtom a) {
  auto it = negated_ids_.find(a);
  if (it != negated_ids_.end())
    return it->second;
  const std::uint32_t id = freshAtomId();
  negated_ids_.emplace(a, id);
  negated_.push_back({a, id});
  return id;
}

std::optional<std::uint32_t> RelaxedHeuristic::atomIndex(GroundAtom a) const {
  auto it = ids_.find(a);
  if (it == ids_.end())
    return std::nullopt;
  return it->second;
}

RelaxedHeuristic::RelaxedHeuristic(const PlanningTask& task, const State& reference,
                                   double min_probability, bool prune_dominated)
    : RelaxedHeuristic(task, reference, Relaxation{min_probability, prune_dominated, false}) {}

RelaxedHeuristic::RelaxedHeuristic(const PlanningTask& task, const State& reference,
                                   const Relaxation& relaxation)
    : negation_(relaxation.negation_and_derived) {
  const Domain& d = task.domain();
  const std::vector<char> statics = staticSymbols(d);
  // one group per ground rule, and one per conditional part (its context adds preconditions)
  // `least`: the probability below which an outcome is not in the determinization
  auto addGroup = [&](const std::vector<std::uint32_t>& pre, const std::vector<Outcome>& outcomes,
                      const Substitution& sub, double least) {
    const auto first = static_cast<std::uint32_t>(ops_.size());
    for (const Outcome& o : outcomes) {
      if (o.probability <= 0.0 || o.probability < least)
        continue;
      Op op;
      op.pre = pre;
      for (const Literal& l : o.changes)
        if (l.relation == Relation::True)
          op.add.push_back(atomId(groundAtom(l, sub)));
        else if (negation_ && l.relation == Relation::False)
          op.add.push_back(negatedAtomId(groundAtom(l, sub)));
      if (op.add.empty())
        continue;  // adds nothing: useless in the relaxation
      ops_.push_back(std::move(op));
    }
    const auto last = static_cast<std::uint32_t>(ops_.size());
    if (last > first)
      groups_.push_back({static_cast<std::uint32_t>(pre.size()), first, last});
  };
  // the context atoms that change (positive ones; with negation_ also negative ones and derived
  // conjunctions); a part's are added to its rule's, once
  auto relaxedPre = [&](const std::vector<Literal>& context, const Substitution& sub,
                        std::vector<std::uint32_t>& pre, std::size_t distinct_from) {
    for (const Literal& l : context) {
      if (statics[l.symbol])
        continue;  // forEachGroundRule checked it in the reference state
      const std::optional<std::uint32_t> id = relaxedAtom(l, sub, d);
      if (id &&
          std::find(pre.begin(), pre.begin() + distinct_from, *id) == pre.begin() + distinct_from)
        pre.push_back(*id);
    }
  };
  forEachGroundRule(
      task, reference, statics, [&](std::size_t, std::size_t r, const Substitution& sub) {
        const Rule& rule = d.rules.rules[r];
        std::vector<std::uint32_t> pre;
        relaxedPre(rule.context, sub, pre, 0);
        addGroup(pre, rule.outcomes, sub, relaxation.min_probability * rule.probabilityTotal());
        for (const ConditionalPart& part : rule.parts) {
          std::vector<std::uint32_t> part_pre = pre;
          relaxedPre(part.context, sub, part_pre, pre.size());
          addGroup(part_pre, part.outcomes, sub, 0.0);  // as the search takes them
        }
      });
  const Substitution none;
  for (const Literal& l : d.goal.literals)
    if (const std::optional<std::uint32_t> id = relaxedAtom(l, none, d))
      goal_.push_back(*id);
  if (relaxation.prune_dominated)
    pruneDominated();
  if (negation_)
    addAxioms(task, reference, statics);
  for (std::size_t g = 0; g < groups_.size(); ++g)
    for (std::uint32_t p : ops_[groups_[g].first].pre)
      ops_needing_[p].push_back(static_cast<std::uint32_t>(g));
  is_goal_.assign(atom_count_, 0);
  for (std::uint32_t g : goal_) {
    goal_count_ += is_goal_[g] ? 0 : 1;
    is_goal_[g] = 1;
  }
  pre_count_.resize(groups_.size());
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    pre_count_[g] = groups_[g].pre_count;
    if (pre_count_[g] == 0)
      no_pre_.push_back(static_cast<std::uint32_t>(g));
  }
}

std::optional<std::uint32_t> RelaxedHeuristic::relaxedAtom(const Literal& l,
                                                           const Substitution& sub,
                                                           const Domain& d) {
  if (!l.isBinary())
    return std::nullopt;
  const Symbol& sym = d.symbols[l.symbol];
  if (!sym.isDerived())
    return l.relation == Relation::True ? atomId(groundAtom(l, sub))
           : negation_                  ? std::optional(negatedAtomId(groundAtom(l, sub)))
                                        : std::nullopt;
  if (!negation_ || l.relation != Relation::True || sym.kind != SymbolKind::Conjunction)
    return std::nullopt;
  const GroundAtom a = groundAtom(l, sub);
  if (ids_.find(a) == ids_.end())
    derived_open_.push_back(a);
  return atomId(a);
}

void RelaxedHeuristic::addAxioms(const PlanningTask& task, const State& reference,
                                 const std::vector<char>& statics) {
  const Domain& d = task.domain();
  const std::size_t n = reference.objectCount();
  // the body's atoms under `sub`, false when a static literal of it does not hold in `reference`
  auto body = [&](const Definition& def, const Substitution& sub, std::vector<std::uint32_t>& pre) {
    for (const Literal& l : def.body) {
      if (statics[l.symbol]) {
        if (!holds(l, sub, reference))
          return false;
        continue;
      }
      if (const std::optional<std::uint32_t> id = relaxedAtom(l, sub, d))
        if (std::find(pre.begin(), pre.end(), *id) == pre.end())
          pre.push_back(*id);
    }
    return true;
  };
  auto axiom = [&](std::vector<std::uint32_t> pre, std::uint32_t head) {
    Op op;
    op.pre = std::move(pre);
    op.add = {head};
    op.axiom = true;
    const auto first = static_cast<std::uint32_t>(ops_.size());
    groups_.push_back({static_cast<std::uint32_t>(op.pre.size()), first, first + 1, 0.0});
    ops_.push_back(std::move(op));
  };
  while (!derived_open_.empty()) {
    const GroundAtom a = derived_open_.back();
    derived_open_.pop_back();
    const std::uint32_t head = ids_.at(a);
    const Symbol& sym = d.symbols[atomSymbol(a)];
    const Definition& def = sym.def();
    Substitution sub;
    for (int i = 0; i < sym.arity; ++i)
      sub.object[i] = atomArg(a, i);
    if (def.quantifier == Definition::Quantifier::Exists) {
      // one axiom per binding of the body's other variables
      forEachExtension(n, bodyVariablesBeyond(def, sym.arity, {}), sub, [&](const Substitution& e) {
        std::vector<std::uint32_t> pre;
        if (body(def, e, pre))
          axiom(std::move(pre), head);
      });
      continue;
    }
    // All Q: for every binding of Q the body holds for some binding of the rest R: with R
    // empty the bodies' atoms together; else, per binding of Q, an atom of its own that an
    // axiom per binding of R reaches
    const std::vector<int> rest = bodyVariablesBeyond(def, sym.arity, def.quantified);
    std::vector<std::uint32_t> pre;
    bool possible = true;
    forEachExtension(n, def.quantified, sub, [&](const Substitution& q) {
      if (!possible)
        return;
      if (rest.empty()) {
        possible = body(def, q, pre);
        return;
      }
      const std::uint32_t some = freshAtomId();
      Substitution qq = q;
      bool any = false;
      forEachExtension(n, rest, qq, [&](const Substitution& e) {
        std::vector<std::uint32_t> inner;
        if (body(def, e, inner)) {
          axiom(std::move(inner), some);
          any = true;
        }
      });
      possible = any;
      pre.push_back(some);
    });
    if (possible)
      axiom(std::move(pre), head);
  }
}

namespace {

bool subset(const std::vector<std::uint32_t>& a, const std::vector<std::uint32_t>& b) {
  return std::includes(b.begin(), b.end(), a.begin(), a.end());  // both sorted
}

}  // namespace

void RelaxedHeuristic::pruneDominated() {
  std::vector<std::vector<std::uint32_t>> pre(ops_.size()), add(ops_.size());
  std::vector<std::vector<std::uint32_t>> achievers(atom_count_);
  for (std::size_t i = 0; i < ops_.size(); ++i) {
    pre[i] = ops_[i].pre;
    add[i] = ops_[i].add;
    std::sort(pre[i].begin(), pre[i].end());
    std::sort(add[i].begin(), add[i].end());
    add[i].erase(std::unique(add[i].begin(), add[i].end()), add[i].end());
    for (std::uint32_t a : add[i])
      achievers[a].push_back(static_cast<std::uint32_t>(i));
  }
  // op i is dominated by op j when j needs no more and adds no less (the first of equal ones
  // stays): every relaxed cost through i is reached through j at no more, so h_add and h_max
  // keep their values
  std::vector<char> dominated(ops_.size(), 0);
  for (std::size_t i = 0; i < ops_.size(); ++i) {
    const std::uint32_t rarest =
        *std::min_element(add[i].begin(), add[i].end(), [&](std::uint32_t a, std::uint32_t b) {
          return achievers[a].size() < achievers[b].size();
        });
    for (std::uint32_t j : achievers[rarest]) {
      if (j == i || pre[j].size() > pre[i].size() || add[j].size() < add[i].size())
        continue;
      const bool equal = pre[j] == pre[i] && add[j] == add[i];
      if ((equal && j < i) || (!equal && subset(pre[j], pre[i]) && subset(add[i], add[j]))) {
        dominated[i] = 1;
        break;
      }
    }
  }
  std::vector<Op> ops;
  std::vector<Group> groups;
  for (const Group& g : groups_) {
    const auto first = static_cast<std::uint32_t>(ops.size());
    for (std::uint32_t i = g.first; i < g.last; ++i)
      if (!dominated[i])
        ops.push_back(std::move(ops_[i]));
    const auto last = static_cast<std::uint32_t>(ops.size());
    if (last > first)
      groups.push_back({g.pre_count, first, last});
  }
  ops_ = std::move(ops);
  groups_ = std::move(groups);
}

void RelaxedHeuristic::propagate(const State& s, bool max) {
  ++evaluations_;
  const std::size_t n = atom_count_;
  cost_.assign(n, kInfinity);
  supporter_.assign(n, -1);
  remaining_ = pre_count_;
  sum_.assign(groups_.size(), 0.0);
  for (auto& b : buckets_)
    b.clear();
  using Item = std::pair<double, std::uint32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> overflow;  // costs past kBuckets
  auto push = [&](double c, std::uint32_t a) {
    if (c >= static_cast<double>(kBuckets)) {
      overflow.push({c, a});
      return;
    }
    const auto b = static_cast<std::size_t>(c);
    if (b >= buckets_.size())
      buckets_.resize(b + 1);
    buckets_[b].push_back(a);
  };
  for (GroundAtom a : s.facts()) {
    auto it = ids_.find(a);
    if (it == ids_.end())
      continue;
    cost_[it->second] = 0.0;
    push(0.0, it->second);
  }
  for (const auto& [a, id] : negated_)
    if (!s.holds(a)) {
      cost_[id] = 0.0;
      push(0.0, id);
    }
  auto fire = [&](std::size_t g) {
    const double c = sum_[g] + groups_[g].cost;  // unit cost per operator, 0 per axiom
    for (std::uint32_t i = groups_[g].first; i < groups_[g].last; ++i)
      for (std::uint32_t a : ops_[i].add)
        if (c < cost_[a]) {
          cost_[a] = c;
          supporter_[a] = static_cast<std::int64_t>(i);
          push(c, a);
        }
  };
  for (std::uint32_t g : no_pre_)
    fire(g);
  std::size_t goals_left = goal_count_;
  // settles atom a at cost c; false once every goal atom is settled
  auto settle = [&](double c, std::uint32_t a) {
    if (c > cost_[a])
      return true;  // stale
    if (is_goal_[a] && --goals_left == 0)
      return false;
    for (std::uint32_t i : ops_needing_[a]) {
      sum_[i] = max ? std::max(sum_[i], c) : sum_[i] + c;
      if (--remaining_[i] == 0)
        fire(i);
    }
    return true;
  };
  if (goals_left == 0)
    return;
  for (std::size_t b = 0; b < buckets_.size(); ++b) {
    std::vector<std::uint32_t>& bucket = buckets_[b];
    std::sort(bucket.begin(), bucket.end());
    bucket.erase(std::unique(bucket.begin(), bucket.end()), bucket.end());
    // by index: an axiom (cost 0) appends to this bucket, and any push may move the buckets
    for (std::size_t i = 0; i < buckets_[b].size(); ++i)
      if (!settle(static_cast<double>(b), buckets_[b][i]))
        return;
  }
  while (!overflow.empty()) {
    const auto [c, a] = overflow.top();
    overflow.pop();
    if (!settle(c, a))
      return;
  }
}

double RelaxedHeuristic::hAdd(const State& s) {
  propagate(s);
  double h = 0.0;
  for (std::uint32_t g : goal_)
    h += cost_[g];
  return h;
}

double RelaxedHeuristic::hMax(const State& s) {
  propagate(s, true);
  double h = 0.0;
  for (std::uint32_t g : goal_)
    h = std::max(h, cost_[g]);
  return h;
}

bool RelaxedHeuristic::helpful(GroundAtom a) const {
  auto it = ids_.find(a);
  return it != ids_.end() && it->second < helpful_.size() && helpful_[it->second];
}

double RelaxedHeuristic::hFF(const State& s) {
  propagate(s);
  return relaxedPlan();
}

double RelaxedHeuristic::hAddMarked(const State& s) {
  const double h = hAdd(s);
  relaxedPlan();
  return h;
}

double RelaxedHeuristic::relaxedPlan() {
  helpful_.resize(atom_count_, 0);
  for (std::uint32_t a : helpful_atoms_)
    helpful_[a] = 0;
  helpful_atoms_.clear();
  std::vector<char> used(ops_.size(), 0), seen(atom_count_, 0);
  std::vector<std::uint32_t> open;
  for (std::uint32_t g : goal_) {
    if (cost_[g] == kInfinity)
      return kInfinity;
    open.push_back(g);
  }
  double count = 0.0;
  while (!open.empty()) {
    const std::uint32_t a = open.back();
    open.pop_back();
    if (seen[a] || cost_[a] == 0.0)
      continue;
    seen[a] = 1;
    if (cost_[a] == 1.0) {
      helpful_[a] = 1;
      helpful_atoms_.push_back(a);
    }
    const std::int64_t op = supporter_[a];
    if (op < 0 || used[op])
      continue;
    used[op] = 1;
    count += ops_[op].axiom ? 0.0 : 1.0;
    for (std::uint32_t p : ops_[op].pre)
      open.push_back(p);
  }
  return count;
}

}  // namespace nidplan::planning
