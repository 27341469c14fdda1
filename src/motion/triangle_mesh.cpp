#include "nidplan/motion/triangle_mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

namespace nidplan::motion {

double TriangleMesh::volume() const {
  double v = 0.0;
  for (const auto& t : triangles)
    v += vertices[t[0]].dot(vertices[t[1]].cross(vertices[t[2]]));
  return v / 6.0;
}

Eigen::AlignedBox3d TriangleMesh::bounds() const {
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& p : vertices)
    box.extend(p);
  return box;
}

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  // the closest point by the Voronoi region of p (Ericson 5.1.5)
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0)
    return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3)
    return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0)
    return a + ab * (d1 / (d1 - d3));
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6)
    return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0)
    return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double pointTriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  return (p - closestPointOnTriangle(p, a, b, c)).norm();
}

Eigen::Vector3d ConvexHull::closestPoint(const Eigen::Vector3d& p) const {
  Eigen::Vector3d best = p;
  double d = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d q =
        closestPointOnTriangle(p, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]);
    if ((q - p).norm() < d)
      d = (q - p).norm(), best = q;
  }
  return best;
}

double ConvexHull::signedDistance(const Eigen::Vector3d& p) const {
  double above = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector4d& pl : planes)
    above = std::max(above, pl.head<3>().dot(p) - pl[3]);
  if (above <= 0.0)
    return above;  // inside: the nearest face plane is the nearest boundary
  double d = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles)
    d = std::min(
        d, pointTriangleDistance(p, mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]));
  return d;
}

double ConvexHull::reach(const Eigen::Vector3d& u) const {
  double r = 0.0;
  for (const Eigen::Vector3d& v : mesh.vertices)
    r = std::max(r, std::abs(u.dot(v)));
  return r;
}

double ConvexHull::radius() const {
  double r = 0.0;
  for (const Eigen::Vector3d& v : mesh.vertices)
    r = std::max(r, v.norm());
  return r;
}

namespace {

struct Face {
  int a, b, c;
  Eigen::Vector3d n;
  double d;
};

Face faceOf(const std::vector<Eigen::Vector3d>& p, int a, int b, int c,
            const Eigen::Vector3d& inside) {
  Face f{a, b, c, (p[b] - p[a]).cross(p[c] - p[a]), 0.0};
  const double len = f.n.norm();
  f.n = len > 0 ? Eigen::Vector3d(f.n / len) : Eigen::Vector3d::UnitZ();
  f.d = f.n.dot(p[a]);
  if (f.n.dot(inside) > f.d) {  // wound inwards: turn it round
    std::swap(f.b, f.c);
    f.n = -f.n;
    f.d = -f.d;
  }
  return f;
}

// Four points that span a tetrahedron of the largest extent found cheaply: the two extreme
// along the widest axis, the farthest from their line, the farthest from their plane.
std::array<int, 4> firstTetrahedron(const std::vector<Eigen::Vector3d>& p, double eps) {
  int lo = 0, hi = 0, axis = 0;
  double widest = -1.0;
  for (int k = 0; k < 3; ++k) {
    int l = 0, h = 0;
    for (int i = 1; i < static_cast<int>(p.size()); ++i) {
      if (p[i][k] < p[l][k])
        l = i;
      if (p[i][k] > p[h][k])
        h = i;
    }
    if (p[h][k] - p[l][k] > widest) {
      widest = p[h][k] - p[l][k];
      lo = l, hi = h, axis = k;
    }
  }
  (void)axis;
  const Eigen::Vector3d dir = (p[hi] - p[lo]).normalized();
  int third = -1, fourth = -1;
  double best = eps;
  for (int i = 0; i < static_cast<int>(p.size()); ++i) {
    const double d = (p[i] - p[lo]).cross(dir).norm();
    if (d > best)
      best = d, third = i;
  }
  if (widest <= eps || third < 0)
    throw std::invalid_argument("the mesh's points lie on one line: it encloses no volume");
  const Eigen::Vector3d n = (p[hi] - p[lo]).cross(p[third] - p[lo]).normalized();
  best = eps;
  for (int i = 0; i < static_cast<int>(p.size()); ++i) {
    const double d = std::abs(n.dot(p[i] - p[lo]));
    if (d > best)
      best = d, fourth = i;
  }
  if (fourth < 0)
    throw std::invalid_argument("the mesh's points lie in one plane: it encloses no volume");
  return {lo, hi, third, fourth};
}

}  // namespace

ConvexHull convexHull(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4)
    throw std::invalid_argument("a mesh needs at least 4 points to enclose a volume");
  Eigen::AlignedBox3d box;
  for (const Eigen::Vector3d& q : points)
    box.extend(q);
  const double eps = 1e-9 * std::max(1e-3, box.diagonal().norm());
  const std::array<int, 4> t = firstTetrahedron(points, eps);
  const Eigen::Vector3d inside = 0.25 * (points[t[0]] + points[t[1]] + points[t[2]] + points[t[3]]);
  std::vector<Face> faces;
  for (const auto& [a, b, c] : {std::array<int, 3>{t[0], t[1], t[2]},
                                {t[0], t[1], t[3]},
                                {t[0], t[2], t[3]},
                                {t[1], t[2], t[3]}})
    faces.push_back(faceOf(points, a, b, c, inside));
  // Beneath-beyond: each point outside the current hull replaces the faces it sees by a cone
  // from itself to their horizon (the edges between a seen and an unseen face).
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    const Eigen::Vector3d& q = points[i];
    std::map<std::pair<int, int>, int> seen_edges;
    std::vector<Face> kept;
    for (const Face& f : faces) {
      if (f.n.dot(q) - f.d > eps) {
        for (const auto& e : {std::pair{f.a, f.b}, {f.b, f.c}, {f.c, f.a}})
          seen_edges[e] = 1;
      } else {
        kept.push_back(f);
      }
    }
    if (seen_edges.empty())
      continue;
    for (const auto& [e, one] : seen_edges)
      if (!seen_edges.count({e.second, e.first}))
        kept.push_back(faceOf(points, e.first, e.second, i, inside));
    faces = std::move(kept);
  }
  ConvexHull hull;
  std::map<int, int> index;  // point -> hull vertex
  auto vertex = [&](int p) {
    auto [it, added] = index.emplace(p, static_cast<int>(hull.mesh.vertices.size()));
    if (added)
      hull.mesh.vertices.push_back(points[p]);
    return it->second;
  };
  for (const Face& f : faces) {
    hull.mesh.triangles.push_back({vertex(f.a), vertex(f.b), vertex(f.c)});
    hull.planes.emplace_back(f.n.x(), f.n.y(), f.n.z(), f.d);
  }
  return hull;
}

MeshShape makeMeshShape(TriangleMesh mesh, std::string uri, std::string file) {
  MeshShape s;
  s.uri = std::move(uri);
  s.file = std::move(file);
  s.hull = convexHull(mesh.vertices);
  s.mesh = std::move(mesh);
  // the deepest of a 16^3 grid's points: a ball of that radius lies in the hull
  const Eigen::AlignedBox3d box = s.hull.mesh.bounds();
  const int n = 16;
  for (int x = 0; x < n; ++x)
    for (int y = 0; y < n; ++y)
      for (int z = 0; z < n; ++z) {
        const Eigen::Vector3d f((x + 0.5) / n, (y + 0.5) / n, (z + 0.5) / n);
        const Eigen::Vector3d p = box.min() + f.cwiseProduct(box.diagonal());
        s.inner_radius = std::max(s.inner_radius, -s.hull.signedDistance(p));
      }
  return s;
}

}  // namespace nidplan::motion
