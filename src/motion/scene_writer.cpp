#include "nidplan/motion/scene_writer.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>

namespace nidplan::motion {

namespace {

// The shortest text that reads back as the same double.
std::string number(double v) {
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, v == 0.0 ? 0.0 : v).ptr;  // no "-0"
  return std::string(text, end);
}

std::string list(const double* v, std::size_t n) {
  std::string out = "[";
  for (std::size_t i = 0; i < n; ++i)
    out += (i ? ", " : "") + number(v[i]);
  return out + "]";
}

std::string poseFields(const Eigen::Isometry3d& pose) {
  const Eigen::Vector3d p = pose.translation(), r = rpyOf(pose.linear());
  return "position: " + list(p.data(), 3) + ", rpy: " + list(r.data(), 3);
}

// {a1: 0.1, ...}: every coordinate by its joint's name, within the joint's limits.
std::string configuration(const RobotModel& robot, const Eigen::VectorXd& q) {
  std::string out = "{";
  for (int i = 0; i < robot.dof(); ++i) {
    const Joint& j = robot.dofJoint(i);
    out += (i ? ", " : "") + j.name + ": " + number(std::clamp(q[i], j.lower, j.upper));
  }
  return out + "}";
}

const char* shapeName(CollisionShape::Kind kind) {
  switch (kind) {
    case CollisionShape::Kind::Box:
      return "box";
    case CollisionShape::Kind::Cylinder:
      return "cylinder";
    case CollisionShape::Kind::Sphere:
      return "sphere";
    default:
      return "?";
  }
}

std::size_t sizeCount(CollisionShape::Kind kind) {
  return kind == CollisionShape::Kind::Box ? 3 : kind == CollisionShape::Kind::Cylinder ? 2 : 1;
}

std::string objectFields(const Scene& scene, const SceneObject& o) {
  std::string out = "shape: " + std::string(shapeName(o.shape.kind)) +
                    ", size: " + list(o.shape.size.data(), sizeCount(o.shape.kind));
  if (o.role == ObjectRole::Held)
    return out + ", role: held, link: " + scene.robot->link(o.held_by).name + ", " +
           poseFields(o.held_offset);
  return out + ", " + poseFields(o.pose()) + ", role: " + roleName(o.role);
}

bool isTable(const SceneObject& o) {
  return o.role == ObjectRole::Support && o.name == "table" &&
         o.shape.kind == CollisionShape::Kind::Box;
}

}  // namespace

Eigen::Vector3d rpyOf(const Eigen::Matrix3d& r) {
  // pitch by atan2, which stays accurate near +-pi/2 where asin(-r(2, 0)) does not
  const double cos_pitch = std::hypot(r(0, 0), r(1, 0));
  const double pitch = std::atan2(-r(2, 0), cos_pitch);
  if (cos_pitch < 1e-9)  // gimbal lock: only roll - yaw (or roll + yaw) is known
    return {0.0, pitch, std::atan2(-r(0, 1), r(1, 1))};
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

std::string sceneYaml(const Scene& scene, const std::string& file) {
  namespace fs = std::filesystem;
  const fs::path robot_path = fs::absolute(scene.robot_file).lexically_normal();
  const std::string robot =
      file.empty() ? robot_path.string()
                   : robot_path.lexically_relative(fs::absolute(file).parent_path()).string();
  std::string out = "robot:\n  file: " + robot + "\n";
  if (scene.robot_base.matrix() != Eigen::Matrix4d::Identity())
    out += "  base: {" + poseFields(scene.robot_base) + "}\n";
  out += "  start: " + configuration(*scene.robot, scene.start) + "\n";
  if (scene.home.size() == scene.robot->dof())
    out += "  home: " + configuration(*scene.robot, scene.home) + "\n";
  const auto found = std::find_if(scene.objects.begin(), scene.objects.end(), isTable);
  const SceneObject* table = found == scene.objects.end() ? nullptr : &*found;
  if (table)
    out += "table: {size: " + list(table->shape.size.data(), 3) + ", " + poseFields(table->pose()) +
           "}\n";
  std::string objects;
  for (const SceneObject& o : scene.objects)
    if (&o != table)
      objects += "  - {name: " + o.name + ", " + objectFields(scene, o) + "}\n";
  if (!objects.empty())
    out += "objects:\n" + objects;
  if (scene.overlap_tolerance != kDefaultOverlapTolerance)
    out += "overlap_tolerance: " + number(scene.overlap_tolerance) + "\n";
  return out;
}

}  // namespace nidplan::motion
