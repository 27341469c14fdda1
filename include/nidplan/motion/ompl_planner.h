#pragma once
// The sampling-based fallback: OMPL's RRTConnect in joint space within the joint limits, with
// an FCL validity checker, then shortcutting and resampling to T + 1 states. Seeded (OMPL's
// sampler and the shortcuts use the given seed); RRTConnect stops at a budget of collision
// checks, so that whether and where it finds a path is a function of the seed and the inputs,
// not of the machine's speed or load, with a time limit behind it as a safety net.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "nidplan/motion/kinematic_world.h"
#include "nidplan/util/parameters.h"

namespace nidplan::motion {

struct OmplOptions {
  // collision checks RRTConnect may make (the validity of its states and motions); the budget
  // that decides, shared among the stretches of a path through via points
  int checks = 200000;
  double time_limit = 20.0;  // seconds for RRTConnect: a safety net behind `checks`
  std::uint64_t seed = 1;
  int shortcut_attempts = 200;     // random shortcuts tried on the found path
  double range = 0.0;              // RRTConnect's step in joint space; 0: OMPL's default
  double thinnest_obstacle = 0.0;  // metres; 0: the thinnest body of the world
  bool via_points = true;  // the motion planners: through the task windows' ends (via_points.h)

  /// The settings by name with their ranges (not seed and thinnest_obstacle, which the caller
  /// sets), bound to this instance, which must outlive the set: --ompl NAME=VALUE.
  util::ParameterSet parameters() &;
  /// The same, read-only.
  util::ParameterSet parameters() const&;
  util::ParameterSet parameters() && = delete;
  util::ParameterSet parameters() const&& = delete;
};

struct OmplResult {
  bool solved = false;         // an exact, collision-free path was found
  Eigen::MatrixXd trajectory;  // (T + 1) x n, start to goal; empty if not solved
  int waypoints = 0;           // of the simplified path, before resampling
  double seconds = 0.0;
  int checks = 0;              // collision checks RRTConnect made
  std::string message;         // why it failed
  std::vector<int> via_times;  // steps where the path passes a via configuration (via_points.h)
};

/// The largest joint-space (L2) step for which no point of the robot moves more than `clearance`
/// metres: |dx| <= sum_k r_k |dq_k| <= |r|_2 |dq|_2, with r_k the reach of the links beyond joint k
/// (1 for prismatic joints).
double jointStepForClearance(const RobotModel& robot, double clearance);

/// The smallest dimension of any body in the world (object or link).
double thinnestBody(const CollisionWorld& world);

/// Whether the straight joint-space segment a -> b is collision-free, checked at steps no longer
/// than jointStepForClearance(robot, half the thinnest body).
bool segmentIsFree(KinematicWorld& world, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                   double max_step);

/// Whether every segment between consecutive rows of a trajectory is free, checked at steps of
/// at most `max_step`. AICO's costs see only the states: its plans can cross a thin obstacle
/// between two of them, which this finds.
bool trajectoryIsFree(KinematicWorld& world, const Eigen::MatrixXd& trajectory, double max_step);

/// The planner's joint bounds are the limits, and half a turn each way ([-pi, pi]) for
/// continuous joints. The first joint of `q` outside them, as "a3 = 2.2 outside [-2.0944,
/// 2.0944]"; "" if none.
std::string outsideBounds(const RobotModel& robot, const Eigen::VectorXd& q);
/// `q` taken into those bounds: limited joints clamped (AICO keeps off the limits with a soft
/// cost, so its end may lie a little beyond one), continuous joints wrapped (the same pose).
Eigen::VectorXd clampToBounds(const RobotModel& robot, Eigen::VectorXd q);

/// Plans from `start` to `goal` and resamples the path to `horizon` + 1 states, equally spaced
/// in joint space. Leaves the world at an arbitrary configuration.
OmplResult planJointPath(KinematicWorld& world, const Eigen::VectorXd& start,
                         const Eigen::VectorXd& goal, int horizon, const OmplOptions& options);

}  // namespace nidplan::motion
