#include "nidplan/motion/sphere_cover.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <tuple>

#include "mesh_cover.h"

namespace nidplan::motion {

namespace {

// The inner cover of a mesh: spheres of its link against those of the other links.
constexpr int kMaxMeshSpheres = 32;

// A mesh's covers in its own frame, made once per mesh and request: every plan builds the
// covers of all its links again, and a mesh's take milliseconds where a box's take microseconds.
// Keyed by the mesh's address, checked against a weak pointer (a freed mesh's address may
// come back).
SphereCover cachedMeshCover(const std::shared_ptr<const MeshShape>& mesh, bool inner, double error,
                            int max_spheres) {
  struct Entry {
    std::weak_ptr<const MeshShape> owner;
    std::map<std::tuple<bool, double, int>, SphereCover> covers;
  };
  static std::mutex mutex;
  static std::map<const MeshShape*, Entry> cache;
  std::lock_guard<std::mutex> lock(mutex);
  Entry& e = cache[mesh.get()];
  if (e.owner.lock() != mesh)
    e = Entry{mesh, {}};
  const auto key = std::make_tuple(inner, error, max_spheres);
  auto it = e.covers.find(key);
  if (it == e.covers.end())
    it = e.covers
             .emplace(key, inner ? insideHull(mesh->hull, error, max_spheres)
                                 : coverHull(mesh->hull, error, max_spheres))
             .first;
  return it->second;
}

SphereCover coverCylinder(double r, double length, double error) {
  const int k = std::max(
      1, static_cast<int>(std::ceil(length / (2.0 * std::sqrt(2.0 * r * error + error * error)))));
  const double s = length / k;
  const double R = std::sqrt(r * r + 0.25 * s * s);
  SphereCover cover;
  for (int i = 0; i < k; ++i)
    cover.spheres.push_back({Eigen::Vector3d(0, 0, -0.5 * length + (i + 0.5) * s), R});
  cover.excess = R - std::min(r, 0.5 * s);
  return cover;
}

// Cells of a k_x x k_y x k_z grid, each held by its circumscribed sphere, whose centre is the
// centre of a ball of radius min(cell) / 2 inside the box.
SphereCover coverBox(const Eigen::Vector3d& size, double error, int max_spheres) {
  SphereCover best;
  for (double cell = size.maxCoeff();; cell *= 0.75) {
    Eigen::Vector3i k;
    for (int i = 0; i < 3; ++i)
      k[i] = std::max(1, static_cast<int>(std::ceil(size[i] / cell - 1e-9)));
    if (k.prod() > max_spheres && !best.spheres.empty())
      return best;
    const Eigen::Vector3d s = size.cwiseQuotient(k.cast<double>());
    const double R = 0.5 * s.norm();
    SphereCover cover;
    for (int x = 0; x < k.x(); ++x)
      for (int y = 0; y < k.y(); ++y)
        for (int z = 0; z < k.z(); ++z)
          cover.spheres.push_back(
              {Eigen::Vector3d((x + 0.5) * s.x(), (y + 0.5) * s.y(), (z + 0.5) * s.z()) -
                   0.5 * size,
               R});
    cover.excess = R - 0.5 * s.minCoeff();
    best = std::move(cover);
    if (best.excess <= error)
      return best;
  }
}

// The cover moved from the shape's frame to its origin's (the link's), with its bounding
// sphere about the centroid of the sphere centres.
SphereCover placed(SphereCover cover, const Eigen::Isometry3d& origin) {
  for (CoverSphere& s : cover.spheres)
    s.centre = origin * s.centre;
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const CoverSphere& s : cover.spheres)
    c += s.centre;
  c /= static_cast<double>(cover.spheres.size());
  double r = 0.0;
  for (const CoverSphere& s : cover.spheres)
    r = std::max(r, (s.centre - c).norm() + s.radius);
  cover.bound_centre = c;
  cover.bound_radius = r;
  return cover;
}

// Spheres of radius rho with centres on the segment from a to b (local coordinates), spaced so
// that the grooves between them are at most `error` deep (rho - sqrt(rho^2 - s^2 / 4)).
std::vector<CoverSphere> alongSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                      double rho, double error) {
  const double length = (b - a).norm();
  const double groove = std::min(error, rho);
  const double spacing =
      2.0 * std::sqrt(std::max(0.0, rho * rho - (rho - groove) * (rho - groove)));
  const int k =
      length > 0.0 ? 1 + static_cast<int>(std::ceil(length / std::max(spacing, 1e-9))) : 1;
  std::vector<CoverSphere> out;
  for (int i = 0; i < k; ++i)
    out.push_back(
        {k == 1 ? a : Eigen::Vector3d(a + (b - a) * (static_cast<double>(i) / (k - 1))), rho});
  return out;
}

}  // namespace

SphereCover insideShape(const CollisionShape& shape, double error) {
  if (!(error > 0.0))
    throw std::invalid_argument("insideShape: the error must be positive");
  SphereCover cover;
  switch (shape.kind) {
    case CollisionShape::Kind::Cylinder: {
      const double r = shape.size.x(), h = 0.5 * shape.size.y(), rho = std::min(r, h);
      cover.spheres =
          alongSegment(Eigen::Vector3d(0, 0, rho - h), Eigen::Vector3d(0, 0, h - rho), rho, error);
      // the end rims are the farthest from the spheres
      cover.shortfall = std::max(std::hypot(r, rho) - rho, error);
      break;
    }
    case CollisionShape::Kind::Box: {
      // a grid of spheres of the least half extent in the plane of the other two axes
      const Eigen::Vector3d half = 0.5 * shape.size;
      int thin = 0;
      half.minCoeff(&thin);
      const double rho = half[thin];
      const int u = (thin + 1) % 3, v = (thin + 2) % 3;
      Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::Zero();
      a[u] = rho - half[u];
      b[u] = half[u] - rho;
      for (const CoverSphere& row : alongSegment(a, b, rho, error)) {
        Eigen::Vector3d c = row.centre, d = row.centre;
        c[v] = rho - half[v];
        d[v] = half[v] - rho;
        for (const CoverSphere& s : alongSegment(c, d, rho, error))
          cover.spheres.push_back(s);
      }
      // the corners of the box are the farthest from the spheres
      cover.shortfall = std::max(std::sqrt(3.0) * rho - rho, error);
      break;
    }
    case CollisionShape::Kind::Sphere:
      cover.spheres.push_back({Eigen::Vector3d::Zero(), shape.size.x()});
      break;
    case CollisionShape::Kind::Mesh:
      cover = cachedMeshCover(shape.mesh, true, error, kMaxMeshSpheres);
      break;
  }
  return placed(std::move(cover), shape.origin);
}

SphereCover coverShape(const CollisionShape& shape, double error, int max_spheres) {
  if (!(error > 0.0))
    throw std::invalid_argument("coverShape: the error must be positive");
  SphereCover cover;
  switch (shape.kind) {
    case CollisionShape::Kind::Cylinder:
      cover = coverCylinder(shape.size.x(), shape.size.y(), error);
      break;
    case CollisionShape::Kind::Box:
      cover = coverBox(shape.size, error, std::max(1, max_spheres));
      break;
    case CollisionShape::Kind::Sphere:
      cover.spheres.push_back({Eigen::Vector3d::Zero(), shape.size.x()});
      break;
    case CollisionShape::Kind::Mesh:
      cover = cachedMeshCover(shape.mesh, false, error, std::max(1, max_spheres));
      break;
  }
  return placed(std::move(cover), shape.origin);
}

}  // namespace nidplan::motion
