// A mesh link in FCL and in the fast layer's spheres: its distances to objects against the
// same box written as a primitive (the hull is the box), the collision verdict on the
// triangles where the hull is larger than the mesh, and the sphere covers' error bounds.

#include <gtest/gtest.h>

#include <string>

#include "nidplan/motion/collision_world.h"
#include "nidplan/motion/kinematics.h"
#include "nidplan/motion/robot_model.h"
#include "nidplan/motion/sphere_cover.h"
#include "nidplan/motion/sphere_distance.h"
#include "nidplan/util/random.h"

namespace nidplan::motion {
namespace {

const std::string kRobotFile = std::string(NIDPLAN_TEST_DATA) + "/robots/mesh_robot.urdf";

// A link on a prismatic joint along x and a revolute one about z, its shape `geometry` tilted.
RobotModel slider(const std::string& geometry) {
  return RobotModel::fromString(
      "<robot name=\"slider\">\n"
      "  <link name=\"base\"/>\n"
      "  <joint name=\"slide\" type=\"prismatic\"><parent link=\"base\"/><child link=\"carriage\"/>"
      "<axis xyz=\"1 0 0\"/><limit lower=\"-2\" upper=\"2\" effort=\"1\" velocity=\"1\"/></joint>\n"
      "  <link name=\"carriage\"/>\n"
      "  <joint name=\"turn\" type=\"revolute\"><parent link=\"carriage\"/><child link=\"paddle\"/>"
      "<axis xyz=\"0 0 1\"/><limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/></joint>\n"
      "  <link name=\"paddle\"><collision><origin xyz=\"0 0 0.2\" rpy=\"0.3 -0.2 0.1\"/>"
      "<geometry>" +
          geometry +
          "</geometry></collision></link>\n"
          "</robot>\n",
      kRobotFile);
}

std::vector<SceneObject> objects() {
  std::vector<SceneObject> out(3);
  out[0].name = "box";
  out[0].shape.kind = CollisionShape::Kind::Box;
  out[0].shape.size = {0.1, 0.1, 0.2};
  out[0].shape.origin.translation() = Eigen::Vector3d(0.4, 0.05, 0.25);
  out[1].name = "cylinder";
  out[1].shape.kind = CollisionShape::Kind::Cylinder;
  out[1].shape.size = {0.03, 0.15, 0};
  out[1].shape.origin.translation() = Eigen::Vector3d(-0.3, 0.1, 0.2);
  out[1].shape.origin.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitX()).matrix();
  out[2].name = "ball";
  out[2].shape.kind = CollisionShape::Kind::Sphere;
  out[2].shape.size = {0.04, 0, 0};
  out[2].shape.origin.translation() = Eigen::Vector3d(0.05, -0.35, 0.3);
  return out;
}

struct Twin {
  RobotModel robot;
  Kinematics kin{robot};
  CollisionWorld world{robot, objects()};
  explicit Twin(const std::string& geometry) : robot(slider(geometry)) {
    world.setDistanceTolerance(1e-9);
  }
  void at(double x, double angle) {
    kin.update(Eigen::Vector2d(x, angle));
    world.update(kin);
  }
  BodyPair pair(const std::string& object) const {
    return {world.linkBody("paddle"), world.objectBody(object)};
  }
};

TEST(MeshCollision, DistancesEqualThoseOfTheSameBoxAsAPrimitive) {
  Twin mesh("<mesh filename=\"../meshes/box_10x20x30cm.stl\"/>");
  Twin box("<box size=\"0.1 0.2 0.3\"/>");
  ASSERT_EQ(mesh.world.body(mesh.world.linkBody("paddle")).shape.kind, CollisionShape::Kind::Mesh);
  util::Rng rng(7);
  int separated = 0, colliding = 0;
  for (int k = 0; k < 60; ++k) {
    const double x = rng.uniform(-0.4, 0.4), angle = rng.uniform(-3, 3);
    mesh.at(x, angle);
    box.at(x, angle);
    for (const char* o : {"box", "cylinder", "ball"}) {
      const Proximity pm = mesh.world.distance(mesh.pair(o));
      const Proximity pb = box.world.distance(box.pair(o));
      const bool hit = box.world.inCollision(box.pair(o));
      EXPECT_EQ(mesh.world.inCollision(mesh.pair(o)), hit) << o << " at " << x << " " << angle;
      if (pb.distance > 1e-4) {
        ++separated;
        EXPECT_NEAR(pm.distance, pb.distance, 1e-5) << o << " at " << x << " " << angle;
        EXPECT_LT((pm.point_b - pb.point_b).norm(), 1e-3) << o;
        // a lower bound of the cull is never above the distance
        EXPECT_LE(mesh.world.boundDistance(mesh.pair(o)), pm.distance + 1e-9);
      } else if (hit) {
        ++colliding;
        EXPECT_LE(pm.distance, 0.0);
      }
    }
    EXPECT_EQ(mesh.world.anyCollision(), box.world.anyCollision());
  }
  EXPECT_GT(separated, 60);
  EXPECT_GT(colliding, 5);
}

TEST(MeshCollision, TheVerdictIsTheTrianglesAndTheDistanceTheHull) {
  // the L's notch: inside its hull, outside the mesh
  Twin ell("<mesh filename=\"../meshes/ell.stl\"/>");
  const RobotModel& r = ell.robot;
  const Eigen::Isometry3d origin = r.link(r.linkIndex("paddle")).shapes[0].origin;
  // a ball of 2 cm radius at (12, 0, 12) cm in the mesh's frame: 5 cm from both arms
  std::vector<SceneObject> ball{objects()[2]};
  ball[0].shape.size.x() = 0.02;
  ball[0].shape.origin = Eigen::Isometry3d::Identity();
  ball[0].shape.origin.translation() = origin * Eigen::Vector3d(0.12, 0.0, 0.12);
  CollisionWorld world(r, ball);
  world.setDistanceTolerance(1e-9);
  ell.kin.update(Eigen::Vector2d::Zero());
  world.update(ell.kin);
  const BodyPair p{world.linkBody("paddle"), world.objectBody("ball")};
  EXPECT_FALSE(world.inCollision(p));
  EXPECT_FALSE(world.anyCollision());
  EXPECT_LT(world.distance(p).distance, 0.0);  // the hull holds the ball
}

TEST(MeshCollision, SphereDistancesToAMeshAreThoseToTheBox) {
  const RobotModel mesh = slider("<mesh filename=\"../meshes/box_10x20x30cm.stl\"/>");
  const RobotModel box = slider("<box size=\"0.1 0.2 0.3\"/>");
  const int paddle = mesh.linkIndex("paddle");
  const CollisionShape& m = mesh.link(paddle).shapes[0];
  const CollisionShape& b = box.link(paddle).shapes[0];
  util::Rng rng(11);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d c(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-0.1, 0.5));
    const Proximity pm = sphereToShape(c, 0.02, m), pb = sphereToShape(c, 0.02, b);
    EXPECT_NEAR(pm.distance, pb.distance, 1e-7) << c.transpose();  // STL stores floats
    EXPECT_LT((pm.point_b - pb.point_b).norm(), 1e-7) << c.transpose();
    if (pb.distance > -0.02) {  // outside the box: one nearest point, one normal
      EXPECT_LT((pm.normal - pb.normal).norm(), 1e-6) << c.transpose();
    }
  }
}

// The spheres' union holds the hull, and every sphere point is within the excess of it.
void expectOuterCover(const CollisionShape& s, const SphereCover& c) {
  const ConvexHull& hull = s.mesh->hull;
  const Eigen::Isometry3d to_shape = s.origin.inverse();
  util::Rng rng(3);
  // hull points (vertices, and random ones inside) are held
  auto held = [&](const Eigen::Vector3d& p) {
    for (const CoverSphere& sp : c.spheres)
      if ((to_shape * sp.centre - p).norm() <= sp.radius + 1e-9)
        return true;
    return false;
  };
  for (const Eigen::Vector3d& v : hull.mesh.vertices)
    EXPECT_TRUE(held(v)) << v.transpose();
  const Eigen::AlignedBox3d box = hull.mesh.bounds();
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3d p =
        box.min() + Eigen::Vector3d(rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1))
                        .cwiseProduct(box.sizes());
    if (hull.signedDistance(p) <= 0) {
      EXPECT_TRUE(held(p)) << p.transpose();
    }
  }
  double worst = 0.0;
  for (const CoverSphere& sp : c.spheres)
    for (int k = 0; k < 50; ++k) {
      Eigen::Vector3d u(rng.normal(), rng.normal(), rng.normal());
      worst =
          std::max(worst, hull.signedDistance(to_shape * sp.centre + sp.radius * u.normalized()));
    }
  EXPECT_LE(worst, c.excess + 1e-9);
  EXPECT_GT(worst, 0.3 * c.excess);  // the bound is not loose
}

TEST(MeshCollision, TheSphereCoversOfAMeshHoldTheirBounds) {
  // the box as a mesh is covered no worse than as a primitive
  const RobotModel as_mesh = slider("<mesh filename=\"../meshes/box_10x20x30cm.stl\"/>");
  const RobotModel primitive = slider("<box size=\"0.1 0.2 0.3\"/>");
  const int paddle = as_mesh.linkIndex("paddle");
  EXPECT_LE(coverShape(as_mesh.link(paddle).shapes[0], 0.02, 64).excess,
            coverShape(primitive.link(paddle).shapes[0], 0.02, 64).excess + 1e-9);
  for (const char* file : {"box_10x20x30cm.stl", "ell.stl"}) {
    const RobotModel r = slider(std::string("<mesh filename=\"../meshes/") + file + "\"/>");
    const CollisionShape& s = r.link(r.linkIndex("paddle")).shapes[0];
    const SphereCover outer = coverShape(s, 0.02, 64);
    EXPECT_LE(outer.spheres.size(), 64u);
    expectOuterCover(s, outer);
    // with spheres enough, the error is met
    const SphereCover fine = coverShape(s, 0.02, 1000);
    EXPECT_LE(fine.excess, 0.02) << file;
    expectOuterCover(s, fine);
    const SphereCover inner = insideShape(s, 0.005);
    ASSERT_FALSE(inner.spheres.empty());
    util::Rng rng(5);
    const Eigen::Isometry3d to_shape = s.origin.inverse();
    for (const CoverSphere& sp : inner.spheres)  // inside the hull
      EXPECT_LE(s.mesh->hull.signedDistance(to_shape * sp.centre) + sp.radius, 1e-9);
    const Eigen::AlignedBox3d box = s.mesh->hull.mesh.bounds();
    double far = 0.0;
    for (int k = 0; k < 4000; ++k) {
      const Eigen::Vector3d p =
          box.min() + Eigen::Vector3d(rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1))
                          .cwiseProduct(box.sizes());
      if (s.mesh->hull.signedDistance(p) > 0)
        continue;
      double d = INFINITY;
      for (const CoverSphere& sp : inner.spheres)
        d = std::min(d, (to_shape * sp.centre - p).norm() - sp.radius);
      far = std::max(far, d);
    }
    EXPECT_LE(far, inner.shortfall) << file;
    EXPECT_LT(inner.shortfall, 0.06) << file;
  }
}

}  // namespace
}  // namespace nidplan::motion
