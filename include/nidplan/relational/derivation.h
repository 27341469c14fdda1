#pragma once
// Computing derived symbols (conjunction, transitive closure, count, sum, avg, max) from the
// atoms of a state (their definitions: docs/formats.md, "Symbols").

#include <functional>
#include <utility>
#include <vector>

#include "nidplan/relational/state.h"
#include "nidplan/relational/symbol.h"

namespace nidplan::relational {

/// Appends to `atoms` every ground atom of binary derived symbol `s` that holds in `state`,
/// or to `values` every value of function-valued derived symbol `s`. Symbols `s` depends on
/// must already be derived in `state`.
void evaluateDerived(const SymbolTable& symbols, SymbolId s, const State& state,
                     std::vector<GroundAtom>& atoms,
                     std::vector<std::pair<GroundAtom, double>>& values);

/// The variables of a definition's body that are neither the symbol's arguments (0 .. arity-1)
/// nor in `exclude`, in order of first appearance.
std::vector<int> bodyVariablesBeyond(const Definition& d, int arity,
                                     const std::vector<int>& exclude);

/// Calls f(sub) for every injective extension of `sub` over `vars`: each variable bound to one
/// of `n` objects, distinct from each other and from the objects already bound in `sub`.
void forEachExtension(std::size_t n, const std::vector<int>& vars, Substitution& sub,
                      const std::function<void(const Substitution&)>& f);

/// Calls f(args) for every injective tuple of `arity` objects out of `n`.
template <class F>
void forEachTuple(std::size_t n, int arity, F&& f) {
  std::array<ObjectIndex, kMaxArity> args{};
  if (arity == 0) {
    f(args);
    return;
  }
  int d = 0;
  args[0] = 0;
  while (d >= 0) {
    if (args[d] >= n) {
      --d;
      if (d >= 0)
        ++args[d];
      continue;
    }
    bool taken = false;
    for (int i = 0; i < d; ++i)
      taken = taken || args[i] == args[d];
    if (taken) {
      ++args[d];
      continue;
    }
    if (d + 1 == arity) {
      f(static_cast<const std::array<ObjectIndex, kMaxArity>&>(args));
      ++args[d];
    } else {
      ++d;
      args[d] = 0;
    }
  }
}

}  // namespace nidplan::relational
