#include "nidplan/planning/prada_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "nidplan/planning/grounding.h"
#include "nidplan/relational/derivation.h"
#include "nidplan/util/error.h"

namespace nidplan::planning {

using namespace relational;

PradaModel::PradaModel(const PlanningTask& task, const State& reference, Settings settings)
    : task_(&task), settings_(settings), n_(task.domain().objects.size()) {
  const Domain& d = task.domain();
  const SymbolTable& symbols = d.symbols;
  const std::size_t ns = symbols.size();
  for (const Rule& r : d.rules.rules)
    if (!r.parts.empty())
      throw util::InputError(
          r.where,
          "PRADA's network does not model a rule's conditional parts (a "
          "factored conditional effect): plan with replan, hindsight, uct or sst");

  // slots: one per ground atom, |range| for integer-set primitive functions
  base_.assign(ns, 0);
  width_.assign(ns, 0);
  for (std::size_t s = 0; s < ns; ++s) {
    const Symbol& sym = symbols[static_cast<SymbolId>(s)];
    if (sym.isAction())
      continue;
    std::size_t count = 1;
    for (int i = 0; i < sym.arity; ++i)
      count *= n_;
    width_[s] = (sym.range == RangeKind::IntegerSet && !sym.isDerived())
                    ? static_cast<std::uint32_t>(sym.values.size())
                    : 1;
    base_[s] = static_cast<std::uint32_t>(slots_);
    slots_ += count * width_[s];
  }
  // one marginal per ground atom, copied for every sampled sequence: refuse what cannot fit
  constexpr std::size_t kMaxSlots = 20'000'000;
  if (slots_ > kMaxSlots)
    throw util::InputError("PRADA's network would have " + std::to_string(slots_) +
                           " variables (at most " + std::to_string(kMaxSlots) +
                           "): too many objects for the symbols' arities");

  static_ = staticSymbols(d);
  for (GroundAtom a : reference.facts())
    if (static_[atomSymbol(a)])
      static_facts_.push_back(a);
  for (const auto& [a, v] : reference.values())
    if (static_[atomSymbol(a)])
      static_values_.emplace_back(a, v);

  // derived symbols needed by contexts and the goal, with what they depend on
  std::vector<char> needed(ns, 0);
  std::function<void(SymbolId)> need = [&](SymbolId s) {
    if (needed[s] || !symbols[s].isDerived())
      return;
    needed[s] = 1;
    const Definition& def = symbols[s].def();
    for (const Literal& l : def.body)
      need(l.symbol);
    if (symbols[s].kind != SymbolKind::Conjunction && symbols[s].kind != SymbolKind::Count)
      need(def.base);
  };
  for (const Rule& r : d.rules.rules)
    for (const Literal& l : r.context)
      need(l.symbol);
  for (const Literal& l : d.goal.literals)
    need(l.symbol);
  for (SymbolId s : symbols.derivationOrder())
    if (needed[s])
      derived_.push_back(s);

  // ground rules, pruned by their static context literals
  rules_of_action_.assign(task.actions().size(), {});
  forEachGroundRule(
      task, reference, static_, [&](std::size_t a, std::size_t ri, const Substitution& full) {
        const Rule& rule = d.rules.rules[ri];
        GroundRule g;
        g.action = a;
        g.changes = rule.changesSomething();
        for (const Literal& l : rule.context)
          if (!isStatic(l.symbol))
            g.context.push_back(groundLiteral(l, full));
        const double total = rule.probabilityTotal();  // as the simulator samples
        for (const Outcome& o : rule.outcomes) {
          GroundOutcome go{o.probability / total, o.reward.value_or(0.0), {}};
          for (const Literal& l : o.changes) {
            const GroundLiteral gl = groundLiteral(l, full);
            double fixed = -1.0;  // what the context says of this variable, if anything
            for (const GroundLiteral& c : g.context)
              if (c.slot == gl.slot &&
                  (c.relation == Relation::True || c.relation == Relation::False))
                fixed = c.relation == Relation::True ? 1.0 : 0.0;
            go.effects.push_back({gl.slot, gl.symbol, gl.relation, gl.value, fixed});
          }
          g.outcomes.push_back(std::move(go));
        }
        rules_of_action_[a].push_back(rules_.size());
        rules_.push_back(std::move(g));
      });
  const Substitution none;
  for (const Literal& l : d.goal.literals)
    goal_.push_back(groundLiteral(l, none));
}

std::uint32_t PradaModel::slotOf(GroundAtom atom) const {
  const SymbolId s = atomSymbol(atom);
  const int arity = task_->domain().symbols[s].arity;
  std::size_t index = 0;
  for (int i = 0; i < arity; ++i)
    index = index * n_ + atomArg(atom, i);
  return base_[s] + static_cast<std::uint32_t>(index * width_[s]);
}

PradaModel::GroundLiteral PradaModel::groundLiteral(const Literal& l,
                                                    const Substitution& sub) const {
  return {slotOf(groundAtom(l, sub)), l.symbol, l.relation, l.value};
}

double PradaModel::literalProbability(const GroundLiteral& l, const Marginals& m) const {
  switch (l.relation) {
    case Relation::True:
      return m[l.slot];
    case Relation::False:
      return 1.0 - m[l.slot];
    default:
      break;
  }
  if (width_[l.symbol] > 1 || task_->domain().symbols[l.symbol].range == RangeKind::IntegerSet) {
    const Symbol& sym = task_->domain().symbols[l.symbol];
    if (width_[l.symbol] > 1) {
      double p = 0.0;
      for (std::size_t i = 0; i < sym.values.size(); ++i)
        if (compare(sym.values[i], l.relation, l.value))
          p += m[l.slot + i];
      return p;
    }
  }
  // expectation-only variables: the comparison is taken on the expectation
  return compare(m[l.slot], l.relation, l.value) ? 1.0 : 0.0;
}

Marginals PradaModel::initial(const State& s) const {
  Marginals m(slots_, 0.0);
  const SymbolTable& symbols = task_->domain().symbols;
  for (GroundAtom a : s.facts()) {
    const SymbolId id = atomSymbol(a);
    if (!symbols[id].isDerived())
      m[slotOf(a)] = 1.0;
  }
  for (std::size_t sid = 0; sid < symbols.size(); ++sid) {
    const Symbol& sym = symbols[static_cast<SymbolId>(sid)];
    if (sym.isAction() || sym.isBinary() || sym.isDerived())
      continue;
    forEachTuple(n_, sym.arity, [&](const auto& args) {
      const GroundAtom a = makeAtom(static_cast<SymbolId>(sid), args.data(), sym.arity);
      const double v = s.value(a);
      const std::uint32_t slot = slotOf(a);
      if (width_[sid] > 1) {
        bool in_range = false;
        for (std::size_t i = 0; i < sym.values.size(); ++i)
          if (sym.values[i] == v) {
            m[slot + i] = 1.0;
            in_range = true;
          }
        // PRADA holds such a value as a distribution over its range: a value outside it
        // (a missing one reads as 0) would have no probability at all, while the simulator
        // would go on with 0, and the two would plan in different worlds
        if (!in_range && !isStatic(static_cast<SymbolId>(sid))) {
          GroundAction named;  // printed as an action is: name(a b)
          named.symbol = static_cast<SymbolId>(sid);
          named.arity = static_cast<std::uint8_t>(sym.arity);
          for (int k = 0; k < sym.arity; ++k)
            named.args[k] = atomArg(a, k);
          char value[32];
          std::snprintf(value, sizeof value, "%g", v);
          const std::string message = "PRADA needs every value of '" + sym.name +
                                      "' inside its range, but " +
                                      toString(named, symbols, task_->domain().objects) + " is " +
                                      (s.hasValue(a) ? std::string(value) : "missing (read as 0)") +
                                      ": give it a value in the state file";
          // the start state names its file; a state reached since has none to name
          const relational::Domain& d = task_->domain();
          if (!d.state_where.file.empty() && s == d.state)
            throw util::InputError(d.state_where, message);
          throw util::InputError(message);
        }
      } else {
        m[slot] = v;
      }
    });
  }
  derive(m);
  return m;
}

void PradaModel::derive(Marginals& m) const {
  for (SymbolId s : derived_)
    deriveSymbol(s, m);
}

void PradaModel::deriveSymbol(SymbolId s, Marginals& m) const {
  const SymbolTable& symbols = task_->domain().symbols;
  const Symbol& sym = symbols[s];
  const Definition& def = sym.def();
  auto bodyProbability = [&](const Substitution& sub) {
    double p = 1.0;
    for (const Literal& l : def.body) {
      p *= literalProbability(groundLiteral(l, sub), m);
      if (p == 0.0)
        break;
    }
    return p;
  };
  // P(exists an extension over `rest` under which the body holds), treating them independent
  auto exists = [&](Substitution& sub, const std::vector<int>& rest) {
    if (rest.empty())
      return bodyProbability(sub);
    double none = 1.0;
    forEachExtension(n_, rest, sub,
                     [&](const Substitution& e) { none *= 1.0 - bodyProbability(e); });
    return 1.0 - none;
  };
  auto bind = [&](const auto& args) {
    Substitution sub;
    for (int i = 0; i < sym.arity; ++i)
      sub.object[i] = args[i];
    return sub;
  };
  switch (sym.kind) {
    case SymbolKind::Conjunction: {
      const bool all = def.quantifier == Definition::Quantifier::ForAll;
      const std::vector<int> rest =
          bodyVariablesBeyond(def, sym.arity, all ? def.quantified : std::vector<int>{});
      forEachTuple(n_, sym.arity, [&](const auto& args) {
        Substitution sub = bind(args);
        double p;
        if (all) {
          p = 1.0;
          forEachExtension(n_, def.quantified, sub, [&](const Substitution& q) {
            Substitution qq = q;
            p *= exists(qq, rest);
          });
        } else {
          p = exists(sub, rest);
        }
        m[slotOf(makeAtom(s, args.data(), sym.arity))] = p;
      });
      break;
    }
    case SymbolKind::Count: {
      const std::vector<int> rest = bodyVariablesBeyond(def, sym.arity, def.quantified);
      forEachTuple(n_, sym.arity, [&](const auto& args) {
        Substitution sub = bind(args);
        double e = 0.0;
        forEachExtension(n_, def.quantified, sub, [&](const Substitution& q) {
          Substitution qq = q;
          e += exists(qq, rest);
        });
        m[slotOf(makeAtom(s, args.data(), sym.arity))] = e;
      });
      break;
    }
    case SymbolKind::TransClosure: {
      // above(x,y) = on(x,y) or exists z: on(x,z) and above(z,y), iterated to a fixed point
      const SymbolId b = def.base;
      auto p0 = [&](std::size_t x, std::size_t y) {
        const std::array<ObjectIndex, 2> xy{static_cast<ObjectIndex>(x),
                                            static_cast<ObjectIndex>(y)};
        return m[slotOf(makeAtom(b, xy.data(), 2))];
      };
      std::vector<double> A(n_ * n_, 0.0), next(n_ * n_, 0.0), P(n_ * n_, 0.0);
      for (std::size_t x = 0; x < n_; ++x)
        for (std::size_t y = 0; y < n_; ++y)
          P[x * n_ + y] = A[x * n_ + y] = x == y ? 0.0 : p0(x, y);
      for (std::size_t iter = 1; iter < n_; ++iter) {
        double change = 0.0;
        for (std::size_t x = 0; x < n_; ++x)
          for (std::size_t y = 0; y < n_; ++y) {
            if (x == y)
              continue;
            double none = 1.0 - P[x * n_ + y];
            for (std::size_t z = 0; z < n_; ++z) {
              const double pxz = P[x * n_ + z];
              if (z == x || z == y || pxz <= 1e-12)
                continue;
              none *= 1.0 - pxz * A[z * n_ + y];
            }
            next[x * n_ + y] = 1.0 - none;
            change = std::max(change, std::fabs(next[x * n_ + y] - A[x * n_ + y]));
          }
        std::swap(A, next);
        if (change < 1e-9)
          break;
      }
      for (std::size_t x = 0; x < n_; ++x)
        for (std::size_t y = 0; y < n_; ++y) {
          if (x == y)
            continue;
          const std::array<ObjectIndex, 2> xy{static_cast<ObjectIndex>(x),
                                              static_cast<ObjectIndex>(y)};
          m[slotOf(makeAtom(s, xy.data(), 2))] = A[x * n_ + y];
        }
      break;
    }
    case SymbolKind::Sum:
    case SymbolKind::Avg:
    case SymbolKind::Max: {
      const SymbolId b = def.base;
      const Symbol& bs = symbols[b];
      double sum = 0.0, max = -1e300;
      std::size_t count = 0;
      forEachTuple(n_, bs.arity, [&](const auto& args) {
        const std::uint32_t slot = slotOf(makeAtom(b, args.data(), bs.arity));
        double e = m[slot];
        if (width_[b] > 1) {
          e = 0.0;
          for (std::size_t i = 0; i < bs.values.size(); ++i)
            e += bs.values[i] * m[slot + i];
        }
        sum += e;
        max = std::max(max, e);
        ++count;
      });
      double v = sum;
      if (sym.kind == SymbolKind::Avg)
        v = count ? sum / static_cast<double>(count) : 0.0;
      if (sym.kind == SymbolKind::Max)
        v = count ? max : 0.0;
      m[slotOf(makeAtom(s, nullptr, 0))] = v;
      break;
    }
    default:
      break;
  }
}

void PradaModel::evaluate(const Marginals& m, Slice& slice) const {
  const double cut = settings_.context_cutoff;
  std::vector<double>& phi = slice.phi;
  phi.resize(rules_.size());
  for (std::size_t r = 0; r < rules_.size(); ++r) {
    double p = 1.0;
    for (const GroundLiteral& l : rules_[r].context) {
      p *= literalProbability(l, m);
      if (p < cut)
        break;
    }
    phi[r] = p < cut ? 0.0 : p;
  }
  slice.psi.assign(rules_.size(), 0.0);
  slice.action_weight.assign(rules_of_action_.size(), 0.0);
  std::vector<double>& suffix = slice.suffix;
  for (std::size_t a = 0; a < rules_of_action_.size(); ++a) {
    const auto& rs = rules_of_action_[a];
    // P(psi_r) = P(phi_r) * prod over the action's other rules of (1 - P(phi_r'))
    suffix.assign(rs.size() + 1, 1.0);
    for (std::size_t i = rs.size(); i-- > 0;)
      suffix[i] = suffix[i + 1] * (1.0 - phi[rs[i]]);
    double prefix = 1.0;
    for (std::size_t i = 0; i < rs.size(); ++i) {
      const std::size_t r = rs[i];
      double psi = phi[r] * prefix * suffix[i + 1];
      if (psi < cut)
        psi = 0.0;
      slice.psi[r] = psi;
      if (rules_[r].changes)
        slice.action_weight[a] += psi;
      prefix *= 1.0 - phi[r];
    }
  }
  double g = 1.0;
  for (const GroundLiteral& l : goal_)
    g *= literalProbability(l, m);
  slice.goal_probability = g;
}

double PradaModel::advance(Marginals& m, const Slice& slice, std::size_t a) const {
  // Factored frontier: P_{t+1}(v) = P_t(v) + sum_r P(psi_r) sum_{o of r touching v} p_o
  // (T_o(P_t)(v) - P_t(v)), which is Lang & Toussaint's update with P(v | r) = impact(r, v) + (1 -
  // impactTotal(r, v)) P_t(v).
  const SymbolTable& symbols = task_->domain().symbols;
  struct Delta {
    std::uint32_t slot;
    double change;
    bool probability;  // a probability (clamped to [0, 1]) rather than an expectation
  };
  std::vector<Delta> delta;
  double reward = 0.0;
  for (std::size_t r : rules_of_action_[a]) {
    const double psi = slice.psi[r];
    if (psi == 0.0)
      continue;
    for (const GroundOutcome& o : rules_[r].outcomes) {
      const double w = psi * o.probability;
      if (w == 0.0)
        continue;
      reward += w * o.reward;
      for (const Effect& e : o.effects) {
        if (e.relation == Relation::True || e.relation == Relation::False) {
          const double target = e.relation == Relation::True ? 1.0 : 0.0;
          const double prior = settings_.condition_on_context && e.context_value >= 0.0
                                   ? e.context_value
                                   : m[e.slot];
          delta.push_back({e.slot, w * (target - prior), true});
          continue;
        }
        const Symbol& sym = symbols[e.symbol];
        const std::uint32_t width = width_[e.symbol];
        if (width <= 1) {
          const double target = e.relation == Relation::Increase ? m[e.slot] + e.value : e.value;
          delta.push_back({e.slot, w * (target - m[e.slot]), false});
          continue;
        }
        // the outcome's map T_o on the distribution; values off the range go to its nearest end
        auto nearest = [&](double v) {
          std::uint32_t best = 0;
          for (std::uint32_t j = 1; j < width; ++j)
            if (std::fabs(sym.values[j] - v) < std::fabs(sym.values[best] - v))
              best = j;
          return best;
        };
        std::vector<double> t(width, 0.0);
        if (e.relation == Relation::Increase) {
          for (std::uint32_t i = 0; i < width; ++i)
            t[nearest(sym.values[i] + e.value)] += m[e.slot + i];
        } else {
          t[nearest(e.value)] = 1.0;
        }
        for (std::uint32_t i = 0; i < width; ++i)
          delta.push_back({e.slot + i, w * (t[i] - m[e.slot + i]), true});
      }
    }
  }
  for (const Delta& d : delta)
    m[d.slot] += d.change;
  for (const Delta& d : delta)
    if (d.probability)
      m[d.slot] = std::clamp(m[d.slot], 0.0, 1.0);  // rounding only
  derive(m);
  return reward;
}

std::vector<Marginals> PradaModel::propagate(const State& s,
                                             const std::vector<std::size_t>& actions) const {
  std::vector<Marginals> out;
  Marginals m = initial(s);
  out.push_back(m);
  Slice slice;
  for (std::size_t a : actions) {
    evaluate(m, slice);
    advance(m, slice, a);
    out.push_back(m);
  }
  return out;
}

double PradaModel::probability(GroundAtom atom, const Marginals& m) const {
  const SymbolId s = atomSymbol(atom);
  const std::uint32_t slot = slotOf(atom);
  if (width_[s] > 1) {
    const Symbol& sym = task_->domain().symbols[s];
    double e = 0.0;
    for (std::size_t i = 0; i < sym.values.size(); ++i)
      e += sym.values[i] * m[slot + i];
    return e;
  }
  return m[slot];
}

bool PradaModel::sameStatics(const State& s) const {
  // static functions count too: the groundings were filtered by comparisons on them (size(X)=1)
  std::vector<GroundAtom> facts;
  for (GroundAtom a : s.facts())
    if (static_[atomSymbol(a)])
      facts.push_back(a);
  std::vector<std::pair<GroundAtom, double>> values;
  for (const auto& [a, v] : s.values())
    if (static_[atomSymbol(a)])
      values.emplace_back(a, v);
  return facts == static_facts_ && values == static_values_;
}

}  // namespace nidplan::planning
