#include "nidplan/relational/literal.h"

#include <algorithm>
#include <cmath>

namespace nidplan::relational {

const char* toString(Relation r) {
  switch (r) {
    case Relation::True:
      return "";
    case Relation::False:
      return "-";
    case Relation::Equal:
      return "=";
    case Relation::Less:
      return "<";
    case Relation::LessEqual:
      return "<=";
    case Relation::Greater:
      return ">";
    case Relation::GreaterEqual:
      return ">=";
    case Relation::Increase:
      return "+=";
  }
  return "?";
}

bool compare(double lhs, Relation r, double rhs) {
  constexpr double eps = 1e-9;  // values are integers in practice; guard against 0.1+0.2
  switch (r) {
    case Relation::Equal:
      return std::fabs(lhs - rhs) <= eps;
    case Relation::Less:
      return lhs < rhs - eps;
    case Relation::LessEqual:
      return lhs <= rhs + eps;
    case Relation::Greater:
      return lhs > rhs + eps;
    case Relation::GreaterEqual:
      return lhs >= rhs - eps;
    case Relation::True:
      return lhs != 0.0;
    case Relation::False:
      return lhs == 0.0;
    case Relation::Increase:
      return false;
  }
  return false;
}

bool Literal::operator==(const Literal& o) const {
  if (symbol != o.symbol || arity != o.arity || relation != o.relation)
    return false;
  if (!isBinary() && value != o.value)
    return false;
  return std::equal(args.begin(), args.begin() + arity, o.args.begin());
}

GroundAtom makeAtom(SymbolId s, const ObjectIndex* args, int arity) {
  GroundAtom a = static_cast<GroundAtom>(s) << 48;
  if (arity <= kFullWidthArity) {
    for (int i = 0; i < arity; ++i)
      a |= static_cast<GroundAtom>(args[i]) << (36 - kAtomArgBits * i);
    return a;
  }
  // wide: the arity in the top four bits, the arguments in equal shares of the low 48
  const int w = atomArgBits(arity);
  a |= static_cast<GroundAtom>(arity) << 60;
  for (int i = 0; i < arity; ++i)
    a |= static_cast<GroundAtom>(args[i]) << (48 - w * (i + 1));
  return a;
}

GroundAtom groundAtom(const Literal& lit, const Substitution& sub) {
  std::array<ObjectIndex, kMaxArity> objs{};
  for (int i = 0; i < lit.arity; ++i)
    objs[i] = resolve(lit.args[i], sub);
  return makeAtom(lit.symbol, objs.data(), lit.arity);
}

void collectVariables(const Literal& lit, std::vector<int>& vars) {
  for (int i = 0; i < lit.arity; ++i) {
    const Term& t = lit.args[i];
    if (t.variable && std::find(vars.begin(), vars.end(), t.index) == vars.end())
      vars.push_back(t.index);
  }
}

}  // namespace nidplan::relational
