#include "nidplan/relational/derivation.h"

#include <algorithm>
#include <limits>

#include "nidplan/relational/matching.h"

namespace nidplan::relational {

std::vector<int> bodyVariablesBeyond(const Definition& d, int arity,
                                     const std::vector<int>& exclude) {
  std::vector<int> vars;
  for (const Literal& l : d.body)
    collectVariables(l, vars);
  std::vector<int> out;
  for (int v : vars)
    if (v >= arity && std::find(exclude.begin(), exclude.end(), v) == exclude.end())
      out.push_back(v);
  return out;
}

namespace {

void extend(std::size_t n, const std::vector<int>& vars, Substitution& sub, std::size_t depth,
            const std::function<void(const Substitution&)>& f) {
  if (depth == vars.size()) {
    f(sub);
    return;
  }
  const int v = vars[depth];
  for (ObjectIndex o = 0; o < n; ++o) {
    bool taken = false;
    for (ObjectIndex b : sub.object)
      taken = taken || b == o;
    if (taken)
      continue;
    sub.object[v] = o;
    extend(n, vars, sub, depth + 1, f);
  }
  sub.object[v] = kUnbound;
}

}  // namespace

void forEachExtension(std::size_t n, const std::vector<int>& vars, Substitution& sub,
                      const std::function<void(const Substitution&)>& f) {
  extend(n, vars, sub, 0, f);
}

namespace {

std::vector<int> argumentVariables(int arity) {
  std::vector<int> v(arity);
  for (int i = 0; i < arity; ++i)
    v[i] = i;
  return v;
}

Substitution bindArguments(const std::array<ObjectIndex, kMaxArity>& args, int arity) {
  Substitution sub;
  for (int i = 0; i < arity; ++i)
    sub.object[i] = args[i];
  return sub;
}

void conjunction(const Symbol& sym, SymbolId id, const State& state,
                 std::vector<GroundAtom>& atoms) {
  const Definition& d = sym.def();
  const std::vector<int> args = argumentVariables(sym.arity);
  if (d.quantifier == Definition::Quantifier::Exists) {
    const Matcher m(d.body, args, bodyVariablesBeyond(d, sym.arity, {}));
    forEachTuple(state.objectCount(), sym.arity, [&](const auto& a) {
      if (m.count(state, bindArguments(a, sym.arity), 1) > 0)
        atoms.push_back(makeAtom(id, a.data(), sym.arity));
    });
    return;
  }
  // All Q: body: for every binding of Q, the body holds for some binding of the rest.
  std::vector<int> bound = args;
  bound.insert(bound.end(), d.quantified.begin(), d.quantified.end());
  const Matcher inner(d.body, bound, bodyVariablesBeyond(d, sym.arity, d.quantified));
  const Matcher outer({}, args, d.quantified);
  forEachTuple(state.objectCount(), sym.arity, [&](const auto& a) {
    bool all = true;
    outer.forEach(state, bindArguments(a, sym.arity), [&](const Substitution& s) {
      all = inner.count(state, s, 1) > 0;
      return all;
    });
    if (all)
      atoms.push_back(makeAtom(id, a.data(), sym.arity));
  });
}

void count(const Symbol& sym, SymbolId id, const State& state,
           std::vector<std::pair<GroundAtom, double>>& values) {
  const Definition& d = sym.def();
  const std::vector<int> args = argumentVariables(sym.arity);
  std::vector<int> bound = args;
  bound.insert(bound.end(), d.quantified.begin(), d.quantified.end());
  const Matcher inner(d.body, bound, bodyVariablesBeyond(d, sym.arity, d.quantified));
  const Matcher outer({}, args, d.quantified);
  forEachTuple(state.objectCount(), sym.arity, [&](const auto& a) {
    int n = 0;
    outer.forEach(state, bindArguments(a, sym.arity), [&](const Substitution& s) {
      n += inner.count(state, s, 1) > 0 ? 1 : 0;
      return true;
    });
    values.push_back({makeAtom(id, a.data(), sym.arity), static_cast<double>(n)});
  });
}

void transitiveClosure(const Symbol& sym, SymbolId id, const State& state,
                       std::vector<GroundAtom>& atoms) {
  const std::size_t n = state.objectCount();
  const SymbolId base = sym.def().base;
  std::vector<std::vector<ObjectIndex>> next(n);
  for (GroundAtom a : state.facts())
    if (atomSymbol(a) == base)
      next[atomArg(a, 0)].push_back(atomArg(a, 1));
  std::vector<char> seen(n);
  std::vector<ObjectIndex> stack;
  for (std::size_t from = 0; from < n; ++from) {
    std::fill(seen.begin(), seen.end(), 0);
    stack.assign(next[from].begin(), next[from].end());
    while (!stack.empty()) {
      const ObjectIndex o = stack.back();
      stack.pop_back();
      if (seen[o])
        continue;
      seen[o] = 1;
      for (ObjectIndex m : next[o])
        stack.push_back(m);
    }
    for (std::size_t to = 0; to < n; ++to) {
      if (!seen[to] || to == from)
        continue;
      const std::array<ObjectIndex, 2> pair{static_cast<ObjectIndex>(from),
                                            static_cast<ObjectIndex>(to)};
      atoms.push_back(makeAtom(id, pair.data(), 2));
    }
  }
}

void aggregate(const SymbolTable& symbols, const Symbol& sym, SymbolId id, const State& state,
               std::vector<std::pair<GroundAtom, double>>& values) {
  const SymbolId base = sym.def().base;
  const Symbol& b = symbols[base];
  double sum = 0.0, max = -std::numeric_limits<double>::infinity();
  std::size_t n = 0;
  forEachTuple(state.objectCount(), b.arity, [&](const auto& a) {
    const GroundAtom atom = makeAtom(base, a.data(), b.arity);
    const double v = b.isBinary() ? (state.holds(atom) ? 1.0 : 0.0) : state.value(atom);
    sum += v;
    max = std::max(max, v);
    ++n;
  });
  double result = sum;
  if (sym.kind == SymbolKind::Avg)
    result = n > 0 ? sum / static_cast<double>(n) : 0.0;
  if (sym.kind == SymbolKind::Max)
    result = n > 0 ? max : 0.0;
  values.push_back({makeAtom(id, nullptr, 0), result});
}

}  // namespace

void evaluateDerived(const SymbolTable& symbols, SymbolId s, const State& state,
                     std::vector<GroundAtom>& atoms,
                     std::vector<std::pair<GroundAtom, double>>& values) {
  const Symbol& sym = symbols[s];
  switch (sym.kind) {
    case SymbolKind::Conjunction:
      conjunction(sym, s, state, atoms);
      break;
    case SymbolKind::TransClosure:
      transitiveClosure(sym, s, state, atoms);
      break;
    case SymbolKind::Count:
      count(sym, s, state, values);
      break;
    case SymbolKind::Sum:
    case SymbolKind::Avg:
    case SymbolKind::Max:
      aggregate(symbols, sym, s, state, values);
      break;
    default:
      break;  // not evaluated (function_change, function_reward, function_difference)
  }
}

}  // namespace nidplan::relational
