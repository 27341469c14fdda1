#pragma once
// Terms, literals and ground atoms.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "nidplan/relational/symbol.h"

namespace nidplan::relational {

using ObjectIndex = std::uint16_t;

/// A logical variable (0 = X, 1 = Y, ...) or a constant (an object index).
struct Term {
  bool variable = true;
  std::uint16_t index = 0;

  static Term var(int v) { return {true, static_cast<std::uint16_t>(v)}; }
  static Term object(ObjectIndex o) { return {false, o}; }
  bool operator==(const Term& o) const { return variable == o.variable && index == o.index; }
  bool operator!=(const Term& o) const { return !(*this == o); }
};

/// How a literal relates a symbol's value to `value`. For binary symbols only `True`/`False`.
/// In outcomes, `Increase` adds `value` (libPRADA's `f(X)+=2`).
enum class Relation { True, False, Equal, Less, LessEqual, Greater, GreaterEqual, Increase };

const char* toString(Relation r);  // "=", "<", ... ("" for True, "-" for False)
bool compare(double lhs, Relation r, double rhs);

struct Literal {
  SymbolId symbol = 0;
  std::uint8_t arity = 0;
  std::array<Term, kMaxArity> args{};
  Relation relation = Relation::True;
  double value = 0.0;

  bool isBinary() const { return relation == Relation::True || relation == Relation::False; }
  bool positive() const { return relation != Relation::False; }
  bool operator==(const Literal& o) const;
  bool operator!=(const Literal& o) const { return !(*this == o); }
};

/// A symbol applied to objects, packed into 64 bits. Up to kFullWidthArity arguments: 12 bits
/// symbol (bits 48-59), 12 bits per argument. A wider atom (5 to kMaxArity arguments) puts its
/// arity in bits 60-63 and splits the remaining 48 bits evenly among its arguments, so it
/// holds fewer objects (maxObjectsForArity); small arities keep the layout and the speed.
using GroundAtom = std::uint64_t;
constexpr int kAtomArgBits = 12;
constexpr int kMaxObjects = 1 << kAtomArgBits;
constexpr int kFullWidthArity = 4;

/// Bits per argument of an atom of `arity` arguments.
constexpr int atomArgBits(int arity) {
  return arity <= kFullWidthArity ? kAtomArgBits : 48 / arity;
}
/// How many objects an atom (or a ground action) of `arity` arguments can name.
constexpr std::size_t maxObjectsForArity(int arity) {
  return arity <= kFullWidthArity ? static_cast<std::size_t>(kMaxObjects - 1)
                                  : std::size_t{1} << atomArgBits(arity);
}

GroundAtom makeAtom(SymbolId s, const ObjectIndex* args, int arity);
inline SymbolId atomSymbol(GroundAtom a) {
  return static_cast<SymbolId>((a >> 48) & (kMaxSymbols - 1));
}
inline ObjectIndex atomArg(GroundAtom a, int i) {
  const int wide = static_cast<int>(a >> 60);
  if (wide == 0)
    return static_cast<ObjectIndex>((a >> (36 - kAtomArgBits * i)) & (kMaxObjects - 1));
  const int w = atomArgBits(wide);
  return static_cast<ObjectIndex>((a >> (48 - w * (i + 1))) & ((1u << w) - 1));
}

/// A substitution: variable -> object, kUnbound where not bound.
constexpr ObjectIndex kUnbound = 0xFFFF;
struct Substitution {
  std::array<ObjectIndex, kMaxVariables> object;
  Substitution() { object.fill(kUnbound); }
  bool bound(int v) const { return object[v] != kUnbound; }
  bool operator==(const Substitution& o) const { return object == o.object; }
};

/// The object a term stands for under `sub` (kUnbound for an unbound variable).
inline ObjectIndex resolve(const Term& t, const Substitution& sub) {
  return t.variable ? sub.object[t.index] : t.index;
}
/// The ground atom of `lit` under `sub`; every variable of lit must be bound.
GroundAtom groundAtom(const Literal& lit, const Substitution& sub);

/// Variables used by a literal, in order of appearance.
void collectVariables(const Literal& lit, std::vector<int>& vars);

}  // namespace nidplan::relational
