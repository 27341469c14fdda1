#include "nidplan/motion/sphere_distance.h"

#include <algorithm>
#include <cmath>

namespace nidplan::motion {

namespace {

// The sphere's part of the answer, once the nearest point of b and the normal are known.
Proximity withSphere(const Eigen::Vector3d& centre, double radius, double centre_distance,
                     const Eigen::Vector3d& point_b, const Eigen::Vector3d& normal) {
  Proximity p;
  p.distance = centre_distance - radius;
  p.normal = normal;
  p.point_b = point_b;
  p.point_a = centre - radius * normal;
  return p;
}

// Any unit vector perpendicular to the unit vector a.
Eigen::Vector3d perpendicular(const Eigen::Vector3d& a) {
  const Eigen::Vector3d other =
      std::abs(a.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return a.cross(other).normalized();
}

}  // namespace

Proximity sphereToSphere(const Eigen::Vector3d& centre, double radius, const Eigen::Vector3d& other,
                         double other_radius) {
  const Eigen::Vector3d v = centre - other;
  const double length = v.norm();
  const Eigen::Vector3d n = length > 1e-12 ? Eigen::Vector3d(v / length) : Eigen::Vector3d::UnitZ();
  return withSphere(centre, radius, length - other_radius, other + other_radius * n, n);
}

Proximity sphereToBox(const Eigen::Vector3d& centre, double radius, const Eigen::Isometry3d& pose,
                      const Eigen::Vector3d& size) {
  const Eigen::Matrix3d& R = pose.linear();
  const Eigen::Vector3d half = 0.5 * size;
  const Eigen::Vector3d q = R.transpose() * (centre - pose.translation());
  const Eigen::Vector3d clamped = q.cwiseMax(-half).cwiseMin(half);
  const Eigen::Vector3d delta = q - clamped;
  const double outside = delta.norm();
  if (outside > 0.0)
    return withSphere(centre, radius, outside, pose * clamped, R * (delta / outside));
  // Inside: the face nearest to the centre (Ericson 5.1.4 read the other way round).
  int face = 0;
  double depth = half.x() - std::abs(q.x());
  for (int k = 1; k < 3; ++k) {
    const double d = half[k] - std::abs(q[k]);
    if (d < depth) {
      depth = d;
      face = k;
    }
  }
  const double side = q[face] < 0.0 ? -1.0 : 1.0;
  Eigen::Vector3d on_face = q;
  on_face[face] = side * half[face];
  return withSphere(centre, radius, -depth, pose * on_face, side * R.col(face));
}

Proximity sphereToCylinder(const Eigen::Vector3d& centre, double radius,
                           const Eigen::Isometry3d& pose, double cylinder_radius, double length) {
  const Eigen::Vector3d a = pose.linear().col(2);
  const Eigen::Vector3d o = pose.translation();
  const double h = 0.5 * length;
  const Eigen::Vector3d v = centre - o;
  const double z = a.dot(v);
  const Eigen::Vector3d w = v - z * a;
  const double rho = w.norm();
  const Eigen::Vector3d u = rho > 1e-12 ? Eigen::Vector3d(w / rho) : perpendicular(a);
  // (rho, z) against the rectangle [0, cylinder_radius] x [-h, h] in the plane of a and u.
  const double nearest_rho = std::min(rho, cylinder_radius);
  const double nearest_z = std::clamp(z, -h, h);
  const double dr = rho - nearest_rho, dz = z - nearest_z;
  const double outside = std::hypot(dr, dz);
  if (outside > 0.0)
    return withSphere(centre, radius, outside, o + nearest_rho * u + nearest_z * a,
                      (dr * u + dz * a) / outside);
  const double to_side = cylinder_radius - rho, to_cap = h - std::abs(z);
  if (to_side <= to_cap)
    return withSphere(centre, radius, -to_side, o + cylinder_radius * u + z * a, u);
  const double side = z < 0.0 ? -1.0 : 1.0;
  return withSphere(centre, radius, -to_cap, o + w + side * h * a, side * a);
}

// To a mesh's convex hull: the nearest boundary point; inside, the normal is the nearest face's.
Proximity sphereToHull(const Eigen::Vector3d& centre, double radius, const Eigen::Isometry3d& pose,
                       const ConvexHull& hull) {
  const Eigen::Vector3d local = pose.inverse() * centre;
  const double d = hull.signedDistance(local);
  const Eigen::Vector3d q = hull.closestPoint(local);
  Eigen::Vector3d n = local - q;
  if (d <= 0.0 || n.norm() < 1e-12) {
    std::size_t nearest = 0;
    for (std::size_t k = 0; k < hull.planes.size(); ++k)
      if (hull.planes[k].head<3>().dot(local) - hull.planes[k][3] >
          hull.planes[nearest].head<3>().dot(local) - hull.planes[nearest][3])
        nearest = k;
    n = hull.planes[nearest].head<3>();
  }
  return withSphere(centre, radius, d, pose * q, pose.linear() * n.normalized());
}

Proximity sphereToShape(const Eigen::Vector3d& centre, double radius, const CollisionShape& shape) {
  switch (shape.kind) {
    case CollisionShape::Kind::Box:
      return sphereToBox(centre, radius, shape.origin, shape.size);
    case CollisionShape::Kind::Cylinder:
      return sphereToCylinder(centre, radius, shape.origin, shape.size.x(), shape.size.y());
    case CollisionShape::Kind::Mesh:
      return sphereToHull(centre, radius, shape.origin, shape.mesh->hull);
    case CollisionShape::Kind::Sphere:
      break;
  }
  return sphereToSphere(centre, radius, shape.origin.translation(), shape.size.x());
}

}  // namespace nidplan::motion
