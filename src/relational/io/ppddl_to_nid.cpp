// PPDDL -> NID rules. See ppddl_to_nid.h for what the conversion guarantees.

#include "nidplan/relational/io/ppddl_to_nid.h"

#include <algorithm>
#include <cctype>
#include <functional>
#include <map>
#include <set>
#include <unordered_map>
#include <unordered_set>

namespace nidplan::relational::io {

namespace {

using ppddl::Effect;
using ppddl::Formula;
using util::InputError;

constexpr std::size_t kMaxConditions = 16;

// ---- ground formulas in negation normal form ---------------------------------------------

struct GF {
  enum class K { True, False, Lit, And, Or };
  K k = K::True;
  std::uint64_t atom = 0;
  bool positive = true;
  std::vector<GF> kids;

  static GF constant(bool v) {
    GF g;
    g.k = v ? K::True : K::False;
    return g;
  }
  static GF literal(std::uint64_t a, bool pos) {
    GF g;
    g.k = K::Lit;
    g.atom = a;
    g.positive = pos;
    return g;
  }
};

GF junction(GF::K k, std::vector<GF> kids) {
  const bool is_and = k == GF::K::And;
  std::vector<GF> keep;
  for (GF& c : kids) {
    if (c.k == (is_and ? GF::K::True : GF::K::False))
      continue;  // neutral
    if (c.k == (is_and ? GF::K::False : GF::K::True))
      return c;  // absorbing
    if (c.k == k) {
      for (GF& g : c.kids)
        keep.push_back(std::move(g));
    } else {
      keep.push_back(std::move(c));
    }
  }
  if (keep.empty())
    return GF::constant(is_and);
  if (keep.size() == 1)
    return std::move(keep.front());
  GF g;
  g.k = k;
  g.kids = std::move(keep);
  return g;
}

GF negate(const GF& f) {
  switch (f.k) {
    case GF::K::True:
      return GF::constant(false);
    case GF::K::False:
      return GF::constant(true);
    case GF::K::Lit:
      return GF::literal(f.atom, !f.positive);
    default: {
      std::vector<GF> kids;
      for (const GF& c : f.kids)
        kids.push_back(negate(c));
      return junction(f.k == GF::K::And ? GF::K::Or : GF::K::And, std::move(kids));
    }
  }
}

GF assume(const GF& f, std::uint64_t atom, bool value) {
  switch (f.k) {
    case GF::K::Lit:
      if (f.atom == atom)
        return GF::constant(f.positive == value);
      return f;
    case GF::K::And:
    case GF::K::Or: {
      std::vector<GF> kids;
      for (const GF& c : f.kids)
        kids.push_back(assume(c, atom, value));
      return junction(f.k, std::move(kids));
    }
    default:
      return f;
  }
}

const GF* firstLiteral(const GF& f) {
  if (f.k == GF::K::Lit)
    return &f;
  for (const GF& c : f.kids)
    if (const GF* l = firstLiteral(c))
      return l;
  return nullptr;
}

using Conjunction = std::vector<std::pair<std::uint64_t, bool>>;  // of literals

/// Disjoint DNF by Shannon expansion: terms that pairwise differ in some literal.
// Each disjoint term becomes a rule: a formula such as (and (or a b) (or c d) ...) has
// exponentially many, and past this many the rule set would not fit in memory anyway.
constexpr std::size_t kMaxContexts = 10000;
// Branches that end false make no term but cost time: the splits are bounded too.
constexpr std::size_t kMaxSplits = 1000000;

struct SplitBudget {
  std::size_t max_terms;  // stop once the output holds one more than this
  std::size_t splits = 0;
};

// Expands into `out` until it holds max_terms + 1 terms (the caller says what that means); the
// splits are counted across calls with the same budget (all cells of one ground action).
void disjointDnf(const GF& f, Conjunction& prefix, std::vector<Conjunction>& out,
                 SplitBudget& budget, const util::SourceLocation& where) {
  if (f.k == GF::K::False || out.size() > budget.max_terms)
    return;
  if (++budget.splits > kMaxSplits)
    throw InputError(where, "this formula needs more than " + std::to_string(kMaxSplits) +
                                " case splits to write as disjoint contexts");
  if (f.k == GF::K::True) {
    out.push_back(prefix);
    return;
  }
  const GF* lit = firstLiteral(f);
  const std::uint64_t x = lit->atom;
  for (bool v : {true, false}) {
    const GF g = assume(f, x, v);
    if (g.k == GF::K::False)
      continue;
    prefix.push_back({x, v});
    disjointDnf(g, prefix, out, budget, where);
    prefix.pop_back();
  }
}

// Whether `f` holds in every state, decided by its disjoint expansion when that is small: the
// terms are disjoint, and a term of k literals holds in 2^-k of the assignments, so they cover
// all exactly when those shares sum to 1. Counted in units of 2^-depth, in integers, exactly.
bool coversEveryState(const GF& f, const util::SourceLocation& where) {
  std::vector<Conjunction> terms;
  Conjunction prefix;
  SplitBudget budget{4096};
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

std::string key(const GF& f) {
  switch (f.k) {
    case GF::K::True:
      return "T";
    case GF::K::False:
      return "F";
    case GF::K::Lit:
      return (f.positive ? "+" : "-") + std::to_string(f.atom);
    default: {
      std::string s = f.k == GF::K::And ? "&(" : "|(";
      for (const GF& c : f.kids)
        s += key(c) + ",";
      return s + ")";
    }
  }
}

bool relaxedSat(const GF& f, const std::unordered_set<std::uint64_t>& reached) {
  switch (f.k) {
    case GF::K::True:
      return true;
    case GF::K::False:
      return false;
    case GF::K::Lit:
      return !f.positive || reached.count(f.atom) > 0;  // a fluent can always become false
    case GF::K::And:
      return std::all_of(f.kids.begin(), f.kids.end(),
                         [&](const GF& c) { return relaxedSat(c, reached); });
    case GF::K::Or:
      return std::any_of(f.kids.begin(), f.kids.end(),
                         [&](const GF& c) { return relaxedSat(c, reached); });
  }
  return false;
}

// ---- ground effects ------------------------------------------------------------------------

struct GE {
  enum class K { And, Add, Del, When, Prob, Reward };
  K k = K::And;
  std::uint64_t atom = 0;
  std::vector<GE> kids;
  std::vector<double> probs;
  GF cond;
  int condition = -1;  // index into the action's distinct conditions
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
std::vector<Branch> flatten(const GE& e, const std::vector<bool>& sigma) {
  switch (e.k) {
    case GE::K::Add:
    case GE::K::Del: {
      Branch b;
      b.changes[e.atom] = e.k == GE::K::Add;
      return {b};
    }
    case GE::K::Reward: {
      Branch b;
      b.reward = e.amount;
      return {b};
    }
    case GE::K::When:
      if (!sigma[e.condition])
        return {Branch{}};
      return flatten(e.kids.front(), sigma);
    case GE::K::Prob: {
      std::vector<Branch> out;
      double rest = 1.0;
      for (std::size_t i = 0; i < e.kids.size(); ++i) {
        rest -= e.probs[i];
        for (Branch b : flatten(e.kids[i], sigma)) {
          b.p *= e.probs[i];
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
    case GE::K::And: {
      std::vector<Branch> acc = {Branch{}};
      for (const GE& c : e.kids) {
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

void collectAdds(const GE& e, const std::unordered_set<std::uint64_t>& reached,
                 std::vector<std::uint64_t>& adds) {
  if (e.k == GE::K::Add)
    adds.push_back(e.atom);
  if (e.k == GE::K::When && !relaxedSat(e.cond, reached))
    return;
  for (const GE& c : e.kids)
    collectAdds(c, reached, adds);
}

// ---- the grounder --------------------------------------------------------------------------

class Converter {
 public:
  Converter(const ppddl::Domain& d, const ppddl::Problem& p) : d_(d), p_(p) {}

  ConvertedProblem run();

 private:
  using Binding = std::map<std::string, ObjectIndex>;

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

  GF ground(const Formula& f, Binding& b) const;
  GE ground(const Effect& e, Binding& b, std::vector<GF>& conditions,
            std::vector<std::string>& keys) const;
  void forEachBinding(const std::vector<ppddl::TypedName>& vars, Binding& b, std::size_t i,
                      const std::function<void()>& f) const;

  const ppddl::Domain& d_;
  const ppddl::Problem& p_;
  ObjectTable objects_;
  std::vector<std::string> object_types_;
  std::map<std::string, std::string> parent_;
  std::map<std::string, SymbolId> pred_index_;  // predicate -> index (its symbol id in atoms here)
  std::vector<char> static_;                    // per predicate index
  std::unordered_set<std::uint64_t> static_facts_;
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

GF Converter::ground(const Formula& f, Binding& b) const {
  switch (f.kind) {
    case Formula::Kind::True:
      return GF::constant(true);
    case Formula::Kind::Atom: {
      const std::uint64_t a = atomOf(f.predicate, f.args, b);
      if (static_[pred_index_.at(f.predicate)])
        return GF::constant(static_facts_.count(a) > 0);
      return GF::literal(a, true);
    }
    case Formula::Kind::Equal:
      return GF::constant(termObject(f.args[0], b) == termObject(f.args[1], b));
    case Formula::Kind::Not:
      return negate(ground(f.children[0], b));
    case Formula::Kind::And:
    case Formula::Kind::Or: {
      std::vector<GF> kids;
      for (const Formula& c : f.children)
        kids.push_back(ground(c, b));
      return junction(f.kind == Formula::Kind::And ? GF::K::And : GF::K::Or, std::move(kids));
    }
    case Formula::Kind::Imply:
      return junction(GF::K::Or, {negate(ground(f.children[0], b)), ground(f.children[1], b)});
    case Formula::Kind::Forall:
    case Formula::Kind::Exists: {
      std::vector<GF> kids;
      Binding inner = b;
      forEachBinding(f.variables, inner, 0,
                     [&]() { kids.push_back(ground(f.children[0], inner)); });
      return junction(f.kind == Formula::Kind::Forall ? GF::K::And : GF::K::Or, std::move(kids));
    }
  }
  return GF::constant(true);
}

GE Converter::ground(const Effect& e, Binding& b, std::vector<GF>& conditions,
                     std::vector<std::string>& keys) const {
  GE g;
  switch (e.kind) {
    case Effect::Kind::And:
      for (const Effect& c : e.children)
        g.kids.push_back(ground(c, b, conditions, keys));
      break;
    case Effect::Kind::Add:
    case Effect::Kind::Delete:
      g.k = e.kind == Effect::Kind::Add ? GE::K::Add : GE::K::Del;
      g.atom = atomOf(e.predicate, e.args, b);
      break;
    case Effect::Kind::Forall: {
      Binding inner = b;
      forEachBinding(e.variables, inner, 0,
                     [&]() { g.kids.push_back(ground(e.children[0], inner, conditions, keys)); });
      break;
    }
    case Effect::Kind::When: {
      GF c = ground(e.condition[0], b);
      if (c.k == GF::K::False)
        break;  // never: an empty and
      GE body = ground(e.children[0], b, conditions, keys);
      if (c.k == GF::K::True)
        return body;
      const std::string k = key(c);
      auto it = std::find(keys.begin(), keys.end(), k);
      g.k = GE::K::When;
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
      g.cond = std::move(c);
      g.kids.push_back(std::move(body));
      break;
    }
    case Effect::Kind::Probabilistic:
      g.k = GE::K::Prob;
      g.probs = e.probabilities;
      for (const Effect& c : e.children)
        g.kids.push_back(ground(c, b, conditions, keys));
      break;
    case Effect::Kind::Reward:
      g.k = GE::K::Reward;
      g.amount = e.amount;
      break;
  }
  return g;
}

ConvertedProblem Converter::run() {
  ConvertedProblem out;
  out.name = p_.name;
  Domain& dom = out.domain;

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

  // predicates: static when no action changes them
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

  std::unordered_set<std::uint64_t> init;
  for (const auto& f : p_.init) {
    std::vector<ppddl::Term> args;
    for (const auto& a : f.args)
      args.push_back({false, a});
    const std::uint64_t atom = atomOf(f.predicate, args, {});
    if (static_[pred_index_.at(f.predicate)])
      static_facts_.insert(atom);
    else
      init.insert(atom);
  }
  out.static_facts = static_facts_.size();

  // ground actions, pruned by static preconditions, then by relaxed reachability
  struct Candidate {
    std::size_t action;
    std::vector<ObjectIndex> args;
    GF pre;
    GE effect;
    std::vector<GF> conditions;
  };
  std::vector<Candidate> cands;
  for (std::size_t ai = 0; ai < d_.actions.size(); ++ai) {
    const ppddl::Action& a = d_.actions[ai];
    if (a.parameters.size() > static_cast<std::size_t>(kMaxArity))
      throw InputError(a.where, "actions of more than " + std::to_string(kMaxArity) +
                                    " parameters are not supported");
    Binding b;
    forEachBinding(a.parameters, b, 0, [&]() {
      GF pre = ground(a.precondition, b);
      if (pre.k == GF::K::False)
        return;
      Candidate c;
      c.action = ai;
      for (const auto& prm : a.parameters)
        c.args.push_back(b.at(prm.name));
      c.pre = std::move(pre);
      std::vector<std::string> keys;
      c.effect = ground(a.effect, b, c.conditions, keys);
      cands.push_back(std::move(c));
    });
  }
  std::unordered_set<std::uint64_t> reached = init;
  std::vector<char> live(cands.size(), 0);
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t i = 0; i < cands.size(); ++i) {
      if (live[i] || !relaxedSat(cands[i].pre, reached))
        continue;
      live[i] = 1;
      changed = true;
      std::vector<std::uint64_t> adds;
      collectAdds(cands[i].effect, reached, adds);
      reached.insert(adds.begin(), adds.end());
    }
  }

  // symbols: one action symbol per PPDDL action, one binary primitive per changing predicate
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
    return dom.symbols.add(s);
  };
  std::vector<SymbolId> action_symbol;
  for (const ppddl::Action& a : d_.actions)
    action_symbol.push_back(addSymbol(a.name, a.parameters.size(), SymbolKind::Action, a.where));
  std::vector<SymbolId> pred_symbol(d_.predicates.size(), 0xFFFF);
  for (std::size_t i = 0; i < d_.predicates.size(); ++i)
    if (!static_[i])
      pred_symbol[i] = addSymbol(d_.predicates[i].name, d_.predicates[i].parameters.size(),
                                 SymbolKind::Primitive, d_.predicates[i].where);
  dom.symbols.finalize();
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
    dom.objects.intern(m);
    out.object_names.push_back(objects_.name(static_cast<ObjectIndex>(i)));
  }
  auto toNid = [&](std::uint64_t atom) {
    // the atoms here use predicate indices as symbols; rename to the output's symbol
    const SymbolId pi = atomSymbol(atom);
    const int arity = static_cast<int>(d_.predicates[pi].parameters.size());
    Literal l;
    l.symbol = pred_symbol[pi];
    l.arity = static_cast<std::uint8_t>(arity);
    for (int k = 0; k < arity; ++k)
      l.args[k] = Term::object(atomArg(atom, k));
    return l;
  };

  // rules: the default rule, then per live ground action one rule per disjoint context
  dom.rules.ensureDefaultRule();
  for (std::size_t i = 0; i < cands.size(); ++i) {
    if (!live[i])
      continue;
    ++out.ground_actions;
    const Candidate& c = cands[i];
    Literal action;
    action.symbol = action_symbol[c.action];
    action.arity = static_cast<std::uint8_t>(c.args.size());
    for (std::size_t k = 0; k < c.args.size(); ++k)
      action.args[k] = Term::object(c.args[k]);
    const std::size_t k = c.conditions.size();
    SplitBudget budget{kMaxContexts};  // for all of this action's cells together
    std::size_t contexts = 0;
    for (std::uint64_t mask = 0; mask < (1ULL << k); ++mask) {
      std::vector<bool> sigma(k);
      std::vector<GF> parts = {c.pre};
      for (std::size_t j = 0; j < k; ++j) {
        sigma[j] = (mask >> j) & 1;
        parts.push_back(sigma[j] ? c.conditions[j] : negate(c.conditions[j]));
      }
      const GF cell = junction(GF::K::And, std::move(parts));
      std::vector<Conjunction> terms;
      Conjunction prefix;
      budget.max_terms = kMaxContexts - contexts;
      disjointDnf(cell, prefix, terms, budget, d_.actions[c.action].where);
      contexts += terms.size();
      if (contexts > kMaxContexts)
        throw InputError(d_.actions[c.action].where,
                         "this action splits into more than " + std::to_string(kMaxContexts) +
                             " disjoint contexts: too many to write as rules");
      if (terms.empty())
        continue;
      const std::vector<Branch> dist = flatten(c.effect, sigma);
      for (const Conjunction& t : terms) {
        // a context that needs an unreachable atom never holds
        if (std::any_of(t.begin(), t.end(),
                        [&](const auto& l) { return l.second && !reached.count(l.first); }))
          continue;
        Rule r;
        r.action = action;
        r.variable_names = standardVariableNames();
        r.where = d_.actions[c.action].where;
        for (const auto& [atom, v] : t) {
          Literal l = toNid(atom);
          l.relation = v ? Relation::True : Relation::False;
          r.context.push_back(l);
        }
        std::vector<Branch> outcomes;
        for (Branch b : dist) {
          // changes the context already makes true are no changes
          for (auto it = b.changes.begin(); it != b.changes.end();) {
            const auto known = std::find(t.begin(), t.end(), std::make_pair(it->first, it->second));
            it = known != t.end() ? b.changes.erase(it) : std::next(it);
          }
          outcomes.push_back(std::move(b));
        }
        merge(outcomes);
        for (const Branch& b : outcomes) {
          Outcome o;
          o.probability = b.p;
          if (b.reward != 0.0)
            o.reward = b.reward;
          for (const auto& [atom, v] : b.changes) {
            Literal l = toNid(atom);
            l.relation = v ? Relation::True : Relation::False;
            o.changes.push_back(l);
          }
          r.outcomes.push_back(std::move(o));
        }
        r.noise_probability = 0.0;
        dom.rules.rules.push_back(std::move(r));
      }
    }
  }
  dom.rules.reindex();

  // start state and goal
  dom.state = State(dom.objects.size());
  for (std::uint64_t a : init) {
    const Literal l = toNid(a);
    dom.state.set(groundAtom(l, Substitution()), true);
  }
  dom.state.derive(dom.symbols);
  Binding none;
  const GF goal = ground(p_.goal, none);
  std::vector<Conjunction> terms;
  Conjunction prefix;
  SplitBudget budget{1};  // a second term already makes it a disjunction
  disjointDnf(goal, prefix, terms, budget, p_.goal.where);
  if (terms.empty())
    throw InputError(p_.goal.where, "the goal can never hold (it is false in every state)");
  if (terms.size() > 1 && coversEveryState(goal, p_.goal.where))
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
  for (const auto& [atom, v] : terms.front()) {
    Literal l = toNid(atom);
    l.relation = v ? Relation::True : Relation::False;
    dom.goal.literals.push_back(l);
  }
  dom.goal.reward = p_.goal_reward.value_or(1.0);
  return out;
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

ConvertedProblem convertToNid(const ppddl::Domain& domain, const ppddl::Problem& problem) {
  return Converter(domain, problem).run();
}

}  // namespace nidplan::relational::io
