// A scene written as a scenario reads back as the same scene: robot, start, home, table,
// objects with their roles, sizes and poses, a held object in its link; rpyOf inverts the
// format's rotation.

#include "nidplan/motion/scene_writer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "nidplan/util/random.h"

namespace nidplan::motion {
namespace {

const std::string kSource = std::string(NIDPLAN_SOURCE_DIR) + "/";

Eigen::Matrix3d rotation(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// `scene` written into a folder of its own (so that the robot's path must be made relative
// to it) and read back.
Scene writtenAndRead(const Scene& scene, const std::string& name) {
  const std::string dir =
      ::testing::TempDir() + "nidplan-scene-writer-" + std::to_string(::getpid()) + "/" + name;
  std::filesystem::create_directories(dir);
  const std::string file = dir + "/scene.yaml";
  util::writeFileAtomically(file, sceneYaml(scene, file));
  return Scene::fromFile(file);
}

void expectSameScene(const Scene& a, const Scene& b) {
  EXPECT_EQ(std::filesystem::canonical(a.robot_file), std::filesystem::canonical(b.robot_file));
  EXPECT_TRUE(a.robot_base.isApprox(b.robot_base, 1e-12));
  EXPECT_TRUE(a.start.isApprox(b.start, 1e-12)) << a.start.transpose() << "\n"
                                                << b.start.transpose();
  EXPECT_EQ(a.home.size(), b.home.size());
  if (a.home.size() == b.home.size() && a.home.size() > 0) {
    EXPECT_TRUE(a.home.isApprox(b.home, 1e-12));
  }
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const SceneObject &x = a.objects[i], &y = b.objects[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.role, y.role) << x.name;
    EXPECT_EQ(x.shape.kind, y.shape.kind) << x.name;
    EXPECT_EQ(x.shape.size, y.shape.size) << x.name;
    EXPECT_LT((x.pose().matrix() - y.pose().matrix()).cwiseAbs().maxCoeff(), 1e-12) << x.name;
    EXPECT_EQ(x.held_by, y.held_by) << x.name;
    EXPECT_LT((x.held_offset.matrix() - y.held_offset.matrix()).cwiseAbs().maxCoeff(), 1e-12)
        << x.name;
  }
}

TEST(SceneWriter, RpyOfInvertsTheFormatsRotation) {
  util::Rng rng(4);
  for (int k = 0; k < 200; ++k) {
    const double roll = (2 * rng.uniform() - 1) * 3.1, pitch = (2 * rng.uniform() - 1) * 1.5,
                 yaw = (2 * rng.uniform() - 1) * 3.1;
    const Eigen::Vector3d r = rpyOf(rotation(roll, pitch, yaw));
    EXPECT_NEAR(r.x(), roll, 1e-9);
    EXPECT_NEAR(r.y(), pitch, 1e-9);
    EXPECT_NEAR(r.z(), yaw, 1e-9);
  }
  // at pitch pi/2 only roll - yaw counts: the rotation, not the angles, comes back
  const Eigen::Matrix3d locked = rotation(0.4, M_PI / 2, -0.3);
  const Eigen::Vector3d r = rpyOf(locked);
  EXPECT_LT((rotation(r.x(), r.y(), r.z()) - locked).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(SceneWriter, ShippedScenariosReadBackAsTheSameScene) {
  for (const char* file :
       {"primitives/scenarios/grasp_1.yaml", "primitives/scenarios/place_1.yaml",
        "primitives/worlds/robot_table.yaml", "tests/data/scenes/table_scene.yaml"}) {
    SCOPED_TRACE(file);
    const Scene scene = Scene::fromFile(kSource + file);
    expectSameScene(scene, writtenAndRead(scene, std::filesystem::path(file).stem().string()));
  }
}

TEST(SceneWriter, AHeldObjectStaysInItsLinkAndTurnedObjectsKeepTheirPose) {
  Scene scene = Scene::fromFile(kSource + "primitives/scenarios/place_1.yaml");
  bool held = false;
  for (const SceneObject& o : scene.objects)
    held = held || (o.role == ObjectRole::Held && o.held_by >= 0);
  ASSERT_TRUE(held);
  // a cylinder lying on its side, turned about z as well, and a base moved and turned
  SceneObject lying = scene.objects.front();
  for (SceneObject& o : scene.objects)
    if (o.role == ObjectRole::Target)
      lying = o;
  lying.name = "lying";
  lying.role = ObjectRole::Obstacle;
  lying.shape.kind = CollisionShape::Kind::Cylinder;
  lying.shape.size = Eigen::Vector3d(0.03, 0.15, 0.0);
  lying.shape.origin.linear() = rotation(M_PI / 2, 0.0, 0.7);
  lying.shape.origin.translation() = Eigen::Vector3d(0.8, 0.35, 0.33);
  scene.objects.push_back(lying);
  expectSameScene(scene, writtenAndRead(scene, "lying"));
}

TEST(SceneWriter, AnOverlapToleranceIsWrittenAndTakenWhenReadBack) {
  Scene scene = Scene::fromFile(kSource + "primitives/scenarios/grasp_1.yaml");
  const std::string file = ::testing::TempDir() + "scene-writer-tolerance.yaml";
  EXPECT_EQ(sceneYaml(scene, file).find("overlap_tolerance"), std::string::npos);  // the default
  // the target sunk 4 mm into the table: refused at the default, taken at 5 mm
  for (SceneObject& o : scene.objects)
    if (o.role == ObjectRole::Target)
      o.shape.origin.translation().z() -= 0.004;
  try {
    Scene::fromText(sceneYaml(scene, file), file);
    FAIL() << "a target 4 mm deep in the table was taken at 2 mm";
  } catch (const util::InputError& e) {
    EXPECT_NE(e.message().find("(tolerance 2 mm)"), std::string::npos) << e.message();
  }
  scene.overlap_tolerance = kRecordedOverlapTolerance;
  EXPECT_EQ(Scene::fromText(sceneYaml(scene, file), file).overlap_tolerance, 0.005);
  try {
    Scene::fromText(sceneYaml(scene, file) + "overlap_tolerance: 0.02\n", file);
    FAIL() << "a second key was taken";
  } catch (const util::InputError&) {
  }
  std::string text = sceneYaml(scene, file);
  text.replace(text.find("overlap_tolerance: 0.005"), 24, "overlap_tolerance: 0.02");
  try {
    Scene::fromText(text, file);
    FAIL() << "a tolerance past 1 cm was taken";
  } catch (const util::InputError& e) {
    EXPECT_NE(e.message().find("overlap_tolerance is from 0 to 0.01 m"), std::string::npos)
        << e.message();
    EXPECT_NE(std::string(e.what()).find(file + ":"), std::string::npos) << e.what();  // its line
  }
}

TEST(SceneWriter, AJointPastItsLimitByRoundingIsPutOnIt) {
  Scene scene = Scene::fromFile(kSource + "primitives/scenarios/grasp_1.yaml");
  const int a2 = scene.robot->dofIndex("a2");
  scene.start[a2] = scene.robot->dofJoint(a2).upper + 1e-12;
  const Scene back = writtenAndRead(scene, "limit");  // fromFile refuses a value past a limit
  EXPECT_EQ(back.start[a2], scene.robot->dofJoint(a2).upper);
}

}  // namespace
}  // namespace nidplan::motion
