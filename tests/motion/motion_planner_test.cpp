// The motion planners, made by name from their registry: AICO, OMPL, or AICO with the OMPL
// fallback; their parameters; one planner shared by threads.

#include "nidplan/motion/motion_planner.h"

#include <gtest/gtest.h>

#include <string>
#include <thread>

#include "nidplan/util/error.h"

namespace nidplan::motion {
namespace {

const std::string kScenes = std::string(NIDPLAN_TEST_DATA) + "/scenes/";
const std::string kPrimitives = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/";

MotionPlan planWith(const std::string& planner, const MotionPrimitive& primitive,
                    const Scene& scene, const std::map<std::string, std::string>& bindings,
                    const AicoOptions& aico = {}, const OmplOptions& ompl = {}) {
  return makeMotionPlanner(planner, {aico, ompl})->plan(primitive, scene, bindings);
}

struct PlanarReach : ::testing::Test {
  MotionPrimitive reach = MotionPrimitive::fromFile(kScenes + "planar_reach.yaml");
  Scene wall = Scene::fromFile(kScenes + "planar_wall.yaml");
  OmplOptions ompl;
  void SetUp() override { ompl.seed = 5; }
};

TEST_F(PlanarReach, RobotWithoutMovingJointsIsAnInputError) {
  const Scene fixed = Scene::fromFile(kScenes + "planar_fixed.yaml");
  for (const char* planner : {"aico", "ompl", "aico+ompl"}) {
    try {
      planWith(planner, reach, fixed, {}, {}, ompl);
      FAIL() << "no error";
    } catch (const util::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("no moving joint"), std::string::npos) << e.what();
      EXPECT_NE(e.where().file.find("planar3_fixed.urdf"), std::string::npos) << e.what();
    }
  }
}

TEST_F(PlanarReach, AicoAloneCrossesTheWall) {
  MotionPlan plan = planWith("aico", reach, wall, {}, {}, ompl);
  EXPECT_EQ(plan.planner, "aico");
  EXPECT_FALSE(plan.collision_free);
  EXPECT_GT(plan.aico.iterations, 0);
}

TEST_F(PlanarReach, FallbackProducesAFreePathToTheTarget) {
  MotionPlan plan = planWith("aico+ompl", reach, wall, {}, {}, ompl);
  // OMPL's path, possibly smoothed by AICO seeded with it.
  EXPECT_TRUE(plan.planner == "ompl" || plan.planner == "ompl+aico") << plan.planner;
  ASSERT_TRUE(plan.ompl.solved) << plan.ompl.message;
  EXPECT_TRUE(plan.collision_free);
  EXPECT_TRUE(plan.measures.s) << "d " << plan.measures.d << " c " << plan.measures.c;
  EXPECT_EQ(plan.trajectory.rows(), 41);
  EXPECT_GT(plan.aico.iterations, 0);  // AICO ran first
}

TEST_F(PlanarReach, OmplAlonePlansToAnEndConfiguration) {
  MotionPlan plan = planWith("ompl", reach, wall, {}, {}, ompl);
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
  MotionPlan alone = planWith("aico", home, scene, home.defaultBindings(scene));
  ASSERT_TRUE(alone.aico.converged && alone.collision_free && alone.measures.s);
  MotionPlan plan = planWith("aico+ompl", home, scene, home.defaultBindings(scene));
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
  const MotionPlan reference = planWith("aico", grasp, scene, grasp.defaultBindings(scene));
  const MotionPlan plan = planWith("aico", grasp, scene, grasp.defaultBindings(scene), fast);
  ASSERT_TRUE(reference.measures.s && reference.collision_free);
  EXPECT_TRUE(plan.aico.converged);
  EXPECT_TRUE(plan.measures.s);
  EXPECT_TRUE(plan.collision_free);
  EXPECT_LT(plan.measures.d, 0.01);
  EXPECT_LT(2 * plan.aico.task_evaluations, reference.aico.task_evaluations);
}

TEST(MotionPlanner, TheRegistryMakesEachPlannerByName) {
  std::vector<std::string> names;
  for (const MotionPlannerEntry& e : motionPlannerRegistry()) {
    names.push_back(e.name);
    EXPECT_EQ(makeMotionPlanner(e.name)->name(), e.name);
    EXPECT_FALSE(e.summary.empty()) << e.name;
  }
  EXPECT_EQ(names, (std::vector<std::string>{"aico", "ompl", "aico+ompl"}));
  EXPECT_EQ(motionPlannerNames("|"), "aico|ompl|aico+ompl");
  try {
    makeMotionPlanner("chomp");
    FAIL() << "no error";
  } catch (const util::InputError& e) {
    EXPECT_STREQ(e.what(), "unknown motion planner 'chomp' (known: aico, ompl, aico+ompl)");
  }
}

// Each planner declares the settings it reads: aico AICO's, ompl the fallback's, aico+ompl both.
TEST(MotionPlanner, EachPlannerDeclaresTheSettingsItUses) {
  const auto aico = makeMotionPlanner("aico");
  const auto ompl = makeMotionPlanner("ompl");
  const auto both = makeMotionPlanner("aico+ompl");
  EXPECT_TRUE(aico->parameters().has("max_iterations"));
  EXPECT_FALSE(aico->parameters().has("time_limit"));
  EXPECT_TRUE(ompl->parameters().has("time_limit"));
  EXPECT_FALSE(ompl->parameters().has("max_iterations"));
  EXPECT_EQ(both->parameters().size(), aico->parameters().size() + ompl->parameters().size());
  both->parameters().set("time_limit", 7);
  both->parameters().set("max_relocations", 2);
  EXPECT_EQ(both->settings().ompl.time_limit, 7.0);
  EXPECT_EQ(both->settings().aico.max_relocations, 2);
  EXPECT_THROW(aico->parameters().set("time_limit", 7), util::InputError);
}

// A setting made through the planner's parameters is what its next plan runs with.
TEST_F(PlanarReach, ASettingByNameChangesTheNextPlan) {
  const auto planner = makeMotionPlanner("aico", {AicoOptions{}, ompl});
  const MotionPlan before = planner->plan(reach, wall, {});
  ASSERT_GT(before.aico.iterations, 2);
  planner->parameters().setFromString("max_iterations=2");
  const MotionPlan after = planner->plan(reach, wall, {});
  EXPECT_EQ(after.aico.iterations, 2);
  EXPECT_FALSE(after.aico.converged);
}

// plan() keeps no state: one planner planning on two threads at once gives each the plan it
// gives alone (tuning runs its trials so).
TEST_F(PlanarReach, OnePlannerPlansOnSeveralThreadsAsAlone) {
  const auto planner = makeMotionPlanner("aico+ompl", {AicoOptions{}, ompl});
  const MotionPlan alone = planner->plan(reach, wall, {});
  MotionPlan a, b;
  std::thread first([&] { a = planner->plan(reach, wall, {}); });
  std::thread second([&] { b = planner->plan(reach, wall, {}); });
  first.join();
  second.join();
  EXPECT_EQ(a.planner, alone.planner);
  EXPECT_EQ(a.trajectory, alone.trajectory);
  EXPECT_EQ(b.trajectory, alone.trajectory);
}

}  // namespace
}  // namespace nidplan::motion
