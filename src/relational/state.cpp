#include "nidplan/relational/state.h"

#include <algorithm>

#include "nidplan/relational/derivation.h"
#include "nidplan/relational/symbol.h"

namespace nidplan::relational {

namespace {
auto valueLess = [](const std::pair<GroundAtom, double>& p, GroundAtom a) { return p.first < a; };
}

bool State::holds(GroundAtom a) const {
  return std::binary_search(facts_.begin(), facts_.end(), a);
}

void State::set(GroundAtom a, bool value) {
  auto it = std::lower_bound(facts_.begin(), facts_.end(), a);
  const bool present = it != facts_.end() && *it == a;
  if (value && !present)
    facts_.insert(it, a);
  if (!value && present)
    facts_.erase(it);
}

double State::value(GroundAtom a) const {
  auto it = std::lower_bound(values_.begin(), values_.end(), a, valueLess);
  return it != values_.end() && it->first == a ? it->second : 0.0;
}

bool State::hasValue(GroundAtom a) const {
  auto it = std::lower_bound(values_.begin(), values_.end(), a, valueLess);
  return it != values_.end() && it->first == a;
}

void State::setValue(GroundAtom a, double v) {
  auto it = std::lower_bound(values_.begin(), values_.end(), a, valueLess);
  if (it != values_.end() && it->first == a)
    it->second = v;
  else
    values_.insert(it, {a, v});
}

void State::derive(const SymbolTable& symbols) {
  auto derived = [&](GroundAtom a) { return symbols[atomSymbol(a)].isDerived(); };
  facts_.erase(std::remove_if(facts_.begin(), facts_.end(), derived), facts_.end());
  values_.erase(std::remove_if(values_.begin(), values_.end(),
                               [&](const auto& p) { return derived(p.first); }),
                values_.end());
  for (SymbolId s : symbols.derivationOrder()) {
    std::vector<GroundAtom> atoms;
    std::vector<std::pair<GroundAtom, double>> vals;
    evaluateDerived(symbols, s, *this, atoms, vals);
    if (!atoms.empty()) {
      const auto mid = facts_.insert(facts_.end(), atoms.begin(), atoms.end());
      std::sort(mid, facts_.end());
      std::inplace_merge(facts_.begin(), mid, facts_.end());
    }
    if (!vals.empty()) {
      const auto mid = values_.insert(values_.end(), vals.begin(), vals.end());
      std::sort(mid, values_.end());
      std::inplace_merge(values_.begin(), mid, values_.end());
    }
  }
}

State State::primitivePart(const SymbolTable& symbols) const {
  State p(object_count_);
  for (GroundAtom a : facts_)
    if (!symbols[atomSymbol(a)].isDerived())
      p.facts_.push_back(a);
  for (const auto& v : values_)
    if (!symbols[atomSymbol(v.first)].isDerived())
      p.values_.push_back(v);
  return p;
}

std::size_t State::hash() const {
  std::uint64_t h = 0xcbf29ce484222325ULL ^ object_count_;
  auto mix = [&](std::uint64_t x) { h ^= x + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2); };
  for (GroundAtom a : facts_)
    mix(a);
  for (const auto& v : values_) {
    mix(v.first);
    mix(static_cast<std::uint64_t>(v.second * 1024.0));
  }
  return static_cast<std::size_t>(h);
}

bool holds(const Literal& lit, const Substitution& sub, const State& state) {
  const GroundAtom a = groundAtom(lit, sub);
  switch (lit.relation) {
    case Relation::True:
      return state.holds(a);
    case Relation::False:
      return !state.holds(a);
    case Relation::Increase:
      return true;
    default:
      return compare(state.value(a), lit.relation, lit.value);
  }
}

}  // namespace nidplan::relational
