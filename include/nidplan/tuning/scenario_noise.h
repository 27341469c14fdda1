#pragma once
// The generalisation experiment's perturbation (thesis chapter V): uniform noise U(-delta, delta)
// on each object's x and y, redrawn until no two objects touch, no object touches the robot at
// its start configuration, and every object stands on the table.

#include <cstdint>

#include "nidplan/motion/scene.h"

namespace nidplan::tuning {

/// Which sampler perturbScene() is: a checkpoint of an evaluation under noise names it, so
/// that one made with another sampler (other scenes from the same seeds) is not resumed.
/// 2: objects apart by their shapes and clear of the robot (1: by footprint circles).
constexpr int kPerturbationVersion = 2;

/// A copy of `scene` with its target and obstacle objects moved. util::InputError if an object
/// does not land on the table in `attempts` draws, or no arrangement of them is admissible in
/// `attempts` draws of all.
motion::Scene perturbScene(const motion::Scene& scene, double delta, std::uint64_t seed,
                           int attempts = 10000);

}  // namespace nidplan::tuning
