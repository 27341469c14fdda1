#pragma once
// Closing the hand on an object (thesis 4.3.1: "close the fingers until they touch the
// object"): each finger turns its joints (at their closing rates) in increments, large while it
// is far from the object and small near it, until one of its links touches the object and
// presses a little into it, so that friction has a normal force to work with. Kinematic: the
// object does not move while the fingers close.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "nidplan/sim/physics_world.h"

namespace nidplan::sim {

struct FingerSpec {
  std::vector<std::string> joints;  // turned together while closing
  std::vector<std::string> links;   // whose touch stops the finger
  // Per joint, the angle it turns per unit of closing (empty: 1 each). The SDH closes with
  // its distal link parallel to the palm axis (proximal +1, distal -1): its finger surfaces
  // then press square onto a cylinder; curling both joints inward tilts the surfaces into a
  // wedge that squeezes the object out of the hand.
  std::vector<double> rates;
};

/// The lwr_sdh hand's three fingers, closing in parallel (see FingerSpec::rates): a positive
/// angle closes the proximal joint, the distal one turns back by as much.
std::vector<FingerSpec> sdhFingers();

struct FingerClosingSettings {
  // empty: the robot's own (robotFingers in robot_hand.h: the lwr_sdh's for that robot)
  std::vector<FingerSpec> fingers;
  double angle_step = 0.005;  // rad per increment (a sliding finger: angle_step * finger_reach m)
  int max_increments = 600;   // bounds the closing, whatever the joint limits
  double squeeze_depth = 0.002;  // m: a finger closes on until it presses this deep
  double touch_distance = 0.0;   // m: closer than this is touching
  // m: the farthest a finger's surface lies from its first joint (the SDH's 0.155 m finger
  // and its 0.013 m radius), so that a turn by gap / finger_reach never overshoots the object
  double finger_reach = 0.17;
};

struct FingerClosingResult {
  Eigen::VectorXd configuration;  // the closed hand (the world is left there)
  std::vector<bool> touching;     // per finger
  int touching_fingers = 0;
};

/// util::InputError for an unknown object, joint or link, or bad settings.
FingerClosingResult closeFingers(PhysicsWorld& world, const std::string& object,
                                 const FingerClosingSettings& settings = {});

}  // namespace nidplan::sim
