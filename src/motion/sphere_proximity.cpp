#include "nidplan/motion/sphere_proximity.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "nidplan/motion/sphere_distance.h"

namespace nidplan::motion {

SphereProximity::SphereProximity(const CollisionWorld& world, double error)
    : world_(&world), error_(error) {
  const int n = world.bodyCount();
  covers_.resize(n);
  inner_.resize(n);
  bound_centre_.assign(n, Eigen::Vector3d::Zero());
  bound_radius_.assign(n, 0.0);
  world_spheres_.resize(2 * n);
  posed_stamp_.assign(2 * n, 0);
  for (int i = 0; i < n; ++i) {
    const Body& b = world.body(i);
    if (b.link >= 0) {
      covers_[i] = coverShape(b.shape, error);
      inner_[i] = insideShape(b.shape, error);
      world_spheres_[2 * i] = covers_[i].spheres;
      world_spheres_[2 * i + 1] = inner_[i].spheres;
      // the outer cover's bound holds the inner cover too, which lies inside the shape
      bound_radius_[i] = covers_[i].bound_radius;
    } else {
      bound_centre_[i] = b.shape.origin.translation();
      bound_radius_[i] = boundingRadius(b.shape);
    }
  }
}

void SphereProximity::pose(const Kinematics& kin) const {
  ++stamp_;
  for (int i = 0; i < world_->bodyCount(); ++i) {
    const int link = world_->body(i).link;
    if (link >= 0)
      bound_centre_[i] = kin.linkPose(link) * covers_[i].bound_centre;
  }
}

const std::vector<CoverSphere>& SphereProximity::worldSpheres(const Kinematics& kin, int i,
                                                              bool inner) const {
  const int slot = 2 * i + (inner ? 1 : 0);
  std::vector<CoverSphere>& out = world_spheres_[slot];
  if (posed_stamp_[slot] != stamp_) {
    const Eigen::Isometry3d& pose = kin.linkPose(world_->body(i).link);
    const std::vector<CoverSphere>& local = (inner ? inner_ : covers_)[i].spheres;
    for (std::size_t k = 0; k < local.size(); ++k)
      out[k].centre = pose * local[k].centre;
    posed_stamp_[slot] = stamp_;
  }
  return out;
}

Proximity SphereProximity::nearest(const Kinematics& kin, const BodyPair& pair,
                                   double margin) const {
  Proximity best;
  best.distance = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d& b_centre = bound_centre_[pair.b];
  const double b_radius = bound_radius_[pair.b];
  const Body& b = world_->body(pair.b);
  // Link-link: the nearest pair of spheres by their scalar distance first, then its witnesses.
  const CoverSphere* best_a = nullptr;
  const CoverSphere* best_b = nullptr;
  const bool link_link = b.link >= 0;
  // Spheres are passed over by squared distances, without a square root, when they cannot come
  // nearer than the margin or the best so far.
  auto beyond = [](const Eigen::Vector3d& u, const Eigen::Vector3d& v, double reach) {
    return reach > 0.0 && (u - v).squaredNorm() >= reach * reach;
  };
  for (const CoverSphere& sa : worldSpheres(kin, pair.a, link_link)) {
    // b's bounding sphere bounds this sphere's distance to all of b from below
    if (beyond(sa.centre, b_centre, std::min(margin, best.distance) + sa.radius + b_radius))
      continue;
    if (!link_link) {
      ++queries_;
      const Proximity p = sphereToShape(sa.centre, sa.radius, b.shape);
      if (p.distance < best.distance)
        best = p;
      continue;
    }
    for (const CoverSphere& sb : worldSpheres(kin, pair.b, true)) {
      if (beyond(sa.centre, sb.centre, std::min(margin, best.distance) + sa.radius + sb.radius))
        continue;
      ++queries_;
      const double d = (sa.centre - sb.centre).norm() - sa.radius - sb.radius;
      if (d < best.distance) {
        best.distance = d;
        best_a = &sa;
        best_b = &sb;
      }
    }
  }
  if (best_a)
    best = sphereToSphere(best_a->centre, best_a->radius, best_b->centre, best_b->radius);
  return best;
}

Proximity SphereProximity::distance(const Kinematics& kin, const BodyPair& pair) const {
  pose(kin);
  return nearest(kin, pair, std::numeric_limits<double>::infinity());
}

void SphereProximity::closePairs(const Kinematics& kin, double margin,
                                 std::vector<std::pair<BodyPair, Proximity>>& close) const {
  pose(kin);
  close.clear();
  for (const auto* pairs : {&world_->linkObjectPairs(), &world_->linkLinkPairs()}) {
    for (const BodyPair& pair : *pairs) {
      const double reach = margin + bound_radius_[pair.a] + bound_radius_[pair.b];
      if ((bound_centre_[pair.a] - bound_centre_[pair.b]).squaredNorm() >= reach * reach)
        continue;
      // The link's bounding sphere against the object's exact shape: a large box (the table)
      // has a bounding sphere that nearly every link enters.
      const Body& b = world_->body(pair.b);
      if (b.link < 0 &&
          sphereToShape(bound_centre_[pair.a], bound_radius_[pair.a], b.shape).distance >= margin)
        continue;
      Proximity p = nearest(kin, pair, margin);
      if (p.distance < margin)
        close.emplace_back(pair, p);
    }
  }
}

}  // namespace nidplan::motion
