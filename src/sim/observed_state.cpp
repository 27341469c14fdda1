#include "nidplan/sim/observed_state.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "nidplan/sim/robot_hand.h"
#include "nidplan/util/error.h"

namespace nidplan::sim {
namespace {

using Kind = motion::CollisionShape::Kind;

/// Half the height of a shape's world bounding box: how far it reaches above and below its
/// centre.
double verticalHalfExtent(const motion::CollisionShape& s, const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d& r = pose.linear();
  switch (s.kind) {
    case Kind::Box:
      return 0.5 * (std::abs(r(2, 0)) * s.size[0] + std::abs(r(2, 1)) * s.size[1] +
                    std::abs(r(2, 2)) * s.size[2]);
    case Kind::Cylinder: {
      const double az = std::min(1.0, std::abs(r(2, 2)));
      return 0.5 * s.size[1] * az + s.size[0] * std::sqrt(1.0 - az * az);
    }
    case Kind::Sphere:
      return s.size[0];
    case Kind::Mesh:  // robot links only; about the shape's frame
      return s.mesh->hull.reach(r.transpose().row(2).transpose());
  }
  return 0.0;
}

/// Whether a horizontal offset from B's centre lies over B's top face, grown by `tolerance`.
bool overTop(const motion::CollisionShape& b, const Eigen::Isometry3d& b_pose,
             const Eigen::Vector3d& offset, double tolerance) {
  switch (b.kind) {
    case Kind::Box: {
      // the offset in B's frame, ignoring the vertical: B is assumed to stand upright
      const Eigen::Vector3d local = b_pose.linear().transpose() * offset;
      return std::abs(local.x()) <= 0.5 * b.size[0] + tolerance &&
             std::abs(local.y()) <= 0.5 * b.size[1] + tolerance;
    }
    case Kind::Cylinder: {
      const Eigen::Vector3d axis = b_pose.linear().col(2);
      const Eigen::Vector3d radial = offset - offset.dot(axis) * axis;
      return radial.head<2>().norm() <= b.size[0] + tolerance;
    }
    case Kind::Sphere:
      return offset.head<2>().norm() <= tolerance;
    case Kind::Mesh:  // scene objects are never meshes
      break;
  }
  return false;
}

std::optional<relational::SymbolId> symbolOf(const relational::Domain& domain,
                                             const std::string& name, int arity) {
  const auto id = domain.symbols.find(name);
  if (!id)
    return std::nullopt;
  if (domain.symbols[*id].arity != arity)
    throw util::InputError("the domain's symbol '" + name + "' has arity " +
                           std::to_string(domain.symbols[*id].arity) + ", expected " +
                           std::to_string(arity));
  return id;
}

void setAtom(relational::State& state, std::optional<relational::SymbolId> symbol,
             std::initializer_list<relational::ObjectIndex> args) {
  if (!symbol)
    return;
  state.set(relational::makeAtom(*symbol, args.begin(), static_cast<int>(args.size())), true);
}

bool nearHome(const PhysicsWorld& world, const ObservationSettings& s) {
  const motion::RobotModel& robot = world.robot();
  if (s.home_posture.size() == 0)
    return false;
  if (s.home_posture.size() != robot.dof() || !s.home_posture.allFinite())
    throw util::InputError("the home posture needs " + std::to_string(robot.dof()) +
                           " finite values, got " + std::to_string(s.home_posture.size()));
  std::vector<int> dofs;
  for (const std::string& j : s.home_joints)
    dofs.push_back(robot.dofIndex(j));
  if (s.home_joints.empty())
    for (int i = 0; i < robot.dof(); ++i)
      dofs.push_back(i);
  const Eigen::VectorXd& q = world.configuration();
  return std::all_of(dofs.begin(), dofs.end(),
                     [&](int i) { return std::abs(q[i] - s.home_posture[i]) <= s.home_tolerance; });
}

/// For each link, the finger it belongs to, or -1; util::InputError for an unknown link.
std::vector<int> fingerOfLink(const motion::RobotModel& robot, const ObservationSettings& s) {
  std::vector<int> finger_of(robot.linkCount(), -1);
  std::vector<std::vector<std::string>> fingers = s.fingers;
  if (fingers.empty())
    for (const FingerSpec& f : robotFingers(robot))
      fingers.push_back(f.links);
  for (std::size_t f = 0; f < fingers.size(); ++f)
    for (const std::string& link : fingers[f])
      finger_of[robot.linkIndex(link)] = static_cast<int>(f);
  return finger_of;
}

}  // namespace

std::vector<std::vector<std::string>> sdhFingerLinks() {
  return {{"finger1_proximal", "finger1_distal"},
          {"finger2_proximal", "finger2_distal"},
          {"finger3_proximal", "finger3_distal"}};
}

bool standsOn(const motion::CollisionShape& a, const Eigen::Isometry3d& a_pose,
              const motion::CollisionShape& b, const Eigen::Isometry3d& b_pose,
              const ObservationSettings& settings) {
  const Eigen::Vector3d offset = a_pose.translation() - b_pose.translation();
  Eigen::Vector3d horizontal = offset;
  horizontal.z() = 0.0;
  if (!overTop(b, b_pose, horizontal, settings.xy_tolerance))
    return false;
  const double a_bottom = a_pose.translation().z() - verticalHalfExtent(a, a_pose);
  const double b_top = b_pose.translation().z() + verticalHalfExtent(b, b_pose);
  return std::abs(a_bottom - b_top) <= settings.z_tolerance;
}

bool heldByFingers(const PhysicsWorld& world, int object, const ObservationSettings& settings) {
  const std::vector<int> finger_of = fingerOfLink(world.robot(), settings);
  std::vector<std::pair<int, Eigen::Vector3d>> pushes;  // finger, push direction
  for (const LinkObjectContact& c : world.linkObjectContacts(settings.contact_distance))
    if (c.object == object && finger_of[c.link] >= 0)
      pushes.emplace_back(finger_of[c.link], c.normal);
  for (std::size_t i = 0; i < pushes.size(); ++i)
    for (std::size_t j = i + 1; j < pushes.size(); ++j)
      if (pushes[i].first != pushes[j].first && pushes[i].second.dot(pushes[j].second) < 0.0)
        return true;
  return false;
}

ObservedState observeState(PhysicsWorld& world, const relational::Domain& domain,
                           const ObservationSettings& settings) {
  if (!std::isfinite(settings.xy_tolerance) || settings.xy_tolerance < 0.0 ||
      !std::isfinite(settings.z_tolerance) || settings.z_tolerance < 0.0 ||
      !std::isfinite(settings.contact_distance) || !std::isfinite(settings.home_tolerance) ||
      settings.home_tolerance < 0.0)
    throw util::InputError("bad observation tolerances");
  fingerOfLink(world.robot(), settings);  // fails early on unknown links
  const auto on = symbolOf(domain, "on", 2);
  const auto inhand = symbolOf(domain, "inhand", 1);
  const auto cylinder = symbolOf(domain, "cylinder", 1);
  const auto table = symbolOf(domain, "table", 1);
  const auto home = symbolOf(domain, "home", 1);
  const auto robot = symbolOf(domain, "robot", 1);

  ObservedState out;
  out.state = relational::State(domain.objects.size());
  world.refreshContacts();

  std::vector<int> objects;  // world objects the domain knows
  std::vector<relational::ObjectIndex> names;
  for (int o = 0; o < world.objectCount(); ++o) {
    const auto index = domain.objects.find(world.object(o).name);
    if (!index) {
      out.unmapped_objects.push_back(world.object(o).name);
      continue;
    }
    objects.push_back(o);
    names.push_back(*index);
  }

  std::vector<bool> held(objects.size(), false);
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const motion::SceneObject& spec = world.object(objects[i]);
    if (spec.shape.kind == Kind::Cylinder)
      setAtom(out.state, cylinder, {names[i]});
    if (spec.role == motion::ObjectRole::Support)
      setAtom(out.state, table, {names[i]});
    // a held object is attached to the hand: the grip the scene starts with
    if (!world.isStatic(objects[i]) &&
        (world.isHeld(objects[i]) || heldByFingers(world, objects[i], settings))) {
      held[i] = true;
      setAtom(out.state, inhand, {names[i]});
    }
  }
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (held[i] || world.isStatic(objects[i]))
      continue;
    const Eigen::Isometry3d a_pose = world.objectPose(objects[i]);
    for (std::size_t j = 0; j < objects.size(); ++j)
      if (j != i && standsOn(world.object(objects[i]).shape, a_pose, world.object(objects[j]).shape,
                             world.objectPose(objects[j]), settings))
        setAtom(out.state, on, {names[i], names[j]});
  }
  if (const auto r = domain.objects.find(settings.robot_object)) {
    setAtom(out.state, robot, {*r});
    if (nearHome(world, settings))
      setAtom(out.state, home, {*r});
  }
  out.state.derive(domain.symbols);
  return out;
}

}  // namespace nidplan::sim
