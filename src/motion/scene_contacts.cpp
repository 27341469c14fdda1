#include "nidplan/motion/scene_contacts.h"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>

#include "fcl_geometry.h"
#include "nidplan/motion/kinematic_world.h"

namespace nidplan::motion {

bool objectsTouch(const SceneObject& a, const SceneObject& b) {
  const fcl::CollisionObjectd oa(fclGeometry(a.shape), a.pose());
  const fcl::CollisionObjectd ob(fclGeometry(b.shape), b.pose());
  fcl::CollisionRequestd request;
  fcl::CollisionResultd result;
  return fcl::collide(&oa, &ob, request, result) > 0;
}

double objectOverlap(const SceneObject& a, const SceneObject& b) {
  const fcl::CollisionObjectd oa(fclGeometry(a.shape), a.pose());
  const fcl::CollisionObjectd ob(fclGeometry(b.shape), b.pose());
  fcl::CollisionRequestd request(1, true);
  request.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::CollisionResultd result;
  if (fcl::collide(&oa, &ob, request, result) == 0 || result.numContacts() == 0)
    return 0.0;
  return std::max(0.0, result.getContact(0).penetration_depth);
}

Resting restingOn(const Scene& scene, std::size_t object) {
  const SceneObject& o = scene.objects.at(object);
  fcl::CollisionObjectd oo(fclGeometry(o.shape), o.pose());
  oo.computeAABB();
  const fcl::AABBd& box = oo.getAABB();
  Resting out;
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    const SceneObject& b = scene.objects[k];
    if (k == object || b.role == ObjectRole::Held ||
        b.pose().translation().z() >= o.pose().translation().z())
      continue;
    fcl::CollisionObjectd ob(fclGeometry(b.shape), b.pose());
    ob.computeAABB();
    const fcl::AABBd& under = ob.getAABB();
    if (under.max_.x() < box.min_.x() || under.min_.x() > box.max_.x() ||
        under.max_.y() < box.min_.y() || under.min_.y() > box.max_.y())
      continue;  // beside it, not beneath
    fcl::DistanceRequestd request;
    request.gjk_solver_type = fcl::GST_LIBCCD;
    fcl::DistanceResultd result;
    const double gap = std::max(0.0, fcl::distance(&oo, &ob, request, result));
    if (out.below < 0 || gap < out.gap)
      out = {static_cast<int>(k), gap};
  }
  return out;
}

namespace {

// Calls f(cw, pair, object index) for each pair of a robot link and a target or obstacle
// object at the scene's start, until f returns true. Not KinematicWorld(scene): that one drops
// the held object's pairs that touch at the start, and an object pushed against the held one
// must count here. The table carries the robot's objects; a held object is part of the hand.
template <typename F>
void forEachRobotObjectPair(const Scene& scene, F f) {
  KinematicWorld world(scene.robot, scene.robot_base, scene.objects);
  world.setConfiguration(scene.start);
  const CollisionWorld& cw = world.collisions();
  for (const BodyPair& pair : cw.linkObjectPairs()) {
    const int o = cw.body(pair.b).object;
    if (o < 0)
      continue;
    const ObjectRole role = scene.objects[o].role;
    if (role != ObjectRole::Target && role != ObjectRole::Obstacle)
      continue;
    if (f(cw, pair, o))
      return;
  }
}

}  // namespace

std::pair<int, double> deepestRobotOverlap(const Scene& scene) {
  std::pair<int, double> deepest{-1, 0.0};
  forEachRobotObjectPair(scene, [&](const CollisionWorld& cw, const BodyPair& pair, int o) {
    if (cw.boundDistance(pair) <= 0.0) {
      const double depth = -cw.distance(pair).distance;
      if (depth > deepest.second)
        deepest = {o, depth};
    }
    return false;
  });
  return deepest;
}

std::string objectTouchingRobot(const Scene& scene) {
  std::string touching;
  forEachRobotObjectPair(scene, [&](const CollisionWorld& cw, const BodyPair& pair, int o) {
    if (cw.inCollision(pair))
      touching = scene.objects[o].name;
    return !touching.empty();
  });
  return touching;
}

}  // namespace nidplan::motion
