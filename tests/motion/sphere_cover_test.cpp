// Sphere covers: every point of the shape is inside a sphere (the cover is conservative), and no
// point of a sphere is farther from the shape than the cover's excess, which sampling comes
// close to (the bound is tight); the sides stick out at most the requested error.

#include "nidplan/motion/sphere_cover.h"

#include <gtest/gtest.h>

#include <cmath>

#include "nidplan/motion/sphere_distance.h"
#include "nidplan/util/random.h"

namespace nidplan::motion {
namespace {

CollisionShape cylinder(double r, double length) {
  CollisionShape s;
  s.kind = CollisionShape::Kind::Cylinder;
  s.size = Eigen::Vector3d(r, length, 0);
  s.origin.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
  s.origin.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).matrix();
  return s;
}

CollisionShape box(const Eigen::Vector3d& size) {
  CollisionShape s;
  s.kind = CollisionShape::Kind::Box;
  s.size = size;
  s.origin.translation() = Eigen::Vector3d(-0.3, 0.1, 0.05);
  s.origin.linear() = Eigen::AngleAxisd(-1.1, Eigen::Vector3d(3, 1, -1).normalized()).matrix();
  return s;
}

// A point of the shape, uniformly in its local bounding box until it falls inside.
Eigen::Vector3d pointInside(const CollisionShape& s, util::Rng& rng) {
  for (;;) {
    const Eigen::Vector3d half = s.kind == CollisionShape::Kind::Box
                                     ? Eigen::Vector3d(0.5 * s.size)
                                     : Eigen::Vector3d(s.size.x(), s.size.x(), 0.5 * s.size.y());
    const Eigen::Vector3d local(rng.uniform(-half.x(), half.x()), rng.uniform(-half.y(), half.y()),
                                rng.uniform(-half.z(), half.z()));
    if (s.kind == CollisionShape::Kind::Box || local.head<2>().norm() <= s.size.x())
      return s.origin * local;
  }
}

// The signed distance of a point to the shape.
double toShape(const CollisionShape& s, const Eigen::Vector3d& p) {
  return sphereToShape(p, 0.0, s).distance;
}

void expectCoverHoldsAndBoundsExcess(const CollisionShape& shape, double error) {
  const SphereCover cover = coverShape(shape, error);
  ASSERT_FALSE(cover.spheres.empty());
  util::Rng rng(7);
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d p = pointInside(shape, rng);
    double inside = INFINITY;
    for (const CoverSphere& s : cover.spheres)
      inside = std::min(inside, (p - s.centre).norm() - s.radius);
    ASSERT_LE(inside, 1e-12) << "a point of the shape outside every sphere";
  }
  double farthest = 0.0;
  for (const CoverSphere& s : cover.spheres) {
    EXPECT_LE((s.centre - cover.bound_centre).norm() + s.radius, cover.bound_radius + 1e-12);
    for (int i = 0; i < 4000; ++i) {
      const Eigen::Vector3d u =
          Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
      farthest = std::max(farthest, toShape(shape, s.centre + s.radius * u));
    }
  }
  EXPECT_LE(farthest, cover.excess + 1e-12);
  EXPECT_GE(farthest, 0.9 * cover.excess) << "the excess is a loose bound";
}

TEST(SphereCover, FingerCylinderHoldsAndTheExcessIsTight) {
  expectCoverHoldsAndBoundsExcess(cylinder(0.013, 0.086), 0.003);
}

TEST(SphereCover, ArmCylinderHoldsAndTheExcessIsTight) {
  expectCoverHoldsAndBoundsExcess(cylinder(0.06, 0.2), 0.005);
}

TEST(SphereCover, BoxHoldsAndTheExcessIsTight) {
  expectCoverHoldsAndBoundsExcess(box(Eigen::Vector3d(0.1, 0.06, 0.02)), 0.01);
}

TEST(SphereCover, CylinderSidesStickOutAtMostTheError) {
  for (double error : {0.001, 0.003, 0.01}) {
    const CollisionShape s = cylinder(0.013, 0.086);
    const SphereCover cover = coverShape(s, error);
    for (const CoverSphere& sphere : cover.spheres)
      EXPECT_LE(sphere.radius - 0.013, error + 1e-12);
    // the least count that does: one sphere fewer would not
    if (cover.spheres.size() > 1) {
      const double fewer = 0.086 / (cover.spheres.size() - 1.0);
      EXPECT_GT(std::sqrt(0.013 * 0.013 + 0.25 * fewer * fewer) - 0.013, error);
    }
  }
  // L / (2 sqrt(2 r e + e^2)) = 4.61 for the finger at 3 mm
  EXPECT_EQ(coverShape(cylinder(0.013, 0.086), 0.003).spheres.size(), 5u);
}

// The inner cover: every sphere inside the shape, and every point of the shape within the
// shortfall of a sphere.
void expectInsideAndBoundsShortfall(const CollisionShape& shape, double error) {
  const SphereCover cover = insideShape(shape, error);
  ASSERT_FALSE(cover.spheres.empty());
  util::Rng rng(8);
  for (const CoverSphere& s : cover.spheres)
    for (int i = 0; i < 2000; ++i) {
      const Eigen::Vector3d u =
          Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()).normalized();
      ASSERT_LE(toShape(shape, s.centre + s.radius * u), 1e-12) << "a sphere leaves the shape";
    }
  double farthest = 0.0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d p = pointInside(shape, rng);
    double gap = INFINITY;
    for (const CoverSphere& s : cover.spheres)
      gap = std::min(gap, (p - s.centre).norm() - s.radius);
    farthest = std::max(farthest, gap);
  }
  EXPECT_LE(farthest, cover.shortfall + 1e-12);
  EXPECT_GE(farthest, 0.8 * cover.shortfall) << "the shortfall is a loose bound";
}

TEST(SphereCover, InnerCoversStayInsideAndBoundTheirShortfall) {
  expectInsideAndBoundsShortfall(cylinder(0.013, 0.086), 0.002);
  expectInsideAndBoundsShortfall(cylinder(0.06, 0.2), 0.003);
  expectInsideAndBoundsShortfall(cylinder(0.04, 0.02), 0.003);  // a disc
  expectInsideAndBoundsShortfall(box(Eigen::Vector3d(0.1, 0.06, 0.02)), 0.002);
}

TEST(SphereCover, SphereIsItself) {
  CollisionShape s;
  s.kind = CollisionShape::Kind::Sphere;
  s.size = Eigen::Vector3d(0.05, 0, 0);
  s.origin.translation() = Eigen::Vector3d(1, 2, 3);
  const SphereCover cover = coverShape(s, 0.001);
  ASSERT_EQ(cover.spheres.size(), 1u);
  EXPECT_EQ(cover.spheres[0].centre, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(cover.spheres[0].radius, 0.05);
  EXPECT_EQ(cover.excess, 0.0);
}

TEST(SphereCover, RefusesANonPositiveError) {
  EXPECT_THROW(coverShape(cylinder(0.01, 0.1), 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace nidplan::motion
