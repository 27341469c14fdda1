// A URDF's meshes found as ROS tools find them: beside the robot file, by file://, and by
// package:// through --package-path's folders and ROS_PACKAGE_PATH; each error at the URDF's
// line of the mesh, naming the mesh.

#include <gtest/gtest.h>
#include <stdlib.h>

#include <string>

#include "nidplan/motion/mesh_file.h"
#include "nidplan/motion/robot_model.h"
#include "nidplan/util/error.h"

namespace nidplan::motion {
namespace {

const std::string kData = NIDPLAN_TEST_DATA;
const std::string kRobotFile = kData + "/robots/mesh_robot.urdf";  // only its folder is used

// A robot of one link whose collision shape is the mesh `uri`, on line 5.
std::string robotWithMesh(const std::string& uri, const std::string& scale = "") {
  return "<?xml version=\"1.0\"?>\n"
         "<robot name=\"r\">\n"
         "  <link name=\"paddle\">\n"
         "    <collision>\n"
         "      <geometry><mesh filename=\"" +
         uri + "\"" + (scale.empty() ? "" : " scale=\"" + scale + "\"") +
         "/></geometry>\n"
         "    </collision>\n"
         "  </link>\n"
         "</robot>\n";
}

// The InputError of reading the robot, as "FILE:LINE: message".
std::string errorOf(const std::string& uri) {
  try {
    RobotModel::fromString(robotWithMesh(uri), kRobotFile);
  } catch (const util::InputError& e) {
    return e.what();
  }
  return "no error";
}

const CollisionShape& onlyShape(const RobotModel& r) {
  return r.link(r.linkIndex("paddle")).shapes.at(0);
}

struct MeshPaths : ::testing::Test {
  void SetUp() override {
    setPackagePath({});
    unsetenv("ROS_PACKAGE_PATH");
  }
  void TearDown() override { SetUp(); }
};

TEST_F(MeshPaths, ARelativePathIsBesideTheRobotFile) {
  const RobotModel r =
      RobotModel::fromString(robotWithMesh("../meshes/box_10x20x30cm.stl"), kRobotFile);
  const CollisionShape& s = onlyShape(r);
  ASSERT_EQ(s.kind, CollisionShape::Kind::Mesh);
  EXPECT_LT((s.size - Eigen::Vector3d(0.1, 0.2, 0.3)).norm(), 1e-6);
  EXPECT_EQ(s.mesh->file, kData + "/robots/../meshes/box_10x20x30cm.stl");
  EXPECT_EQ(s.mesh->uri, "../meshes/box_10x20x30cm.stl");
  EXPECT_NEAR(boundingRadius(s), 0.5 * std::sqrt(0.01 + 0.04 + 0.09), 1e-6);
}

TEST_F(MeshPaths, TheScaleAttributeScalesEachAxis) {
  const RobotModel r =
      RobotModel::fromString(robotWithMesh("../meshes/box_4x6x10cm.dae", "2 1 0.5"), kRobotFile);
  EXPECT_LT((onlyShape(r).size - Eigen::Vector3d(0.08, 0.06, 0.05)).norm(), 1e-6);
  EXPECT_NEAR(onlyShape(r).mesh->mesh.volume(), 0.04 * 0.06 * 0.1, 1e-8);
}

TEST_F(MeshPaths, AFileUriIsAnAbsolutePath) {
  const RobotModel r = RobotModel::fromString(
      robotWithMesh("file://" + kData + "/meshes/box_10x20x30cm.stl"), kRobotFile);
  EXPECT_EQ(onlyShape(r).mesh->file, kData + "/meshes/box_10x20x30cm.stl");
}

TEST_F(MeshPaths, PackageUrisThroughThePackagePath) {
  const std::string uri = "package://nidplan_test_meshes/meshes/box_10x20x30cm.stl";
  const std::string in_package = "/nidplan_test_meshes/meshes/box_10x20x30cm.stl";
  // a folder that holds the package
  setPackagePath({kData + "/nowhere", kData + "/packages"});
  EXPECT_EQ(onlyShape(RobotModel::fromString(robotWithMesh(uri), kRobotFile)).mesh->file,
            kData + "/packages" + in_package);
  // ROS_PACKAGE_PATH, searched after the set folders, found by its package.xml two levels down
  setPackagePath({kData + "/nowhere"});
  setenv("ROS_PACKAGE_PATH", (kData + "/robots:" + kData).c_str(), 1);
  EXPECT_EQ(packagePath(),
            (std::vector<std::string>{kData + "/nowhere", kData + "/robots", kData}));
  EXPECT_EQ(onlyShape(RobotModel::fromString(robotWithMesh(uri), kRobotFile)).mesh->file,
            kData + "/packages" + in_package);
  // the package's own folder as an entry
  setPackagePath({kData + "/packages/nidplan_test_meshes"});
  unsetenv("ROS_PACKAGE_PATH");
  EXPECT_EQ(onlyShape(RobotModel::fromString(robotWithMesh(uri), kRobotFile)).mesh->file,
            kData + "/packages/nidplan_test_meshes/meshes/box_10x20x30cm.stl");
}

TEST_F(MeshPaths, AnUnknownPackageIsAnErrorAtTheMeshsLine) {
  const std::string e = errorOf("package://no_such_package/meshes/a.stl");
  EXPECT_EQ(e.rfind(kRobotFile + ":5: link 'paddle': mesh 'package://no_such_package/meshes/a.stl'"
                                 ": no package 'no_such_package' in the package path (empty;",
                    0),
            0u)
      << e;
  setPackagePath({kData + "/packages"});
  EXPECT_NE(errorOf("package://no_such_package/a.stl").find("(" + kData + "/packages;"),
            std::string::npos);
  EXPECT_NE(errorOf("package://nidplan_test_meshes").find("a package URI is package://NAME/PATH"),
            std::string::npos);
}

TEST_F(MeshPaths, AMissingOrUnreadableMeshNamesTheUrdfLineAndTheMesh) {
  setPackagePath({kData + "/packages"});
  std::string e = errorOf("package://nidplan_test_meshes/meshes/gone.stl");
  EXPECT_EQ(e, kRobotFile + ":5: link 'paddle': mesh file '" + kData +
                   "/packages/nidplan_test_meshes/meshes/gone.stl': no such file");
  e = errorOf("../meshes/not_a_mesh.stl");
  EXPECT_EQ(e.rfind(kRobotFile + ":5: link 'paddle': mesh file '" + kData +
                        "/robots/../meshes/not_a_mesh.stl': cannot be read: ",
                    0),
            0u)
      << e;
  e = errorOf("http://example.org/a.stl");
  EXPECT_NE(e.find(":5: link 'paddle': mesh 'http://example.org/a.stl': only package://, file://"),
            std::string::npos)
      << e;
  try {
    RobotModel::fromString(robotWithMesh("../meshes/box_10x20x30cm.stl", "1 0 1"), kRobotFile);
    FAIL();
  } catch (const util::InputError& err) {
    EXPECT_NE(std::string(err.what()).find(":5: link 'paddle': mesh "), std::string::npos);
    EXPECT_NE(std::string(err.what()).find("scale must be positive"), std::string::npos);
  }
}

}  // namespace
}  // namespace nidplan::motion
