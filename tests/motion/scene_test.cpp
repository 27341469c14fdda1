// Scenario files: what they hold, and a FILE:LINE:COL error for each kind of bad entry.

#include "nidplan/motion/scene.h"

#include <gtest/gtest.h>

#include <string>

#include "nidplan/motion/kinematics.h"
#include "nidplan/motion/scene_contacts.h"
#include "nidplan/util/error.h"

namespace nidplan::motion {
namespace {

const std::string kScenes = std::string(NIDPLAN_TEST_DATA) + "/scenes/";

TEST(Scene, ReadsRobotStartTableAndObjects) {
  Scene s = Scene::fromFile(kScenes + "table_scene.yaml");
  ASSERT_TRUE(s.robot);
  EXPECT_EQ(s.robot->dof(), 14);
  EXPECT_DOUBLE_EQ(s.start[s.robot->dofIndex("a2")], 0.3);
  EXPECT_DOUBLE_EQ(s.start[s.robot->dofIndex("knuckle")], 0.5);
  EXPECT_DOUBLE_EQ(s.start[s.robot->dofIndex("a1")], 0.0);
  ASSERT_EQ(s.objects.size(), 4u);
  EXPECT_EQ(s.objects[0].name, "table");
  EXPECT_EQ(s.objects[0].role, ObjectRole::Support);
  const SceneObject& cyl = s.object("cyl1");
  EXPECT_EQ(cyl.role, ObjectRole::Target);
  EXPECT_EQ(cyl.shape.kind, CollisionShape::Kind::Cylinder);
  EXPECT_DOUBLE_EQ(cyl.shape.size.x(), 0.03);
  EXPECT_DOUBLE_EQ(cyl.shape.size.y(), 0.15);
  EXPECT_TRUE(cyl.pose().translation().isApprox(Eigen::Vector3d(0.6, 0.1, 0.575)));
  EXPECT_TRUE(cyl.axis().isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_EQ(s.object("box1").role, ObjectRole::Obstacle);  // the default role
  EXPECT_NEAR(Eigen::AngleAxisd(s.object("box1").pose().linear()).angle(), 0.3, 1e-12);
  EXPECT_THROW(s.object("nothing"), util::InputError);
}

struct BadScene {
  std::string file;
  int line;
  std::string words;
};
void PrintTo(const BadScene& c, std::ostream* os) {
  *os << c.file;
}

class BadSceneFile : public ::testing::TestWithParam<BadScene> {};

TEST_P(BadSceneFile, GivesFileLineAndReason) {
  const BadScene& c = GetParam();
  try {
    Scene::fromFile(kScenes + c.file);
    FAIL() << "no error for " << c.file;
  } catch (const util::InputError& e) {
    EXPECT_EQ(e.where().file, kScenes + c.file);
    EXPECT_EQ(e.where().line, c.line) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.words), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Files, BadSceneFile,
    ::testing::Values(BadScene{"bad_role.yaml", 8, "enemy"}, BadScene{"bad_start.yaml", 5, "elbow"},
                      BadScene{"bad_size.yaml", 3, "3 numbers"}, BadScene{"bad_yaml.yaml", 4, ""},
                      BadScene{"bad_held_link.yaml", 4, "thumb"},
                      BadScene{"bad_held_without_link.yaml", 4, "names the link that holds it"},
                      BadScene{"bad_nan_start.yaml", 3, "finite number"},
                      BadScene{"bad_base.yaml", 3, "expected a map"},
                      BadScene{"bad_robot_file.yaml", 3, "no_such_robot.urdf"},
                      BadScene{"bad_thin_object.yaml", 5, "from 0.001 to 1000 m"},
                      BadScene{"bad_far_object.yaml", 5, "each coordinate from -1000 to 1000 m"},
                      BadScene{"bad_recursive_alias.yaml", 5, "recursive alias"},
                      BadScene{"bad_misspelt_position.yaml", 5, "unknown key 'positon'"},
                      // 10^9 values once its aliases are expanded, in 566 bytes
                      BadScene{"bad_alias_fan_out.yaml", 3, "aliases of aliases"},
                      BadScene{"bad_sunk_cylinder.yaml", 7,
                               "object 'cyl1' is 0.045 m deep in 'table': objects may touch, not "
                               "overlap"},
                      BadScene{"bad_floating_cylinder.yaml", 9,
                               "object 'cyl1' floats 0.035 m above 'table': free objects rest on "
                               "what is beneath them (tolerance 2 mm)"},
                      BadScene{"bad_beside_table.yaml", 7,
                               "object 'cyl1' has nothing beneath it to rest on"},
                      BadScene{"bad_object_in_robot.yaml", 5,
                               "object 'ball' overlaps the robot at its start by"}));

// Resting is on what is beneath, not on the table alone: a cylinder on a box on the table reads,
// each resting on the nearest object beneath it; the box raised 2.5 mm floats 2.5 mm.
TEST(Scene, AnObjectRestsOnWhatIsBeneathIt) {
  Scene s = Scene::fromFile(kScenes + "stacked_on_box.yaml");
  const auto index = [&](const std::string& name) {
    for (std::size_t k = 0; k < s.objects.size(); ++k)
      if (s.objects[k].name == name)
        return k;
    return s.objects.size();
  };
  const Resting cyl = restingOn(s, index("cyl1")), box = restingOn(s, index("box1"));
  ASSERT_GE(cyl.below, 0);
  EXPECT_EQ(s.objects[cyl.below].name, "box1");
  EXPECT_LT(cyl.gap, 1e-4);
  ASSERT_GE(box.below, 0);
  EXPECT_EQ(s.objects[box.below].name, "table");
  s.objects[index("box1")].shape.origin.translation().z() += 0.0025;
  EXPECT_NEAR(restingOn(s, index("box1")).gap, 0.0025, 1e-4);
  EXPECT_EQ(restingOn(s, index("table")).below, -1);  // nothing is beneath the table
}

TEST(Scene, AHeldObjectSitsInItsLinkAtTheStart) {
  const Scene s = Scene::fromFile(kScenes + "held_scene.yaml");
  const SceneObject& held = s.object("cyl0");
  EXPECT_EQ(held.role, ObjectRole::Held);
  ASSERT_EQ(held.held_by, s.robot->linkIndex("grasp_center"));
  Kinematics kin(*s.robot, s.robot_base);
  kin.update(s.start);
  // the world pose is the link's pose times the offset given in the file
  const Eigen::Isometry3d expected = kin.linkPose(held.held_by) * held.held_offset;
  EXPECT_TRUE(held.pose().isApprox(expected, 1e-12));
  EXPECT_NEAR(held.held_offset.translation().z(), 0.02, 1e-12);
  // its axis is the hand's y axis
  EXPECT_NEAR(held.axis().dot(kin.linkPose(held.held_by).linear().col(1)), 1.0, 1e-6);
  EXPECT_EQ(s.home.size(), s.robot->dof());
  EXPECT_DOUBLE_EQ(s.home[s.robot->dofIndex("a4")], 1.6);
}

}  // namespace
}  // namespace nidplan::motion
