#pragma once
// A motion primitive P = {alpha, Phi} (thesis section 4.1, eq 4.5), read from YAML: the action
// symbol it implements and the outcome it should produce, its tasks with targets bound to scene
// objects through the action's arguments, each task's precision schedule, which precisions are
// tunable (with bounds), the horizon T and the step metric W, and the success thresholds.
//
//   action: grasp                  # the symbol of the domain's action
//   arguments: [X]                 # bound to scene object names when instantiated
//   held: X                        # optional: the argument in the hand at the start (role held)
//   outcome: "inhand(X)"           # the literal the action should make true
//   domain: ../domains/robot_table # the domain whose rule it is (for physics trials)
//   scenarios: "scenarios/grasp_*.yaml"   # where its success rate is measured
//   horizon: 100
//   step_metric: {diagonal: [0.1, ...], scale: 10}   # or {default: 0.1, joints: {a1: 0.1}}
//   allow_contact: {object: X, links: [finger1_distal, ...]}
//   tasks:
//     - name: reach
//       map: {type: position, link: grasp_center, point: [0, 0, 0]}
//       target: {object: X, offset: [0, 0, 0]}       # y*: the object's centre (+ offset)
//       interpolate: true                             # y*_t from phi(q_0) to y*
//       precision: {mid: 1e-2, end: 1e3}              # or {constant: v}, {final: v, fraction: f},
//                                                     # {window: v, from: f0, to: f1}
//       tunable: {mid: [1e-4, 1e1], end: [1e1, 1e5]}
//     - {name: align, map: {type: alignment, link: palm, axis: [0, 1, 0], world_axis: {object: X}},
//        target: 1, precision: {final: 1e1, fraction: 0.2}}
//     - {name: open, map: {type: posture, joints: [finger1_proximal_joint]}, target: [0.3], ...}
//     - {name: home, map: {type: posture}, target: start | [q...], ...}
//     - {name: collision, map: {type: proximity, margin: 0.03}, precision: {constant: 1e-1}}
//     - {name: limits, map: {type: limits, margin: 0.1}, precision: {constant: 1e1}}
//   measures: {link: grasp_center, object: X, offset: [0, 0, 0], collision_margin: 0.01,
//              limit_margin: 0.01, max_distance: 0.05, max_collision: 1, max_limits: 1,
//              max_iterations: 100,     # point: [x, y, z] (in the link's frame; default 0)
//             }                         # or target: [x, y, z] (a world point), or
//                                       # configuration: [q...] (homing) instead of object

#include <map>
#include <string>
#include <vector>

#include "nidplan/motion/kinematic_world.h"
#include "nidplan/motion/motion_problem.h"
#include "nidplan/motion/scene.h"
#include "nidplan/motion/trajectory_measures.h"
#include "nidplan/util/error.h"
#include "nidplan/util/parameters.h"

namespace nidplan::motion {

/// A precision schedule: mid and end, constant, a final window, or a window in between.
struct PrecisionSchedule {
  enum class Kind { MidEnd, Constant, Final, Window };
  Kind kind = Kind::Constant;
  double mid = 0.0;       // MidEnd: t < T; Constant: all t; Final, Window: in the window
  double end = 0.0;       // MidEnd: t = T
  double fraction = 0.2;  // Final: the last fraction of the steps
  // Window: from T * from to T * to (fractions of the horizon): a via point, e.g. a pre-grasp
  // pose the hand passes before it moves straight onto the object.
  double from = 0.0, to = 1.0;

  Eigen::VectorXd values(int horizon) const;
};

/// A reference to a point or axis: a scene object given by an argument name (or an object
/// name), or numbers.
struct TaskSpec {
  std::string name;
  std::string type;  // position, alignment, posture, proximity, limits
  std::string link;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  // position: in the link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // alignment: in the link frame
  std::string world_axis_object;                    // alignment: that object's axis, or
  Eigen::Vector3d world_axis = Eigen::Vector3d::UnitZ();
  std::vector<std::string> joints;  // posture: empty means all
  double margin = 0.0;              // proximity (m), limits (fraction)
  std::string target_object;        // position: the object's centre + offset
  Eigen::Vector3d target_offset = Eigen::Vector3d::Zero();
  std::vector<double> target_values;  // otherwise: the numbers
  bool target_is_start = false;       // posture: the start configuration
  bool interpolate = false;           // y*_t from phi(q_0) to y*
  PrecisionSchedule precision;
  // Tunable fields of the schedule ("mid", "end", "constant", "final") and their bounds.
  std::map<std::string, std::pair<double, double>> tunable;
  int line = 0;
};

/// What a primitive becomes in one scenario: the problem, and how to judge its trajectory.
struct PrimitiveInstance {
  MotionProblem problem;
  MeasureSettings measures;
  std::vector<std::pair<std::string, std::string>> allowed_contacts;  // (link, object)
};

class MotionPrimitive {
 public:
  /// util::IoError if unreadable; util::InputError (FILE:LINE:COL) for a bad entry.
  static MotionPrimitive fromFile(const std::string& path);

  const std::string& file() const { return file_; }
  const std::string& action() const { return action_; }
  const std::vector<std::string>& arguments() const { return arguments_; }
  const std::string& outcome() const { return outcome_; }
  /// Where in the file `action:`, `outcome:` and `domain:` stand (line 0 if absent), for
  /// errors that only a later step finds.
  util::SourceLocation actionWhere() const { return {file_, action_line_, 0}; }
  util::SourceLocation outcomeWhere() const { return {file_, outcome_line_, 0}; }
  util::SourceLocation domainWhere() const { return {file_, domain_line_, 0}; }
  /// The folder of the symbolic domain whose rule the action is (`domain:`), empty if none.
  const std::string& domainFolder() const { return domain_; }
  /// The scenario files its success rate is measured on (`scenarios:`, a glob pattern),
  /// sorted. util::InputError if the file names none or the pattern matches no file.
  std::vector<std::string> scenarioFiles() const;
  int horizon() const { return horizon_; }
  const std::vector<TaskSpec>& tasks() const { return tasks_; }

  /// The tunable precisions alpha, named "TASK.FIELD" (e.g. "reach.end"), with their bounds,
  /// bound to this primitive (which must outlive the set); a value outside them is an
  /// util::InputError at the task's line.
  util::ParameterSet tunables() &;
  /// The same, read-only.
  util::ParameterSet tunables() const&;
  util::ParameterSet tunables() && = delete;
  util::ParameterSet tunables() const&& = delete;
  /// Sets one tunable precision; util::InputError if unknown or outside its bounds.
  void setPrecision(const std::string& name, double value) { tunables().set(name, value); }

  /// Binds the arguments to scene objects (argument name -> object name) and builds the
  /// problem for that scene. util::InputError for an unbound argument, an unknown object, link
  /// or joint. Task targets are computed from the scene's start configuration.
  PrimitiveInstance instantiate(const Scene& scene,
                                const std::map<std::string, std::string>& bindings) const;
  /// The argument held in the hand at the start (`held:`), empty if none.
  const std::string& heldArgument() const { return held_; }
  /// Binds the held argument to the scene's held object and the others in order to the
  /// scene's objects with role target; an argument without one stays unbound.
  std::map<std::string, std::string> defaultBindings(const Scene& scene) const;
  /// util::InputError, at `arguments:`, for an argument `bindings` leaves without an object
  /// (the scenario has too few targets, or nothing in the hand for the held one).
  void checkBound(const Scene& scene, const std::map<std::string, std::string>& bindings) const;

 private:
  friend class PrimitiveFile;  // reads the file's sections into one (motion_primitive.cpp)
  static MotionPrimitive read(const std::string& path);  // fromFile without the YAML guard
  // The steps of instantiate(), each an util::InputError at the entry's line when the robot or
  // the scene lacks what it names.
  [[noreturn]] void failAt(int line, const std::string& message) const;
  const SceneObject& boundObject(const Scene& scene,
                                 const std::map<std::string, std::string>& bindings,
                                 const std::string& ref, int line) const;
  int linkOf(const RobotModel& robot, const std::string& name, int line) const;
  Eigen::MatrixXd stepMetric(const RobotModel& robot) const;
  Task task(const TaskSpec& spec, const Scene& scene,
            const std::map<std::string, std::string>& bindings, KinematicWorld& world) const;
  MeasureSettings measureSettings(const Scene& scene,
                                  const std::map<std::string, std::string>& bindings,
                                  KinematicWorld& world) const;
  std::string file_;
  std::string action_;
  std::vector<std::string> arguments_;
  std::string outcome_;
  std::string held_;
  std::string domain_, scenarios_;
  int horizon_ = 100;
  std::vector<double> step_diagonal_;
  std::map<std::string, double> step_joints_;
  double step_default_ = 1.0;
  double step_scale_ = 1.0;
  std::vector<std::pair<std::string, std::string>> allow_contact_;  // (link, object or arg)
  std::vector<TaskSpec> tasks_;
  MeasureSettings measures_;
  std::string measure_link_;
  std::string measure_object_;
  Eigen::Vector3d measure_offset_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d measure_point_ = Eigen::Vector3d::Zero();  // d from this point of the link
  std::vector<double> measure_configuration_;  // d to the link point at this configuration
  // lines of the entries that instantiate() checks against a robot or a scene
  int action_line_ = 0, outcome_line_ = 0, domain_line_ = 0, step_metric_line_ = 0;
  int allow_contact_line_ = 0, measure_link_line_ = 0, measure_object_line_ = 0;
  int measure_configuration_line_ = 0, arguments_line_ = 0;
  std::map<std::string, int> step_joint_lines_;
};

/// Applies allowed contacts to a world: removes those link-object pairs.
void applyAllowedContacts(KinematicWorld& world, const PrimitiveInstance& instance);

}  // namespace nidplan::motion
