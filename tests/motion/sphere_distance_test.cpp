// The closed-form sphere distances against FCL's on random poses: the signed distance, the
// witness points and the normal, separated and penetrating, for boxes, cylinders and spheres.

#include "nidplan/motion/sphere_distance.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include <memory>

#include "nidplan/util/random.h"

namespace nidplan::motion {
namespace {

Eigen::Isometry3d randomPose(util::Rng& rng) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  Eigen::Quaterniond q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
  pose.linear() = q.normalized().toRotationMatrix();
  pose.translation() =
      Eigen::Vector3d(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1));
  return pose;
}

std::shared_ptr<fcl::CollisionGeometryd> geometry(const CollisionShape& s) {
  switch (s.kind) {
    case CollisionShape::Kind::Box:
      return std::make_shared<fcl::Boxd>(s.size.x(), s.size.y(), s.size.z());
    case CollisionShape::Kind::Cylinder:
      return std::make_shared<fcl::Cylinderd>(s.size.x(), s.size.y());
    case CollisionShape::Kind::Sphere:
    case CollisionShape::Kind::Mesh:  // not among the shapes compared here
      break;
  }
  return std::make_shared<fcl::Sphered>(s.size.x());
}

// FCL's answer for a sphere against the shape: the distance and witness points when apart,
// the penetration depth when they overlap (and nothing else).
struct FclAnswer {
  bool apart;
  double distance;
  Eigen::Vector3d on_sphere, on_shape;
};

FclAnswer fclDistance(const Eigen::Vector3d& centre, double radius, const CollisionShape& shape) {
  fcl::CollisionObjectd sphere(std::make_shared<fcl::Sphered>(radius));
  sphere.setTranslation(centre);
  fcl::CollisionObjectd other(geometry(shape));
  other.setTransform(shape.origin);
  fcl::DistanceRequestd request(true);
  request.gjk_solver_type = fcl::GST_LIBCCD;
  request.distance_tolerance = 1e-10;
  fcl::DistanceResultd result;
  fcl::distance(&sphere, &other, request, result);
  if (result.min_distance > 0)
    return {true, result.min_distance, result.nearest_points[0], result.nearest_points[1]};
  fcl::CollisionRequestd creq(1, true);
  creq.gjk_solver_type = fcl::GST_LIBCCD;
  fcl::CollisionResultd cres;
  fcl::collide(&sphere, &other, creq, cres);
  const double depth = cres.numContacts() > 0 ? cres.getContact(0).penetration_depth : 0.0;
  return {false, -depth, centre, centre};
}

CollisionShape randomShape(util::Rng& rng, int kind) {
  CollisionShape s;
  s.origin = randomPose(rng);
  if (kind == 0) {
    s.kind = CollisionShape::Kind::Box;
    s.size =
        Eigen::Vector3d(rng.uniform(0.02, 0.3), rng.uniform(0.02, 0.3), rng.uniform(0.02, 0.3));
  } else if (kind == 1) {
    s.kind = CollisionShape::Kind::Cylinder;
    s.size = Eigen::Vector3d(rng.uniform(0.01, 0.1), rng.uniform(0.02, 0.3), 0.0);
  } else {
    s.kind = CollisionShape::Kind::Sphere;
    s.size = Eigen::Vector3d(rng.uniform(0.01, 0.1), 0.0, 0.0);
  }
  return s;
}

class SphereDistance : public ::testing::TestWithParam<int> {};

TEST_P(SphereDistance, SeparatedMatchesFclWithWitnessPointsAndNormal) {
  util::Rng rng(100 + GetParam());
  int apart = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const CollisionShape shape = randomShape(rng, GetParam());
    const Eigen::Vector3d centre(rng.uniform(-0.4, 0.4), rng.uniform(-0.4, 0.4),
                                 rng.uniform(-0.4, 0.4));
    const double radius = rng.uniform(0.005, 0.05);
    const FclAnswer ref = fclDistance(centre, radius, shape);
    if (!ref.apart || ref.distance < 1e-3)
      continue;
    ++apart;
    const Proximity p = sphereToShape(centre, radius, shape);
    EXPECT_NEAR(p.distance, ref.distance, 1e-6) << trial;
    EXPECT_LT((p.point_a - ref.on_sphere).norm(), 1e-4) << trial;
    EXPECT_LT((p.point_b - ref.on_shape).norm(), 1e-4) << trial;
    // the normal is the unit vector from b's witness to a's, and the distance their gap
    EXPECT_NEAR(p.normal.norm(), 1.0, 1e-12);
    EXPECT_LT((p.normal - (p.point_a - p.point_b).normalized()).norm(), 1e-9) << trial;
    EXPECT_NEAR((p.point_a - p.point_b).norm(), p.distance, 1e-9) << trial;
  }
  EXPECT_GT(apart, 200);
}

TEST_P(SphereDistance, PenetrationDepthMatchesFclAndTheNormalLeadsOut) {
  util::Rng rng(200 + GetParam());
  int overlapping = 0;
  for (int trial = 0; trial < 600; ++trial) {
    const CollisionShape shape = randomShape(rng, GetParam());
    const double radius = rng.uniform(0.005, 0.05);
    // near the shape's surface, inside or out
    const Eigen::Vector3d centre =
        shape.origin *
        Eigen::Vector3d(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1));
    const FclAnswer ref = fclDistance(centre, radius, shape);
    if (ref.apart || ref.distance > -1e-4)
      continue;
    ++overlapping;
    const Proximity p = sphereToShape(centre, radius, shape);
    EXPECT_NEAR(p.distance, ref.distance, 1e-5) << trial;
    // Moving the sphere out along the normal by the depth (plus a little) separates them.
    const Eigen::Vector3d out = centre + (-p.distance + 1e-4) * p.normal;
    EXPECT_TRUE(fclDistance(out, radius, shape).apart) << trial;
    EXPECT_NEAR(sphereToShape(out, radius, shape).distance, 1e-4, 1e-9) << trial;
  }
  EXPECT_GT(overlapping, 50);
}

std::string shapeName(const ::testing::TestParamInfo<int>& shape) {
  return shape.param == 0 ? "Box" : shape.param == 1 ? "Cylinder" : "Sphere";
}

INSTANTIATE_TEST_SUITE_P(Shapes, SphereDistance, ::testing::Values(0, 1, 2), shapeName);

TEST(SphereDistance, KnownValues) {
  CollisionShape box;
  box.kind = CollisionShape::Kind::Box;
  box.size = Eigen::Vector3d(0.2, 0.4, 0.6);
  // 0.3 beyond the +x face, radius 0.05
  Proximity p = sphereToShape(Eigen::Vector3d(0.4, 0.1, 0.2), 0.05, box);
  EXPECT_NEAR(p.distance, 0.25, 1e-12);
  EXPECT_LT((p.point_b - Eigen::Vector3d(0.1, 0.1, 0.2)).norm(), 1e-12);
  EXPECT_LT((p.normal - Eigen::Vector3d::UnitX()).norm(), 1e-12);
  // inside, 0.02 from the -y face
  p = sphereToShape(Eigen::Vector3d(0, -0.18, 0), 0.01, box);
  EXPECT_NEAR(p.distance, -0.03, 1e-12);
  EXPECT_LT((p.normal + Eigen::Vector3d::UnitY()).norm(), 1e-12);
  CollisionShape cylinder;
  cylinder.kind = CollisionShape::Kind::Cylinder;
  cylinder.size = Eigen::Vector3d(0.03, 0.15, 0);
  // beside the rim: 0.04 out and 0.03 above the top
  p = sphereToShape(Eigen::Vector3d(0.07, 0, 0.105), 0.01, cylinder);
  EXPECT_NEAR(p.distance, 0.05 - 0.01, 1e-12);
  EXPECT_LT((p.point_b - Eigen::Vector3d(0.03, 0, 0.075)).norm(), 1e-12);
  // on the axis, inside: the caps are nearer than the side only near them
  p = sphereToShape(Eigen::Vector3d(0, 0, 0.07), 0.001, cylinder);
  EXPECT_NEAR(p.distance, -0.005 - 0.001, 1e-12);
  EXPECT_LT((p.normal - Eigen::Vector3d::UnitZ()).norm(), 1e-12);
}

}  // namespace
}  // namespace nidplan::motion
