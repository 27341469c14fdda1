#pragma once
// The trajectory measures beta of the thesis, section 4.3.1 (Psi_{q -> beta}): final distance
// d (eq 4.13), collision c (eqs 4.14-4.16), joint limits m (eqs 4.17-4.19), length l,
// iterations i, and success s (eq 4.20). The grasp test g belongs to the physics module.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "nidplan/motion/kinematic_world.h"

namespace nidplan::motion {

struct MeasureSettings {
  int distance_link = -1;  // the grasp centre's link; d is measured from its origin
  Eigen::Vector3d distance_point = Eigen::Vector3d::Zero();  // in that link's frame
  Eigen::Vector3d target = Eigen::Vector3d::Zero();          // the object centre (world)
  double collision_margin = 0.02;  // c_{i,t} = max(0, 1 - d_{i,t} / margin): >= 1 in contact
  double limit_margin = 0.02;      // a fraction of each joint's range
  // Success thresholds theta (eq 4.20).
  double max_distance = 0.05;
  double max_collision = 1.0;
  double max_limits = 1.0;
  int max_iterations = 100;
};

struct TrajectoryMeasures {
  double d = 0.0;              // |grasp centre - object centre| at t = T
  double c = 0.0;              // max over checked pairs and t of c_{i,t}
  double m = 0.0;              // max over joints and t of m_{i,t}
  double l = 0.0;              // sum_t |q_t - q_{t-1}|_2
  int i = 0;                   // planner iterations
  bool s = false;              // c < theta_c and m < theta_m and d < theta_d and i < theta_i
  std::string worst_pair;      // "link - object" where c was reached, for reports
  MeasureSettings thresholds;  // the settings s was decided with

  /// Each threshold of eq. 4.20 that is broken, with its value and its limit, in the order
  /// d, c, m, i: {"c = 2.257 >= max_collision 1", ...}; empty when s holds.
  std::vector<std::string> brokenThresholds() const;
  /// The same joined by ", ": the reason a report gives.
  std::string brokenText() const;
  /// The names of the broken limits alone, "max_collision, max_iterations".
  std::string brokenLimits() const;
};

/// m_{i,t} for one joint: max(0, (lo + mr - q) / mr, (q - hi + mr) / mr), mr = margin (hi - lo):
/// 0 away from the limits, 1 at a limit. Continuous joints give 0.
double limitMeasure(const Joint& joint, double q, double margin);

/// d (eq 4.13) at the world's current configuration; 0 without a distance link.
double finalDistance(const KinematicWorld& world, const MeasureSettings& settings);

/// Evaluates a (T + 1) x n trajectory; sets the world along it. The pairs checked are those of
/// the world's CollisionWorld (contacts allowed there, e.g. hand and grasped object, are not).
TrajectoryMeasures measureTrajectory(KinematicWorld& world, const Eigen::MatrixXd& trajectory,
                                     int iterations, const MeasureSettings& settings);

}  // namespace nidplan::motion
