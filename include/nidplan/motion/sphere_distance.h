#pragma once
// Closed-form signed distances from a sphere to the scene's primitive shapes (Ericson,
// Real-Time Collision Detection, 2005, sections 5.1.3 and 5.1.4), with witness points and the
// unit normal: what a sphere-covered robot needs for its proximity cost, at a few nanoseconds a
// query instead of GJK's microseconds. The convention is CollisionWorld's: a is the sphere, b
// the shape, the normal points from b to a (the distance grows when the sphere moves along it),
// and the distance is negative by the penetration depth when they overlap.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "nidplan/motion/collision_world.h"
#include "nidplan/motion/robot_model.h"

namespace nidplan::motion {

/// A sphere against a sphere (centre `other`, radius `other_radius`).
Proximity sphereToSphere(const Eigen::Vector3d& centre, double radius, const Eigen::Vector3d& other,
                         double other_radius);

/// A sphere against an oriented box of full extents `size` at `pose`. Inside the box the
/// nearest face decides the depth and the normal.
Proximity sphereToBox(const Eigen::Vector3d& centre, double radius, const Eigen::Isometry3d& pose,
                      const Eigen::Vector3d& size);

/// A sphere against a capped cylinder of `cylinder_radius` and `length` standing along the z
/// axis of `pose`: the point's distance to a rectangle in the plane through the axis.
Proximity sphereToCylinder(const Eigen::Vector3d& centre, double radius,
                           const Eigen::Isometry3d& pose, double cylinder_radius, double length);

/// A sphere against any CollisionShape whose `origin` is its pose in the world.
Proximity sphereToShape(const Eigen::Vector3d& centre, double radius, const CollisionShape& shape);

}  // namespace nidplan::motion
