// AICO's warm start: the tasks solved at the ends of their windows and at T, joined by straight
// lines; refused where a line passes through a body; what it saves on a homing.

#include "nidplan/motion/aico_warm_start.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "nidplan/motion/motion_planner.h"
#include "nidplan/motion/ompl_planner.h"
#include "nidplan/motion/via_points.h"

namespace nidplan::motion {
namespace {

const std::string kPrimitives = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/";

AicoOptions fastLayer() {
  AicoOptions o;
  o.gauss_newton = 1;
  o.proximity_spheres = 0.003;
  return o;
}

struct Planned {
  MotionPrimitive primitive;
  Scene scene;
  PrimitiveInstance inst;
  KinematicWorld world;
  Planned(const std::string& primitive_file, const std::string& scenario)
      : primitive(MotionPrimitive::fromFile(kPrimitives + primitive_file)),
        scene(Scene::fromFile(kPrimitives + "scenarios/" + scenario + ".yaml")),
        inst(primitive.instantiate(scene, primitive.defaultBindings(scene))),
        world(scene) {
    applyAllowedContacts(world, inst);
    world.setProximitySpheres(0.003);
  }
};

// grasp_3's lines pass no body: through the two pre-grasp ends (t = 75, 90) to the grasp, each
// solved from the one before, straight in between and bent only there.
TEST(WarmStart, IsStraightBetweenTheTasksSolvedAtTheViaTimesAndTheEnd) {
  Planned g("grasp_cylinder.yaml", "grasp_3");
  const MotionProblem& p = g.inst.problem;
  ASSERT_EQ(viaTimes(p), (std::vector<int>{75, 90}));
  const WarmStart warm = warmStart(g.world, p, fastLayer());
  ASSERT_EQ(warm.trajectory.rows(), p.horizon + 1);
  EXPECT_GT(warm.evaluations, 0);
  EXPECT_EQ(warm.trajectory.row(0), p.start.transpose());
  for (int t = 1; t < p.horizon; ++t) {
    const double bend =
        (warm.trajectory.row(t + 1) - 2 * warm.trajectory.row(t) + warm.trajectory.row(t - 1))
            .cwiseAbs()
            .maxCoeff();
    if (t == 75 || t == 90)
      EXPECT_GT(bend, 1e-3) << t;
    else
      EXPECT_LT(bend, 1e-12) << t;
  }
  // each end is inverse kinematics from the end before, as AICO solves one step
  AicoOptions ik = fastLayer();
  Eigen::VectorXd from = p.start;
  for (int t : {75, 90, 100}) {
    const AicoResult r =
        Aico(ik).solve(g.world, stepProblem(p, t, from), from.transpose().replicate(2, 1));
    const Eigen::VectorXd q = clampToBounds(g.world.robot(), r.trajectory.row(1).transpose());
    EXPECT_LT((warm.trajectory.row(t).transpose() - q).cwiseAbs().maxCoeff(), 1e-12) << t;
    from = q;
  }
  // and the grasp's end reaches the cylinder
  g.world.setConfiguration(warm.trajectory.row(p.horizon).transpose());
  EXPECT_LT(finalDistance(g.world, g.inst.measures), g.inst.measures.max_distance);
}

// place_5's straight line takes the palm 8 cm into a cylinder: no warm start, and AICO asked
// for one plans exactly as from q_0 held still.
TEST(WarmStart, ThroughABodyIsRefusedAndAicoStartsCold) {
  Planned pl("place_cylinder.yaml", "place_5");
  EXPECT_EQ(warmStart(pl.world, pl.inst.problem, fastLayer()).trajectory.size(), 0);
  AicoOptions warm = fastLayer();
  warm.warm_start = 1;
  const AicoResult cold = Aico(fastLayer()).solve(pl.world, pl.inst.problem);
  const AicoResult tried = Aico(warm).solve(pl.world, pl.inst.problem);
  EXPECT_EQ(tried.trajectory, cold.trajectory);
  EXPECT_EQ(tried.iterations, cold.iterations);
  EXPECT_GT(tried.task_evaluations, cold.task_evaluations);  // the inverse kinematics' too
}

// A homing's posture target is interpolated from the start: the warm start is nearly the
// optimum, and the plan takes a fraction of the evaluations, with the same success.
TEST(WarmStart, PlansAHomingWithFewerEvaluations) {
  const MotionPrimitive homing = MotionPrimitive::fromFile(kPrimitives + "homing.yaml");
  const Scene scene = Scene::fromFile(kPrimitives + "scenarios/home_1.yaml");
  AicoOptions warm = fastLayer();
  warm.warm_start = 1;
  const MotionPlan cold = makeMotionPlanner("aico", {fastLayer(), {}})->plan(homing, scene, {});
  const MotionPlan plan = makeMotionPlanner("aico", {warm, {}})->plan(homing, scene, {});
  ASSERT_TRUE(cold.measures.s && cold.collision_free);
  EXPECT_TRUE(plan.aico.converged);
  EXPECT_TRUE(plan.measures.s);
  EXPECT_TRUE(plan.collision_free);
  EXPECT_LT(plan.measures.d, 0.01);
  EXPECT_LT(plan.aico.iterations, cold.aico.iterations);
  EXPECT_LT(2 * plan.aico.task_evaluations, cold.aico.task_evaluations);
  EXPECT_LE(plan.measures.l, cold.measures.l + 0.01);
}

}  // namespace
}  // namespace nidplan::motion
