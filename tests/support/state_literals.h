#pragma once
// Whether a ground literal holds in a state, named as people write it: holds(d, s, "on",
// {"a", "b"}). Shared by the tests that read states off a physics world.

#include <vector>

#include "nidplan/relational/domain.h"

namespace nidplan::testing {

inline bool holds(const relational::Domain& d, const relational::State& s, const char* symbol,
                  std::vector<const char*> args) {
  std::vector<relational::ObjectIndex> o;
  for (const char* a : args)
    o.push_back(*d.objects.find(a));
  return s.holds(
      relational::makeAtom(*d.symbols.find(symbol), o.data(), static_cast<int>(o.size())));
}

}  // namespace nidplan::testing
