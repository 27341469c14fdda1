#include "nidplan/motion/scene.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "nidplan/motion/kinematics.h"
#include "nidplan/motion/scene_contacts.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "yaml_reader.h"

namespace nidplan::motion {
namespace {

struct SceneReader : YamlReader {
  SceneObject object(const YAML::Node& n, const std::string& default_name, ObjectRole default_role,
                     const std::string& default_shape) const {
    if (!n.IsMap())
      fail(n, "an object must be a map");
    SceneObject o;
    o.name = n["name"] ? text(n["name"], "name") : default_name;
    if (o.name.empty())
      fail(n, "object without a name");
    onlyKeys(n, {"name", "role", "shape", "size", "position", "rpy", "link"},
             "object '" + o.name + "'");
    o.role = default_role;
    if (n["role"]) {
      const std::string r = text(n["role"], "role");
      if (r == "target")
        o.role = ObjectRole::Target;
      else if (r == "obstacle")
        o.role = ObjectRole::Obstacle;
      else if (r == "support")
        o.role = ObjectRole::Support;
      else if (r == "held")
        o.role = ObjectRole::Held;
      else
        fail(n["role"], "unknown role '" + r + "' (target, obstacle, support or held)");
    }
    const std::string shape = n["shape"] ? text(n["shape"], "shape") : default_shape;
    if (!n["size"])
      fail(n, "object '" + o.name + "' has no size");
    std::vector<double> size = numbers(n["size"], "size");
    std::size_t expected = 0;
    if (shape == "box") {
      o.shape.kind = CollisionShape::Kind::Box;
      expected = 3;
    } else if (shape == "cylinder") {
      o.shape.kind = CollisionShape::Kind::Cylinder;
      expected = 2;
    } else if (shape == "sphere") {
      o.shape.kind = CollisionShape::Kind::Sphere;
      expected = 1;
    } else {
      fail(n["shape"] ? n["shape"] : n, "unknown shape '" + shape + "' (box, cylinder, sphere)");
    }
    if (size.size() != expected)
      fail(n["size"], shape + " size needs " + std::to_string(expected) + " numbers");
    for (std::size_t i = 0; i < size.size(); ++i) {
      if (!CollisionShape::admissibleSize(size[i]))
        fail(n["size"], "sizes must be from 0.001 to 1000 m");
      o.shape.size[i] = size[i];
    }
    o.shape.origin = pose(n, "object '" + o.name + "'");
    return o;
  }
};

std::string folderOf(const std::string& path) {
  std::size_t slash = path.rfind('/');
  return slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
}

}  // namespace

const char* roleName(ObjectRole role) {
  switch (role) {
    case ObjectRole::Target:
      return "target";
    case ObjectRole::Obstacle:
      return "obstacle";
    case ObjectRole::Support:
      return "support";
    case ObjectRole::Held:
      return "held";
  }
  return "?";
}

namespace {
Scene readScene(const YAML::Node& root, const std::string& path);
}

Scene Scene::fromFile(const std::string& path) {
  return withYamlErrors(path, [&] { return readScene(loadYamlMap(path, "a scenario"), path); });
}

Scene Scene::fromText(const std::string& text, const std::string& path) {
  return withYamlErrors(path,
                        [&] { return readScene(parseYamlMap(text, path, "a scenario"), path); });
}

namespace {

// A scene that cannot be: objects inside each other or inside the robot at its start, or
// floating above what they stand on. A
// cylinder sunk into the table would otherwise be planned for, and the user would learn it only
// from the physics. Touching is fine (objects stand on the table); deeper than this is not.
void checkPhysical(const Scene& scene, const std::vector<YAML::Node>& nodes, const SceneReader& r) {
  const double tolerance = scene.overlap_tolerance;
  char within[48];
  std::snprintf(within, sizeof within, " (tolerance %g mm)", tolerance * 1000.0);
  for (std::size_t j = 0; j < scene.objects.size(); ++j)
    for (std::size_t i = 0; i < j; ++i) {
      const SceneObject &a = scene.objects[i], &b = scene.objects[j];
      if (a.role == ObjectRole::Held || b.role == ObjectRole::Held)
        continue;  // held in the hand: part of the robot
      const double depth = objectOverlap(a, b);
      if (depth > tolerance) {
        char m[160];
        std::snprintf(m, sizeof m, "%.3f m deep in ", depth);
        r.fail(nodes[j], "object '" + b.name + "' is " + m + "'" + a.name +
                             "': objects may touch, not overlap" + within);
      }
    }
  // Objects rest on what is beneath them (a scene with a support has a "down"; without one, as
  // the planar arm's walls in its plane, there is nothing to rest on). Held objects are the
  // hand's, supports are fixed; a floating object would drop at the first physics step.
  const bool supported =
      std::any_of(scene.objects.begin(), scene.objects.end(),
                  [](const SceneObject& o) { return o.role == ObjectRole::Support; });
  for (std::size_t k = 0; supported && k < scene.objects.size(); ++k) {
    const SceneObject& o = scene.objects[k];
    if (o.role != ObjectRole::Target && o.role != ObjectRole::Obstacle)
      continue;
    const Resting rest = restingOn(scene, k);
    if (rest.below < 0)
      r.fail(nodes[k], "object '" + o.name +
                           "' has nothing beneath it to rest on: free objects stand on a "
                           "support or another object" +
                           within);
    if (rest.gap > tolerance) {
      char m[64];
      std::snprintf(m, sizeof m, "%.3f m", rest.gap);
      r.fail(nodes[k], "object '" + o.name + "' floats " + m + " above '" +
                           scene.objects[rest.below].name +
                           "': free objects rest on what is beneath them" + within);
    }
  }
  const auto [o, depth] = deepestRobotOverlap(scene);
  if (o >= 0 && depth > tolerance) {
    char m[64];
    std::snprintf(m, sizeof m, "%.3f m", depth);
    r.fail(nodes[o], "object '" + scene.objects[o].name + "' overlaps the robot at its start by " +
                         m + within);
  }
}

Scene readScene(const YAML::Node& root, const std::string& path) {
  SceneReader r;
  r.file = path;

  Scene scene;
  scene.file = path;
  r.onlyKeys(root, {"robot", "table", "objects", "overlap_tolerance"}, "a scenario");
  if (const YAML::Node t = root["overlap_tolerance"]) {
    scene.overlap_tolerance = r.number(t, "overlap_tolerance");
    if (!(scene.overlap_tolerance >= 0.0 && scene.overlap_tolerance <= kMaxOverlapTolerance))
      r.fail(t, "overlap_tolerance is from 0 to 0.01 m");
  }
  const YAML::Node robot = root["robot"];
  if (!robot || !robot.IsMap() || !robot["file"])
    r.fail(root, "missing robot: {file: ...}");
  r.onlyKeys(robot, {"file", "base", "start", "home"}, "robot");
  const std::string robot_file = r.text(robot["file"], "robot file");
  scene.robot_file =
      (!robot_file.empty() && robot_file[0] == '/') ? robot_file : folderOf(path) + robot_file;
  try {
    scene.robot = std::make_shared<const RobotModel>(RobotModel::fromFile(scene.robot_file));
  } catch (const util::IoError& e) {  // say which scenario names the missing robot
    r.fail(robot["file"], e.what());
  }
  if (robot["base"]) {
    r.onlyKeys(robot["base"], {"position", "rpy"}, "base");
    scene.robot_base = r.pose(robot["base"], "base");
  }
  // a configuration by joint name, the others 0
  auto configuration = [&](const YAML::Node& node, const std::string& what) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(scene.robot->dof());
    if (!node.IsMap())
      r.fail(node, what + ": expected a map from joint names to values");
    for (const auto& kv : node) {
      const std::string joint = r.text(kv.first, "joint name");
      int i = -1;
      try {
        i = scene.robot->dofIndex(joint);
      } catch (const util::InputError&) {
        r.fail(kv.first, "the robot has no moving joint '" + joint + "'");
      }
      const double v = r.number(kv.second, what + " value");
      const Joint& j = scene.robot->dofJoint(i);
      if (v < j.lower || v > j.upper)
        r.fail(kv.second, what + " value of '" + joint + "' is outside its limits");
      q[i] = v;
    }
    return q;
  };
  scene.start = Eigen::VectorXd::Zero(scene.robot->dof());
  if (const YAML::Node start = robot["start"])
    scene.start = configuration(start, "start");
  if (const YAML::Node home = robot["home"])
    scene.home = configuration(home, "home");

  std::vector<YAML::Node> nodes;  // each object's, for the scene's own checks below
  if (const YAML::Node table = root["table"]) {
    scene.objects.push_back(r.object(table, "table", ObjectRole::Support, "box"));
    nodes.push_back(table);
  }
  if (const YAML::Node objects = root["objects"]) {
    if (!objects.IsSequence())
      r.fail(objects, "objects: expected a list");
    for (const YAML::Node& o : objects) {
      SceneObject obj = r.object(o, "", ObjectRole::Obstacle, "");
      if (scene.hasObject(obj.name))
        r.fail(o, "duplicate object name '" + obj.name + "'");
      if ((obj.role == ObjectRole::Held) != static_cast<bool>(o["link"]))
        r.fail(o, obj.role == ObjectRole::Held
                      ? "a held object names the link that holds it (link: grasp_center)"
                      : "only a held object names a link");
      if (obj.role == ObjectRole::Held) {
        // its pose is given in the link's frame at the start configuration
        const std::string link = r.text(o["link"], "link");
        try {
          obj.held_by = scene.robot->linkIndex(link);
        } catch (const util::InputError&) {
          r.fail(o["link"], "the robot has no link '" + link + "'");
        }
        Kinematics kin(*scene.robot, scene.robot_base);
        kin.update(scene.start);
        obj.held_offset = obj.shape.origin;
        obj.shape.origin = kin.linkPose(obj.held_by) * obj.held_offset;
      }
      scene.objects.push_back(obj);
      nodes.push_back(o);
    }
  }
  checkPhysical(scene, nodes, r);
  return scene;
}

}  // namespace

bool Scene::hasObject(const std::string& name) const {
  return std::any_of(objects.begin(), objects.end(),
                     [&](const SceneObject& o) { return o.name == name; });
}

const SceneObject& Scene::object(const std::string& name) const {
  for (const SceneObject& o : objects)
    if (o.name == name)
      return o;
  throw util::InputError(util::SourceLocation{file, 0, 0},
                         "the scene has no object '" + name + "'");
}

}  // namespace nidplan::motion
