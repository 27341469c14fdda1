#pragma once
// Sphere covers of a mesh's convex hull (sphere_cover.h's coverShape and insideShape for a
// mesh); private to the motion module.

#include "nidplan/motion/sphere_cover.h"

namespace nidplan::motion {

/// Spheres whose union holds the hull, each the one about a grid cell's share of the hull
/// (the polytope cell ∩ hull, whose farthest point from the centre is one of its vertices), the
/// grid refined until the excess is at most `error` or another refinement would pass
/// `max_spheres`. Excess: per sphere, its radius less the depth of its centre in the hull.
SphereCover coverHull(const ConvexHull& hull, double error, int max_spheres);
/// Spheres inside the hull (about grid points, of their depth), with a shortfall bound from a
/// grid of spacing h over the hull: the distance of each point to the spheres, plus h * sqrt(3)
/// / 2 (the distance to the spheres changes by at most the distance moved).
SphereCover insideHull(const ConvexHull& hull, double error, int max_spheres);

}  // namespace nidplan::motion
