#include "mesh_cover.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

namespace nidplan::motion {
namespace {

using Segment = std::pair<Eigen::Vector3d, Eigen::Vector3d>;

// The part of segment a-b where every n . p <= d holds (Cyrus-Beck clipping); false if none.
bool clip(const std::vector<Eigen::Vector4d>& halfspaces, Segment& s) {
  double t0 = 0.0, t1 = 1.0;
  const Eigen::Vector3d dir = s.second - s.first;
  for (const Eigen::Vector4d& h : halfspaces) {
    const double num = h[3] - h.head<3>().dot(s.first), den = h.head<3>().dot(dir);
    if (std::abs(den) < 1e-15) {
      if (num < 0)
        return false;
      continue;
    }
    const double t = num / den;
    if (den > 0)
      t1 = std::min(t1, t);
    else
      t0 = std::max(t0, t);
    if (t0 > t1)
      return false;
  }
  s = {s.first + t0 * dir, s.first + t1 * dir};
  return true;
}

std::vector<Eigen::Vector4d> boxHalfspaces(const Eigen::AlignedBox3d& box) {
  std::vector<Eigen::Vector4d> h;
  for (int k = 0; k < 3; ++k) {
    Eigen::Vector3d n = Eigen::Vector3d::Zero();
    n[k] = 1;
    h.emplace_back(n.x(), n.y(), n.z(), box.max()[k]);
    h.emplace_back(-n.x(), -n.y(), -n.z(), -box.min()[k]);
  }
  return h;
}

std::vector<Segment> boxEdges(const Eigen::AlignedBox3d& box) {
  std::vector<Segment> edges;
  for (int k = 0; k < 3; ++k)
    for (int i = 0; i < 4; ++i) {
      Eigen::Vector3d a = box.min(), b;
      a[(k + 1) % 3] = i & 1 ? box.max()[(k + 1) % 3] : box.min()[(k + 1) % 3];
      a[(k + 2) % 3] = i & 2 ? box.max()[(k + 2) % 3] : box.min()[(k + 2) % 3];
      b = a;
      b[k] = box.max()[k];
      edges.emplace_back(a, b);
    }
  return edges;
}

std::vector<Segment> hullEdges(const ConvexHull& hull) {
  std::set<std::pair<int, int>> seen;
  std::vector<Segment> edges;
  for (const auto& t : hull.mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = std::min(t[k], t[(k + 1) % 3]), b = std::max(t[k], t[(k + 1) % 3]);
      if (seen.insert({a, b}).second)
        edges.emplace_back(hull.mesh.vertices[a], hull.mesh.vertices[b]);
    }
  return edges;
}

// The vertices of the polytope cell ∩ hull (among other points of it): the ends of the hull's
// edges clipped to the cell and of the cell's edges clipped to the hull.
std::vector<Eigen::Vector3d> sharePoints(const ConvexHull& hull, const std::vector<Segment>& edges,
                                         const Eigen::AlignedBox3d& cell) {
  std::vector<Eigen::Vector3d> points;
  const std::vector<Eigen::Vector4d> cell_planes = boxHalfspaces(cell);
  for (Segment s : edges)
    if (clip(cell_planes, s))
      points.insert(points.end(), {s.first, s.second});
  for (Segment s : boxEdges(cell))
    if (clip(hull.planes, s))
      points.insert(points.end(), {s.first, s.second});
  return points;
}

// A grid over the box of cells at most `cell` m a side.
std::vector<Eigen::AlignedBox3d> gridCells(const Eigen::AlignedBox3d& box, double cell) {
  Eigen::Vector3i k;
  for (int i = 0; i < 3; ++i)
    k[i] = std::max(1, static_cast<int>(std::ceil(box.sizes()[i] / cell - 1e-9)));
  const Eigen::Vector3d s = box.sizes().cwiseQuotient(k.cast<double>());
  std::vector<Eigen::AlignedBox3d> cells;
  for (int x = 0; x < k.x(); ++x)
    for (int y = 0; y < k.y(); ++y)
      for (int z = 0; z < k.z(); ++z) {
        const Eigen::Vector3d lo = box.min() + Eigen::Vector3d(x, y, z).cwiseProduct(s);
        cells.emplace_back(lo, lo + s);
      }
  return cells;
}

SphereCover coverAtCellSize(const ConvexHull& hull, const std::vector<Segment>& edges,
                            double cell) {
  SphereCover cover;
  for (const Eigen::AlignedBox3d& c : gridCells(hull.mesh.bounds(), cell)) {
    const std::vector<Eigen::Vector3d> points = sharePoints(hull, edges, c);
    if (points.empty())
      continue;
    Eigen::AlignedBox3d around;
    for (const Eigen::Vector3d& p : points)
      around.extend(p);
    const Eigen::Vector3d centre = around.center();
    double r = 0.0;
    for (const Eigen::Vector3d& p : points)
      r = std::max(r, (p - centre).norm());
    cover.spheres.push_back({centre, r});
    // a point of the sphere is at most r from the centre, which is signedDistance from the hull
    cover.excess = std::max(cover.excess, r + hull.signedDistance(centre));
  }
  return cover;
}

// The distance of p to the union of the spheres (0 inside one).
double toSpheres(const std::vector<CoverSphere>& spheres, const Eigen::Vector3d& p) {
  double d = INFINITY;
  for (const CoverSphere& s : spheres)
    d = std::min(d, (p - s.centre).norm() - s.radius);
  return std::max(0.0, d);
}

// The largest height of p above the hull's face planes: at most its distance to the hull.
double aboveFaces(const ConvexHull& hull, const Eigen::Vector3d& p) {
  double above = -INFINITY;
  for (const Eigen::Vector4d& pl : hull.planes)
    above = std::max(above, pl.head<3>().dot(p) - pl[3]);
  return above;
}

}  // namespace

SphereCover coverHull(const ConvexHull& hull, double error, int max_spheres) {
  const std::vector<Segment> edges = hullEdges(hull);
  SphereCover best;
  for (double cell = hull.mesh.bounds().sizes().maxCoeff();; cell *= 0.75) {
    SphereCover cover = coverAtCellSize(hull, edges, cell);
    if (static_cast<int>(cover.spheres.size()) > max_spheres && !best.spheres.empty())
      return best;
    best = std::move(cover);
    if (best.excess <= error)
      return best;
  }
}

SphereCover insideHull(const ConvexHull& hull, double error, int max_spheres) {
  const Eigen::AlignedBox3d box = hull.mesh.bounds();
  SphereCover cover;
  for (double cell = box.sizes().maxCoeff() / 2;; cell *= 0.75) {
    std::vector<CoverSphere> spheres;
    for (const Eigen::AlignedBox3d& c : gridCells(box, cell)) {
      const double depth = -hull.signedDistance(c.center());
      if (depth > 0)
        spheres.push_back({c.center(), depth});
    }
    if (static_cast<int>(spheres.size()) > max_spheres && !cover.spheres.empty())
      break;
    cover.spheres = std::move(spheres);
    if (cover.spheres.size() * 2 > static_cast<std::size_t>(max_spheres))
      break;
  }
  // the shortfall, bounded on a grid over the hull
  const double h = std::max(error, box.sizes().maxCoeff() / 32);
  double far = 0.0;
  for (const Eigen::AlignedBox3d& c : gridCells(box, h)) {
    const double half_diagonal = 0.5 * c.sizes().norm();
    if (aboveFaces(hull, c.center()) > half_diagonal)
      continue;  // the cell holds no point of the hull
    far = std::max(far, toSpheres(cover.spheres, c.center()) + half_diagonal);
  }
  cover.shortfall = std::max(far, error);
  return cover;
}

}  // namespace nidplan::motion
