#include "nidplan/relational/symbol.h"

#include <functional>

#include "nidplan/relational/literal.h"

namespace nidplan::relational {

namespace {
struct KindName {
  SymbolKind kind;
  const char* name;
};
constexpr KindName kKindNames[] = {
    {SymbolKind::Action, "action"},
    {SymbolKind::Primitive, "primitive"},
    {SymbolKind::Conjunction, "conjunction"},
    {SymbolKind::TransClosure, "transclosure"},
    {SymbolKind::Count, "count"},
    {SymbolKind::Avg, "avg"},
    {SymbolKind::Max, "max"},
    {SymbolKind::Sum, "sum"},
    {SymbolKind::FunctionChange, "function_change"},
    {SymbolKind::FunctionReward, "function_reward"},
    {SymbolKind::FunctionDifference, "function_difference"},
};
struct RangeName {
  RangeKind kind;
  const char* name;
};
constexpr RangeName kRangeNames[] = {
    {RangeKind::Binary, "binary"},
    {RangeKind::IntegerSet, "integer_set"},
    {RangeKind::Integers, "integers"},
    {RangeKind::Reals, "reals"},
};
}  // namespace

const char* toString(SymbolKind k) {
  for (const auto& kn : kKindNames)
    if (kn.kind == k)
      return kn.name;
  return "?";
}

const char* toString(RangeKind k) {
  for (const auto& rn : kRangeNames)
    if (rn.kind == k)
      return rn.name;
  return "?";
}

std::optional<SymbolKind> symbolKindFromString(const std::string& s) {
  for (const auto& kn : kKindNames)
    if (s == kn.name)
      return kn.kind;
  return std::nullopt;
}

std::optional<RangeKind> rangeKindFromString(const std::string& s) {
  for (const auto& rn : kRangeNames)
    if (s == rn.name)
      return rn.kind;
  return std::nullopt;
}

bool Symbol::isEvaluated() const {
  switch (kind) {
    case SymbolKind::FunctionChange:
    case SymbolKind::FunctionReward:
    case SymbolKind::FunctionDifference:
      return false;
    default:
      return true;
  }
}

bool operator==(const Symbol& a, const Symbol& b) {
  if (a.name != b.name || a.arity != b.arity || a.kind != b.kind || a.range != b.range ||
      a.values != b.values || a.definition.size() != b.definition.size())
    return false;
  for (std::size_t i = 0; i < a.definition.size(); ++i) {
    const Definition& x = a.definition[i];
    const Definition& y = b.definition[i];
    if (x.quantifier != y.quantifier || x.quantified != y.quantified || x.body != y.body ||
        x.base != y.base || x.text != y.text || x.variable_names != y.variable_names)
      return false;
  }
  return true;
}

SymbolId SymbolTable::add(Symbol s) {
  if (find(s.name))
    throw util::InputError(s.where, "symbol '" + s.name + "' is declared twice");
  if (symbols_.size() >= static_cast<std::size_t>(kMaxSymbols))
    throw util::InputError(s.where,
                           "too many symbols (at most " + std::to_string(kMaxSymbols) + ")");
  symbols_.push_back(std::move(s));
  return static_cast<SymbolId>(symbols_.size() - 1);
}

std::optional<SymbolId> SymbolTable::find(const std::string& name) const {
  for (std::size_t i = 0; i < symbols_.size(); ++i)
    if (symbols_[i].name == name)
      return static_cast<SymbolId>(i);
  return std::nullopt;
}

void SymbolTable::finalize() {
  derivation_order_.clear();
  std::vector<int> mark(symbols_.size(), 0);  // 0 new, 1 on the stack, 2 done
  std::function<void(SymbolId)> visit = [&](SymbolId id) {
    const Symbol& s = symbols_[id];
    if (mark[id] == 2)
      return;
    if (mark[id] == 1)
      throw util::InputError(s.where, "derived symbol '" + s.name + "' is defined through itself");
    mark[id] = 1;
    if (s.isDerived() && s.isEvaluated() && !s.definition.empty()) {
      const Definition& d = s.def();
      for (const Literal& l : d.body)
        visit(l.symbol);
      if (s.kind != SymbolKind::Conjunction && s.kind != SymbolKind::Count) {
        if (d.base == id)
          throw util::InputError(s.where,
                                 "derived symbol '" + s.name + "' is defined through itself");
        visit(d.base);
      }
      derivation_order_.push_back(id);
    }
    mark[id] = 2;
  };
  for (std::size_t i = 0; i < symbols_.size(); ++i)
    visit(static_cast<SymbolId>(i));
}

}  // namespace nidplan::relational
