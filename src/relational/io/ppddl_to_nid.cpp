// PPDDL -> NID rules. See ppddl_to_nid.h for what the conversion guarantees.

#include "nidplan/relational/io/ppddl_to_nid.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>

#include "nidplan/relational/io/read_limits.h"

namespace nidplan::relational::io {

namespace {

using ppddl::Effect;
using ppddl::Formula;
using util::InputError;

constexpr std::size_t kMaxConditions = 16;

// ---- ground formulas in negation normal form ---------------------------------------------

struct GroundFormula {
  enum class Kind { True, False, Literal, And, Or };
  Kind kind = Kind::True;
  std::uint64_t atom = 0;
  bool positive = true;
  std::vector<GroundFormula> children;

  static GroundFormula constant(bool v) {
    GroundFormula g;
    g.kind = v ? Kind::True : Kind::False;
    return g;
  }
  static GroundFormula literal(std::uint64_t a, bool pos) {
    GroundFormula g;
    g.kind = Kind::Literal;
    g.atom = a;
    g.positive = pos;
    return g;
  }
};

GroundFormula junction(GroundFormula::Kind kind, std::vector<GroundFormula> children) {
  const bool is_and = kind == GroundFormula::Kind::And;
  std::vector<GroundFormula> keep;
  for (GroundFormula& c : children) {
    if (c.kind == (is_and ? GroundFormula::Kind::True : GroundFormula::Kind::False))
      continue;  // neutral
    if (c.kind == (is_and ? GroundFormula::Kind::False : GroundFormula::Kind::True))
      return c;  // absorbing
    if (c.kind == kind) {
      for (GroundFormula& g : c.children)
        keep.push_back(std::move(g));
    } else {
      keep.push_back(std::move(c));
    }
  }
  if (keep.empty())
    return GroundFormula::constant(is_and);
  if (keep.size() == 1)
    return std::move(keep.front());
  GroundFormula g;
  g.kind = kind;
  g.children = std::move(keep);
  return g;
}

GroundFormula negate(const GroundFormula& f) {
  switch (f.kind) {
    case GroundFormula::Kind::True:
      return GroundFormula::constant(false);
    case GroundFormula::Kind::False:
      return GroundFormula::constant(true);
    case GroundFormula::Kind::Literal:
      return GroundFormula::literal(f.atom, !f.positive);
    default: {
      std::vector<GroundFormula> children;
      for (const GroundFormula& c : f.children)
        children.push_back(negate(c));
      return junction(
          f.kind == GroundFormula::Kind::And ? GroundFormula::Kind::Or : GroundFormula::Kind::And,
          std::move(children));
    }
  }
}

GroundFormula assume(const GroundFormula& f, std::uint64_t atom, bool value) {
  switch (f.kind) {
    case GroundFormula::Kind::Literal:
      if (f.atom == atom)
        return GroundFormula::constant(f.positive == value);
      return f;
    case GroundFormula::Kind::And:
    case GroundFormula::Kind::Or: {
      std::vector<GroundFormula> children;
      for (const GroundFormula& c : f.children)
        children.push_back(assume(c, atom, value));
      return junction(f.kind, std::move(children));
    }
    default:
      return f;
  }
}

const GroundFormula* firstLiteral(const GroundFormula& f) {
  if (f.kind == GroundFormula::Kind::Literal)
    return &f;
  for (const GroundFormula& c : f.children)
    if (const GroundFormula* l = firstLiteral(c))
      return l;
  return nullptr;
}

using Conjunction = std::vector<std::pair<std::uint64_t, bool>>;  // of literals

/// Disjoint DNF by Shannon expansion: terms that pairwise differ in some literal; its bounds
/// are ConversionLimits'.
struct SplitBudget {
  std::size_t max_terms;  // stop once the output holds one more than this
  std::size_t max_splits;
  std::size_t splits = 0;
};

// Expands into `out` until it holds max_terms + 1 terms (the caller says what that means); the
// splits are counted across calls with the same budget (all cells of one ground action).
void disjointDnf(const GroundFormula& f, Conjunction& prefix, std::vector<Conjunction>& out,
                 SplitBudget& budget, const util::SourceLocation& where) {
  if (f.kind == GroundFormula::Kind::False || out.size() > budget.max_terms)
    return;
  if (++budget.splits > budget.max_splits)
    throw InputError(where, "this formula needs more than " + std::to_string(budget.max_splits) +
                                " case splits to write as disjoint contexts");
  if (f.kind == GroundFormula::Kind::True) {
    out.push_back(prefix);
    return;
  }
  const GroundFormula* lit = firstLiteral(f);
  const std::uint64_t x = lit->atom;
  for (bool v : {true, false}) {
    const GroundFormula g = assume(f, x, v);
    if (g.kind == GroundFormula::Kind::False)
      continue;
    prefix.push_back({x, v});
    disjointDnf(g, prefix, out, budget, where);
    prefix.pop_back();
  }
}

// Whether `f` holds in every state, decided by its disjoint expansion when that is small: the
// terms are disjoint, and a term of k literals holds in 2^-k of the assignments, so they cover
// all exactly when those shares sum to 1. Counted in units of 2^-depth, in integers, exactly.
bool coversEveryState(const GroundFormula& f, std::size_t max_splits,
                      const util::SourceLocation& where) {
  std::vector<Conjunction> terms;
  Conjunction prefix;
  SplitBudget budget{4096, max_splits};
  try {
    disjointDnf(f, prefix, terms, budget, where);
  } catch (const InputError&) {
    return false;  // too many case splits to tell: the caller reports a disjunction
  }
  if (terms.size() > budget.max_terms)
    return false;  // too many cases to tell, likewise
  std::size_t depth = 0;
  for (const Conjunction& t : terms)
    depth = std::max(depth, t.size());
  if (depth > 62)
    return false;             // shares too small to count in 64 bits
  std::uint64_t covered = 0;  // disjoint shares sum to at most 2^depth: no overflow
  for (const Conjunction& t : terms)
    covered += std::uint64_t{1} << (depth - t.size());
  return covered == std::uint64_t{1} << depth;
}

std::string key(const GroundFormula& f) {
  switch (f.kind) {
    case GroundFormula::Kind::True:
      return "T";
    case GroundFormula::Kind::False:
      return "F";
    case GroundFormula::Kind::Literal:
      return (f.positive ? "+" : "-") + std::to_string(f.atom);
    default: {
      std::string s = f.kind == GroundFormula::Kind::And ? "&(" : "|(";
      for (const GroundFormula& c : f.children)
        s += key(c) + ",";
      return s + ")";
    }
  }
}

bool relaxedSat(const GroundFormula& f, const std::unordered_set<std::uint64_t>& reached) {
  switch (f.kind) {
    case GroundFormula::Kind::True:
      return true;
    case GroundFormula::Kind::False:
      return false;
    case GroundFormula::Kind::Literal:
      return !f.positive || reached.count(f.atom) > 0;  // a fluent can always become false
    case GroundFormula::Kind::And:
      return std::all_of(f.children.begin(), f.children.end(),
                         [&](const GroundFormula& c) { return relaxedSat(c, reached); });
    case GroundFormula::Kind::Or:
      return std::any_of(f.children.begin(), f.children.end(),
                         [&](const GroundFormula& c) { return relaxedSat(c, reached); });
  }
  return false;
}

// ---- ground effects ------------------------------------------------------------------------

struct GroundEffect {
  enum class Kind { And, Add, Delete, When, Probabilistic, Reward };
  Kind kind = Kind::And;
  std::uint64_t atom = 0;
  std::vector<GroundEffect> children;
  std::vector<double> probabilities;
  GroundFormula guard;  // When: the condition
  int condition = -1;   // When: its index into the action's distinct conditions
  double amount = 0.0;
};

struct Branch {
  double p = 1.0;
  std::map<std::uint64_t, bool> changes;
  double reward = 0.0;
};

void merge(std::vector<Branch>& bs) {
  std::vector<Branch> out;
  for (Branch& b : bs) {
    if (b.p <= 0.0)
      continue;
    auto it = std::find_if(out.begin(), out.end(), [&](const Branch& o) {
      return o.changes == b.changes && o.reward == b.reward;
    });
    if (it != out.end())
      it->p += b.p;
    else
      out.push_back(std::move(b));
  }
  bs = std::move(out);
}

/// The distribution over change sets of `e` when the conditions have the truth values `sigma`.
std::vector<Branch> flatten(const GroundEffect& e, const std::vector<bool>& sigma) {
  switch (e.kind) {
    case GroundEffect::Kind::Add:
    case GroundEffect::Kind::Delete: {
      Branch b;
      b.changes[e.atom] = e.kind == GroundEffect::Kind::Add;
      return {b};
    }
    case GroundEffect::Kind::Reward: {
      Branch b;
      b.reward = e.amount;
      return {b};
    }
    case GroundEffect::Kind::When:
      if (!sigma[e.condition])
        return {Branch{}};
      return flatten(e.children.front(), sigma);
    case GroundEffect::Kind::Probabilistic: {
      std::vector<Branch> out;
      double rest = 1.0;
      for (std::size_t i = 0; i < e.children.size(); ++i) {
        rest -= e.probabilities[i];
        for (Branch b : flatten(e.children[i], sigma)) {
          b.p *= e.probabilities[i];
          out.push_back(std::move(b));
        }
      }
      if (rest > 1e-12) {
        Branch none;
        none.p = rest;
        out.push_back(none);
      }
      merge(out);
      return out;
    }
    case GroundEffect::Kind::And: {
      std::vector<Branch> acc = {Branch{}};
      for (const GroundEffect& c : e.children) {
        const std::vector<Branch> d = flatten(c, sigma);
        std::vector<Branch> next;
        for (const Branch& a : acc)
          for (const Branch& b : d) {
            Branch m = a;
            m.p *= b.p;
            m.reward += b.reward;
            // PDDL applies deletes before adds: an atom both added and deleted is added
            for (const auto& [atom, v] : b.changes) {
              auto it = m.changes.find(atom);
              if (it == m.changes.end())
                m.changes[atom] = v;
              else
                it->second = it->second || v;
            }
            next.push_back(std::move(m));
          }
        merge(next);
        acc = std::move(next);
      }
      return acc;
    }
  }
  return {Branch{}};
}

void collectAdds(const GroundEffect& e, const std::unordered_set<std::uint64_t>& reached,
                 std::vector<std::uint64_t>& adds) {
  if (e.kind == GroundEffect::Kind::Add)
    adds.push_back(e.atom);
  if (e.kind == GroundEffect::Kind::When && !relaxedSat(e.guard, reached))
    return;
  for (const GroundEffect& c : e.children)
    collectAdds(c, reached, adds);
}

// ---- the grounder --------------------------------------------------------------------------

class Converter {
 public:
  Converter(const ppddl::Domain& d, const ppddl::Problem& p, const ConversionLimits& limits)
      : d_(d), p_(p), limits_(limits) {}

  /// The steps in order: each reads what the ones before it made.
  ConvertedProblem run();

 private:
  using Binding = std::map<std::string, ObjectIndex>;

  /// A ground action before relaxed reachability: its precondition (static atoms compiled
  /// away), its effect and the distinct conditions of its conditional effects.
  struct ActionInstance {
    std::size_t action;  // index into the domain's actions
    std::vector<ObjectIndex> args;
    GroundFormula precondition;
    GroundEffect effect;
    std::vector<GroundFormula> conditions;
  };

  bool isA(const std::string& type, const std::string& wanted) const {
    std::string t = type;
    for (int guard = 0; guard < 64; ++guard) {
      if (t == wanted || wanted == "object")
        return true;
      auto it = parent_.find(t);
      if (it == parent_.end() || it->second == t)
        return false;
      t = it->second;
    }
    return false;
  }
  std::vector<ObjectIndex> ofType(const std::string& type) const {
    std::vector<ObjectIndex> out;
    for (std::size_t i = 0; i < object_types_.size(); ++i)
      if (isA(object_types_[i], type))
        out.push_back(static_cast<ObjectIndex>(i));
    return out;
  }
  std::uint64_t atomOf(const std::string& pred, const std::vector<ppddl::Term>& args,
                       const Binding& b) const {
    std::array<ObjectIndex, kMaxArity> objs{};
    for (std::size_t i = 0; i < args.size(); ++i)
      objs[i] = args[i].variable ? b.at(args[i].name) : objects_.find(args[i].name).value();
    return makeAtom(pred_index_.at(pred), objs.data(), static_cast<int>(args.size()));
  }
  ObjectIndex termObject(const ppddl::Term& t, const Binding& b) const {
    return t.variable ? b.at(t.name) : objects_.find(t.name).value();
  }

  GroundFormula ground(const Formula& f, Binding& b) const;
  GroundEffect ground(const Effect& e, Binding& b, std::vector<GroundFormula>& conditions,
                      std::vector<std::string>& keys) const;
  void forEachBinding(const std::vector<ppddl::TypedName>& vars, Binding& b, std::size_t i,
                      const std::function<void()>& f) const;

  // the steps of run()
  void collectObjects();
  void findStaticPredicates();
  void collectInitialFacts();
  std::vector<ActionInstance> groundActions() const;
  void markReachable(const std::vector<ActionInstance>& actions);
  void makeSymbols(ConvertedProblem& out);
  void nameObjects(ConvertedProblem& out) const;
  void writeRules(const std::vector<ActionInstance>& actions, ConvertedProblem& out) const;
  void writeRulesOf(const ActionInstance& a, RuleSet& rules) const;
  Rule ruleFor(const ActionInstance& a, const Literal& action, const Conjunction& context,
               const std::vector<Branch>& distribution) const;
  void writeStartState(Domain& dom) const;
  void writeGoal(Domain& dom) const;

  /// `atom` (its symbol a predicate index) as a literal of the output's symbols.
  Literal literalOf(std::uint64_t atom, bool value) const;

  const ppddl::Domain& d_;
  const ppddl::Problem& p_;
  ConversionLimits limits_;
  ObjectTable objects_;
  std::vector<std::string> object_types_;
  std::map<std::string, std::string> parent_;
  std::map<std::string, SymbolId> pred_index_;  // predicate -> index (its symbol id in atoms here)
  std::vector<char> static_;                    // per predicate index
  std::unordered_set<std::uint64_t> static_facts_;
  std::unordered_set<std::uint64_t> init_;     // the start state's facts that actions change
  std::unordered_set<std::uint64_t> reached_;  // atoms the relaxed problem reaches
  std::vector<char> live_;                     // per ground action: relaxed-reachable
  std::vector<SymbolId> action_symbol_;        // per PPDDL action
  std::vector<SymbolId> pred_symbol_;          // per predicate index; 0xFFFF when static
};

void Converter::forEachBinding(const std::vector<ppddl::TypedName>& vars, Binding& b, std::size_t i,
                               const std::function<void()>& f) const {
  if (i == vars.size()) {
    f();
    return;
  }
  for (ObjectIndex o : ofType(vars[i].type)) {
    b[vars[i].name] = o;
    forEachBinding(vars, b, i + 1, f);
  }
  b.erase(vars[i].name);
}

GroundFormula Converter::ground(const Formula& f, Binding& b) const {
  switch (f.kind) {
    case Formula::Kind::True:
      return GroundFormula::constant(true);
    case Formula::Kind::Atom: {
      const std::uint64_t a = atomOf(f.predicate, f.args, b);
      if (static_[pred_index_.at(f.predicate)])
        return GroundFormula::constant(static_facts_.count(a) > 0);
      return GroundFormula::literal(a, true);
    }
    case Formula::Kind::Equal:
      return GroundFormula::constant(termObject(f.args[0], b) == termObject(f.args[1], b));
    case Formula::Kind::Not:
      return negate(ground(f.children[0], b));
    case Formula::Kind::And:
    case Formula::Kind::Or: {
      std::vector<GroundFormula> children;
      for (const Formula& c : f.children)
        children.push_back(ground(c, b));
      return junction(
          f.kind == Formula::Kind::And ? GroundFormula::Kind::And : GroundFormula::Kind::Or,
          std::move(children));
    }
    case Formula::Kind::Imply:
      return junction(GroundFormula::Kind::Or,
                      {negate(ground(f.children[0], b)), ground(f.children[1], b)});
    case Formula::Kind::Forall:
    case Formula::Kind::Exists: {
      std::vector<GroundFormula> children;
      Binding inner = b;
      forEachBinding(f.variables, inner, 0,
                     [&]() { children.push_back(ground(f.children[0], inner)); });
      return junction(
          f.kind == Formula::Kind::Forall ? GroundFormula::Kind::And : GroundFormula::Kind::Or,
          std::move(children));
    }
  }
  return GroundFormula::constant(true);
}

GroundEffect Converter::ground(const Effect& e, Binding& b, std::vector<GroundFormula>& conditions,
                               std::vector<std::string>& keys) const {
  GroundEffect g;
  switch (e.kind) {
    case Effect::Kind::And:
      for (const Effect& c : e.children)
        g.children.push_back(ground(c, b, conditions, keys));
      break;
    case Effect::Kind::Add:
    case Effect::Kind::Delete:
      g.kind = e.kind == Effect::Kind::Add ? GroundEffect::Kind::Add : GroundEffect::Kind::Delete;
      g.atom = atomOf(e.predicate, e.args, b);
      break;
    case Effect::Kind::Forall: {
      Binding inner = b;
      forEachBinding(e.variables, inner, 0, [&]() {
        g.children.push_back(ground(e.children[0], inner, conditions, keys));
      });
      break;
    }
    case Effect::Kind::When: {
      GroundFormula c = ground(e.condition[0], b);
      if (c.kind == GroundFormula::Kind::False)
        break;  // never: an empty and
      GroundEffect body = ground(e.children[0], b, conditions, keys);
      if (c.kind == GroundFormula::Kind::True)
        return body;
      const std::string k = key(c);
      auto it = std::find(keys.begin(), keys.end(), k);
      g.kind = GroundEffect::Kind::When;
      if (it == keys.end()) {
        if (conditions.size() >= kMaxConditions)
          throw InputError(
              e.where,
              "more than " + std::to_string(kMaxConditions) +
                  " distinct conditions in one ground action: too many to split into rules");
        keys.push_back(k);
        conditions.push_back(c);
        g.condition = static_cast<int>(conditions.size() - 1);
      } else {
        g.condition = static_cast<int>(it - keys.begin());
      }
      g.guard = std::move(c);
      g.children.push_back(std::move(body));
      break;
    }
    case Effect::Kind::Probabilistic:
      g.kind = GroundEffect::Kind::Probabilistic;
      g.probabilities = e.probabilities;
      for (const Effect& c : e.children)
        g.children.push_back(ground(c, b, conditions, keys));
      break;
    case Effect::Kind::Reward:
      g.kind = GroundEffect::Kind::Reward;
      g.amount = e.amount;
      break;
  }
  return g;
}

ConvertedProblem Converter::run() {
  ConvertedProblem out;
  out.name = p_.name;
  collectObjects();
  findStaticPredicates();
  collectInitialFacts();
  out.static_facts = static_facts_.size();
  const std::vector<ActionInstance> actions = groundActions();
  markReachable(actions);
  makeSymbols(out);
  nameObjects(out);
  writeRules(actions, out);
  writeStartState(out.domain);
  writeGoal(out.domain);
  return out;
}

// The type hierarchy, and the domain's constants then the problem's objects (a problem object
// that repeats a constant is the constant).
void Converter::collectObjects() {
  for (const auto& t : d_.types)
    parent_[t.name] = t.type;
  for (const auto& c : d_.constants) {
    objects_.intern(c.name);
    object_types_.push_back(c.type);
  }
  for (const auto& o : p_.objects) {
    if (objects_.find(o.name))
      continue;
    objects_.intern(o.name);
    object_types_.push_back(o.type);
  }
  if (objects_.size() >= static_cast<std::size_t>(kMaxObjects - 1))
    throw InputError(p_.where, "too many objects");
}

// Predicates are static when no action adds or deletes them: they are compiled away.
void Converter::findStaticPredicates() {
  static_.assign(d_.predicates.size(), 1);
  for (std::size_t i = 0; i < d_.predicates.size(); ++i) {
    if (d_.predicates[i].parameters.size() > static_cast<std::size_t>(kMaxArity))
      throw InputError(
          d_.predicates[i].where,
          "predicates of more than " + std::to_string(kMaxArity) + " arguments are not supported");
    pred_index_[d_.predicates[i].name] = static_cast<SymbolId>(i);
  }
  std::function<void(const Effect&)> mark = [&](const Effect& e) {
    if (e.kind == Effect::Kind::Add || e.kind == Effect::Kind::Delete)
      static_[pred_index_.at(e.predicate)] = 0;
    for (const Effect& c : e.children)
      mark(c);
  };
  for (const auto& a : d_.actions)
    mark(a.effect);
}

// The initial facts, split into the static ones and the start state's.
void Converter::collectInitialFacts() {
  for (const auto& f : p_.init) {
    std::vector<ppddl::Term> args;
    for (const auto& a : f.args)
      args.push_back({false, a});
    const std::uint64_t atom = atomOf(f.predicate, args, {});
    if (static_[pred_index_.at(f.predicate)])
      static_facts_.insert(atom);
    else
      init_.insert(atom);
  }
}

// Every binding of every action's parameters whose precondition is not false on the static
// facts, its effect ground.
std::vector<Converter::ActionInstance> Converter::groundActions() const {
  std::vector<ActionInstance> out;
  for (std::size_t ai = 0; ai < d_.actions.size(); ++ai) {
    const ppddl::Action& a = d_.actions[ai];
    if (a.parameters.size() > static_cast<std::size_t>(kMaxArity))
      throw InputError(a.where, "actions of more than " + std::to_string(kMaxArity) +
                                    " parameters are not supported");
    Binding b;
    forEachBinding(a.parameters, b, 0, [&]() {
      GroundFormula pre = ground(a.precondition, b);
      if (pre.kind == GroundFormula::Kind::False)
        return;
      if (out.size() >= limits_.max_ground_actions)
        throw InputError(p_.where, beyondBoundMessage(limits_.max_ground_actions,
                                                      "ground actions (grounding " + a.name + ")",
                                                      "ConversionLimits::max_ground_actions"));
      ActionInstance g;
      g.action = ai;
      for (const auto& prm : a.parameters)
        g.args.push_back(b.at(prm.name));
      g.precondition = std::move(pre);
      std::vector<std::string> keys;
      g.effect = ground(a.effect, b, g.conditions, keys);
      out.push_back(std::move(g));
    });
  }
  return out;
}

// Relaxed reachability from the start state (delete effects ignored): which ground actions
// can ever apply, and which atoms can ever hold.
void Converter::markReachable(const std::vector<ActionInstance>& actions) {
  reached_ = init_;
  live_.assign(actions.size(), 0);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < actions.size(); ++i) {
      if (live_[i] || !relaxedSat(actions[i].precondition, reached_))
        continue;
      live_[i] = 1;
      changed = true;
      std::vector<std::uint64_t> adds;
      collectAdds(actions[i].effect, reached_, adds);
      reached_.insert(adds.begin(), adds.end());
    }
  }
}

// One action symbol per PPDDL action, one binary primitive per changing predicate, named
// apart from each other and from the default action.
void Converter::makeSymbols(ConvertedProblem& out) {
  std::set<std::string> used = {kDefaultActionName};
  auto unique = [&](const std::string& ppddl_name) {
    std::string n = nidName(ppddl_name);
    if (!std::islower(static_cast<unsigned char>(n[0])))
      n = "p_" + n;
    std::string m = n;
    for (int k = 2; used.count(m); ++k)
      m = n + "_" + std::to_string(k);
    used.insert(m);
    return m;
  };
  auto addSymbol = [&](const std::string& ppddl_name, std::size_t arity, SymbolKind kind,
                       const util::SourceLocation& where) {
    Symbol s;
    s.name = unique(ppddl_name);
    s.arity = static_cast<int>(arity);
    s.kind = kind;
    s.where = where;
    out.symbol_names.push_back(ppddl_name);
    return out.domain.symbols.add(s);
  };
  for (const ppddl::Action& a : d_.actions)
    action_symbol_.push_back(addSymbol(a.name, a.parameters.size(), SymbolKind::Action, a.where));
  pred_symbol_.assign(d_.predicates.size(), 0xFFFF);
  for (std::size_t i = 0; i < d_.predicates.size(); ++i)
    if (!static_[i])
      pred_symbol_[i] = addSymbol(d_.predicates[i].name, d_.predicates[i].parameters.size(),
                                  SymbolKind::Primitive, d_.predicates[i].where);
  out.domain.symbols.finalize();
}

// The objects under libPRADA names, in the same order, named apart.
void Converter::nameObjects(ConvertedProblem& out) const {
  std::set<std::string> object_names;
  for (std::size_t i = 0; i < objects_.size(); ++i) {
    std::string n = nidName(objects_.name(static_cast<ObjectIndex>(i)));
    const bool digits = std::all_of(
        n.begin(), n.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
    if (!digits && !std::isalpha(static_cast<unsigned char>(n[0])))
      n = "o_" + n;
    std::string m = n;
    for (int k = 2; object_names.count(m); ++k)
      m = n + "_" + std::to_string(k);
    object_names.insert(m);
    out.domain.objects.intern(m);
    out.object_names.push_back(objects_.name(static_cast<ObjectIndex>(i)));
  }
}

Literal Converter::literalOf(std::uint64_t atom, bool value) const {
  const SymbolId pi = atomSymbol(atom);
  const int arity = static_cast<int>(d_.predicates[pi].parameters.size());
  Literal l;
  l.symbol = pred_symbol_[pi];
  l.arity = static_cast<std::uint8_t>(arity);
  for (int k = 0; k < arity; ++k)
    l.args[k] = Term::object(atomArg(atom, k));
  l.relation = value ? Relation::True : Relation::False;
  return l;
}

// The default rule, then the rules of each reachable ground action.
void Converter::writeRules(const std::vector<ActionInstance>& actions,
                           ConvertedProblem& out) const {
  out.domain.rules.ensureDefaultRule();
  for (std::size_t i = 0; i < actions.size(); ++i) {
    if (!live_[i])
      continue;
    ++out.ground_actions;
    writeRulesOf(actions[i], out.domain.rules);
  }
  out.domain.rules.reindex();
}

// A ground action's rules: for each truth assignment to its k distinct conditions (a cell),
// the precondition and the cell split into disjoint contexts, each one rule whose outcomes
// are the effect's distribution under that assignment.
void Converter::writeRulesOf(const ActionInstance& a, RuleSet& rules) const {
  Literal action;
  action.symbol = action_symbol_[a.action];
  action.arity = static_cast<std::uint8_t>(a.args.size());
  for (std::size_t k = 0; k < a.args.size(); ++k)
    action.args[k] = Term::object(a.args[k]);
  const util::SourceLocation& where = d_.actions[a.action].where;
  const std::size_t k = a.conditions.size();
  SplitBudget budget{limits_.max_contexts, limits_.max_splits};  // all this action's cells
  std::size_t contexts = 0;
  for (std::uint64_t mask = 0; mask < (1ULL << k); ++mask) {
    std::vector<bool> sigma(k);
    std::vector<GroundFormula> parts = {a.precondition};
    for (std::size_t j = 0; j < k; ++j) {
      sigma[j] = (mask >> j) & 1;
      parts.push_back(sigma[j] ? a.conditions[j] : negate(a.conditions[j]));
    }
    const GroundFormula cell = junction(GroundFormula::Kind::And, std::move(parts));
    std::vector<Conjunction> terms;
    Conjunction prefix;
    budget.max_terms = limits_.max_contexts - contexts;
    disjointDnf(cell, prefix, terms, budget, where);
    contexts += terms.size();
    if (contexts > limits_.max_contexts)
      throw InputError(where, "this action splits into more than " +
                                  std::to_string(limits_.max_contexts) +
                                  " disjoint contexts: too many to write as rules");
    if (terms.empty())
      continue;
    const std::vector<Branch> distribution = flatten(a.effect, sigma);
    for (const Conjunction& t : terms) {
      // a context that needs an unreachable atom never holds
      if (std::any_of(t.begin(), t.end(),
                      [&](const auto& l) { return l.second && !reached_.count(l.first); }))
        continue;
      rules.rules.push_back(ruleFor(a, action, t, distribution));
    }
  }
}

// The rule of one context: its outcomes are the distribution's change sets less the changes
// the context already makes true, merged where that makes them equal.
Rule Converter::ruleFor(const ActionInstance& a, const Literal& action, const Conjunction& context,
                        const std::vector<Branch>& distribution) const {
  Rule r;
  r.action = action;
  r.variable_names = standardVariableNames();
  r.where = d_.actions[a.action].where;
  for (const auto& [atom, v] : context)
    r.context.push_back(literalOf(atom, v));
  std::vector<Branch> outcomes;
  for (Branch b : distribution) {
    for (auto it = b.changes.begin(); it != b.changes.end();) {
      const auto known =
          std::find(context.begin(), context.end(), std::make_pair(it->first, it->second));
      it = known != context.end() ? b.changes.erase(it) : std::next(it);
    }
    outcomes.push_back(std::move(b));
  }
  merge(outcomes);
  for (const Branch& b : outcomes) {
    Outcome o;
    o.probability = b.p;
    if (b.reward != 0.0)
      o.reward = b.reward;
    for (const auto& [atom, v] : b.changes)
      o.changes.push_back(literalOf(atom, v));
    r.outcomes.push_back(std::move(o));
  }
  r.noise_probability = 0.0;
  return r;
}

void Converter::writeStartState(Domain& dom) const {
  dom.state = State(dom.objects.size());
  for (std::uint64_t a : init_)
    dom.state.set(groundAtom(literalOf(a, true), Substitution()), true);
  dom.state.derive(dom.symbols);
}

// The goal must be one conjunction of literals over changing predicates: anything else is
// refused with the reason.
void Converter::writeGoal(Domain& dom) const {
  Binding none;
  const GroundFormula goal = ground(p_.goal, none);
  std::vector<Conjunction> terms;
  Conjunction prefix;
  SplitBudget budget{1, limits_.max_splits};  // a second term already makes it a disjunction
  disjointDnf(goal, prefix, terms, budget, p_.goal.where);
  if (terms.empty())
    throw InputError(p_.goal.where, "the goal can never hold (it is false in every state)");
  if (terms.size() > 1 && coversEveryState(goal, limits_.max_splits, p_.goal.where))
    throw InputError(p_.goal.where,
                     "the goal holds in every state (its cases cover them all): there is "
                     "nothing to plan");
  if (terms.size() > 1)
    throw InputError(p_.goal.where,
                     "goals must be a conjunction of literals (this one is a disjunction)");
  if (terms.front().empty())
    throw InputError(p_.goal.where,
                     "the goal holds in every state (it names only facts no action changes): "
                     "there is nothing to plan");
  dom.goal.kind = Goal::Kind::LiteralList;
  for (const auto& [atom, v] : terms.front())
    dom.goal.literals.push_back(literalOf(atom, v));
  dom.goal.reward = p_.goal_reward.value_or(1.0);
}

}  // namespace

std::string nidName(const std::string& ppddl_name) {
  std::string n;
  for (char c : ppddl_name) {
    const auto u = static_cast<unsigned char>(c);
    n += std::isalnum(u) ? static_cast<char>(std::tolower(u)) : '_';
  }
  return n.empty() ? "_" : n;
}

ConvertedProblem convertToNid(const ppddl::Domain& domain, const ppddl::Problem& problem,
                              const ConversionLimits& limits) {
  return Converter(domain, problem, limits).run();
}

}  // namespace nidplan::relational::io
