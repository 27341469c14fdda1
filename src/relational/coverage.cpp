#include "nidplan/relational/coverage.h"

#include <algorithm>
#include <cmath>

#include "nidplan/relational/object.h"
#include "nidplan/relational/symbol.h"

namespace nidplan::relational {

bool GroundAction::operator==(const GroundAction& o) const {
  return symbol == o.symbol && arity == o.arity &&
         std::equal(args.begin(), args.begin() + arity, o.args.begin());
}

std::string toString(const GroundAction& a, const SymbolTable& symbols,
                     const ObjectTable& objects) {
  std::string s = symbols[a.symbol].name + "(";
  for (int i = 0; i < a.arity; ++i) {
    if (i > 0)
      s += " ";
    s += objects.name(a.args[i]);
  }
  return s + ")";
}

std::uint64_t actionKey(const GroundAction& a) {
  return makeAtom(a.symbol, a.args.data(), a.arity);
}

CoverageChecker::CoverageChecker(const RuleSet& rules) : rules_(&rules) {
  matchers_.reserve(rules.rules.size());
  for (std::size_t i = 0; i < rules.rules.size(); ++i) {
    const Rule& r = rules.rules[i];
    matchers_.emplace_back(r.context, r.actionVariables(), r.deicticVariables());
    if (r.is_default)
      continue;
    if (r.actionVariables().empty() && r.action.arity > 0) {
      GroundAction g;
      g.symbol = r.action.symbol;
      g.arity = r.action.arity;
      for (int k = 0; k < g.arity; ++k)
        g.args[k] = r.action.args[k].index;
      ground_[actionKey(g)].push_back(i);
    } else {
      if (lifted_.size() <= r.action.symbol)
        lifted_.resize(r.action.symbol + 1);
      lifted_[r.action.symbol].push_back(i);
    }
  }
}

template <class F>
void CoverageChecker::forEachCandidate(const GroundAction& action, F&& f) const {
  if (action.symbol < lifted_.size())
    for (std::size_t r : lifted_[action.symbol])
      f(r);
  if (!ground_.empty()) {
    auto it = ground_.find(actionKey(action));
    if (it != ground_.end())
      for (std::size_t r : it->second)
        f(r);
  }
}

std::vector<std::size_t> CoverageChecker::candidateRules(const GroundAction& action) const {
  std::vector<std::size_t> out;
  forEachCandidate(action, [&](std::size_t r) { out.push_back(r); });
  std::sort(out.begin(), out.end());
  return out;
}

bool CoverageChecker::bindAction(std::size_t r, const GroundAction& action,
                                 Substitution& sub) const {
  const Rule& rule = rules_->rules[r];
  if (rule.is_default || rule.action.symbol != action.symbol || rule.action.arity != action.arity)
    return false;
  for (int i = 0; i < action.arity; ++i) {
    const Term& t = rule.action.args[i];
    const ObjectIndex o = action.args[i];
    if (!t.variable) {
      if (t.index != o)
        return false;
    } else if (sub.bound(t.index)) {
      if (sub.object[t.index] != o)
        return false;
    } else {
      // distinct variables stand for distinct objects
      for (ObjectIndex bound : sub.object)
        if (bound == o)
          return false;
      sub.object[t.index] = o;
    }
  }
  return true;
}

int CoverageChecker::contextMatches(std::size_t r, const State& state,
                                    const Substitution& action_binding, int limit,
                                    Substitution* first) const {
  int n = 0;
  matchers_[r].forEach(state, action_binding, [&](const Substitution& s) {
    if (n == 0 && first != nullptr)
      *first = s;
    return ++n < limit;
  });
  return n;
}

Covering CoverageChecker::cover(const State& state, const GroundAction& action) const {
  Covering c;
  c.rule = rules_->defaultRule();
  forEachCandidate(action, [&](std::size_t r) {
    Substitution sub;
    if (!bindAction(r, action, sub))
      return;
    Substitution full;
    if (contextMatches(r, state, sub, 2, &full) != 1)
      return;
    if (++c.candidates == 1) {
      c.rule = r;
      c.sub = full;
      c.by_default = false;
    }
  });
  if (c.candidates != 1) {
    c.rule = rules_->defaultRule();
    c.sub = Substitution();
    c.by_default = true;
  }
  return c;
}

namespace {
// An integer-set function stays in its range: a change past an end stops at that end.
double clampToRange(const Symbol& s, double v) {
  if (s.range != RangeKind::IntegerSet || s.values.empty())
    return v;
  double best = s.values.front();
  for (int x : s.values)
    if (std::fabs(x - v) < std::fabs(best - v))
      best = x;
  return best;
}
}  // namespace

namespace {
void applyChange(State& next, const Literal& l, const Substitution& sub,
                 const SymbolTable& symbols) {
  const GroundAtom a = groundAtom(l, sub);
  switch (l.relation) {
    case Relation::True:
      next.set(a, true);
      break;
    case Relation::False:
      next.set(a, false);
      break;
    case Relation::Increase:
      next.setValue(a, clampToRange(symbols[l.symbol], next.value(a) + l.value));
      break;
    default:  // Equal: set the value (validated at load: outcomes use = or +=)
      next.setValue(a, l.value);
      break;
  }
}
}  // namespace

State applyOutcome(const State& state, const Outcome& o, const Substitution& sub,
                   const SymbolTable& symbols) {
  State next = state;
  for (const Literal& l : o.changes)
    applyChange(next, l, sub, symbols);
  next.derive(symbols);
  return next;
}

bool partFires(const ConditionalPart& part, const State& state, const Substitution& sub) {
  for (const Literal& l : part.context)
    if (!holds(l, sub, state))
      return false;
  return true;
}

State applyOutcomes(const State& state, const Outcome& o,
                    const std::vector<const Outcome*>& part_outcomes, const Substitution& sub,
                    const SymbolTable& symbols) {
  if (part_outcomes.empty())
    return applyOutcome(state, o, sub, symbols);
  std::vector<const Outcome*> all = {&o};
  all.insert(all.end(), part_outcomes.begin(), part_outcomes.end());
  State next = state;
  for (Relation pass : {Relation::False, Relation::True})
    for (const Outcome* x : all)
      for (const Literal& l : x->changes)
        if (l.relation == pass)
          applyChange(next, l, sub, symbols);
  for (const Outcome* x : all)
    for (const Literal& l : x->changes)
      if (!l.isBinary())
        applyChange(next, l, sub, symbols);
  next.derive(symbols);
  return next;
}

}  // namespace nidplan::relational
