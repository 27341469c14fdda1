#pragma once
// FCL collision objects for the robot's links and the scene's objects: distances with witness
// points and normals, and collision checks behind a cull of cheap bounds. FCL stays inside the .cpp
// file (its headers are slow to compile).

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "nidplan/motion/kinematics.h"
#include "nidplan/motion/robot_model.h"
#include "nidplan/motion/scene.h"

namespace nidplan::motion {

/// One collision shape: of a link (link >= 0) or of a scene object (object >= 0).
struct Body {
  std::string name;  // link or object name
  int link = -1;
  int object = -1;
  CollisionShape shape;  // origin: in the link frame, or in the world for objects
};

/// Two bodies; `a` is always a link body, `b` a link body or an object body.
struct BodyPair {
  int a = -1;
  int b = -1;
};

/// The result of a distance query between the bodies of a pair, in the world frame.
struct Proximity {
  double distance = 0.0;                              // signed: < 0 when they penetrate
  Eigen::Vector3d point_a = Eigen::Vector3d::Zero();  // witness point on body a
  Eigen::Vector3d point_b = Eigen::Vector3d::Zero();  // witness point on body b
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  // unit; d grows when a moves along it
};

class CollisionWorld {
 public:
  /// Bodies for every shape of every link and every object; an object with role held is a
  /// body of the link holding it (at its held_offset). The pairs to check are all link-object
  /// pairs and the link-link pairs on different links that are not adjacent.
  /// Adjacent: parent and child, where links without shapes are skipped over and links joined
  /// by fixed joints count as one.
  CollisionWorld(const RobotModel& robot, const std::vector<SceneObject>& objects);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// Moves the link bodies to the poses of `kin` (which must be of the same robot).
  void update(const Kinematics& kin);

  int bodyCount() const { return static_cast<int>(bodies_.size()); }
  const Body& body(int i) const { return bodies_[i]; }
  /// Index of the (first) body of a scene object / of a link; -1 if none.
  int objectBody(const std::string& name) const;
  int linkBody(const std::string& name) const;
  /// The current world pose of a body.
  Eigen::Isometry3d bodyPose(int i) const;

  const std::vector<BodyPair>& linkObjectPairs() const { return link_object_pairs_; }
  const std::vector<BodyPair>& linkLinkPairs() const { return link_link_pairs_; }
  /// Removes every pair between a link and an object, e.g. the hand's links and the object it
  /// grasps, which it must touch. Names that do not exist are ignored.
  void allowContact(const std::string& link, const std::string& object);
  /// Removes the pairs of the bodies named `name` with every body they touch at the current
  /// poses: a held object and the fingers holding it touch by construction.
  void ignoreCurrentContacts(const std::string& name);

  /// GJK's stopping tolerance. FCL's default, 1e-6, leaves errors of about 2e-4 m between a
  /// cylinder and a box, enough to spoil AICO's collision gradients on the grasp scenarios;
  /// 1e-9 makes them about 1e-9 m at about 1.6 times the cost of 1e-7, the default here.
  void setDistanceTolerance(double tolerance) { distance_tolerance_ = tolerance; }
  double distanceTolerance() const { return distance_tolerance_; }

  /// Signed distance with witness points (FCL, GJK/EPA via libccd).
  Proximity distance(const BodyPair& pair) const;
  /// How many distance() queries this world has answered: FCL narrow-phase calls, the main
  /// cost of a motion plan (bench/fcl_distance.cpp).
  std::uint64_t distanceQueries() const { return distance_queries_; }
  bool inCollision(const BodyPair& pair) const;
  /// A lower bound of the distance from the bodies' bounding spheres, bounding capsules and
  /// axis-aligned bounding boxes, and the gap between their extents along the pair's last
  /// normal from distance() and along the line between the capsules' axes; cheap.
  double boundDistance(const BodyPair& pair) const;
  /// Pairs (link-object first, then link-link) whose distance is below `margin`: the pairs
  /// whose boundDistance() is below it go to FCL's narrow phase. The hinge costs and measures
  /// over these pairs are zero beyond the margin, so culling changes no result.
  std::vector<std::pair<BodyPair, Proximity>> closePairs(double margin) const;
  /// Whether any checked pair collides: the link-object pairs, then the link-link pairs, each
  /// through FCL's narrow phase unless its lower bound holds it apart.
  bool anyCollision() const;

 private:
  /// boundDistance(), but returns as soon as a bound reaches `enough`.
  double lowerBound(const BodyPair& pair, double enough) const;
  /// Whether the bounding spheres alone hold the pair `enough` apart, with room to spare, so
  /// that lowerBound(pair, enough) >= enough for certain; decided without a square root.
  bool spheresApart(const BodyPair& pair, double enough) const;
  /// Keeps FCL's normal of the pair for lowerBound(). Queries are therefore not safe from
  /// several threads on one world (nor is giving FCL a moved body's pose, done when first needed).
  void rememberNormal(const BodyPair& pair, const Eigen::Vector3d& normal) const;
  /// FCL's AABB of body i, computed when first needed after the body moved.
  void refreshAabb(int i) const;
  struct Fcl;
  std::vector<Body> bodies_;
  std::vector<BodyPair> link_object_pairs_;
  std::vector<BodyPair> link_link_pairs_;
  std::unique_ptr<Fcl> fcl_;
  double distance_tolerance_ = 1e-7;
  mutable std::uint64_t distance_queries_ = 0;
};

}  // namespace nidplan::motion
