#pragma once
// A scenario: the robot (its URDF file, base pose and start configuration) and the objects on
// and around the table, read from YAML. Object names are the ones the symbolic domain uses.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "nidplan/motion/robot_model.h"

namespace nidplan::motion {

/// Held: in the robot's hand at the start (a place action's object); the motion layer leaves it
/// out (the hand's links stand for it), the physics world attaches it to the hand.
enum class ObjectRole { Target, Obstacle, Support, Held };

const char* roleName(ObjectRole role);

/// An object of the scene; `shape.origin` is its pose in the world (for a held object, at the
/// start configuration). Cylinders stand along their local z axis.
struct SceneObject {
  std::string name;
  ObjectRole role = ObjectRole::Obstacle;
  CollisionShape shape;
  int held_by = -1;                                               // the link holding a held object
  Eigen::Isometry3d held_offset = Eigen::Isometry3d::Identity();  // its pose in that link

  const Eigen::Isometry3d& pose() const { return shape.origin; }
  /// The unit axis of a cylinder (its local z) in the world.
  Eigen::Vector3d axis() const { return shape.origin.linear().col(2); }
};

/// The YAML format (paths are relative to the scenario file):
///   robot:
///     file: ../robots/lwr_sdh.urdf
///     base: {position: [0, 0, 0], rpy: [0, 0, 0]}      # optional
///     start: {a1: 0.1, a2: -0.3}                        # by joint name; others are 0
///     home: {a2: 0.3, a4: 1.6}          # optional: the posture home(R) stands for, as start
///   table: {size: [0.8, 1.0, 0.05], position: [0.7, 0, 0.675]}   # optional; role support
///   objects:
///     - {name: cyl1, shape: cylinder, size: [0.03, 0.15], position: [...], rpy: [...],
///        role: target}                     # box size: [x, y, z]; sphere size: [r]
///     - {name: cyl0, shape: cylinder, size: [0.03, 0.15], role: held, link: grasp_center,
///        position: [0, 0, 0]}              # held: pose in the link's frame at the start
///   overlap_tolerance: 0.005   # optional, m (2 mm, at most 10 mm): the checks below
/// How deep objects may sink into each other or into the robot at its start, or float above
/// what they rest on, before a scenario is refused (m); and the most a scenario may allow.
inline constexpr double kDefaultOverlapTolerance = 0.002, kMaxOverlapTolerance = 0.01;
/// What a scene recorded from the physics allows (`run --scenes`): resting contacts there sink
/// a few millimetres.
inline constexpr double kRecordedOverlapTolerance = 0.005;

struct Scene {
  std::string file;
  std::string robot_file;
  std::shared_ptr<const RobotModel> robot;
  Eigen::Isometry3d robot_base = Eigen::Isometry3d::Identity();
  Eigen::VectorXd start;
  Eigen::VectorXd home;  // empty when the scenario names none
  std::vector<SceneObject> objects;
  double overlap_tolerance = kDefaultOverlapTolerance;  // `overlap_tolerance:`, m

  /// Reads a scenario and its robot. util::IoError if a file cannot be read; util::InputError
  /// with FILE:LINE:COL for a bad entry (unknown shape or role, wrong sizes, unknown joint,
  /// start outside the joint limits, duplicate names) and for a scene that cannot be: objects
  /// overlapping each other or the robot at its start, or (with a support) a free object not
  /// resting on what is beneath it, each by more than overlap_tolerance.
  static Scene fromFile(const std::string& path);
  /// The same for the text of a scenario that is, or is to be, the file `path` (its paths are
  /// relative to that file's folder, its errors name it).
  static Scene fromText(const std::string& text, const std::string& path);

  bool hasObject(const std::string& name) const;
  /// util::InputError if there is no such object.
  const SceneObject& object(const std::string& name) const;
};

}  // namespace nidplan::motion
