#pragma once
// The proximity of the robot's links to the objects and to each other, made for speed: every
// link body covered by spheres (SphereCover), the objects kept exact, every distance in closed
// form (sphere_distance.h). A body pair's distance is the least over its spheres, so each pair
// of CollisionWorld gives at most one term, as with FCL. Against objects the links' outer
// covers serve: the distance is never above the exact one and at most the cover's excess below
// it. Between links the inner covers serve (their flat-end bulges would otherwise touch across
// the joints in every posture): never below the exact distance, at most both shortfalls above.
// Exact geometry stays where validity is decided (the measures, the collision-free verdict, OMPL,
// physics): this serves the cost.

#include <Eigen/Core>
#include <cstdint>
#include <utility>
#include <vector>

#include "nidplan/motion/collision_world.h"
#include "nidplan/motion/kinematics.h"
#include "nidplan/motion/sphere_cover.h"

namespace nidplan::motion {

class SphereProximity {
 public:
  /// Covers every link body of `world` with spheres that stick out at most `error` (m) on their
  /// sides. Reads the pairs to check from `world` at each call, so pairs removed later
  /// (allowContact, ignoreCurrentContacts) stay removed; `world` must outlive this.
  SphereProximity(const CollisionWorld& world, double error);

  double error() const { return error_; }
  /// The cover of body i (empty for an object body, which stays exact).
  const SphereCover& cover(int body) const { return covers_[body]; }
  /// Its inner cover, for the link-link pairs.
  const SphereCover& innerCover(int body) const { return inner_[body]; }
  /// How far body i's geometry against objects may stick out of its shape: its cover's excess;
  /// 0 for objects.
  double excess(int body) const { return covers_[body].excess; }
  /// How far body i's shape may reach beyond its geometry against other links.
  double shortfall(int body) const { return inner_[body].shortfall; }

  /// The distance of one pair at `kin`'s poses (CollisionWorld::distance in this geometry).
  Proximity distance(const Kinematics& kin, const BodyPair& pair) const;
  /// The world's pairs closer than `margin` at `kin`'s poses, link-object pairs first, into
  /// `close` (cleared first), as CollisionWorld::closePairs.
  void closePairs(const Kinematics& kin, double margin,
                  std::vector<std::pair<BodyPair, Proximity>>& close) const;
  /// Sphere-to-shape distances computed, for the benchmarks.
  std::uint64_t distanceQueries() const { return queries_; }

 private:
  /// Poses the bounding spheres of every body for a new configuration.
  void pose(const Kinematics& kin) const;
  /// The spheres of link body i's outer (or inner) cover in the world, computed once per
  /// configuration.
  const std::vector<CoverSphere>& worldSpheres(const Kinematics& kin, int i, bool inner) const;
  /// The least distance over the spheres of a to the exact body b, or to b's spheres; only
  /// spheres that may come closer than `margin` are measured. distance = +inf if none does.
  Proximity nearest(const Kinematics& kin, const BodyPair& pair, double margin) const;

  const CollisionWorld* world_;
  double error_;
  std::vector<SphereCover> covers_, inner_;
  // Each body's bounding sphere in the world at the current configuration; an object's is fixed.
  mutable std::vector<Eigen::Vector3d> bound_centre_;
  std::vector<double> bound_radius_;
  // [2 i] the outer, [2 i + 1] the inner cover of body i in the world
  mutable std::vector<std::vector<CoverSphere>> world_spheres_;
  mutable std::vector<std::uint64_t> posed_stamp_;  // the call whose poses world_spheres_ hold
  mutable std::uint64_t stamp_ = 0;                 // one per call: one configuration
  mutable std::uint64_t queries_ = 0;
};

}  // namespace nidplan::motion
