// The scene a loop step met, as a scenario of its primitive: the bound objects are its targets
// in the arguments' order, so that the primitive binds them again; the others are obstacles.

#include "nidplan/agent/step_scenario.h"

#include <gtest/gtest.h>

#include <string>

#include "nidplan/agent/rule_export.h"
#include "nidplan/motion/scene_writer.h"

namespace nidplan::agent {
namespace {

const std::string kSource = std::string(NIDPLAN_SOURCE_DIR) + "/";

TEST(StepScenario, AGraspOfAnotherObjectMakesItTheTargetAndTheOthersObstacles) {
  const motion::Scene world =
      motion::Scene::fromFile(kSource + "primitives/worlds/robot_table.yaml");
  const motion::MotionPrimitive grasp =
      motion::MotionPrimitive::fromFile(kSource + "primitives/grasp_cylinder.yaml");
  const std::string x = grasp.arguments().front();
  const motion::Scene s = stepScenario(world, grasp, {{x, "c"}});
  // the world has a and b as targets: the grasp of c makes them obstacles, c the first object
  ASSERT_FALSE(s.objects.empty());
  EXPECT_EQ(s.objects.front().name, "c");
  EXPECT_EQ(s.object("c").role, motion::ObjectRole::Target);
  EXPECT_EQ(s.object("a").role, motion::ObjectRole::Obstacle);
  EXPECT_EQ(s.object("b").role, motion::ObjectRole::Obstacle);
  EXPECT_EQ(s.object("table").role, motion::ObjectRole::Support);
  EXPECT_TRUE(scenarioIsFor(grasp, s));
  EXPECT_EQ(grasp.defaultBindings(s), (std::map<std::string, std::string>{{x, "c"}}));
}

TEST(StepScenario, APlaceKeepsItsObjectInTheHandAndBindsItsSupportAgain) {
  motion::Scene met = motion::Scene::fromFile(kSource + "primitives/scenarios/place_1.yaml");
  // another target before the box, which the place does not go to
  motion::SceneObject other = met.object("box1");
  other.name = "box0";
  other.shape.origin.translation().y() += 0.3;
  met.objects.insert(met.objects.begin() + 1, other);
  const motion::MotionPrimitive place =
      motion::MotionPrimitive::fromFile(kSource + "primitives/place_cylinder.yaml");
  std::map<std::string, std::string> bindings;
  for (const std::string& a : place.arguments())
    bindings[a] = a == place.heldArgument() ? "cyl0" : "box1";
  const motion::Scene s = stepScenario(met, place, bindings);
  EXPECT_EQ(s.objects.front().name, "box1");
  EXPECT_EQ(s.object("box1").role, motion::ObjectRole::Target);
  EXPECT_EQ(s.object("box0").role, motion::ObjectRole::Obstacle);
  EXPECT_EQ(s.object("cyl0").role, motion::ObjectRole::Held);
  EXPECT_TRUE(scenarioIsFor(place, s));
  EXPECT_EQ(place.defaultBindings(s), bindings);
  // and its text reads back as a scenario for the place
  const std::string file = ::testing::TempDir() + "step-scenario.yaml";
  EXPECT_TRUE(scenarioIsFor(place, motion::Scene::fromText(motion::sceneYaml(s, file), file)));
}

}  // namespace
}  // namespace nidplan::agent
