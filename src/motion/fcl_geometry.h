#pragma once
// FCL's geometry for one of our collision shapes; private to the motion module, which alone
// talks to FCL. A mesh has two: its convex hull (fcl::Convex), which GJK measures distances
// to, and the triangles themselves (a BVH of oriented boxes), which the collision verdicts use.

#include <fcl/geometry/collision_geometry.h>

#include <memory>

#include "nidplan/motion/robot_model.h"

namespace nidplan::motion {

/// The geometry distances are measured to: the shape, or a mesh's convex hull.
std::shared_ptr<fcl::CollisionGeometryd> fclGeometry(const CollisionShape& shape);
/// The geometry whose overlap is a collision: a mesh's triangles; null for the primitives,
/// whose fclGeometry is exact.
std::shared_ptr<fcl::CollisionGeometryd> fclExactGeometry(const CollisionShape& shape);

}  // namespace nidplan::motion
