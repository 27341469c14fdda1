#pragma once
// Whether a scene admits a grasp at all, whatever the precisions: grasp poses sampled around
// the target cylinder as the grasp primitive defines a grasp (its grasp point on the cylinder's
// axis, its tasks at T: the hand's axis along the cylinder, the palm level, the fingers open),
// with an approach direction around the axis and a height along it fixed by two more
// constraints. Each pose is solved by the primitive's inverse kinematics (its tasks at a step,
// via_points.h), checked for collisions on the exact shapes (FCL), reached by the OMPL
// fallback's path through the primitive's pre-grasp poses, and executed in Bullet with the
// grasp test (sim::judgePlan, the trial of `motion --execute` and of the tuner). The counts of
// the poses that pass each stage say which stage kills them when no precision solves a scene.

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "nidplan/motion/motion_primitive.h"
#include "nidplan/motion/scene.h"
#include "nidplan/relational/domain.h"
#include "nidplan/sim/primitive_trial.h"

namespace nidplan::sim {

struct GraspPoseSettings {
  int azimuths = 24;           // approach directions, evenly around the cylinder's axis
  double first_azimuth = 0.0;  // rad; 0: along the world x axis's part across the cylinder
  int heights = 5;             // grasp points along the axis, evenly in [-height, height]
  double height = 0.04;        // m from the centre: d stays below the grasp's max_distance
  // The hand's approach axis in the frame of the measured link (grasp_center): from the hand
  // into the cylinder, the axis along which the primitive's pre-grasp poses lie.
  Eigen::Vector3d approach_axis = Eigen::Vector3d::UnitZ();
  double approach_precision = 1e3;  // of the task that turns that axis to the sampled direction
  int ik_restarts = 10;  // seeded perturbations of the start of a solve, as the fallback's
  int ik_rounds = 10;    // one-step solves, each from the last one's solution
  double position_tolerance = 0.01;  // m: a position task counts as reached this near its target
  double angle_tolerance = 0.1;      // rad: an alignment task, this near its target angle
  std::uint64_t seed = 1;
  std::size_t threads = 1;  // 0: all cores; the result does not depend on it
};

/// How far a sampled pose got, each stage implying the ones before it.
enum class GraspStage {
  Sampled,   // the pose was sampled
  Solved,    // the arm reaches it: IK without the collision cost meets every position and
             // alignment task at T
  Free,      // a solution, with the collision cost or without, that is collision-free (FCL)
  Path,      // RRTConnect found a path there (through the pre-grasp poses if they are free)
  Measures,  // the trajectory passes eq. 4.20 and is free between its states
  Held,      // executed in Bullet, the grasp held the whole jiggle test
  Success,   // the whole trial succeeded: outcome observed, nothing moved or knocked over
};
constexpr int kGraspStages = 7;
/// "sampled", "IK solved", "collision-free", "path found", "eq. 4.20", "grasp held", "success".
const char* toString(GraspStage stage);

struct GraspPoseResult {
  double azimuth = 0.0;  // rad, of the approach direction about the cylinder's axis
  double height = 0.0;   // m along the axis from its centre
  GraspStage stage = GraspStage::Sampled;  // the last stage passed
  bool pregrasp_free = false;              // every pre-grasp pose solved without collision
  Eigen::VectorXd configuration;           // the inverse kinematics' solution, if solved
  std::string why;  // why it went no further: the colliding bodies, OMPL's message, the trial's
  int g = 0;        // the grasp test's steps, if executed
};

struct GraspFeasibility {
  std::string target;                  // the cylinder
  std::vector<GraspPoseResult> poses;  // azimuth-major
  /// How many poses passed each stage (index: GraspStage).
  std::vector<int> counts() const;
  /// The stage where most poses stopped and its most frequent reason (figures left out): "12 of
  /// 24 poses get no further than IK solved (12: collides: finger3_proximal - cyl2)".
  std::string mainStop() const;
};

/// The grasp of `primitive` (its outcome must put an object in the hand, a cylinder) in
/// `scene`, its arguments bound by `bindings`, searched over azimuths x heights poses; pose k is
/// seeded from (settings.seed, k). `trial` gives the motion settings (AICO's for the inverse
/// kinematics, OMPL's budget) and the physics. util::InputError if the primitive grasps no
/// cylinder of the scene, or as judgePlan.
GraspFeasibility searchGraspPoses(const motion::MotionPrimitive& primitive,
                                  const motion::Scene& scene,
                                  const std::map<std::string, std::string>& bindings,
                                  const relational::Domain& domain, const TrialSettings& trial,
                                  const GraspPoseSettings& settings);

}  // namespace nidplan::sim
