#include "fcl_geometry.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>

namespace nidplan::motion {
namespace {

std::shared_ptr<fcl::CollisionGeometryd> convexOf(const ConvexHull& hull) {
  auto vertices = std::make_shared<std::vector<fcl::Vector3d>>(hull.mesh.vertices.begin(),
                                                               hull.mesh.vertices.end());
  auto faces = std::make_shared<std::vector<int>>();
  for (const auto& t : hull.mesh.triangles)
    faces->insert(faces->end(), {3, t[0], t[1], t[2]});
  return std::make_shared<fcl::Convexd>(vertices, static_cast<int>(hull.mesh.triangles.size()),
                                        faces);
}

}  // namespace

std::shared_ptr<fcl::CollisionGeometryd> fclGeometry(const CollisionShape& s) {
  switch (s.kind) {
    case CollisionShape::Kind::Box:
      return std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z());
    case CollisionShape::Kind::Cylinder:
      return std::make_shared<fcl::Cylinderd>(s.size.x(), s.size.y());
    case CollisionShape::Kind::Sphere:
      return std::make_shared<fcl::Sphered>(s.size.x());
    case CollisionShape::Kind::Mesh:
      return convexOf(s.mesh->hull);
  }
  return nullptr;
}

std::shared_ptr<fcl::CollisionGeometryd> fclExactGeometry(const CollisionShape& s) {
  if (s.kind != CollisionShape::Kind::Mesh)
    return nullptr;
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> points(s.mesh->mesh.vertices.begin(), s.mesh->mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  for (const auto& t : s.mesh->mesh.triangles)
    triangles.emplace_back(t[0], t[1], t[2]);
  model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(points.size()));
  model->addSubModel(points, triangles);
  model->endModel();
  model->computeLocalAABB();
  return model;
}

}  // namespace nidplan::motion
