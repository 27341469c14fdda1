#include "fcl_geometry.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

namespace nidplan::motion {

std::shared_ptr<fcl::CollisionGeometryd> fclGeometry(const CollisionShape& s) {
  switch (s.kind) {
    case CollisionShape::Kind::Box:
      return std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z());
    case CollisionShape::Kind::Cylinder:
      return std::make_shared<fcl::Cylinderd>(s.size.x(), s.size.y());
    case CollisionShape::Kind::Sphere:
      return std::make_shared<fcl::Sphered>(s.size.x());
  }
  return nullptr;
}

}  // namespace nidplan::motion
