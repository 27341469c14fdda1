#pragma once
// The generalisation experiment's perturbation (thesis chapter V): uniform noise U(-delta, delta)
// on each object's x and y, redrawn until no two objects touch, no object touches the robot at
// its start configuration, and every object stands on the table.

#include <cstdint>

#include "nidplan/motion/scene.h"

namespace nidplan::tuning {

/// A copy of `scene` with its target and obstacle objects moved. util::InputError if an object
/// does not land on the table in `attempts` draws, or no arrangement of them is admissible in
/// `attempts` draws of all.
motion::Scene perturbScene(const motion::Scene& scene, double delta, std::uint64_t seed,
                           int attempts = 10000);

}  // namespace nidplan::tuning
