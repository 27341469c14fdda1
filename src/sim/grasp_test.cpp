#include "nidplan/sim/grasp_test.h"

#include <algorithm>
#include <cmath>

#include "nidplan/util/error.h"

namespace nidplan::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// The hand: `root` and every link below it (links are stored parents first).
std::vector<int> handLinks(const motion::RobotModel& robot, int root) {
  std::vector<bool> in(robot.linkCount(), false);
  in[root] = true;
  std::vector<int> out{root};
  for (int l = 0; l < robot.linkCount(); ++l) {
    const int parent = robot.link(l).parent_link;
    if (l != root && parent >= 0 && in[parent]) {
      in[l] = true;
      out.push_back(l);
    }
  }
  return out;
}

double rotationAngle(const Eigen::Matrix3d& r) {
  return std::acos(std::clamp((r.trace() - 1.0) / 2.0, -1.0, 1.0));
}

}  // namespace

GraspTest::GraspTest(GraspTestSettings settings) : settings_(std::move(settings)) {
  const GraspTestSettings& s = settings_;
  if (s.hold_steps < 0 || s.max_steps < s.hold_steps || s.max_steps > 100000)
    throw util::InputError("grasp test steps must satisfy 0 <= hold <= max <= 10^5");
  if (!std::isfinite(s.jiggle_amplitude) || s.jiggle_period < 1 ||
      !std::isfinite(s.position_threshold) || s.position_threshold <= 0.0 ||
      std::isnan(s.angle_threshold) || s.angle_threshold <= 0.0 || s.substeps < 1 ||
      s.substeps > 100 || !std::isfinite(s.fingertip_stiffness) || s.fingertip_stiffness < 0.0 ||
      !std::isfinite(s.fingertip_damping) || s.fingertip_damping < 0.0 ||
      !std::isfinite(s.fingertip_friction) || s.fingertip_friction < 0.0)
    throw util::InputError("bad grasp test settings");
}

Eigen::Matrix3d GraspTest::jiggleRotation(int step) const {
  const double a = settings_.jiggle_amplitude;
  const double p = settings_.jiggle_period;
  return (Eigen::AngleAxisd(a * std::sin(2.0 * kPi * step / p), Eigen::Vector3d::UnitX()) *
          Eigen::AngleAxisd(a * std::sin(kPi * step / p), Eigen::Vector3d::UnitY()))
      .toRotationMatrix();
}

GraspTestResult GraspTest::run(PhysicsWorld& world, const std::string& object) const {
  const GraspTestSettings& s = settings_;
  const int target = world.objectIndex(object);
  const motion::RobotModel& robot = world.robot();
  const int root = robot.linkIndex(s.hand_root);
  const int pivot = robot.linkIndex(s.pivot_link);

  GraspTestResult result;
  if (s.close_fingers)
    result.closing = closeFingers(world, object, s.closing);

  // Free space: the hand and a copy of the object where they are now, nothing else.
  motion::SceneObject copy = world.object(target);
  copy.role = motion::ObjectRole::Obstacle;
  copy.shape.origin = world.objectPose(target);
  PhysicsSettings physics = world.settings();
  physics.substeps = s.substeps;
  physics.robot_contact_stiffness = s.fingertip_stiffness;
  physics.robot_contact_damping = s.fingertip_damping;
  physics.robot_friction = s.fingertip_friction;
  physics.two_friction_directions = true;  // else the held object creeps sideways
  PhysicsWorld free_space(world.robotPointer(), world.base(), {copy}, physics,
                          handLinks(robot, root));
  free_space.resetConfiguration(world.configuration());

  const Eigen::Isometry3d base = world.base();
  const Eigen::Vector3d centre = free_space.linkPose(pivot).translation();
  auto relative = [&] { return free_space.linkPose(pivot).inverse() * free_space.objectPose(0); };
  const Eigen::Isometry3d start_relative = relative();

  result.g = s.max_steps;
  for (int k = 1; k <= s.max_steps; ++k) {
    if (k > s.hold_steps) {
      // the rotation about the grasp centre, applied to the whole hand
      Eigen::Isometry3d jiggle = Eigen::Isometry3d::Identity();
      jiggle.linear() = jiggleRotation(k - s.hold_steps);
      jiggle.translation() = centre - jiggle.linear() * centre;
      free_space.setBase(jiggle * base);
    }
    free_space.step();
    const Eigen::Isometry3d now = relative();
    result.drift = (now.translation() - start_relative.translation()).norm();
    const double turn = rotationAngle(start_relative.linear().transpose() * now.linear());
    if (result.drift > s.position_threshold || turn > s.angle_threshold) {
      result.g = k - 1;
      break;
    }
  }
  result.held = result.g == s.max_steps;
  return result;
}

}  // namespace nidplan::sim
