// Planning a primitive with AICO, OMPL, or AICO with the OMPL fallback.

#include "nidplan/motion/motion_planner.h"

#include <gtest/gtest.h>

#include <string>

#include "nidplan/util/error.h"

namespace nidplan::motion {
namespace {

const std::string kScenes = std::string(NIDPLAN_TEST_DATA) + "/scenes/";
const std::string kPrimitives = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/";

struct PlanarReach : ::testing::Test {
  MotionPrimitive reach = MotionPrimitive::fromFile(kScenes + "planar_reach.yaml");
  Scene wall = Scene::fromFile(kScenes + "planar_wall.yaml");
  OmplOptions ompl;
  void SetUp() override { ompl.seed = 5; }
};

TEST_F(PlanarReach, RobotWithoutMovingJointsIsAnInputError) {
  const Scene fixed = Scene::fromFile(kScenes + "planar_fixed.yaml");
  for (PlannerChoice c : {PlannerChoice::Aico, PlannerChoice::Ompl, PlannerChoice::AicoThenOmpl}) {
    try {
      planPrimitive(reach, fixed, {}, c, {}, ompl);
      FAIL() << "no error";
    } catch (const util::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("no moving joint"), std::string::npos) << e.what();
      EXPECT_NE(e.where().file.find("planar3_fixed.urdf"), std::string::npos) << e.what();
    }
  }
}

TEST_F(PlanarReach, AicoAloneCrossesTheWall) {
  MotionPlan plan = planPrimitive(reach, wall, {}, PlannerChoice::Aico, {}, ompl);
  EXPECT_EQ(plan.planner, "aico");
  EXPECT_FALSE(plan.collision_free);
  EXPECT_GT(plan.aico.iterations, 0);
}

TEST_F(PlanarReach, FallbackProducesAFreePathToTheTarget) {
  MotionPlan plan = planPrimitive(reach, wall, {}, PlannerChoice::AicoThenOmpl, {}, ompl);
  // OMPL's path, possibly smoothed by AICO seeded with it.
  EXPECT_TRUE(plan.planner == "ompl" || plan.planner == "ompl+aico") << plan.planner;
  ASSERT_TRUE(plan.ompl.solved) << plan.ompl.message;
  EXPECT_TRUE(plan.collision_free);
  EXPECT_TRUE(plan.measures.s) << "d " << plan.measures.d << " c " << plan.measures.c;
  EXPECT_EQ(plan.trajectory.rows(), 41);
  EXPECT_GT(plan.aico.iterations, 0);  // AICO ran first
}

TEST_F(PlanarReach, OmplAlonePlansToAnEndConfiguration) {
  MotionPlan plan = planPrimitive(reach, wall, {}, PlannerChoice::Ompl, {}, ompl);
  EXPECT_EQ(plan.planner, "ompl");
  EXPECT_EQ(plan.aico.iterations, 0);  // AICO did not run
  EXPECT_TRUE(plan.collision_free);
  EXPECT_LT(plan.measures.d, 0.05);
}

// Homing, whose AICO plan converges in a few sweeps: the grasps' outcomes hang on rounding (a
// change of the last bit in a message flips some of them) and on the hand, which is retuned.
TEST(MotionPlanner, AicoKeepsItsPlanWhenItIsGood) {
  MotionPrimitive home = MotionPrimitive::fromFile(kPrimitives + "homing.yaml");
  Scene scene = Scene::fromFile(kPrimitives + "scenarios/home_1.yaml");
  MotionPlan alone =
      planPrimitive(home, scene, home.defaultBindings(scene), PlannerChoice::Aico, {}, {});
  ASSERT_TRUE(alone.aico.converged && alone.collision_free && alone.measures.s);
  MotionPlan plan =
      planPrimitive(home, scene, home.defaultBindings(scene), PlannerChoice::AicoThenOmpl, {}, {});
  EXPECT_EQ(plan.planner, "aico");
  EXPECT_EQ(plan.ompl.solved, false);  // OMPL did not run
  EXPECT_EQ(plan.trajectory, alone.trajectory);
  EXPECT_TRUE(plan.collision_free);
  EXPECT_TRUE(plan.measures.s);
}

// The fast layer (AICO's Gauss-Newton form on sphere-covered links) plans the shipped grasp of
// grasp_1 as the reference does, with far fewer task evaluations: what makes it fast.
TEST(MotionPlanner, FastLayerPlansTheGraspWithFewerEvaluations) {
  MotionPrimitive grasp = MotionPrimitive::fromFile(kPrimitives + "grasp_cylinder.yaml");
  Scene scene = Scene::fromFile(kPrimitives + "scenarios/grasp_1.yaml");
  AicoOptions fast;
  fast.gauss_newton = 1;
  fast.proximity_spheres = 0.003;
  const MotionPlan reference =
      planPrimitive(grasp, scene, grasp.defaultBindings(scene), PlannerChoice::Aico, {}, {});
  const MotionPlan plan =
      planPrimitive(grasp, scene, grasp.defaultBindings(scene), PlannerChoice::Aico, fast, {});
  ASSERT_TRUE(reference.measures.s && reference.collision_free);
  EXPECT_TRUE(plan.aico.converged);
  EXPECT_TRUE(plan.measures.s);
  EXPECT_TRUE(plan.collision_free);
  EXPECT_LT(plan.measures.d, 0.01);
  EXPECT_LT(2 * plan.aico.task_evaluations, reference.aico.task_evaluations);
}

TEST(MotionPlanner, PlannerNames) {
  EXPECT_EQ(plannerChoiceFromName("aico+ompl"), PlannerChoice::AicoThenOmpl);
  EXPECT_EQ(plannerChoiceFromName("ompl"), PlannerChoice::Ompl);
  EXPECT_THROW(plannerChoiceFromName("chomp"), util::InputError);
}

}  // namespace
}  // namespace nidplan::motion
