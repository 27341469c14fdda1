#include "nidplan/motion/scene_contacts.h"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>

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
