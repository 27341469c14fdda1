#pragma once
// Via points for the sampling-based fallback. A primitive's window tasks (a grasp's pre-grasp
// positions, on for a stretch of the horizon and off at its end) shape the way to the goal, not
// the goal itself; a joint-space path straight to the goal ignores them, and a hand then sweeps
// sideways into the cylinder it should approach along its axis. The fallback therefore passes
// through a configuration that satisfies the tasks at the end of each window.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "nidplan/motion/aico.h"
#include "nidplan/motion/motion_problem.h"
#include "nidplan/motion/ompl_planner.h"

namespace nidplan::motion {

/// The steps 0 < t < T at which some task's window ends: its precision is on at t, off at t + 1
/// and off at T. Sorted, without repeats; empty for a problem whose tasks all hold to the end.
std::vector<int> viaTimes(const MotionProblem& problem);

/// The tasks as they stand at step t (their targets and precisions at t) as a problem of one
/// step from `from`, its step metric the problem's scaled by `metric_scale` (weak: it keeps the
/// solution near `from`). Solving it is inverse kinematics.
MotionProblem stepProblem(const MotionProblem& problem, int t, const Eigen::VectorXd& from,
                          double metric_scale = 1e-3);

/// Solves the tasks as they stand at step t (their targets and precisions at t) in one step
/// from `from`, with a weak step metric that keeps the solution near it: inverse kinematics.
/// Limited joints are clamped into their limits and continuous ones wrapped. Tries `restarts`
/// seeded perturbations of `from` if the first solution collides; false if none is free.
bool configurationAt(KinematicWorld& world, const MotionProblem& problem, int t,
                     const Eigen::VectorXd& from, const AicoOptions& options, std::uint64_t seed,
                     int restarts, Eigen::VectorXd* q);

/// Plans through `configurations` (start first, goal last) reaching configuration k at step
/// times[k] (times[0] = 0, increasing): one RRTConnect and shortcutting per stretch, each
/// resampled to its number of steps, together (times.back() + 1) states. The stretches share
/// options.checks and options.time_limit (each later stretch keeps budget / (2 stretches) of
/// each); the k-th stretch, counted from 0, uses the seed options.seed + k. Fails, with the
/// stretch named in the message, if any stretch does.
OmplResult planJointPathVia(KinematicWorld& world,
                            const std::vector<Eigen::VectorXd>& configurations,
                            const std::vector<int>& times, const OmplOptions& options);

/// planJointPathVia, and if a stretch fails (a via configuration RRTConnect cannot reach),
/// the direct path from the start to the goal in the time left; the message then says both.
OmplResult planJointPathThrough(KinematicWorld& world,
                                const std::vector<Eigen::VectorXd>& configurations,
                                const std::vector<int>& times, const OmplOptions& options);

}  // namespace nidplan::motion
