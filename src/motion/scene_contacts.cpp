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

std::pair<int, double> deepestRobotOverlap(const Scene& scene) {
  KinematicWorld world(scene.robot, scene.robot_base, scene.objects);
  world.setConfiguration(scene.start);
  const CollisionWorld& cw = world.collisions();
  std::pair<int, double> deepest{-1, 0.0};
  for (const BodyPair& pair : cw.linkObjectPairs()) {
    const int o = cw.body(pair.b).object;
    if (o < 0)
      continue;
    const ObjectRole role = scene.objects[o].role;
    if (role != ObjectRole::Target && role != ObjectRole::Obstacle)
      continue;
    if (cw.boundDistance(pair) > 0.0)
      continue;
    const double depth = -cw.distance(pair).distance;
    if (depth > deepest.second)
      deepest = {o, depth};
  }
  return deepest;
}

std::string objectTouchingRobot(const Scene& scene) {
  // Not KinematicWorld(scene): that one drops the held object's pairs that touch at the start,
  // and an object pushed against the held one must count here.
  KinematicWorld world(scene.robot, scene.robot_base, scene.objects);
  world.setConfiguration(scene.start);
  const CollisionWorld& cw = world.collisions();
  for (const BodyPair& pair : cw.linkObjectPairs()) {
    const int o = cw.body(pair.b).object;
    if (o < 0)
      continue;
    const ObjectRole role = scene.objects[o].role;
    if (role != ObjectRole::Target && role != ObjectRole::Obstacle)
      continue;  // the table carries the robot's objects; a held object is part of the hand
    if (cw.inCollision(pair))
      return scene.objects[o].name;
  }
  return {};
}

}  // namespace nidplan::motion
