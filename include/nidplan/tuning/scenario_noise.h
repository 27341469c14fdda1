#pragma once
// The generalisation experiment's perturbation (thesis chapter V): uniform noise U(-delta, delta)
// on each object's x and y, redrawn until no two objects touch and every object stands on the
// table.

#include <cstdint>

#include "nidplan/motion/scene.h"

namespace nidplan::tuning {

/// A copy of `scene` with its non-support objects moved. util::InputError if no admissible
/// arrangement is found in `attempts` draws (delta too large for the table, say).
motion::Scene perturbScene(const motion::Scene& scene, double delta, std::uint64_t seed,
                           int attempts = 10000);

}  // namespace nidplan::tuning
