#pragma once
// Terms, literals and ground atoms.

#include <array>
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

/// A symbol applied to objects, packed into 64 bits: 12 bits symbol, 12 bits per argument.
using GroundAtom = std::uint64_t;
constexpr int kAtomArgBits = 12;
constexpr int kMaxObjects = 1 << kAtomArgBits;

GroundAtom makeAtom(SymbolId s, const ObjectIndex* args, int arity);
inline SymbolId atomSymbol(GroundAtom a) {
  return static_cast<SymbolId>(a >> 48);
}
inline ObjectIndex atomArg(GroundAtom a, int i) {
  return static_cast<ObjectIndex>((a >> (36 - kAtomArgBits * i)) & (kMaxObjects - 1));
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
