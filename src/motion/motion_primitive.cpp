#include "nidplan/motion/motion_primitive.h"

#include <glob.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "nidplan/motion/alignment_task.h"
#include "nidplan/motion/joint_limit_task.h"
#include "nidplan/motion/position_task.h"
#include "nidplan/motion/posture_task.h"
#include "nidplan/motion/proximity_task.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "yaml_reader.h"

namespace nidplan::motion {

Eigen::VectorXd PrecisionSchedule::values(int horizon) const {
  switch (kind) {
    case Kind::MidEnd:
      return schedule::midEnd(horizon, mid, end);
    case Kind::Constant:
      return schedule::constant(horizon, mid);
    case Kind::Final:
      return schedule::finalWindow(horizon, mid, fraction);
    case Kind::Window: {
      Eigen::VectorXd p = Eigen::VectorXd::Zero(horizon + 1);
      const int a = std::max(1, static_cast<int>(std::lround(horizon * from)));
      const int b = std::min(horizon, static_cast<int>(std::lround(horizon * to)));
      for (int t = a; t <= b; ++t)
        p[t] = mid;
      return p;
    }
  }
  return {};
}

namespace {

const char* kTaskTypes[] = {"position", "alignment", "posture", "proximity", "limits"};

struct PrimitiveReader : YamlReader {
  PrecisionSchedule precision(const YAML::Node& n) const {
    if (!n || !n.IsMap())
      fail(n,
           "precision: expected {mid, end}, {constant}, {final, fraction} or {window, from, to}");
    // a misspelt key is named as such, not as a schedule with a field missing
    onlyKeys(n, {"mid", "end", "constant", "final", "fraction", "window", "from", "to"},
             "precision");
    PrecisionSchedule p;
    if (n["mid"] || n["end"]) {
      if (!n["mid"] || !n["end"])
        fail(n, "precision needs both mid and end");
      p.kind = PrecisionSchedule::Kind::MidEnd;
      onlyKeys(n, {"mid", "end"}, "precision {mid, end}");
      p.mid = number(n["mid"], "mid");
      p.end = number(n["end"], "end");
    } else if (n["constant"]) {
      p.kind = PrecisionSchedule::Kind::Constant;
      onlyKeys(n, {"constant"}, "precision {constant}");
      p.mid = number(n["constant"], "constant");
    } else if (n["final"]) {
      p.kind = PrecisionSchedule::Kind::Final;
      onlyKeys(n, {"final", "fraction"}, "precision {final, fraction}");
      p.mid = number(n["final"], "final");
      if (n["fraction"])
        p.fraction = number(n["fraction"], "fraction");
      if (!(p.fraction > 0 && p.fraction <= 1))
        fail(n, "fraction must be in (0, 1]");
    } else if (n["window"]) {
      p.kind = PrecisionSchedule::Kind::Window;
      onlyKeys(n, {"window", "from", "to"}, "precision {window, from, to}");
      p.mid = number(n["window"], "window");
      if (!n["from"] || !n["to"])
        fail(n, "a window precision needs from and to (fractions of the horizon)");
      p.from = number(n["from"], "from");
      p.to = number(n["to"], "to");
      if (!(p.from >= 0 && p.from <= p.to && p.to <= 1))
        fail(n, "window: expected 0 <= from <= to <= 1");
    } else {
      fail(n,
           "precision: expected {mid, end}, {constant}, {final, fraction} or {window, from, to}");
    }
    if (p.mid < 0 || p.end < 0)
      fail(n, "precisions must not be negative");
    return p;
  }

  TaskSpec task(const YAML::Node& n) const {
    if (!n.IsMap())
      fail(n, "a task must be a map");
    TaskSpec t;
    t.line = at(n).line;
    if (!n["name"])
      fail(n, "a task needs a name:");
    t.name = text(n["name"], "task name");
    onlyKeys(n, {"name", "map", "target", "interpolate", "precision", "tunable"},
             "task '" + t.name + "'");
    const YAML::Node map = n["map"];
    if (!map || !map.IsMap())
      fail(n, "task '" + t.name + "' has no map: {type: ...}");
    onlyKeys(map, {"type", "link", "point", "axis", "world_axis", "joints", "margin"},
             "task '" + t.name + "' map");
    t.type = text(need(map, "type", "task '" + t.name + "' map"), "map type");
    if (std::find(std::begin(kTaskTypes), std::end(kTaskTypes), t.type) == std::end(kTaskTypes))
      fail(map["type"], "unknown task map type '" + t.type +
                            "' (position, alignment, posture, proximity, limits)");
    if (map["link"])
      t.link = text(map["link"], "link");
    if ((t.type == "position" || t.type == "alignment") && t.link.empty())
      fail(map, t.type + " needs a link");
    if (map["point"])
      t.point = vector3(map["point"], "point");
    if (map["axis"]) {
      t.axis = vector3(map["axis"], "axis");
      if (t.axis.norm() < 1e-12)
        fail(map["axis"], "axis: must not be zero");
    }
    if (const YAML::Node w = map["world_axis"]) {
      onlyKeys(w, {"object"}, "world_axis");
      if (w.IsMap())
        t.world_axis_object = text(need(w, "object", "world_axis"), "world_axis object");
      else {
        t.world_axis = vector3(w, "world_axis");
        if (t.world_axis.norm() < 1e-12)
          fail(w, "world_axis: must not be zero");
      }
    }
    if (map["joints"]) {
      if (!map["joints"].IsSequence())
        fail(map["joints"], "joints: expected a list of joint names");
      for (const YAML::Node& j : map["joints"])
        t.joints.push_back(text(j, "joint"));
    }
    if (t.type == "proximity" || t.type == "limits") {
      if (!map["margin"])
        fail(map, t.type + " needs a margin");
      t.margin = number(map["margin"], "margin");
      if (!(t.margin > 0))
        fail(map["margin"], "margin must be positive");
    }
    if (const YAML::Node target = n["target"]) {
      onlyKeys(target, {"object", "offset"}, "target");
      if (target.IsMap()) {
        t.target_object = text(need(target, "object", "target"), "target object");
        if (target["offset"])
          t.target_offset = vector3(target["offset"], "offset");
      } else if (target.IsScalar() && target.Scalar() == "start") {
        t.target_is_start = true;
      } else if (target.IsScalar()) {
        t.target_values = {number(target, "target")};
      } else {
        t.target_values = numbers(target, "target");
      }
    }
    if (n["interpolate"])
      t.interpolate = flag(n["interpolate"], "interpolate");
    t.precision = precision(n["precision"]);
    if (const YAML::Node tun = n["tunable"]) {
      if (!tun.IsMap())
        fail(tun, "tunable: expected {field: [min, max]}");
      for (const auto& kv : tun) {
        const std::string field = text(kv.first, "tunable field");
        const bool ok =
            (t.precision.kind == PrecisionSchedule::Kind::MidEnd &&
             (field == "mid" || field == "end")) ||
            (t.precision.kind == PrecisionSchedule::Kind::Constant && field == "constant") ||
            (t.precision.kind == PrecisionSchedule::Kind::Final && field == "final") ||
            (t.precision.kind == PrecisionSchedule::Kind::Window && field == "window");
        if (!ok)
          fail(kv.first, "'" + field + "' is not a field of this task's precision schedule");
        std::vector<double> b = numbers(kv.second, "bounds");
        if (b.size() != 2 || !(b[0] > 0) || !(b[0] <= b[1]))
          fail(kv.second, "bounds: expected [min, max] with 0 < min <= max");
        t.tunable[field] = {b[0], b[1]};
      }
    }
    return t;
  }
};

double& scheduleField(PrecisionSchedule& p, const std::string& field) {
  return field == "end" ? p.end : p.mid;
}
const double& scheduleField(const PrecisionSchedule& p, const std::string& field) {
  return field == "end" ? p.end : p.mid;
}

// The tunable precisions of `tasks` (const: read-only), each at its task's line.
template <typename Tasks>
util::ParameterSet precisionParameters(const std::string& file, Tasks& tasks) {
  util::ParameterSet s("the primitive", util::SourceLocation{file, 0, 0});
  for (auto& t : tasks)
    for (const auto& [field, bounds] : t.tunable)
      s.declare(t.name + "." + field, "precision of task " + t.name,
                &scheduleField(t.precision, field), bounds.first, bounds.second)
          .where = util::SourceLocation{file, t.line, 0};
  return s;
}

}  // namespace

std::vector<std::string> MotionPrimitive::scenarioFiles() const {
  if (scenarios_.empty())
    throw util::InputError(file_ + ": names no scenarios (scenarios: \"scenarios/grasp_*.yaml\")");
  glob_t g{};
  std::vector<std::string> out;
  if (::glob(scenarios_.c_str(), 0, nullptr, &g) == 0)
    for (std::size_t i = 0; i < g.gl_pathc; ++i)
      out.emplace_back(g.gl_pathv[i]);
  ::globfree(&g);
  if (out.empty())
    throw util::InputError(file_ + ": no scenario file matches " + scenarios_);
  return out;  // glob sorts
}

MotionPrimitive MotionPrimitive::fromFile(const std::string& path) {
  return withYamlErrors(path, [&] { return read(path); });
}

// A primitive file read section by section, each step filling its part of the primitive;
// errors at FILE:LINE:COL of the entry.
class PrimitiveFile {
 public:
  explicit PrimitiveFile(const std::string& path) : root(loadYamlMap(path, "a primitive")) {
    r.file = path;
    p.file_ = path;
  }

  MotionPrimitive read() {
    r.onlyKeys(root,
               {"action", "arguments", "outcome", "held", "domain", "scenarios", "horizon",
                "step_metric", "allow_contact", "tasks", "measures"},
               "a primitive");
    readAction();
    readPaths(std::filesystem::path(p.file_).parent_path());
    readHorizon();
    readStepMetric();
    readAllowedContacts();
    readTasks();
    readMeasures();
    return p;
  }

 private:
  void readAction();
  void readPaths(const std::filesystem::path& folder);
  void readHorizon();
  void readStepMetric();
  void readAllowedContacts();
  void readTasks();
  void readMeasures();

  PrimitiveReader r;
  const YAML::Node root;
  MotionPrimitive p;
};

// The symbolic side: the action, its arguments, the desired outcome, the argument held.
void PrimitiveFile::readAction() {
  if (!root["action"])
    r.fail(root, "missing action: (the symbol of the domain action the primitive executes)");
  p.action_ = r.text(root["action"], "action");
  p.action_line_ = r.at(root["action"]).line;
  if (root["arguments"]) {
    p.arguments_line_ = r.at(root["arguments"]).line;
    if (!root["arguments"].IsSequence())
      r.fail(root["arguments"], "arguments: expected a list");
    for (const YAML::Node& a : root["arguments"])
      p.arguments_.push_back(r.text(a, "argument"));
  }
  if (root["outcome"]) {
    p.outcome_ = r.text(root["outcome"], "outcome");
    p.outcome_line_ = r.at(root["outcome"]).line;
    if (p.outcome_.find("<noise>") != std::string::npos)
      r.fail(root["outcome"],
             "outcome: the desired outcome names the changes it makes (as in "
             "the rules file), not <noise>");
  }
  if (root["held"]) {
    p.held_ = r.text(root["held"], "held");
    if (std::find(p.arguments_.begin(), p.arguments_.end(), p.held_) == p.arguments_.end())
      r.fail(root["held"], "held: '" + p.held_ + "' is not one of the arguments");
  }
}

// The domain folder and the scenarios' pattern, relative to the primitive file.
void PrimitiveFile::readPaths(const std::filesystem::path& folder) {
  if (root["domain"]) {
    p.domain_ = (folder / r.text(root["domain"], "domain")).lexically_normal().string();
    p.domain_line_ = r.at(root["domain"]).line;
  }
  if (root["scenarios"])
    p.scenarios_ = (folder / r.text(root["scenarios"], "scenarios")).string();
}

void PrimitiveFile::readHorizon() {
  if (root["horizon"]) {
    const double T = r.number(root["horizon"], "horizon");
    if (!(T >= 1 && T <= 10000) || T != static_cast<int>(T))
      r.fail(root["horizon"], "horizon must be a whole number from 1 to 10000");
    p.horizon_ = static_cast<int>(T);
  }
}

void PrimitiveFile::readStepMetric() {
  if (const YAML::Node w = root["step_metric"]) {
    if (!w.IsMap())
      r.fail(w, "step_metric: expected {diagonal: [...]} or {default: v, joints: {...}}");
    r.onlyKeys(w, {"diagonal", "default", "scale", "joints"}, "step_metric");
    p.step_metric_line_ = r.at(w).line;
    // W must be positive definite: every weight positive.
    auto positive = [&](const YAML::Node& n, const std::string& what) {
      const double x = r.number(n, what);
      if (!(x > 0))
        r.fail(n, "step_metric " + what + ": must be positive");
      return x;
    };
    if (const YAML::Node d = w["diagonal"]) {
      p.step_metric_line_ = r.at(d).line;
      p.step_diagonal_ = r.numbers(d, "diagonal");
      for (const YAML::Node& x : d)
        positive(x, "diagonal");
    }
    if (w["default"])
      p.step_default_ = positive(w["default"], "default");
    if (w["scale"])
      p.step_scale_ = positive(w["scale"], "scale");
    if (const YAML::Node j = w["joints"])
      for (const auto& kv : r.map(j, "step_metric joints", "{JOINT: weight}")) {
        const std::string joint = r.text(kv.first, "joint");
        p.step_joints_[joint] = positive(kv.second, "weight");
        p.step_joint_lines_[joint] = r.at(kv.first).line;
      }
  }
}

void PrimitiveFile::readAllowedContacts() {
  if (const YAML::Node ac = root["allow_contact"]) {
    r.map(ac, "allow_contact", "{object: X, links: [...]}");
    r.onlyKeys(ac, {"object", "links"}, "allow_contact");
    p.allow_contact_line_ = r.at(r.need(ac, "object", "allow_contact")).line;
    const std::string object =
        r.text(r.need(ac, "object", "allow_contact"), "allow_contact object");
    if (!ac["links"] || !ac["links"].IsSequence())
      r.fail(ac, "allow_contact: expected links: [...]");
    for (const YAML::Node& l : ac["links"])
      p.allow_contact_.emplace_back(r.text(l, "link"), object);
  }
}

void PrimitiveFile::readTasks() {
  const YAML::Node tasks = root["tasks"];
  if (!tasks)
    r.fail(root, "missing tasks: (the list of task variables the motion is planned for)");
  if (!tasks.IsSequence() || tasks.size() == 0)
    r.fail(tasks, "tasks: expected a list of at least one task");
  for (const YAML::Node& t : tasks) {
    TaskSpec spec = r.task(t);
    for (const TaskSpec& other : p.tasks_)
      if (other.name == spec.name)
        r.fail(t, "duplicate task name '" + spec.name + "'");
    p.tasks_.push_back(spec);
  }
}

void PrimitiveFile::readMeasures() {
  if (const YAML::Node m = root["measures"]) {
    r.map(m, "measures", "{link: ..., object: ..., max_distance: ...}");
    r.onlyKeys(m,
               {"link", "object", "offset", "point", "target", "configuration", "collision_margin",
                "limit_margin", "max_distance", "max_collision", "max_limits", "max_iterations"},
               "measures");
    if (m["link"]) {
      p.measure_link_ = r.text(m["link"], "measures link");
      p.measure_link_line_ = r.at(m["link"]).line;
    }
    if (m["object"]) {
      p.measure_object_ = r.text(m["object"], "measures object");
      p.measure_object_line_ = r.at(m["object"]).line;
    }
    if (m["offset"])
      p.measure_offset_ = r.vector3(m["offset"], "offset");
    if (m["point"])
      p.measure_point_ = r.vector3(m["point"], "point");
    if (m["target"]) {
      if (m["object"])
        r.fail(m["target"], "measures: give an object or a target point, not both");
      p.measure_offset_ = r.vector3(m["target"], "target");  // a world point: no object
    }
    if (m["configuration"]) {
      p.measure_configuration_ = r.numbers(m["configuration"], "configuration");
      p.measure_configuration_line_ = r.at(m["configuration"]).line;
    }
    // Margins and thresholds must be positive: with a threshold of 0 or less nothing succeeds.
    auto num = [&](const char* key, double& out) {
      if (m[key]) {
        out = r.number(m[key], key);
        if (!(out > 0))
          r.fail(m[key], std::string(key) + ": must be positive");
      }
    };
    num("collision_margin", p.measures_.collision_margin);
    num("limit_margin", p.measures_.limit_margin);
    num("max_distance", p.measures_.max_distance);
    num("max_collision", p.measures_.max_collision);
    num("max_limits", p.measures_.max_limits);
    if (m["max_iterations"]) {
      const double it = r.number(m["max_iterations"], "max_iterations");
      if (!(it >= 1 && it <= 1e6) || it != static_cast<int>(it))
        r.fail(m["max_iterations"], "max_iterations: a whole number from 1 to 1000000");
      p.measures_.max_iterations = static_cast<int>(it);
    }
  }
}

MotionPrimitive MotionPrimitive::read(const std::string& path) {
  return PrimitiveFile(path).read();
}

util::ParameterSet MotionPrimitive::tunables() & {
  return precisionParameters(file_, tasks_);
}

util::ParameterSet MotionPrimitive::tunables() const& {
  return precisionParameters(file_, tasks_);
}

std::map<std::string, std::string> MotionPrimitive::defaultBindings(const Scene& scene) const {
  // Only targets: falling back on an obstacle or the table would run (and tune) the action on
  // an object the scenario did not mean; an argument left unbound is refused by checkBound().
  std::vector<std::string> candidates;
  for (const SceneObject& o : scene.objects)
    if (o.role == ObjectRole::Target)
      candidates.push_back(o.name);
  std::map<std::string, std::string> b;
  std::size_t next = 0;
  for (const std::string& a : arguments_) {
    if (a == held_) {
      for (const SceneObject& o : scene.objects)
        if (o.role == ObjectRole::Held)
          b[a] = o.name;
    } else if (next < candidates.size()) {
      b[a] = candidates[next++];
    }
  }
  return b;
}

void MotionPrimitive::checkBound(const Scene& scene,
                                 const std::map<std::string, std::string>& bindings) const {
  for (const std::string& a : arguments_)
    if (bindings.find(a) == bindings.end())
      throw util::InputError(
          util::SourceLocation{file_, arguments_line_, 0},
          "argument " + a + " of action " + action_ + " is bound to no object of scenario " +
              scene.file +
              (a == held_ ? ": it holds no object in the hand (role held), and " + a +
                                " is the one held (held: " + a + ")"
                          : ": the arguments take its objects of role target in order, and it "
                            "has too few"));
}

void MotionPrimitive::failAt(int line, const std::string& message) const {
  throw util::InputError(util::SourceLocation{file_, line, 0}, message);
}

// An argument name resolves through the bindings; anything else is an object name.
const SceneObject& MotionPrimitive::boundObject(const Scene& scene,
                                                const std::map<std::string, std::string>& bindings,
                                                const std::string& ref, int line) const {
  std::string name = ref;
  if (std::find(arguments_.begin(), arguments_.end(), ref) != arguments_.end()) {
    auto it = bindings.find(ref);
    if (it == bindings.end())
      failAt(line, "argument " + ref + " of action " + action_ + " is not bound to an object");
    name = it->second;
  }
  if (!scene.hasObject(name))
    failAt(line, "scenario " + scene.file + " has no object '" + name + "'");
  return scene.object(name);
}

int MotionPrimitive::linkOf(const RobotModel& robot, const std::string& name, int line) const {
  if (!robot.hasLink(name))
    failAt(line, "robot " + robot.fileName() + " has no link '" + name + "'");
  return robot.linkIndex(name);
}

// W: the default weight, the diagonal's and the named joints' over it, scaled.
Eigen::MatrixXd MotionPrimitive::stepMetric(const RobotModel& robot) const {
  const int n = robot.dof();
  const std::vector<std::string> dof_names = robot.dofNames();
  Eigen::VectorXd w = Eigen::VectorXd::Constant(n, step_default_);
  if (!step_diagonal_.empty()) {
    if (static_cast<int>(step_diagonal_.size()) > n)
      failAt(step_metric_line_, "step_metric: the diagonal has " +
                                    std::to_string(step_diagonal_.size()) + " entries, the robot " +
                                    std::to_string(n) + " moving joints");
    for (std::size_t i = 0; i < step_diagonal_.size(); ++i)
      w[static_cast<int>(i)] = step_diagonal_[i];
  }
  for (const auto& [joint, value] : step_joints_) {
    if (std::find(dof_names.begin(), dof_names.end(), joint) == dof_names.end())
      failAt(step_joint_lines_.at(joint),
             "step_metric: the robot has no moving joint '" + joint + "'");
    w[robot.dofIndex(joint)] = value;
  }
  return (step_scale_ * w).asDiagonal();
}

// One task variable in the scene: its map, its target (from the scene's start configuration,
// the world's) and its precisions over the horizon.
Task MotionPrimitive::task(const TaskSpec& spec, const Scene& scene,
                           const std::map<std::string, std::string>& bindings,
                           KinematicWorld& world) const {
  const RobotModel& robot = *scene.robot;
  const int n = robot.dof(), T = horizon_;
  Task task;
  task.name = spec.name;
  Eigen::VectorXd target;
  if (spec.type == "position") {
    task.map = std::make_shared<PositionTask>(linkOf(robot, spec.link, spec.line), spec.point);
    if (!spec.target_object.empty())
      target = boundObject(scene, bindings, spec.target_object, spec.line).pose().translation() +
               spec.target_offset;
    else if (spec.target_values.size() == 3)
      target = Eigen::Map<const Eigen::Vector3d>(spec.target_values.data());
    else
      failAt(spec.line, "position task '" + spec.name + "' needs a target object or 3 numbers");
  } else if (spec.type == "alignment") {
    const Eigen::Vector3d axis =
        spec.world_axis_object.empty()
            ? spec.world_axis
            : boundObject(scene, bindings, spec.world_axis_object, spec.line).axis();
    task.map =
        std::make_shared<AlignmentTask>(linkOf(robot, spec.link, spec.line), spec.axis, axis);
    target = Eigen::VectorXd::Constant(1, spec.target_values.empty() ? 1.0 : spec.target_values[0]);
  } else if (spec.type == "posture") {
    const std::vector<std::string> dof_names = robot.dofNames();
    std::vector<int> idx;
    for (const std::string& j : spec.joints) {
      if (std::find(dof_names.begin(), dof_names.end(), j) == dof_names.end())
        failAt(spec.line, "the robot has no moving joint '" + j + "'");
      idx.push_back(robot.dofIndex(j));
    }
    if (idx.empty())
      for (int i = 0; i < n; ++i)
        idx.push_back(i);
    task.map = std::make_shared<PostureTask>(idx, n);
    target.resize(static_cast<int>(idx.size()));
    if (spec.target_is_start) {
      for (std::size_t k = 0; k < idx.size(); ++k)
        target[static_cast<int>(k)] = scene.start[idx[k]];
    } else if (spec.target_values.size() == idx.size()) {
      for (std::size_t k = 0; k < idx.size(); ++k)
        target[static_cast<int>(k)] = spec.target_values[k];
    } else if (spec.target_values.size() == 1) {
      target.setConstant(spec.target_values[0]);
    } else {
      failAt(spec.line, "posture task '" + spec.name + "' needs 'start', one number or " +
                            std::to_string(idx.size()) + " numbers");
    }
  } else if (spec.type == "proximity") {
    task.map = std::make_shared<ProximityTask>(spec.margin);
    target = Eigen::VectorXd::Zero(1);
  } else {
    task.map = std::make_shared<JointLimitTask>(spec.margin);
    target = Eigen::VectorXd::Zero(1);
  }
  if (spec.interpolate) {
    Eigen::VectorXd from;
    Eigen::MatrixXd J;
    task.map->evaluate(world, from, J);
    task.targets = schedule::interpolatedTarget(T, from, target);
  } else {
    task.targets = schedule::fixedTarget(T, target);
  }
  task.precisions = spec.precision.values(T);
  return task;
}

// The measures' link, point and target in the scene. Leaves the world at the measures'
// configuration if they give one.
MeasureSettings MotionPrimitive::measureSettings(const Scene& scene,
                                                 const std::map<std::string, std::string>& bindings,
                                                 KinematicWorld& world) const {
  const RobotModel& robot = *scene.robot;
  const int n = robot.dof();
  MeasureSettings m = measures_;
  if (!measure_link_.empty())
    m.distance_link = linkOf(robot, measure_link_, measure_link_line_);
  m.distance_point = measure_point_;
  m.target = measure_offset_;
  if (!measure_object_.empty())
    m.target =
        boundObject(scene, bindings, measure_object_, measure_object_line_).pose().translation() +
        measure_offset_;
  if (!measure_configuration_.empty()) {
    if (static_cast<int>(measure_configuration_.size()) != n || m.distance_link < 0)
      failAt(measure_configuration_line_,
             "measures: configuration needs a link and one value per moving joint (" +
                 std::to_string(n) + ")");
    world.setConfiguration(Eigen::Map<const Eigen::VectorXd>(measure_configuration_.data(), n));
    m.target = world.kinematics().pointPosition(m.distance_link, m.distance_point);
  }
  return m;
}

PrimitiveInstance MotionPrimitive::instantiate(
    const Scene& scene, const std::map<std::string, std::string>& bindings) const {
  if (scene.robot->dof() == 0)
    throw util::InputError(util::SourceLocation{scene.robot_file, 0, 0},
                           "the robot has no moving joint: there is no motion to plan");
  PrimitiveInstance inst;
  MotionProblem& p = inst.problem;
  p.horizon = horizon_;
  p.start = scene.start;
  p.step_metric = stepMetric(*scene.robot);
  KinematicWorld world(scene);
  for (const TaskSpec& spec : tasks_)
    p.tasks.push_back(task(spec, scene, bindings, world));
  for (const auto& [l, o] : allow_contact_)
    inst.allowed_contacts.emplace_back(l,
                                       boundObject(scene, bindings, o, allow_contact_line_).name);
  inst.measures = measureSettings(scene, bindings, world);
  return inst;
}

void applyAllowedContacts(KinematicWorld& world, const PrimitiveInstance& instance) {
  for (const auto& [link, object] : instance.allowed_contacts)
    world.collisions().allowContact(link, object);
}

}  // namespace nidplan::motion
