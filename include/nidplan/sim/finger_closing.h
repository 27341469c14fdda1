#pragma once
// Closing the hand on an object (thesis 4.3.1: "close the fingers until they touch the
// object"): each finger turns its joints in small increments until one of its links touches
// the object and presses a little into it, so that friction has a normal force to work with.
// Kinematic: the object does not move while the fingers close.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "nidplan/sim/physics_world.h"

namespace nidplan::sim {

struct FingerSpec {
  std::vector<std::string> joints;  // turned together while closing
  std::vector<std::string> links;   // whose touch stops the finger
};

/// The lwr_sdh hand's three fingers: a positive angle closes each joint.
std::vector<FingerSpec> sdhFingers();

struct FingerClosingSettings {
  std::vector<FingerSpec> fingers = sdhFingers();
  double angle_step = 0.005;     // rad per increment
  int max_increments = 600;      // bounds the closing, whatever the joint limits
  double squeeze_depth = 0.001;  // m: a finger closes on until it presses this deep
  double touch_distance = 0.0;   // m: closer than this is touching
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
