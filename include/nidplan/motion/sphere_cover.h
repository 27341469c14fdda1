#pragma once
// Spheres that together hold a collision shape, with a bound on how far they stick out (the
// robot model of GPMP2 and CHOMP: spheres fixed to the links). A cylinder of radius r and
// length L gets k spheres on its axis, spacing s = L / k, radius R = sqrt(r^2 + s^2 / 4): each
// holds exactly one slab of thickness s. Each sphere's centre is the centre of a ball of
// radius min(r, s / 2) inside the cylinder, so no point of the cover is farther than
// R - min(r, s / 2) from the shape: that is the cover's excess. k is the least with
// R - r <= the requested error on the sides (k = ceil(L / (2 sqrt(2 r e + e^2)))); the flat
// ends stick out by R - s / 2, reported in the excess. A box gets a grid of cells, each held by
// its circumscribed sphere, refined until the excess meets the error. A sphere is itself.
// The inner cover (insideShape) is the other way round: spheres that never leave the shape, of
// radius rho = min(r, L / 2) along a cylinder's axis (a box's least half extent on a grid in its
// other two), so that the shape reaches at most `shortfall` beyond them. Between links the outer
// covers' flat-end bulges would touch across every joint; the inner ones never make a contact
// that is not there. A mesh is covered as its convex hull (mesh_cover.h): outer spheres each
// holding a grid cell's share of the hull, inner spheres about grid points of their depth.

#include <Eigen/Core>
#include <vector>

#include "nidplan/motion/robot_model.h"

namespace nidplan::motion {

struct CoverSphere {
  Eigen::Vector3d centre;  // in the frame the shape's origin is given in (its link's)
  double radius;
};

struct SphereCover {
  std::vector<CoverSphere> spheres;
  double excess = 0.0;     // no point of a sphere is farther than this from the shape
  double shortfall = 0.0;  // no point of the shape is farther than this from the spheres
  /// The sphere about `bound_centre` that holds every sphere of the cover.
  Eigen::Vector3d bound_centre = Eigen::Vector3d::Zero();
  double bound_radius = 0.0;
};

/// Covers `shape` (placed by its origin) so that its sides stick out by at most `error` (m),
/// `error` > 0; at most `max_spheres` spheres for a box (its excess then says what it reached).
SphereCover coverShape(const CollisionShape& shape, double error, int max_spheres = 64);
/// Spheres inside `shape`, spaced so that the grooves between them are at most `error` deep.
SphereCover insideShape(const CollisionShape& shape, double error);

}  // namespace nidplan::motion
