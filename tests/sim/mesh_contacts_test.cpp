// Bullet with a mesh link (its convex hull as a btConvexHullShape): the distances and contacts
// of the same box written as a primitive, and an object that comes to rest on the mesh.

#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "nidplan/motion/robot_model.h"
#include "nidplan/sim/physics_world.h"

namespace nidplan::sim {
namespace {

const std::string kRobotFile = std::string(NIDPLAN_TEST_DATA) + "/robots/mesh_robot.urdf";

// A 10 x 20 x 30 cm paddle on a slide along x, as `geometry`, its centre 20 cm up.
std::shared_ptr<const motion::RobotModel> paddle(const std::string& geometry) {
  return std::make_shared<const motion::RobotModel>(motion::RobotModel::fromString(
      "<robot name=\"slider\">\n"
      "  <link name=\"base\"/>\n"
      "  <joint name=\"slide\" type=\"prismatic\"><parent link=\"base\"/><child link=\"paddle\"/>"
      "<axis xyz=\"1 0 0\"/><limit lower=\"-2\" upper=\"2\" effort=\"1\" velocity=\"1\"/></joint>\n"
      "  <link name=\"paddle\"><collision><origin xyz=\"0 0 0.2\" rpy=\"0 0 0\"/>"
      "<geometry>" +
          geometry +
          "</geometry></collision></link>\n"
          "</robot>\n",
      kRobotFile));
}

const char* kMesh = "<mesh filename=\"../meshes/box_10x20x30cm.stl\"/>";
const char* kBox = "<box size=\"0.1 0.2 0.3\"/>";

// A 6 cm cube at (x, 0, z).
motion::SceneObject cube(double x, double z) {
  motion::SceneObject o;
  o.name = "cube";
  o.role = motion::ObjectRole::Target;
  o.shape.kind = motion::CollisionShape::Kind::Box;
  o.shape.size = {0.06, 0.06, 0.06};
  o.shape.origin.translation() = Eigen::Vector3d(x, 0.0, z);
  return o;
}

TEST(MeshContacts, DistancesAndContactsAreThoseOfTheBox) {
  for (double x : {-0.2, -0.09, -0.07, 0.0}) {
    PhysicsWorld mesh(paddle(kMesh), Eigen::Isometry3d::Identity(), {cube(0.0, 0.2)});
    PhysicsWorld box(paddle(kBox), Eigen::Isometry3d::Identity(), {cube(0.0, 0.2)});
    for (PhysicsWorld* w : {&mesh, &box}) {
      w->resetConfiguration(Eigen::VectorXd::Constant(1, x));
      w->refreshContacts();
    }
    const int link = mesh.robot().linkIndex("paddle");
    // the paddle's face at x + 0.05, the cube's at -0.03: apart by -x - 0.08
    const double dm = mesh.linkObjectDistance(link, 0, 0.5);
    const double db = box.linkObjectDistance(link, 0, 0.5);
    EXPECT_NEAR(db, -x - 0.08, 1e-3) << x;
    EXPECT_NEAR(dm, db, 1.5e-3) << x;  // the hull's margin: 0.5 mm
    EXPECT_EQ(mesh.linkObjectContacts().empty(), box.linkObjectContacts().empty()) << x;
    if (x > -0.08) {
      ASSERT_FALSE(mesh.linkObjectContacts().empty()) << x;
      EXPECT_EQ(mesh.linkObjectContacts()[0].link, link);
    }
  }
}

TEST(MeshContacts, AnObjectComesToRestOnTheMesh) {
  // the cube let go 2 cm above the paddle's top (z = 0.35)
  PhysicsWorld world(paddle(kMesh), Eigen::Isometry3d::Identity(), {cube(0.0, 0.35 + 0.03 + 0.02)});
  world.step(150);
  const Eigen::Vector3d p = world.objectPose(0).translation();
  EXPECT_NEAR(p.z(), 0.35 + 0.03, 0.003);
  EXPECT_NEAR(p.x(), 0.0, 0.003);
  EXPECT_LT(world.objectLinearVelocity(0).norm(), 0.01);
  world.refreshContacts();
  const auto contacts = world.linkObjectContacts(0.002);
  ASSERT_FALSE(contacts.empty());
  EXPECT_NEAR(contacts[0].normal.z(), 1.0, 0.05);  // pushed up
}

}  // namespace
}  // namespace nidplan::sim
