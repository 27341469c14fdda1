#include "nidplan/learning/rule_learner.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>
#include <unordered_map>

#include "nidplan/relational/coverage.h"
#include "nidplan/util/error.h"
#include "nidplan/util/random.h"

namespace nidplan::learning {

using relational::CoverageChecker;
using relational::Covering;
using relational::GroundAction;
using relational::Literal;
using relational::Relation;
using relational::Rule;
using relational::RuleSet;
using relational::State;
using relational::Substitution;
using relational::SymbolTable;
using relational::Term;
using relational::io::Experience;

const char* toString(SearchOperator op) {
  switch (op) {
    case SearchOperator::ExplainExamples:
      return "ExplainExamples";
    case SearchOperator::DropContextLiterals:
      return "DropContextLiterals";
    case SearchOperator::DropReferences:
      return "DropReferences";
    case SearchOperator::DropRules:
      return "DropRules";
    case SearchOperator::SplitOnLiterals:
      return "SplitOnLiterals";
    case SearchOperator::AddLiterals:
      return "AddLiterals";
    case SearchOperator::AddReferences:
      return "AddReferences";
  }
  return "?";
}

namespace {

using Changes = std::vector<Literal>;  // sorted by literalLess

bool literalLess(const Literal& a, const Literal& b) {
  auto key = [](const Literal& l) {
    std::array<int, 2 * relational::kMaxArity> args{};
    for (int i = 0; i < l.arity; ++i) {
      args[2 * i] = l.args[i].variable;
      args[2 * i + 1] = l.args[i].index;
    }
    return std::make_tuple(l.symbol, l.arity, args, static_cast<int>(l.relation));
  };
  return key(a) < key(b);
}

std::vector<std::string> variableNames(int n) {
  std::vector<std::string> names = relational::standardVariableNames();
  for (int v = static_cast<int>(names.size()); v < n; ++v)
    names.push_back("V" + std::to_string(v + 1));
  names.resize(std::max<std::size_t>(n, 0));
  return names;
}

int variableCount(const Rule& r) {
  int n = 0;
  auto see = [&](const Literal& l) {
    for (int i = 0; i < l.arity; ++i)
      if (l.args[i].variable)
        n = std::max(n, l.args[i].index + 1);
  };
  see(r.action);
  for (const Literal& l : r.context)
    see(l);
  return n;
}

bool mentions(const Literal& l, int v) {
  for (int i = 0; i < l.arity; ++i)
    if (l.args[i].variable && l.args[i].index == v)
      return true;
  return false;
}

// The ground atoms that became true and false, in the primitive part (binary symbols).
struct Diff {
  std::vector<relational::GroundAtom> added, removed;
  bool values_changed = false;
  bool empty() const { return added.empty() && removed.empty() && !values_changed; }
};

Diff diff(const Experience& e, const SymbolTable& symbols) {
  const State b = e.before.primitivePart(symbols), a = e.after.primitivePart(symbols);
  Diff d;
  std::set_difference(a.facts().begin(), a.facts().end(), b.facts().begin(), b.facts().end(),
                      std::back_inserter(d.added));
  std::set_difference(b.facts().begin(), b.facts().end(), a.facts().begin(), a.facts().end(),
                      std::back_inserter(d.removed));
  d.values_changed = a.values() != b.values();
  return d;
}

// The change as literals over the substitution's variables; false if it names an object no
// variable stands for, or changes a function value (then it is noise for the rule).
bool abstractChanges(const Diff& d, const Substitution& sub, const SymbolTable& symbols,
                     Changes& out) {
  out.clear();
  if (d.values_changed)
    return false;
  auto literalOf = [&](relational::GroundAtom atom, bool positive) {
    Literal l;
    l.symbol = relational::atomSymbol(atom);
    l.arity = static_cast<std::uint8_t>(symbols[l.symbol].arity);
    l.relation = positive ? Relation::True : Relation::False;
    for (int i = 0; i < l.arity; ++i) {
      const relational::ObjectIndex o = relational::atomArg(atom, i);
      int v = 0;
      while (v < relational::kMaxVariables && sub.object[v] != o)
        ++v;
      if (v == relational::kMaxVariables)
        return false;
      l.args[i] = Term::var(v);
    }
    out.push_back(l);
    return true;
  };
  for (relational::GroundAtom atom : d.added)
    if (!literalOf(atom, true))
      return false;
  for (relational::GroundAtom atom : d.removed)
    if (!literalOf(atom, false))
      return false;
  std::sort(out.begin(), out.end(), literalLess);
  return true;
}

struct Covered {
  std::size_t experience;
  Substitution sub;
};

class Learner {
 public:
  Learner(const std::vector<Experience>& experiences, const SymbolTable& symbols,
          const LearnerSettings& settings)
      : ex_(experiences), symbols_(symbols), s_(settings) {
    for (const Experience& e : ex_)
      diffs_.push_back(diff(e, symbols_));
    // Repeated experiences (a robot that tries the same thing in the same state) would each
    // propose the same explaining rule: each is proposed once, for its first occurrence.
    std::unordered_map<std::size_t, std::vector<std::size_t>> seen;
    first_same_.resize(ex_.size());
    for (std::size_t i = 0; i < ex_.size(); ++i) {
      const Experience& e = ex_[i];
      std::size_t h = e.before.hash() * 1000003u ^ e.after.hash();
      h = h * 31u + e.action.symbol;
      for (int k = 0; k < e.action.arity; ++k)
        h = h * 31u + e.action.args[k];
      std::vector<std::size_t>& same_hash = seen[h];
      first_same_[i] = i;
      for (std::size_t j : same_hash)
        if (ex_[j].action == e.action && ex_[j].before == e.before && ex_[j].after == e.after) {
          first_same_[i] = j;
          break;
        }
      if (first_same_[i] == i)
        same_hash.push_back(i);
    }
  }

  // Fits the rule's outcomes to what it covers; returns its part of the score.
  double fitOutcomes(Rule& rule, const std::vector<Covered>& covered) const {
    std::vector<std::pair<Changes, int>> groups;
    int unexplained = 0;
    std::vector<int> own(covered.size(), -1);  // each experience's group, -1: not expressible
    Changes c;
    for (std::size_t k = 0; k < covered.size(); ++k) {
      if (!abstractChanges(diffs_[covered[k].experience], covered[k].sub, symbols_, c)) {
        ++unexplained;
        continue;
      }
      auto g =
          std::find_if(groups.begin(), groups.end(), [&](const auto& p) { return p.first == c; });
      own[k] = static_cast<int>(g - groups.begin());
      if (g == groups.end())
        groups.emplace_back(c, 1);
      else
        ++g->second;
    }
    // An outcome explains an experience when applying it to the state gives the next state:
    // its own change, and any other whose extra literals already held (e.g. -home(Z) when
    // home(Z) was false).
    std::vector<std::vector<std::size_t>> explains(covered.size());
    for (std::size_t k = 0; k < covered.size(); ++k) {
      const Experience& e = ex_[covered[k].experience];
      for (std::size_t g = 0; g < groups.size(); ++g)
        if (static_cast<int>(g) == own[k] ||
            relational::applyOutcome(e.before, relational::Outcome{0.0, groups[g].first, {}},
                                     covered[k].sub, symbols_) == e.after)
          explains[k].push_back(g);
    }
    const double n = static_cast<double>(covered.size());
    std::vector<char> kept(groups.size(), 1);
    auto contribution = [&]() {
      double noise = unexplained / n, complexity = static_cast<double>(rule.context.size());
      for (std::size_t g = 0; g < groups.size(); ++g)
        if (!kept[g])
          noise += groups[g].second / n;
        else
          complexity += static_cast<double>(groups[g].first.size());
      double log_l = 0.0;
      for (std::size_t k = 0; k < covered.size(); ++k) {
        double l = s_.p_min * noise;
        for (std::size_t g : explains[k])
          if (kept[g])
            l += groups[g].second / n;
        log_l += std::log(l);
      }
      return log_l - s_.alpha * complexity;
    };
    double best = contribution();
    for (bool improved = true; improved;) {  // greedy: move outcomes into noise while it helps
      improved = false;
      std::size_t best_g = groups.size();
      for (std::size_t g = 0; g < groups.size(); ++g) {
        if (!kept[g])
          continue;
        kept[g] = 0;
        const double v = contribution();
        kept[g] = 1;
        if (v > best + 1e-12) {
          best = v;
          best_g = g;
        }
      }
      if (best_g < groups.size()) {
        kept[best_g] = 0;
        improved = true;
      }
    }
    rule.outcomes.clear();
    rule.noise_probability = unexplained / n;
    for (std::size_t g = 0; g < groups.size(); ++g) {
      if (kept[g])
        rule.outcomes.push_back({groups[g].second / n, groups[g].first, std::nullopt});
      else
        rule.noise_probability += groups[g].second / n;
    }
    return best;
  }

  // Scores the set: rules refit, those covering nothing dropped (until none is), the default
  // rule fit to the rest.
  double evaluate(std::vector<Rule> rules, RuleSet* fitted) const {
    for (;;) {
      RuleSet rs;
      rs.rules = rules;
      rs.ensureDefaultRule();
      const CoverageChecker cc(rs);
      std::vector<std::vector<Covered>> covered(rs.rules.size());
      for (std::size_t i = 0; i < ex_.size(); ++i) {
        const Covering c = cc.cover(ex_[i].before, ex_[i].action);
        covered[c.by_default ? rs.defaultRule() : c.rule].push_back({i, c.sub});
      }
      std::vector<Rule> kept;
      double score = 0.0;
      for (std::size_t r = 0; r < rs.rules.size(); ++r) {
        if (r == rs.defaultRule() || covered[r].empty())
          continue;
        Rule rule = rs.rules[r];
        score += fitOutcomes(rule, covered[r]);
        kept.push_back(std::move(rule));
      }
      if (kept.size() < rules.size()) {  // a rule covers nothing: without it, others may
        rules = std::move(kept);
        continue;
      }
      const std::vector<Covered>& rest = covered[rs.defaultRule()];
      int changed = 0;
      for (const Covered& k : rest)
        changed += !diffs_[k.experience].empty();
      const double noise =
          rest.empty() ? s_.min_default_noise
                       : std::max(s_.min_default_noise, changed / static_cast<double>(rest.size()));
      const double unchanged = static_cast<double>(rest.size()) - changed;
      if (changed > 0)
        score += changed * std::log(noise * s_.p_min_default);
      if (unchanged > 0)  // (with every experience changed, noise is 1 and this term absent)
        score += unchanged * std::log((1.0 - noise) * 100.0 * s_.p_min_default);
      if (fitted) {
        Rule d = rs.rules[rs.defaultRule()];
        d.outcomes = {{1.0 - noise, {}, std::nullopt}};
        d.noise_probability = noise;
        fitted->rules.clear();
        fitted->rules.push_back(std::move(d));
        for (Rule& r : kept)
          fitted->rules.push_back(std::move(r));
        fitted->reindex();
      }
      return score;
    }
  }

  // The experiences `rule` alone covers.
  std::vector<std::size_t> coveredBy(const Rule& rule) const {
    RuleSet rs;
    rs.rules = {rule};
    rs.ensureDefaultRule();
    const CoverageChecker cc(rs);
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < ex_.size(); ++i)
      if (!cc.cover(ex_[i].before, ex_[i].action).by_default)
        out.push_back(i);
    return out;
  }

  // `rules` with rule `replaced` (or none) taken out, `added` put in, and the rules that cover
  // any of the experiences `added` covers taken out (Pasula et al.: new rules replace old ones).
  std::vector<Rule> withRule(const std::vector<Rule>& rules, std::size_t replaced,
                             std::vector<Rule> added) const {
    std::vector<std::size_t> claimed;
    for (const Rule& a : added)
      for (std::size_t i : coveredBy(a))
        claimed.push_back(i);
    std::sort(claimed.begin(), claimed.end());
    std::vector<Rule> out;
    for (std::size_t r = 0; r < rules.size(); ++r) {
      if (r == replaced)
        continue;
      const std::vector<std::size_t> mine = coveredBy(rules[r]);
      const bool overlaps = std::any_of(mine.begin(), mine.end(), [&](std::size_t i) {
        return std::binary_search(claimed.begin(), claimed.end(), i);
      });
      if (!overlaps)
        out.push_back(rules[r]);
    }
    for (Rule& a : added)
      out.push_back(std::move(a));
    return out;
  }

  // Literals over variables 0..n-1 (distinct ones in each literal) of the binary state symbols.
  std::vector<Literal> literalsOver(int n) const {
    std::vector<Literal> out;
    for (std::size_t s = 0; s < symbols_.size(); ++s) {
      const relational::Symbol& sym = symbols_[static_cast<relational::SymbolId>(s)];
      if (sym.isAction() || !sym.isBinary() || !sym.isEvaluated() || sym.arity > n)
        continue;
      std::vector<int> args(sym.arity, 0);
      std::function<void(int)> place = [&](int i) {
        if (i == sym.arity) {
          Literal l;
          l.symbol = static_cast<relational::SymbolId>(s);
          l.arity = static_cast<std::uint8_t>(sym.arity);
          for (int k = 0; k < sym.arity; ++k)
            l.args[k] = Term::var(args[k]);
          out.push_back(l);
          return;
        }
        for (int v = 0; v < n; ++v) {
          if (std::find(args.begin(), args.begin() + i, v) != args.begin() + i)
            continue;
          args[i] = v;
          place(i + 1);
        }
      };
      place(0);
    }
    return out;
  }

  bool inContext(const Rule& r, const Literal& l) const {
    return std::any_of(r.context.begin(), r.context.end(), [&](const Literal& c) {
      return c.symbol == l.symbol && c.arity == l.arity && c.args == l.args;
    });
  }

  // ExplainExamples (Pasula et al., JAIR 2007): a rule for one experience no rule covers.
  std::vector<Rule> explain(std::size_t i) const {
    const Experience& e = ex_[i];
    Rule r;
    r.action.symbol = e.action.symbol;
    r.action.arity = e.action.arity;
    Substitution sub;
    int n = 0;
    auto variableFor = [&](relational::ObjectIndex o) {
      for (int v = 0; v < n; ++v)
        if (sub.object[v] == o)
          return v;
      sub.object[n] = o;
      return n++;
    };
    for (int k = 0; k < e.action.arity; ++k)
      r.action.args[k] = Term::var(variableFor(e.action.args[k]));
    const int action_vars = n;
    int changed_objects = 0;
    for (const auto* atoms : {&diffs_[i].added, &diffs_[i].removed})
      for (relational::GroundAtom atom : *atoms)
        for (int k = 0; k < symbols_[relational::atomSymbol(atom)].arity; ++k) {
          const relational::ObjectIndex o = relational::atomArg(atom, k);
          bool known = false;
          for (int v = 0; v < n; ++v)
            known = known || sub.object[v] == o;
          if (!known && changed_objects < s_.max_changed_objects && n < relational::kMaxVariables) {
            variableFor(o);
            ++changed_objects;
          }
        }
    for (Literal l : literalsOver(n)) {
      l.relation = relational::holds(l, sub, e.before) ? Relation::True : Relation::False;
      r.context.push_back(l);
    }
    r.variable_names = variableNames(n);
    r.outcomes = {{1.0, {}, std::nullopt}};
    // keep the context only if it binds the references uniquely in this experience
    RuleSet rs;
    rs.rules = {r};
    rs.ensureDefaultRule();
    const CoverageChecker cc(rs);
    const std::size_t at = rs.defaultRule() == 0 ? 1 : 0;
    Substitution binding;
    if (!cc.bindAction(at, e.action, binding) || cc.contextMatches(at, e.before, binding, 2) != 1) {
      r.context.clear();
      r.variable_names = variableNames(action_vars);
    }
    return {r};
  }

  // Renumbers a rule's variables to 0..k-1 after some were dropped.
  static Rule compact(Rule r) {
    std::vector<int> used;
    auto see = [&](const Literal& l) {
      for (int i = 0; i < l.arity; ++i)
        if (l.args[i].variable &&
            std::find(used.begin(), used.end(), l.args[i].index) == used.end())
          used.push_back(l.args[i].index);
    };
    see(r.action);
    for (const Literal& l : r.context)
      see(l);
    auto rename = [&](Literal& l) {
      for (int i = 0; i < l.arity; ++i)
        if (l.args[i].variable)
          l.args[i].index = static_cast<std::uint16_t>(
              std::find(used.begin(), used.end(), l.args[i].index) - used.begin());
    };
    rename(r.action);
    for (Literal& l : r.context)
      rename(l);
    r.variable_names = variableNames(static_cast<int>(used.size()));
    return r;
  }

  std::vector<std::vector<Rule>> propose(SearchOperator op, const std::vector<Rule>& rules,
                                         const RuleSet& fitted) const {
    std::vector<std::vector<Rule>> out;
    const std::size_t none = rules.size();
    switch (op) {
      case SearchOperator::ExplainExamples: {
        const CoverageChecker cc(fitted);
        for (std::size_t i = 0; i < ex_.size(); ++i)
          if (first_same_[i] == i && cc.cover(ex_[i].before, ex_[i].action).by_default)
            out.push_back(withRule(rules, none, explain(i)));
        break;
      }
      case SearchOperator::DropContextLiterals:
        for (std::size_t r = 0; r < rules.size(); ++r)
          for (std::size_t k = 0; k < rules[r].context.size(); ++k) {
            Rule c = rules[r];
            c.context.erase(c.context.begin() + static_cast<std::ptrdiff_t>(k));
            out.push_back(withRule(rules, r, {compact(c)}));
          }
        break;
      case SearchOperator::DropReferences:
        for (std::size_t r = 0; r < rules.size(); ++r)
          for (int v : rules[r].deicticVariables()) {
            Rule c = rules[r];
            c.context.erase(std::remove_if(c.context.begin(), c.context.end(),
                                           [&](const Literal& l) { return mentions(l, v); }),
                            c.context.end());
            out.push_back(withRule(rules, r, {compact(c)}));
          }
        break;
      case SearchOperator::DropRules:
        for (std::size_t r = 0; r < rules.size(); ++r) {
          std::vector<Rule> c = rules;
          c.erase(c.begin() + static_cast<std::ptrdiff_t>(r));
          out.push_back(std::move(c));
        }
        break;
      case SearchOperator::AddLiterals:
      case SearchOperator::SplitOnLiterals:
        for (std::size_t r = 0; r < rules.size(); ++r)
          for (Literal l : literalsOver(variableCount(rules[r]))) {
            if (inContext(rules[r], l))
              continue;
            for (Relation rel : {Relation::True, Relation::False}) {
              l.relation = rel;
              Rule c = rules[r];
              c.context.push_back(l);
              if (op == SearchOperator::AddLiterals) {
                out.push_back(withRule(rules, r, {c}));
              } else if (rel == Relation::True) {
                Rule d = rules[r];
                l.relation = Relation::False;
                d.context.push_back(l);
                out.push_back(withRule(rules, r, {c, d}));
                break;
              }
            }
          }
        break;
      case SearchOperator::AddReferences:
        for (std::size_t r = 0; r < rules.size(); ++r) {
          const int n = variableCount(rules[r]);
          if (n >= relational::kMaxVariables)
            continue;
          for (const Literal& l : literalsOver(n + 1)) {
            if (!mentions(l, n))
              continue;  // a literal about the new variable (alone, or tied to old ones)
            Rule c = rules[r];
            c.context.push_back(l);
            c.variable_names = variableNames(n + 1);
            out.push_back(withRule(rules, r, {c}));
          }
        }
        break;
    }
    return out;
  }

 private:
  const std::vector<Experience>& ex_;
  const SymbolTable& symbols_;
  const LearnerSettings& s_;
  std::vector<Diff> diffs_;
  std::vector<std::size_t> first_same_;  // the first experience equal to each
};

}  // namespace

double scoreRules(const std::vector<Rule>& rules, const std::vector<Experience>& experiences,
                  const SymbolTable& symbols, const LearnerSettings& settings, RuleSet* fitted) {
  return Learner(experiences, symbols, settings).evaluate(rules, fitted);
}

LearnedRules learnRules(const std::vector<Experience>& experiences, const SymbolTable& symbols,
                        const LearnerSettings& settings,
                        const std::function<void(const LearnedRules&)>& on_step) {
  if (experiences.empty())
    throw util::InputError("rule learning needs at least one experience");
  if (!(settings.alpha >= 0) || !(settings.p_min > 0) || !(settings.p_min_default > 0) ||
      !(settings.min_default_noise > 0 && settings.min_default_noise < 1) ||
      settings.max_changed_objects < 0 || settings.max_steps < 0)
    throw util::InputError("bad rule learner settings");
  const Learner learner(experiences, symbols, settings);
  const std::vector<std::pair<SearchOperator, double>> weights = {
      {SearchOperator::ExplainExamples, 4}, {SearchOperator::DropContextLiterals, 100},
      {SearchOperator::DropReferences, 2},  {SearchOperator::DropRules, 3},
      {SearchOperator::SplitOnLiterals, 3}, {SearchOperator::AddLiterals, 2},
      {SearchOperator::AddReferences, 3}};
  std::vector<double> bonus(weights.size(), 0.0);
  util::Rng rng(settings.seed);
  LearnedRules out;
  out.score = learner.evaluate({}, &out.rules);
  std::vector<char> failed(weights.size(), 0);
  while (out.steps < settings.max_steps &&
         std::find(failed.begin(), failed.end(), 0) != failed.end()) {
    std::vector<double> w(weights.size());
    for (std::size_t k = 0; k < weights.size(); ++k)
      w[k] = failed[k] ? 0.0 : weights[k].second + bonus[k];
    const std::size_t k = rng.categorical(w);
    ++out.steps;
    std::vector<Rule> current(out.rules.rules.begin() + 1, out.rules.rules.end());
    double best = out.score;
    RuleSet best_rules;
    for (const std::vector<Rule>& candidate :
         learner.propose(weights[k].first, current, out.rules)) {
      RuleSet fitted;
      const double v = learner.evaluate(candidate, &fitted);
      ++out.scored;
      if (v > best + 1e-9) {
        best = v;
        best_rules = std::move(fitted);
      }
    }
    if (best > out.score + 1e-9) {
      out.score = best;
      out.rules = std::move(best_rules);
      out.accepted.push_back(weights[k].first);
      bonus[k] += 0.5;  // libPRADA favours operators that succeeded
      std::fill(failed.begin(), failed.end(), 0);
      if (on_step)
        on_step(out);
    } else {
      failed[k] = 1;
      bonus[k] = 0.0;  // the bonus is for recent successes
    }
  }
  return out;
}

}  // namespace nidplan::learning
