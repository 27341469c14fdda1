#pragma once
// A first trajectory for AICO (AicoOptions::warm_start) instead of q_0 held still: the tasks
// solved by inverse kinematics at the end of each task window (via_points.h) and at T, each from
// the configuration before, joined by straight lines in joint space. Where the tasks want the
// arm is then known from the start, and the optimiser spends its iterations on the way, not on
// travelling there a clipped step at a time.

#include <Eigen/Core>

#include "nidplan/motion/aico.h"

namespace nidplan::motion {

struct WarmStart {
  Eigen::MatrixXd trajectory;  // (T + 1) x n, row 0 = q_0; empty where it enters a body
  int evaluations = 0;         // task evaluations of the inverse kinematics solves
};

/// How deep a state of the straight lines may enter a body (m, in the proximity geometry of
/// the solve) for the warm start to be used: touching, not passing through.
constexpr double kWarmStartDepth = 1e-3;

/// The warm start of `problem`, its inverse kinematics solved with `options` (their geometry
/// and solver); empty if a state of it enters a body deeper than kWarmStartDepth, where the
/// collision cost's gradient would flip from step to step and the caller starts cold.
WarmStart warmStart(KinematicWorld& world, const MotionProblem& problem,
                    const AicoOptions& options);

}  // namespace nidplan::motion
