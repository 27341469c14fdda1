#pragma once
// A robot's fingers read off its URDF, for a hand other than the lwr_sdh's (docs/robots.md):
// every moving joint right below the hand link (or below a link fixed to it) starts a finger,
// which holds the moving joints and the shaped links of the subtree below it. Each joint closes
// in the direction that brings the finger's links nearer the grasp centre (at the middle of the
// joint's range), at rate 1.

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "nidplan/motion/robot_model.h"
#include "nidplan/sim/finger_closing.h"

namespace nidplan::sim {

/// The lwr_sdh's fingers (sdhFingers()) if the robot has their joints, else those read off its
/// tree as above. util::InputError if `hand_link` or `pivot_link` is not a link of the robot, or
/// no moving joint hangs below the hand.
std::vector<FingerSpec> robotFingers(const motion::RobotModel& robot,
                                     const std::string& hand_link = "palm",
                                     const std::string& pivot_link = "grasp_center");

/// The posture that opens the fingers from q to let go of an object: each finger joint moved
/// against its closing rate, by `slide` m (prismatic) or `turn` rad (revolute), within limits.
std::map<std::string, double> openedFingers(const motion::RobotModel& robot,
                                            const Eigen::VectorXd& q, double slide = 0.01,
                                            double turn = 0.5);

}  // namespace nidplan::sim
