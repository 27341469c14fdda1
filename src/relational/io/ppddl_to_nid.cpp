// PPDDL -> NID rules. See ppddl_to_nid.h for what the conversion guarantees.

#include "nidplan/relational/io/ppddl_to_nid.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <map>
#include <set>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include "nidplan/relational/io/read_limits.h"
#include "reachable_bindings.h"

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
  void checkArities() const;
  std::vector<Anchor> anchorsOf(const ppddl::Action& a) const;
  std::vector<ActionInstance> groundReachable();
  bool reach(const ActionInstance& a);
  void makeSymbols(ConvertedProblem& out);
  void nameObjects(ConvertedProblem& out) const;
  void writeRules(const std::vector<ActionInstance>& actions, ConvertedProblem& out) const;
  void writeRulesOf(const ActionInstance& a, RuleSet& rules) const;
  void writeFactoredRulesOf(const ActionInstance& a, const Literal& action, RuleSet& rules) const;
  std::vector<ConditionalPart> partsOf(const ActionInstance& a, const GroundEffect& conjunct,
                                       SplitBudget& budget, std::size_t& contexts) const;
  bool reachable(const Conjunction& context) const;
  std::vector<Conjunction> contextsOf(const GroundFormula& cell, SplitBudget& budget,
                                      std::size_t& contexts,
                                      const util::SourceLocation& where) const;
  Rule ruleFor(const ActionInstance& a, const Literal& action, const Conjunction& context,
               const std::vector<Branch>& distribution, bool strip_known = true) const;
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
  std::vector<std::vector<GroundAtom>> reached_by_predicate_;  // the same, static facts too
  std::vector<SymbolId> action_symbol_;                        // per PPDDL action
  std::vector<SymbolId> pred_symbol_;  // per predicate index; 0xFFFF when static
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
  checkArities();
  const std::vector<ActionInstance> actions = groundReachable();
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
  for (std::size_t i = 0; i < d_.predicates.size(); ++i)
    pred_index_[d_.predicates[i].name] = static_cast<SymbolId>(i);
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

// Arities within what ground atoms and actions hold (literal.h): at most kMaxArity arguments,
// and past kFullWidthArity no more objects than the narrower arguments can name.
void Converter::checkArities() const {
  auto check = [&](const std::string& what, const std::string& name, std::size_t arity,
                   const util::SourceLocation& where) {
    if (arity > static_cast<std::size_t>(kMaxArity))
      throw InputError(where, what + " '" + name + "' has " + std::to_string(arity) +
                                  " parameters: nidplan supports at most " +
                                  std::to_string(kMaxArity));
    const std::size_t fit = maxObjectsForArity(static_cast<int>(arity));
    if (objects_.size() > fit)
      throw InputError(where, what + " '" + name + "' has " + std::to_string(arity) +
                                  " parameters: at that arity nidplan names at most " +
                                  std::to_string(fit) + " objects, and this problem has " +
                                  std::to_string(objects_.size()));
  };
  for (const ppddl::Predicate& p : d_.predicates)
    check("predicate", p.name, p.parameters.size(), p.where);
  for (const ppddl::Action& a : d_.actions)
    check("action", a.name, a.parameters.size(), a.where);
}

// The positive atoms of the precondition's top-level conjunction, over the action's parameters
// and constants: every applicable binding makes each of them a reached atom.
std::vector<Anchor> Converter::anchorsOf(const ppddl::Action& a) const {
  std::vector<Anchor> out;
  std::function<void(const Formula&)> walk = [&](const Formula& f) {
    if (f.kind == Formula::Kind::And) {
      for (const Formula& c : f.children)
        walk(c);
      return;
    }
    if (f.kind != Formula::Kind::Atom)
      return;
    Anchor anchor;
    anchor.predicate = pred_index_.at(f.predicate);
    for (const ppddl::Term& t : f.args) {
      AnchorArg arg;
      if (t.variable) {
        auto it = std::find_if(a.parameters.begin(), a.parameters.end(),
                               [&](const ppddl::TypedName& p) { return p.name == t.name; });
        if (it == a.parameters.end())
          return;  // not a parameter (cannot happen at the top level): no anchor
        arg.index = static_cast<int>(it - a.parameters.begin());
      } else {
        arg.parameter = false;
        arg.index = objects_.find(t.name).value();
      }
      anchor.args.push_back(arg);
    }
    out.push_back(std::move(anchor));
  };
  walk(a.precondition);
  return out;
}

// Adds what `a` adds in the relaxed problem (its conditional effects whose conditions are
// relaxed-reachable) to the reached atoms; whether anything was new.
bool Converter::reach(const ActionInstance& a) {
  std::vector<std::uint64_t> adds;
  collectAdds(a.effect, reached_, adds);
  bool grew = false;
  for (std::uint64_t atom : adds)
    if (reached_.insert(atom).second) {
      reached_by_predicate_[atomSymbol(atom)].push_back(atom);
      grew = true;
    }
  return grew;
}

// Relaxed reachability from the start state (deletes and probabilities ignored), grounding as
// it goes: each round joins every action's precondition atoms with the atoms reached so far
// (ReachableBindings), grounds the new bindings, keeps those whose precondition is
// relaxed-reachable and adds what they add, until nothing new is reached. A binding whose
// precondition is false on the static facts is dropped for good; one not reachable yet is
// tried again next round. The result is in the order of the actions, then of their arguments.
std::vector<Converter::ActionInstance> Converter::groundReachable() {
  reached_ = init_;
  reached_by_predicate_.assign(d_.predicates.size(), {});
  for (std::uint64_t atom : init_)
    reached_by_predicate_[atomSymbol(atom)].push_back(atom);
  for (std::uint64_t atom : static_facts_)
    reached_by_predicate_[atomSymbol(atom)].push_back(atom);
  std::vector<ReachableBindings> joins;
  for (const ppddl::Action& a : d_.actions) {
    std::vector<std::vector<ObjectIndex>> candidates;
    for (const ppddl::TypedName& prm : a.parameters)
      candidates.push_back(ofType(prm.type));
    joins.emplace_back(std::move(candidates), anchorsOf(a), objects_.size());
  }
  std::vector<ActionInstance> out;
  std::vector<std::set<std::vector<ObjectIndex>>> settled(d_.actions.size());
  std::size_t tried = 0;
  for (bool grew = true; grew;) {
    grew = false;
    for (std::size_t ai = 0; ai < d_.actions.size(); ++ai) {
      const ppddl::Action& a = d_.actions[ai];
      joins[ai].forEach(reached_by_predicate_, [&](const std::vector<ObjectIndex>& args) {
        if (settled[ai].count(args))
          return;
        if (++tried > limits_.max_bindings)
          throw InputError(a.where,
                           "grounding tries more than " + std::to_string(limits_.max_bindings) +
                               " bindings of the actions' parameters: too large to ground");
        Binding b;
        for (std::size_t k = 0; k < args.size(); ++k)
          b[a.parameters[k].name] = args[k];
        GroundFormula pre = ground(a.precondition, b);
        if (pre.kind != GroundFormula::Kind::False && !relaxedSat(pre, reached_))
          return;  // not yet: a later round may reach it
        settled[ai].insert(args);
        if (pre.kind == GroundFormula::Kind::False)
          return;  // never, by the static facts
        if (out.size() >= limits_.max_ground_actions)
          throw InputError(p_.where,
                           beyondBoundMessage(limits_.max_ground_actions,
                                              "reachable ground actions (grounding " + a.name + ")",
                                              "ConversionLimits::max_ground_actions"));
        ActionInstance g;
        g.action = ai;
        g.args = args;
        g.precondition = std::move(pre);
        std::vector<std::string> keys;
        g.effect = ground(a.effect, b, g.conditions, keys);
        out.push_back(std::move(g));
        grew = reach(out.back()) || grew;
      });
    }
    // a conditional effect's condition may have become reachable after its action did
    for (const ActionInstance& g : out)
      grew = reach(g) || grew;
  }
  std::sort(out.begin(), out.end(), [](const ActionInstance& x, const ActionInstance& y) {
    return std::tie(x.action, x.args) < std::tie(y.action, y.args);
  });
  return out;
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
  for (const ActionInstance& a : actions) {
    ++out.ground_actions;
    writeRulesOf(a, out.domain.rules);
  }
  out.domain.rules.reindex();
}

// The disjoint contexts of `cell`, counted against the ground action's bound on contexts.
std::vector<Conjunction> Converter::contextsOf(const GroundFormula& cell, SplitBudget& budget,
                                               std::size_t& contexts,
                                               const util::SourceLocation& where) const {
  std::vector<Conjunction> terms;
  Conjunction prefix;
  budget.max_terms = limits_.max_contexts - contexts;
  disjointDnf(cell, prefix, terms, budget, where);
  contexts += terms.size();
  if (contexts > limits_.max_contexts)
    throw InputError(where, "this action splits into more than " +
                                std::to_string(limits_.max_contexts) +
                                " disjoint contexts: too many to write as rules");
  return terms;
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
  if (k > limits_.factor_above) {
    writeFactoredRulesOf(a, action, rules);
    return;
  }
  if (k > kMaxConditions)
    throw InputError(where, "more than " + std::to_string(kMaxConditions) +
                                " distinct conditions in one ground action: too many to split "
                                "into rules");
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
    const std::vector<Conjunction> terms = contextsOf(cell, budget, contexts, where);
    if (terms.empty())
      continue;
    const std::vector<Branch> distribution = flatten(a.effect, sigma);
    for (const Conjunction& t : terms)
      if (reachable(t))
        rules.rules.push_back(ruleFor(a, action, t, distribution));
  }
}

// A context that needs an unreachable atom never holds.
bool Converter::reachable(const Conjunction& context) const {
  return std::none_of(context.begin(), context.end(),
                      [&](const auto& l) { return l.second && !reached_.count(l.first); });
}

namespace {

void conjunctsOf(const GroundEffect& e, std::vector<const GroundEffect*>& out) {
  if (e.kind != GroundEffect::Kind::And) {
    out.push_back(&e);
    return;
  }
  for (const GroundEffect& c : e.children)
    conjunctsOf(c, out);
}

void conditionsOf(const GroundEffect& e, std::vector<int>& out) {
  if (e.kind == GroundEffect::Kind::When &&
      std::find(out.begin(), out.end(), e.condition) == out.end())
    out.push_back(e.condition);
  for (const GroundEffect& c : e.children)
    conditionsOf(c, out);
}

bool changesNothing(const std::vector<Branch>& distribution) {
  return std::all_of(distribution.begin(), distribution.end(),
                     [](const Branch& b) { return b.changes.empty() && b.reward == 0.0; });
}

std::vector<Outcome> outcomesOf(const std::vector<Branch>& distribution,
                                const std::function<Literal(std::uint64_t, bool)>& literal) {
  std::vector<Outcome> out;
  for (const Branch& b : distribution) {
    Outcome o;
    o.probability = b.p;
    if (b.reward != 0.0)
      o.reward = b.reward;
    for (const auto& [atom, v] : b.changes)
      o.changes.push_back(literal(atom, v));
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace

// Factored (Rule::parts): the precondition's disjoint contexts make the rules, the effect's
// conjuncts without conditions their outcomes; each conjunct with conditions becomes
// conditional parts, one per truth assignment to the conditions it names and disjoint context
// of that assignment, so the rules grow with the conjuncts, not with 2^(all conditions). Given
// the state the conjuncts draw their branches independently, which is what PPDDL says.
void Converter::writeFactoredRulesOf(const ActionInstance& a, const Literal& action,
                                     RuleSet& rules) const {
  std::vector<const GroundEffect*> conjuncts;
  conjunctsOf(a.effect, conjuncts);
  GroundEffect fixed;  // an And of the conjuncts without conditions
  std::vector<ConditionalPart> parts;
  SplitBudget budget{limits_.max_contexts, limits_.max_splits};
  std::size_t contexts = 0;
  for (const GroundEffect* c : conjuncts) {
    std::vector<int> conds;
    conditionsOf(*c, conds);
    if (conds.empty()) {
      fixed.children.push_back(*c);
      continue;
    }
    std::vector<ConditionalPart> more = partsOf(a, *c, budget, contexts);
    parts.insert(parts.end(), std::make_move_iterator(more.begin()),
                 std::make_move_iterator(more.end()));
  }
  const std::vector<Branch> distribution = flatten(fixed, std::vector<bool>(a.conditions.size()));
  for (const Conjunction& t :
       contextsOf(a.precondition, budget, contexts, d_.actions[a.action].where)) {
    if (!reachable(t))
      continue;
    Rule r = ruleFor(a, action, t, distribution, false);
    r.parts = parts;
    rules.rules.push_back(std::move(r));
  }
}

// The parts of one conjunct of the effect that names conditions: for each truth assignment to its
// conditions under which it changes something, the assignment's disjoint contexts, each with the
// conjunct's distribution under it.
std::vector<ConditionalPart> Converter::partsOf(const ActionInstance& a,
                                                const GroundEffect& conjunct, SplitBudget& budget,
                                                std::size_t& contexts) const {
  const util::SourceLocation& where = d_.actions[a.action].where;
  std::vector<int> conds;
  conditionsOf(conjunct, conds);
  std::vector<ConditionalPart> out;
  if (conds.size() > kMaxConditions)
    throw InputError(where, "more than " + std::to_string(kMaxConditions) +
                                " distinct conditions in one conditional effect: too many to "
                                "split into parts");
  const auto literal = [&](std::uint64_t atom, bool v) { return literalOf(atom, v); };
  for (std::uint64_t mask = 0; mask < (1ULL << conds.size()); ++mask) {
    std::vector<bool> sigma(a.conditions.size(), false);
    std::vector<GroundFormula> cell_parts;
    for (std::size_t j = 0; j < conds.size(); ++j) {
      const bool v = (mask >> j) & 1;
      sigma[conds[j]] = v;
      cell_parts.push_back(v ? a.conditions[conds[j]] : negate(a.conditions[conds[j]]));
    }
    const std::vector<Branch> distribution = flatten(conjunct, sigma);
    if (changesNothing(distribution))
      continue;
    const GroundFormula cell = junction(GroundFormula::Kind::And, std::move(cell_parts));
    for (const Conjunction& t : contextsOf(cell, budget, contexts, where)) {
      if (!reachable(t))
        continue;
      ConditionalPart p;
      for (const auto& [atom, v] : t)
        p.context.push_back(literalOf(atom, v));
      p.outcomes = outcomesOf(distribution, literal);
      out.push_back(std::move(p));
    }
  }
  return out;
}

// The rule of one context: its outcomes are the distribution's change sets less the changes
// the context already makes true, merged where that makes them equal.
Rule Converter::ruleFor(const ActionInstance& a, const Literal& action, const Conjunction& context,
                        const std::vector<Branch>& distribution, bool strip_known) const {
  Rule r;
  r.action = action;
  r.variable_names = standardVariableNames();
  r.where = d_.actions[a.action].where;
  for (const auto& [atom, v] : context)
    r.context.push_back(literalOf(atom, v));
  std::vector<Branch> outcomes;
  for (Branch b : distribution) {
    // (not beside conditional parts: a part's delete must meet the add it would undo)
    for (auto it = b.changes.begin(); strip_known && it != b.changes.end();) {
      const auto known =
          std::find(context.begin(), context.end(), std::make_pair(it->first, it->second));
      it = known != context.end() ? b.changes.erase(it) : std::next(it);
    }
    outcomes.push_back(std::move(b));
  }
  merge(outcomes);
  r.outcomes = outcomesOf(outcomes, [&](std::uint64_t atom, bool v) { return literalOf(atom, v); });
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
