#pragma once
// The grasp test g (thesis 4.3.1, figure 4.7): after a grasp trajectory the fingers close on
// the object, the hand and the object are copied into free space (a small world of their own,
// no table), held for 100 steps, then the hand follows a fixed jiggle rotation about the grasp
// centre. g is the number of steps the object stays at its initial pose relative to the hand,
// at most 1000: the longer, the more robust the grasp.

#include <Eigen/Geometry>
#include <limits>
#include <string>

#include "nidplan/sim/finger_closing.h"
#include "nidplan/sim/physics_world.h"

namespace nidplan::sim {

struct GraspTestSettings {
  bool close_fingers = true;  // false tests the hand as it is (e.g. an open hand)
  FingerClosingSettings closing;
  std::string hand_root = "palm";           // this link and those below it are the hand
  std::string pivot_link = "grasp_center";  // the jiggle turns about this link's origin
  int hold_steps = 100;                     // thesis: the hand rests for 100 steps
  int max_steps = 1000;                     // thesis: at most 1000 steps in all
  double jiggle_amplitude = 0.5;            // rad
  int jiggle_period = 100;                  // steps
  double position_threshold = 0.02;         // m the object may drift relative to the hand
  // rad it may turn relative to the hand; off (infinite) by default, as in the thesis, which
  // stops on distance only (a cylinder turning about its own axis is still held)
  double angle_threshold = std::numeric_limits<double>::infinity();
  // Free space physics: Bullet substeps per step, and soft fingertips (N/m, N s/m), so that
  // the squeeze of the closed fingers is a steady force; rigid kinematic fingers squirt a
  // small object out instead. One step per 10 ms suffices with parallel closing and
  // isotropic friction (PhysicsSettings::two_friction_directions), and keeps a test at about
  // 20 ms.
  int substeps = 1;
  double fingertip_stiffness = 3000.0;
  double fingertip_damping = 30.0;
  // The SDH's rubber fingertips (about 1.5 against the default object's 0.8; Bullet multiplies
  // the two): with a 2 mm squeeze, a 0.2 kg cylinder then holds in any orientation of the hand.
  double fingertip_friction = 1.5;
};

struct GraspTestResult {
  int g = 0;                    // steps survived (hold included); max_steps: held to the end
  bool held = false;            // g == max_steps
  FingerClosingResult closing;  // empty configuration if the fingers were not closed
  double drift = 0.0;  // m, the object's distance from its start pose relative to the hand, at
                       // the end
};

class GraspTest {
 public:
  /// util::InputError for bad settings (steps must satisfy 0 <= hold <= max <= 10^5).
  explicit GraspTest(GraspTestSettings settings = {});

  const GraspTestSettings& settings() const { return settings_; }

  /// Runs the test for `object` of `world` (closing the fingers there first, if set). The
  /// world is left with the hand closed; the test itself runs in a copy. util::InputError for
  /// an unknown object or links.
  GraspTestResult run(PhysicsWorld& world, const std::string& object) const;

  /// The jiggle's rotation `step` steps after the hold: a rotation about the world x axis by
  /// A sin(2 pi s / P) and about the world y axis by A sin(pi s / P).
  Eigen::Matrix3d jiggleRotation(int step) const;

 private:
  GraspTestSettings settings_;
};

}  // namespace nidplan::sim
