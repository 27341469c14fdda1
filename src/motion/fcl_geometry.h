#pragma once
// FCL's geometry for one of our collision shapes; private to the motion module, which alone
// talks to FCL.

#include <fcl/geometry/collision_geometry.h>

#include <memory>

#include "nidplan/motion/robot_model.h"

namespace nidplan::motion {

std::shared_ptr<fcl::CollisionGeometryd> fclGeometry(const CollisionShape& shape);

}  // namespace nidplan::motion
