#pragma once
// A triangle mesh in its shape's frame, its convex hull, and the few measures of them the
// collision layers need: the volume (divergence theorem), the bounds, and how far a point lies
// inside or outside the hull.

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace nidplan::motion {

struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside

  /// The enclosed volume (the sum of the signed tetrahedra from the origin); meaningful for a
  /// closed mesh.
  double volume() const;
  Eigen::AlignedBox3d bounds() const;
};

/// A convex polytope: its boundary as triangles and one outward plane per triangle.
struct ConvexHull {
  TriangleMesh mesh;
  std::vector<Eigen::Vector4d> planes;  // n.x n.y n.z d, with n . p <= d inside, |n| = 1

  /// The signed distance of p to the hull's boundary when p is inside (negative: minus the
  /// depth) and the exact distance to the hull when it is outside.
  double signedDistance(const Eigen::Vector3d& p) const;
  /// The point of the hull's boundary nearest to p.
  Eigen::Vector3d closestPoint(const Eigen::Vector3d& p) const;
  /// max over the hull's vertices of |u . v|: how far it reaches from its frame's origin along
  /// u or -u.
  double reach(const Eigen::Vector3d& u) const;
  /// The largest distance of a vertex from the frame's origin.
  double radius() const;
};

/// The convex hull of `points` (an incremental hull; Preparata and Hong's beneath-beyond).
/// std::invalid_argument if the points span no volume (fewer than 4, or all in one plane).
ConvexHull convexHull(const std::vector<Eigen::Vector3d>& points);

/// The point of the triangle abc nearest to p (Ericson, Real-Time Collision Detection, 5.1.5),
/// and its distance.
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c);
double pointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/// A robot link's mesh as read from its file and scaled, with its hull and what the layers
/// derive from it once.
struct MeshShape {
  std::string uri;   // as the URDF wrote it
  std::string file;  // the file it resolved to
  TriangleMesh mesh;
  ConvexHull hull;
  /// The radius of a ball inside the hull (about the deepest point of a grid over it): twice
  /// it is a lower bound of the hull's thinnest width.
  double inner_radius = 0.0;
};

/// The hull and inner radius of `mesh`; std::invalid_argument as convexHull.
MeshShape makeMeshShape(TriangleMesh mesh, std::string uri, std::string file);

}  // namespace nidplan::motion
