#include "nidplan/motion/collision_world.h"

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "fcl_geometry.h"

namespace nidplan::motion {

struct CollisionWorld::Fcl {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;  // one per body
  // a mesh body's triangles, for the collision verdicts; null for primitives (objects[i] is
  // exact) — objects[i] is then the mesh's convex hull, for distances
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> exact;
  std::vector<double> radius;  // of each body's bounding sphere about its centre
  // Each body's world pose, as FCL holds it, kept here so that the cull reads it without
  // calls into FCL.
  std::vector<Eigen::Vector3d> centre;
  std::vector<Eigen::Matrix3d> rotation;
  // normals[a * bodies + b]: the last normal FCL gave for the pair, in the world frame for a
  // link-object pair and in a's frame for a link-link pair (their relative pose changes
  // slowly); zero if none yet. Only a direction to try in the cull: any direction gives a
  // valid bound.
  std::vector<Eigen::Vector3d> normals;
  std::vector<char> aabb_stale;  // a link body moved since FCL last computed its AABB
  // A link body moved since FCL's objects were given its pose: most poses are only culled,
  // so FCL gets a pose when a query first needs it.
  std::vector<char> pose_stale;

  // Body i's FCL object (and its triangles) at its current pose.
  fcl::CollisionObjectd* posed(int i) {
    if (pose_stale[i]) {
      fcl::Transform3d pose = fcl::Transform3d::Identity();
      pose.linear() = rotation[i];
      pose.translation() = centre[i];
      objects[i]->setTransform(pose);
      if (exact[i])
        exact[i]->setTransform(pose);
      pose_stale[i] = 0;
    }
    return objects[i].get();
  }
  // The object whose overlap with another is a collision: a mesh's triangles, else the shape.
  fcl::CollisionObjectd* verdictObject(int body) {
    posed(body);
    return exact[body] ? exact[body].get() : objects[body].get();
  }
  bool collide(int a, int b) {
    fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    return fcl::collide(verdictObject(a), verdictObject(b), request, result) > 0;
  }
};

namespace {

// The link that carries `link` rigidly: the nearest ancestor reached through fixed joints only.
int rigidRoot(const RobotModel& robot, int link) {
  while (robot.link(link).parent_joint >= 0 &&
         robot.joint(robot.link(link).parent_joint).type == JointType::Fixed)
    link = robot.link(link).parent_link;
  return link;
}

// The nearest rigid group above `link` across one moving joint that has shapes, skipping
// groups without shapes; -1 if none.
int shapedParentGroup(const RobotModel& robot, const std::vector<char>& group_has_shapes,
                      int link) {
  int g = rigidRoot(robot, link);
  while (robot.link(g).parent_link >= 0) {
    g = rigidRoot(robot, robot.link(g).parent_link);
    if (group_has_shapes[g])
      return g;
  }
  return -1;
}

// The vector between the closest points of segments p0-p1 and q0-q1, from the second to the
// first (Ericson, Real-Time Collision Detection, section 5.1.9, clamped closest points).
Eigen::Vector3d segmentGap(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1,
                           const Eigen::Vector3d& q0, const Eigen::Vector3d& q1) {
  const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a <= 1e-18 && e <= 1e-18)
    return r;
  if (a <= 1e-18) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= 1e-18) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 1e-18 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1.0) {
        t = 1.0;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p0 + d1 * s) - (q0 + d2 * t);
}

// A capsule that holds the shape: a segment (in the world) and a radius.
struct Capsule {
  Eigen::Vector3d a, b;
  double radius;
};

Capsule boundingCapsule(const CollisionShape& shape, const Eigen::Vector3d& c,
                        const Eigen::Matrix3d& rotation) {
  switch (shape.kind) {
    case CollisionShape::Kind::Cylinder: {
      const Eigen::Vector3d half = rotation.col(2) * (0.5 * shape.size.y());
      return {c - half, c + half, shape.size.x()};
    }
    case CollisionShape::Kind::Sphere:
      return {c, c, shape.size.x()};
    case CollisionShape::Kind::Mesh:
      return {c, c, shape.mesh->hull.radius()};
    case CollisionShape::Kind::Box:
      break;
  }
  return {c, c, 0.5 * shape.size.norm()};
}

// How far the shape reaches from its centre along the unit world direction u (its support
// function, minus u . centre). Shapes are symmetric about their centre, so this is the same
// for -u; a mesh's hull is not, and gives the larger of the two.
double supportExtent(const CollisionShape& shape, const Eigen::Matrix3d& rotation,
                     const Eigen::Vector3d& u) {
  const Eigen::Vector3d l = rotation.transpose() * u;
  switch (shape.kind) {
    case CollisionShape::Kind::Box:
      return 0.5 * (shape.size.array() * l.array().abs()).sum();
    case CollisionShape::Kind::Cylinder:
      return 0.5 * shape.size.y() * std::abs(l.z()) +
             shape.size.x() * std::sqrt(std::max(0.0, 1.0 - l.z() * l.z()));
    case CollisionShape::Kind::Sphere:
      return shape.size.x();
    case CollisionShape::Kind::Mesh:
      return shape.mesh->hull.reach(l);
  }
  return INFINITY;
}

}  // namespace

CollisionWorld::CollisionWorld(const RobotModel& robot, const std::vector<SceneObject>& objects)
    : fcl_(std::make_unique<Fcl>()) {
  for (int l = 0; l < robot.linkCount(); ++l)
    for (const CollisionShape& s : robot.link(l).shapes)
      bodies_.push_back(Body{robot.link(l).name, l, -1, s});
  // A held object moves with its link: a body of that link, named after the object.
  for (const SceneObject& o : objects)
    if (o.role == ObjectRole::Held && o.held_by >= 0 && o.held_by < robot.linkCount()) {
      CollisionShape shape = o.shape;
      shape.origin = o.held_offset;
      bodies_.push_back(Body{o.name, o.held_by, -1, shape});
    }
  const int link_bodies = static_cast<int>(bodies_.size());
  for (std::size_t o = 0; o < objects.size(); ++o)
    if (objects[o].role != ObjectRole::Held)
      bodies_.push_back(Body{objects[o].name, -1, static_cast<int>(o), objects[o].shape});

  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    auto obj = std::make_unique<fcl::CollisionObjectd>(fclGeometry(bodies_[i].shape));
    if (bodies_[i].object >= 0) {
      obj->setTransform(bodies_[i].shape.origin);
      obj->computeAABB();
    }
    fcl_->objects.push_back(std::move(obj));
    std::unique_ptr<fcl::CollisionObjectd> exact;
    if (auto triangles = fclExactGeometry(bodies_[i].shape))
      exact = std::make_unique<fcl::CollisionObjectd>(triangles);
    fcl_->exact.push_back(std::move(exact));
  }

  // Adjacency between rigid groups of links.
  std::vector<char> group_has_shapes(robot.linkCount(), 0);
  for (int l = 0; l < robot.linkCount(); ++l)
    if (!robot.link(l).shapes.empty())
      group_has_shapes[rigidRoot(robot, l)] = 1;
  auto adjacent = [&](int la, int lb) {
    const int ga = rigidRoot(robot, la), gb = rigidRoot(robot, lb);
    return ga == gb || shapedParentGroup(robot, group_has_shapes, la) == gb ||
           shapedParentGroup(robot, group_has_shapes, lb) == ga;
  };

  for (int a = 0; a < link_bodies; ++a) {
    for (int b = link_bodies; b < bodyCount(); ++b) {
      link_object_pairs_.push_back({a, b});
    }
    for (int b = a + 1; b < link_bodies; ++b) {
      if (adjacent(bodies_[a].link, bodies_[b].link))
        continue;
      link_link_pairs_.push_back({a, b});
    }
  }

  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    fcl_->radius.push_back(boundingRadius(bodies_[i].shape));
    fcl_->centre.push_back(fcl_->objects[i]->getTranslation());
    fcl_->rotation.push_back(fcl_->objects[i]->getRotation());
  }
  fcl_->normals.assign(bodies_.size() * bodies_.size(), Eigen::Vector3d::Zero());
  fcl_->aabb_stale.assign(bodies_.size(), 0);
  fcl_->pose_stale.assign(bodies_.size(), 0);
}

CollisionWorld::~CollisionWorld() = default;

void CollisionWorld::ignoreCurrentContacts(const std::string& name) {
  auto touching = [&](const BodyPair& p) {
    return (bodies_[p.a].name == name || bodies_[p.b].name == name) && distance(p).distance <= 0.0;
  };
  for (std::vector<BodyPair>* pairs : {&link_object_pairs_, &link_link_pairs_}) {
    std::vector<BodyPair> kept;
    for (const BodyPair& p : *pairs)
      if (!touching(p))
        kept.push_back(p);
    *pairs = std::move(kept);
  }
}

void CollisionWorld::refreshAabb(int i) const {
  if (!fcl_->aabb_stale[i])
    return;
  fcl_->posed(i)->computeAABB();
  fcl_->aabb_stale[i] = 0;
}

void CollisionWorld::update(const Kinematics& kin) {
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const Body& b = bodies_[i];
    if (b.link < 0)
      continue;
    const Eigen::Isometry3d pose = kin.linkPose(b.link) * b.shape.origin;
    fcl_->pose_stale[i] = 1;
    fcl_->aabb_stale[i] = 1;
    fcl_->centre[i] = pose.translation();
    fcl_->rotation[i] = pose.linear();
  }
}

int CollisionWorld::objectBody(const std::string& name) const {
  for (int i = 0; i < bodyCount(); ++i)
    if (bodies_[i].object >= 0 && bodies_[i].name == name)
      return i;
  return -1;
}

int CollisionWorld::linkBody(const std::string& name) const {
  for (int i = 0; i < bodyCount(); ++i)
    if (bodies_[i].link >= 0 && bodies_[i].name == name)
      return i;
  return -1;
}

Eigen::Isometry3d CollisionWorld::bodyPose(int i) const {
  return Eigen::Isometry3d(fcl_->posed(i)->getTransform().matrix());
}

void CollisionWorld::allowContact(const std::string& link, const std::string& object) {
  auto match = [&](const BodyPair& p) {
    return bodies_[p.a].name == link && bodies_[p.b].object >= 0 && bodies_[p.b].name == object;
  };
  link_object_pairs_.erase(
      std::remove_if(link_object_pairs_.begin(), link_object_pairs_.end(), match),
      link_object_pairs_.end());
}

Proximity CollisionWorld::distance(const BodyPair& pair) const {
  ++distance_queries_;
  fcl::CollisionObjectd* oa = fcl_->posed(pair.a);
  fcl::CollisionObjectd* ob = fcl_->posed(pair.b);
  Proximity p;
  // Separated bodies: GJK distance. FCL's signed distance (its own EPA) is avoided: in Debian's
  // libfcl 0.7 it aborts on an internal assertion for some penetrating cylinder pairs.
  fcl::DistanceRequestd request(true);
  request.gjk_solver_type = fcl::GST_LIBCCD;
  request.distance_tolerance = distance_tolerance_;
  fcl::DistanceResultd result;
  fcl::distance(oa, ob, request, result);
  if (result.min_distance > 0) {
    p.distance = result.min_distance;
    p.point_a = result.nearest_points[0];
    p.point_b = result.nearest_points[1];
    const Eigen::Vector3d n = p.point_a - p.point_b;
    p.normal = n.norm() > 1e-12
                   ? Eigen::Vector3d(n.normalized())
                   : Eigen::Vector3d((oa->getTranslation() - ob->getTranslation()).normalized());
    rememberNormal(pair, p.normal);
    return p;
  }
  // Touching or penetrating: the deepest contact from the collision query (libccd's EPA).
  // Its normal points from a to b; both witness points are taken at the contact position.
  fcl::CollisionRequestd creq(1, true);
  creq.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::CollisionResultd cres;
  fcl::collide(oa, ob, creq, cres);
  p.distance = 0.0;
  p.normal = oa->getTranslation() - ob->getTranslation();
  p.normal =
      p.normal.norm() > 0 ? Eigen::Vector3d(p.normal.normalized()) : Eigen::Vector3d::UnitZ();
  p.point_a = p.point_b = 0.5 * (oa->getTranslation() + ob->getTranslation());
  if (cres.numContacts() > 0) {
    const fcl::Contactd& c = cres.getContact(0);
    p.distance = -c.penetration_depth;
    if (c.normal.norm() > 0)
      p.normal = -c.normal.normalized();
    p.point_a = p.point_b = c.pos;
  }
  rememberNormal(pair, p.normal);
  return p;
}

void CollisionWorld::rememberNormal(const BodyPair& pair, const Eigen::Vector3d& normal) const {
  const bool link_link = bodies_[pair.b].link >= 0;
  fcl_->normals[pair.a * bodies_.size() + pair.b] =
      link_link ? Eigen::Vector3d(fcl_->objects[pair.a]->getRotation().transpose() * normal)
                : normal;
}

bool CollisionWorld::inCollision(const BodyPair& pair) const {
  return fcl_->collide(pair.a, pair.b);
}

double CollisionWorld::boundDistance(const BodyPair& pair) const {
  return lowerBound(pair, INFINITY);
}

// Each bound below holds the bodies apart by at least its value; the cheapest come first.
// Along a unit direction u the gap between the bodies' extents, |u . (c_a - c_b)| - s_a(u) -
// s_b(u), is a separating-axis bound; it is tight for u near FCL's last normal of the pair
// (the poses change little between queries) and for u between the closest points of the axes.
double CollisionWorld::lowerBound(const BodyPair& pair, double enough) const {
  const Eigen::Vector3d& ca_centre = fcl_->centre[pair.a];
  const Eigen::Matrix3d& ra = fcl_->rotation[pair.a];
  const Eigen::Matrix3d& rb = fcl_->rotation[pair.b];
  const CollisionShape& sa = bodies_[pair.a].shape;
  const CollisionShape& sb = bodies_[pair.b].shape;
  const Eigen::Vector3d d = ca_centre - fcl_->centre[pair.b];
  const double spheres = fcl_->radius[pair.a] + fcl_->radius[pair.b];
  double bound = d.norm() - spheres;  // the bounding spheres decide most pairs
  if (bound >= enough)
    return bound;
  auto alongAxis = [&](const Eigen::Vector3d& u) {
    return std::abs(u.dot(d)) - supportExtent(sa, ra, u) - supportExtent(sb, rb, u);
  };
  const Eigen::Vector3d& n = fcl_->normals[pair.a * bodies_.size() + pair.b];
  if (n.squaredNorm() > 0) {
    const bool link_link = bodies_[pair.b].link >= 0;
    bound = std::max(bound, alongAxis(link_link ? Eigen::Vector3d(ra * n) : n));
    if (bound >= enough)
      return bound;
  }
  // The AABBs of tilted cylinders are loose; their bounding capsules are tight.
  const Capsule ca = boundingCapsule(sa, ca_centre, ra);
  const Capsule cb = boundingCapsule(sb, fcl_->centre[pair.b], rb);
  const Eigen::Vector3d gap = segmentGap(ca.a, ca.b, cb.a, cb.b);
  const double g = gap.norm();
  bound = std::max(bound, g - ca.radius - cb.radius);
  if (g > 1e-9)
    bound = std::max(bound, alongAxis(gap / g));
  if (bound >= enough)
    return bound;
  refreshAabb(pair.a);
  refreshAabb(pair.b);
  return std::max(bound,
                  fcl_->objects[pair.a]->getAABB().distance(fcl_->objects[pair.b]->getAABB()));
}

// The cull's first test, inlined where it decides most pairs (87% in a grasp plan). Squared
// lengths spare the square root; the factor keeps the rounding of the two forms from ever
// letting this skip a pair that lowerBound() would pass, so the cull decides as before.
bool CollisionWorld::spheresApart(const BodyPair& pair, double enough) const {
  const double reach = enough + fcl_->radius[pair.a] + fcl_->radius[pair.b];
  return reach > 0 &&
         (fcl_->centre[pair.a] - fcl_->centre[pair.b]).squaredNorm() > reach * reach * (1 + 1e-9);
}

std::vector<std::pair<BodyPair, Proximity>> CollisionWorld::closePairs(double margin) const {
  std::vector<std::pair<BodyPair, Proximity>> close;
  for (const auto* pairs : {&link_object_pairs_, &link_link_pairs_}) {
    for (const BodyPair& pair : *pairs) {
      if (spheresApart(pair, margin) || lowerBound(pair, margin) >= margin)
        continue;
      Proximity p = distance(pair);
      if (p.distance < margin)
        close.emplace_back(pair, p);
    }
  }
  return close;
}

bool CollisionWorld::anyCollision() const {
  // Pair by pair, each culled as the link-link pairs are, rather than through FCL's broad phase:
  // refitting its tree at every configuration cost more than the culls it saved.
  for (const auto* pairs : {&link_object_pairs_, &link_link_pairs_})
    for (const BodyPair& pair : *pairs)
      if (!spheresApart(pair, 0.0) && lowerBound(pair, 0.0) <= 0 && inCollision(pair))
        return true;
  return false;
}

}  // namespace nidplan::motion
