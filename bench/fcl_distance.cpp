// What a motion plan's distance queries cost, and why a 20 ms grasp plan is out of
// reach with FCL and the reference layer's AICO. Two parts, in one run:
//
// 1. FCL's distance between the shapes our robot and scenes are made of, for poses within a
//    proximity margin (0 to 4 cm apart, as the queries of a plan are): the finger-sized link
//    cylinder against an object cylinder and against a box, with FCL's two GJK solvers (libccd's
//    and FCL's own) at several tolerances, FCL's own with its cached guess on coherent pose
//    sequences (as relocations query), and the closed-form sphere distances for scale.
//    Accuracy is against libccd at 1e-12.
// 2. AICO on the six grasp scenarios with the expert precisions, in the world the motion planners
//    build: task evaluations, FCL distance queries, and those queries' cost at the measured
//    per-query time (libccd at 1e-7, the project's setting), beside AICO's own CPU time (the
//    median of three runs); and what those task evaluations cost without any distance query
//    (the same problem without its proximity task, per evaluation, times the plan's count).
//
//   build/bench/fcl_distance [--out DIR]
//
// Markdown on stdout and in DIR/fcl_distance.md (default bench/results).

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/detail/gjk_solver_indep.h>
#include <fcl/narrowphase/detail/gjk_solver_libccd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "bench_options.h"
#include "bench_output.h"
#include "bench_timing.h"
#include "nidplan/motion/aico.h"
#include "nidplan/motion/motion_primitive.h"
#include "nidplan/motion/proximity_task.h"

using namespace nidplan;

namespace {

constexpr int kSequences = 400, kSteps = 50;  // coherent pose sequences: 20,000 poses

struct Query {
  double us = 0, max_error = 0;
};

// Poses of the link cylinder relative to the object at the origin: random starts 0 to 4 cm
// from it, each followed by small steps (2 mm, 0.02 rad) as between two relocations.
template <typename Object>
std::vector<fcl::Transform3d> nearPoses(const fcl::Cylinderd& link, const Object& object) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(-1, 1);
  fcl::detail::GJKSolver_libccd<double> exact;
  exact.distance_tolerance = 1e-12;
  std::vector<fcl::Transform3d> poses;
  const fcl::Transform3d origin = fcl::Transform3d::Identity();
  while (poses.size() < static_cast<std::size_t>(kSequences * kSteps)) {
    fcl::Transform3d t = fcl::Transform3d::Identity();
    t.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
    t.translation() = 0.15 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    double d = -1;
    exact.shapeDistance(link, t, object, origin, &d, nullptr, nullptr);
    if (!(d > 0 && d < 0.04))
      continue;
    for (int k = 0; k < kSteps; ++k) {
      poses.push_back(t);
      t.translation() += 0.002 * Eigen::Vector3d(u(rng), u(rng), u(rng));
      t.linear() =
          t.linear() * Eigen::AngleAxisd(0.02, Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized())
                           .toRotationMatrix();
    }
  }
  return poses;
}

template <typename Solver, typename Shape, typename Object>
Query timeQueries(Solver& solver, const Shape& link, const Object& object,
                  const std::vector<fcl::Transform3d>& poses, const std::vector<double>& truth,
                  bool reset_guess_per_sequence) {
  Query q;
  const fcl::Transform3d origin = fcl::Transform3d::Identity();
  const double c0 = bench::threadSeconds();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if constexpr (std::is_same_v<Solver, fcl::detail::GJKSolver_indep<double>>)
      if (reset_guess_per_sequence && i % kSteps == 0)
        solver.setCachedGuess(fcl::Vector3d::UnitX());
    double d = -1;
    solver.shapeDistance(link, poses[i], object, origin, &d, nullptr, nullptr);
    if (!truth.empty() && truth[i] > 0 && d > 0)
      q.max_error = std::max(q.max_error, std::abs(d - truth[i]));
  }
  q.us = 1e6 * (bench::threadSeconds() - c0) / static_cast<double>(poses.size());
  return q;
}

std::string fmt(const char* format, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

// Part 1 for one object shape; returns libccd's time per query at 1e-7.
template <typename Object>
double queryTable(const std::string& name, const Object& object, std::string& md) {
  const fcl::Cylinderd link(0.012, 0.08);  // a finger link: radius 1.2 cm, 8 cm long
  const std::vector<fcl::Transform3d> poses = nearPoses(link, object);
  std::vector<double> truth(poses.size());
  {
    fcl::detail::GJKSolver_libccd<double> exact;
    exact.distance_tolerance = 1e-12;
    for (std::size_t i = 0; i < poses.size(); ++i)
      exact.shapeDistance(link, poses[i], object, fcl::Transform3d::Identity(), &truth[i], nullptr,
                          nullptr);
  }
  double ours = 0;
  for (double tol : {1e-9, 1e-7, 1e-6}) {
    fcl::detail::GJKSolver_libccd<double> ccd;
    ccd.distance_tolerance = tol;
    const Query q = timeQueries(ccd, link, object, poses, truth, false);
    if (tol == 1e-7)
      ours = q.us;
    md += "| " + name + " | libccd (FCL's default) | " + fmt("%.0e", tol) + " | " +
          fmt("%.2f", q.us) + " | " + fmt("%.1e", q.max_error) + " |\n";
  }
  for (double tol : {1e-9, 1e-7, 1e-6})
    for (bool warm : {false, true}) {
      fcl::detail::GJKSolver_indep<double> indep;
      indep.gjk_tolerance = tol;
      indep.enableCachedGuess(warm);
      const Query q = timeQueries(indep, link, object, poses, truth, warm);
      md += "| " + name + " | FCL's own" + (warm ? ", cached guess" : "") + " | " +
            fmt("%.0e", tol) + " | " + fmt("%.2f", q.us) + " | " + fmt("%.1e", q.max_error) +
            " |\n";
    }
  {
    const fcl::Sphered sphere(0.012);
    fcl::detail::GJKSolver_libccd<double> ccd;
    const Query q = timeQueries(ccd, sphere, object, poses, {}, false);
    md += "| sphere r 1.2 cm - " + name.substr(name.find('-') + 2) + " | closed form (FCL) | - | " +
          fmt("%.2f", q.us) + " | exact |\n";
  }
  return ours;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out = std::string(NIDPLAN_SOURCE_DIR) + "/bench/results";
  CLI::App app{"FCL distance queries and the cost of a grasp plan", "fcl_distance"};
  app.add_option("--out", out, "folder of fcl_distance.md")->capture_default_str();
  if (const auto exit_code = bench::parseOptions(app, argc, argv))
    return *exit_code;
  std::string md =
      "# FCL distance queries and the cost of a grasp plan\n\n```\nbuild/bench/fcl_distance\n```"
      "\n\nOne query: the link cylinder (r 1.2 cm, 8 cm) 0 to 4 cm from the object, 20,000 "
      "poses in 400 sequences of small steps; CPU time of one core; error against libccd at "
      "1e-12.\n\n| pair | solver | tolerance | us per query | max distance error [m] |\n"
      "|---|---|---|---|---|\n";
  const double per_query =
      queryTable("link cylinder - cylinder r 3 cm", fcl::Cylinderd(0.03, 0.15), md);
  queryTable("link cylinder - box 10 x 6 x 20 cm", fcl::Boxd(0.1, 0.06, 0.2), md);

  md +=
      "\nAICO on the grasp scenarios (expert precisions, AICO's default settings); "
      "the queries' cost at " +
      fmt("%.2f", per_query) +
      " us each (libccd, 1e-7, cylinder - cylinder above):\n\n"
      "| scenario | sweeps | task evaluations | distance queries | queries' cost | "
      "evaluation without distances | the plan's evaluations without distances | AICO CPU |\n"
      "|---|---|---|---|---|---|---|---|\n";
  const std::string dir = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/";
  const motion::MotionPrimitive grasp =
      motion::MotionPrimitive::fromFile(dir + "grasp_cylinder.yaml");
  std::vector<double> floors, totals, rest;
  for (int k = 1; k <= 6; ++k) {
    const std::string name = "grasp_" + std::to_string(k);
    const motion::Scene scene = motion::Scene::fromFile(dir + "scenarios/" + name + ".yaml");
    const motion::PrimitiveInstance inst = grasp.instantiate(scene, grasp.defaultBindings(scene));
    motion::KinematicWorld world(scene);
    motion::applyAllowedContacts(world, inst);
    // The queries of one plan (deterministic), the CPU time as the median of three.
    const std::uint64_t before = world.collisions().distanceQueries();
    motion::AicoResult r = motion::Aico().solve(world, inst.problem);
    const double queries = static_cast<double>(world.collisions().distanceQueries() - before);
    const double cpu =
        bench::timeMedian(3, [&] { r = motion::Aico().solve(world, inst.problem); }).cpu;
    // Everything but the distances: the same problem without its proximity task, per task
    // evaluation, times the evaluations of the real plan.
    motion::MotionProblem free = inst.problem;
    free.tasks.erase(
        std::remove_if(free.tasks.begin(), free.tasks.end(),
                       [](const motion::Task& t) {
                         return dynamic_cast<const motion::ProximityTask*>(t.map.get()) != nullptr;
                       }),
        free.tasks.end());
    motion::AicoResult rf;
    const double cpu_free =
        bench::timeMedian(3, [&] { rf = motion::Aico().solve(world, free); }).cpu;
    const double per_evaluation = cpu_free / rf.task_evaluations;
    floors.push_back(1e-6 * per_query * queries);
    totals.push_back(cpu);
    rest.push_back(per_evaluation * r.task_evaluations);
    md += "| " + name + " | " + std::to_string(r.iterations) + " | " +
          std::to_string(r.task_evaluations) + " | " + fmt("%.0f", queries) + " | " +
          fmt("%.1f ms", 1e3 * floors.back()) + " | " + fmt("%.1f", 1e6 * per_evaluation) +
          " us | " + fmt("%.1f ms", 1e3 * rest.back()) + " | " + fmt("%.1f ms", 1e3 * cpu) + " |\n";
  }
  md += "\nMedians: the queries cost " + fmt("%.1f ms", 1e3 * bench::median(floors)) +
        " of AICO's " + fmt("%.1f ms", 1e3 * bench::median(totals)) +
        " a grasp plan, and the plan's task evaluations without any distance " +
        fmt("%.1f ms", 1e3 * bench::median(rest)) +
        " (kinematics, the other task maps, messages: the same problem without its proximity "
        "task, per evaluation); the issue's target is 20 ms for all of it.\n";
  std::printf("%s", md.c_str());
  return bench::writeResults("fcl_distance", out, {{"fcl_distance.md", md}}) ? 0 : 1;
}
