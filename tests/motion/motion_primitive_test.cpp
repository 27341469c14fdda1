// Motion primitive files: what they hold, their tunable precisions, binding to a scenario, the
// shipped primitives and scenarios, and FILE:LINE errors for bad files.

#include "nidplan/motion/motion_primitive.h"

#include <gtest/gtest.h>

#include <string>

#include "nidplan/motion/aico.h"
#include "nidplan/util/error.h"

namespace nidplan::motion {
namespace {

const std::string kPrimitives = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/";
// Broken primitive files live with the scene fixtures.
const std::string kData = std::string(NIDPLAN_TEST_DATA) + "/scenes/bad_primitives/";

TEST(MotionPrimitive, GraspFileHoldsTheSymbolTasksAndTunables) {
  MotionPrimitive p = MotionPrimitive::fromFile(kPrimitives + "grasp_cylinder.yaml");
  EXPECT_EQ(p.action(), "graspCylinder");
  EXPECT_EQ(p.arguments(), std::vector<std::string>{"X"});
  EXPECT_EQ(p.outcome(), "inhand(X) -on(X Y) -home(R)");
  EXPECT_EQ(p.horizon(), 100);
  ASSERT_EQ(p.tasks().size(), 9u);
  EXPECT_EQ(p.tasks()[0].type, "position");
  EXPECT_EQ(p.tasks()[0].precision.kind, PrecisionSchedule::Kind::MidEnd);
  const util::ParameterSet alpha = p.tunables();
  ASSERT_GE(alpha.size(), 6u);
  EXPECT_EQ(alpha[0].name, "reach.end");  // fields in name order
  EXPECT_DOUBLE_EQ(alpha[0].value(), 1e3);
  EXPECT_DOUBLE_EQ(alpha[0].min, 1e0);
  EXPECT_DOUBLE_EQ(alpha[0].max, 1e6);
  p.setPrecision("reach.end", 42.0);
  EXPECT_DOUBLE_EQ(p.tasks()[0].precision.end, 42.0);
  EXPECT_DOUBLE_EQ(alpha[0].value(), 42.0);  // the set reads the primitive
  try {                                      // at the task's line
    p.setPrecision("reach.end", 1e9);
    FAIL() << "out of bounds and set";
  } catch (const util::InputError& e) {
    EXPECT_EQ(e.where().line, p.tasks()[0].line) << e.what();
    EXPECT_NE(std::string(e.what()).find("must lie in [1, 1e+06], got 1e+09"), std::string::npos)
        << e.what();
  }
  EXPECT_DOUBLE_EQ(p.tasks()[0].precision.end, 42.0);
  // the pre-grasp via point: a window of the horizon
  EXPECT_EQ(p.tasks()[1].name, "approach");
  EXPECT_EQ(p.tasks()[1].precision.kind, PrecisionSchedule::Kind::Window);
  p.setPrecision("approach.window", 3.0);
  EXPECT_DOUBLE_EQ(p.tasks()[1].precision.mid, 3.0);
  EXPECT_THROW(p.setPrecision("posture.constant", 1.0), util::InputError);  // not tunable
}

TEST(MotionPrimitive, InstantiatesOnAScenario) {
  MotionPrimitive p = MotionPrimitive::fromFile(kPrimitives + "grasp_cylinder.yaml");
  Scene scene = Scene::fromFile(kPrimitives + "scenarios/grasp_1.yaml");
  auto bindings = p.defaultBindings(scene);
  ASSERT_EQ(bindings.at("X"), "cyl1");  // the scene's target
  PrimitiveInstance inst = p.instantiate(scene, bindings);
  const MotionProblem& prob = inst.problem;
  EXPECT_EQ(prob.horizon, 100);
  EXPECT_EQ(prob.start, scene.start);
  // W = 10 [.1 .1 .2 .2 .2 1 1] and 10 * .1 for the hand joints.
  EXPECT_DOUBLE_EQ(prob.step_metric(2, 2), 2.0);
  EXPECT_DOUBLE_EQ(prob.step_metric(6, 6), 10.0);
  EXPECT_DOUBLE_EQ(prob.step_metric(10, 10), 1.0);
  EXPECT_DOUBLE_EQ(prob.step_metric(0, 1), 0.0);
  // The reach target runs from the grasp point (2 cm beyond the grasp centre) at the start to
  // the cylinder's centre.
  const Task& reach = prob.tasks[0];
  KinematicWorld world(scene);
  const Eigen::Vector3d point(0.0, 0.0, 0.02);
  const Eigen::Vector3d from =
      world.kinematics().pointPosition(scene.robot->linkIndex("grasp_center"), point);
  EXPECT_LT((reach.targets.row(0).transpose() - from).norm(), 1e-12);
  EXPECT_LT((reach.targets.row(100).transpose() - scene.object("cyl1").pose().translation()).norm(),
            1e-12);
  EXPECT_DOUBLE_EQ(reach.precisions[0], 0.0);
  EXPECT_DOUBLE_EQ(reach.precisions[50], 1e-2);
  EXPECT_DOUBLE_EQ(reach.precisions[100], 1e3);
  // The pre-grasp from t = 60 to 75, the alignment in the last 70 %.
  EXPECT_DOUBLE_EQ(prob.tasks[1].precisions[59], 0.0);
  EXPECT_DOUBLE_EQ(prob.tasks[1].precisions[60], 1e3);
  EXPECT_DOUBLE_EQ(prob.tasks[1].precisions[75], 1e3);
  EXPECT_DOUBLE_EQ(prob.tasks[1].precisions[76], 0.0);
  EXPECT_EQ(prob.tasks[3].name, "align");
  EXPECT_DOUBLE_EQ(prob.tasks[3].precisions[29], 0.0);
  EXPECT_DOUBLE_EQ(prob.tasks[3].precisions[30], 1e1);
  EXPECT_TRUE(inst.allowed_contacts.empty());  // the fingers keep clear of the cylinder
  EXPECT_EQ(inst.measures.distance_link, scene.robot->linkIndex("grasp_center"));
  EXPECT_EQ(inst.measures.distance_point, point);
  EXPECT_DOUBLE_EQ(inst.measures.max_distance, 0.05);
  EXPECT_THROW(p.instantiate(scene, {}), util::InputError);  // X unbound
  EXPECT_THROW(p.instantiate(scene, {{"X", "nothing"}}), util::InputError);
}

TEST(MotionPrimitive, ExpertGraspSucceedsOnTheEasyScenario) {
  MotionPrimitive p = MotionPrimitive::fromFile(kPrimitives + "grasp_cylinder.yaml");
  Scene scene = Scene::fromFile(kPrimitives + "scenarios/grasp_1.yaml");
  PrimitiveInstance inst = p.instantiate(scene, p.defaultBindings(scene));
  KinematicWorld world(scene);
  applyAllowedContacts(world, inst);
  AicoResult r = Aico().solve(world, inst.problem);
  TrajectoryMeasures m = measureTrajectory(world, r.trajectory, r.iterations, inst.measures);
  EXPECT_TRUE(m.s) << "d " << m.d << " c " << m.c << " m " << m.m << " i " << m.i;
  EXPECT_LT(m.d, 0.02);
}

// Every shipped scenario loads, starts free of collisions, and binds to its primitive.
TEST(MotionPrimitive, ShippedScenariosFitTheirPrimitives) {
  const std::pair<const char*, const char*> kinds[] = {
      {"grasp", "grasp_cylinder.yaml"}, {"place", "place_cylinder.yaml"}, {"home", "homing.yaml"}};
  for (const auto& [prefix, file] : kinds) {
    MotionPrimitive p = MotionPrimitive::fromFile(kPrimitives + file);
    for (int i = 1; i <= 6; ++i) {
      const std::string path =
          kPrimitives + "scenarios/" + prefix + "_" + std::to_string(i) + ".yaml";
      Scene scene = Scene::fromFile(path);
      KinematicWorld world(scene);
      EXPECT_FALSE(world.collisions().anyCollision()) << path;
      PrimitiveInstance inst = p.instantiate(scene, p.defaultBindings(scene));
      EXPECT_NO_THROW(inst.problem.check()) << path;
    }
  }
}

struct BadPrimitive {
  std::string file;
  int line;
  std::string words;
};
void PrintTo(const BadPrimitive& c, std::ostream* os) {
  *os << c.file;
}
class BadPrimitiveFile : public ::testing::TestWithParam<BadPrimitive> {};

TEST_P(BadPrimitiveFile, GivesFileLineAndReason) {
  const BadPrimitive& c = GetParam();
  try {
    MotionPrimitive p = MotionPrimitive::fromFile(kData + c.file);
    Scene scene = Scene::fromFile(kPrimitives + "scenarios/grasp_1.yaml");
    p.instantiate(scene, p.defaultBindings(scene));
    FAIL() << "no error for " << c.file;
  } catch (const util::InputError& e) {
    EXPECT_EQ(e.where().file, kData + c.file);
    EXPECT_EQ(e.where().line, c.line) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.words), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Files, BadPrimitiveFile,
    ::testing::Values(BadPrimitive{"bad_map_type.yaml", 9, "wiggle"},
                      BadPrimitive{"bad_tunable.yaml", 8, "constant"},
                      BadPrimitive{"unknown_link.yaml", 4, "thumb_tip"},
                      BadPrimitive{"bad_window.yaml", 11, "from <= to"},
                      // .nan and .inf pass range checks: refused as such
                      BadPrimitive{"nan_precision.yaml", 7, "finite number"},
                      BadPrimitive{"bad_interpolate.yaml", 7, "true or false"},
                      BadPrimitive{"measures_scalar.yaml", 8, "expected a map"},
                      BadPrimitive{"negative_scale.yaml", 3, "positive"},
                      BadPrimitive{"zero_axis.yaml", 5, "must not be zero"},
                      BadPrimitive{"duplicate_key.yaml", 4, "given twice"},
                      BadPrimitive{"bad_max_iterations.yaml", 9, "whole number"},
                      BadPrimitive{"unnamed_task.yaml", 4, "needs a name"},
                      BadPrimitive{"zero_weight.yaml", 3, "must be positive"},
                      BadPrimitive{"zero_threshold.yaml", 8, "must be positive"},
                      BadPrimitive{"zero_world_axis.yaml", 5, "must not be zero"},
                      BadPrimitive{"missing_map_type.yaml", 5, "missing type:"},
                      BadPrimitive{"noise_outcome.yaml", 3, "not <noise>"},
                      // a misspelt key would leave its default in force
                      BadPrimitive{"misspelt_precision.yaml", 11, "unknown key 'precsion'"},
                      BadPrimitive{"mixed_schedule.yaml", 7, "unknown key 'constant'"},
                      BadPrimitive{"misspelt_end.yaml", 7, "unknown key 'ned'"},
                      BadPrimitive{"misspelt_measure.yaml", 10, "unknown key 'max_distnace'"},
                      // found only against the robot or the scene, yet at their lines
                      BadPrimitive{"empty_tasks.yaml", 3, "at least one task"},
                      BadPrimitive{"step_metric_too_long.yaml", 4, "the diagonal has 30 entries"},
                      BadPrimitive{"measures_unknown_link.yaml", 10, "has no link 'thumb_tip'"},
                      BadPrimitive{"allow_contact_unknown_object.yaml", 8, "no object 'cyl9'"},
                      BadPrimitive{"measures_configuration_short.yaml", 10,
                                   "one value per moving joint"}));

}  // namespace
}  // namespace nidplan::motion
