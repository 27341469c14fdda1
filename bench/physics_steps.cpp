// Physics speed: Bullet steps per second for the lwr_sdh arm with six cylinders on
// the table (the arm at rest, and the arm sweeping over the table), and the time of one grasp
// test (closing the fingers, then 1000 steps of hold and jiggle in free space). Each for the
// physics' version 2 (argument 2: objects as polyhedra, the default) and version 1 (Bullet's
// cylinders), side by side.
//
//   build/bench/physics_steps [--benchmark_filter=...]

#include <benchmark/benchmark.h>

#include <string>

#include "benchmark_main.h"
#include "nidplan/motion/kinematics.h"
#include "nidplan/motion/scene.h"
#include "nidplan/sim/grasp_test.h"
#include "nidplan/sim/physics_world.h"

using namespace nidplan;

namespace {

sim::PhysicsSettings physicsVersion(const benchmark::State& state) {
  sim::PhysicsSettings s;
  s.polyhedral_object_contacts = state.range(0) == 2;
  return s;
}

motion::SceneObject standingCylinder(const std::string& name, double x, double y, double z) {
  motion::SceneObject o;
  o.name = name;
  o.shape.kind = motion::CollisionShape::Kind::Cylinder;
  o.shape.size = Eigen::Vector3d(0.03, 0.15, 0.0);
  o.shape.origin = Eigen::Isometry3d::Identity();
  o.shape.origin.translation() = Eigen::Vector3d(x, y, z);
  return o;
}

/// grasp_1's table and two cylinders, and four more cylinders on the table: six in all.
motion::Scene sixCylinders() {
  motion::Scene scene = motion::Scene::fromFile(std::string(NIDPLAN_SOURCE_DIR) +
                                                "/primitives/scenarios/grasp_1.yaml");
  const double z = 0.375;  // standing on the table top at 0.3
  scene.objects.push_back(standingCylinder("cyl3", 0.55, -0.2, z));
  scene.objects.push_back(standingCylinder("cyl4", 0.85, -0.2, z));
  scene.objects.push_back(standingCylinder("cyl5", 0.85, 0.0, z));
  scene.objects.push_back(standingCylinder("cyl6", 0.55, 0.25, z));
  return scene;
}

void PhysicsStepsArmAtRest(benchmark::State& state) {
  sim::PhysicsWorld world(sixCylinders(), physicsVersion(state));
  for (auto _ : state)
    world.step();
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(PhysicsStepsArmAtRest)->ArgName("physics")->Arg(2)->Arg(1);

void PhysicsStepsArmMoving(benchmark::State& state) {
  const motion::Scene scene = sixCylinders();
  sim::PhysicsWorld world(scene, physicsVersion(state));
  Eigen::VectorXd q = scene.start;
  long k = 0;
  for (auto _ : state) {
    // a1 swings the arm over the table and back every 4 s
    q[0] = 0.6 * std::sin(2.0 * 3.14159265358979 * static_cast<double>(k++) / 400.0);
    world.setConfiguration(q);
    world.step();
  }
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(PhysicsStepsArmMoving)->ArgName("physics")->Arg(2)->Arg(1);

/// The hand open around a cylinder at the grasp point, as a grasp trajectory leaves it: the
/// open hand of primitives/grasp_cylinder.yaml, a cylinder of the scenarios' size 2 cm beyond
/// grasp_center along the palm axis, its axis along the palm's y axis.
motion::Scene openHandAroundCylinder() {
  motion::Scene scene =
      motion::Scene::fromFile(std::string(NIDPLAN_SOURCE_DIR) + "/tests/data/sim/robot_only.yaml");
  const motion::RobotModel& r = *scene.robot;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(r.dof());
  q[r.dofIndex("a2")] = 1.0;
  q[r.dofIndex("a4")] = 1.0;
  for (const char* f : {"finger1", "finger2", "finger3"}) {
    const double open = std::string(f) == "finger3" ? 0.3 : 0.5;
    q[r.dofIndex(std::string(f) + "_proximal_joint")] = -open;
    q[r.dofIndex(std::string(f) + "_distal_joint")] = open;
  }
  scene.start = q;
  motion::Kinematics kin(r, scene.robot_base);
  kin.update(q);
  const Eigen::Isometry3d centre = kin.linkPose(r.linkIndex("grasp_center"));
  motion::SceneObject o = standingCylinder("a", 0, 0, 0);
  o.shape.origin.translation() = centre * Eigen::Vector3d(0.0, 0.0, 0.02);
  o.shape.origin.linear().col(2) = centre.linear().col(1);
  o.shape.origin.linear().col(0) = centre.linear().col(2);
  o.shape.origin.linear().col(1) = centre.linear().col(0);
  scene.objects.push_back(o);
  return scene;
}

void OneGraspTest(benchmark::State& state) {
  const motion::Scene scene = openHandAroundCylinder();
  const sim::GraspTest test;
  int g = 0;
  for (auto _ : state) {
    sim::PhysicsWorld world(scene, physicsVersion(state));
    g = test.run(world, "a").g;
    benchmark::DoNotOptimize(g);
  }
  state.counters["g"] = g;
}
BENCHMARK(OneGraspTest)->ArgName("physics")->Arg(2)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  return nidplan::bench::runBenchmarks(argc, argv);
}
