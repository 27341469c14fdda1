// `nidplan motion` as a user runs it: measures, the files it writes, and its exit codes.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "support/run_nidplan.h"

namespace {
const std::string kPrimitives = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/";

// The verdicts the shipped scenarios get now, pinned so that a change of them shows: planned by
// AICO alone (`motion P S --planner aico --json`: exit 0 and "success": true, or exit 1 and
// false) and then executed in Bullet (`... --execute`: exit 0 and "action succeeded", or exit 1
// and "action failed"). A deliberate change of the motion layer's defaults updates this table:
// run those two commands for each row.
struct Verdict {
  const char* primitive;
  const char* scenario;
  bool planned, executed;
};
constexpr Verdict kShipped[] = {
    {"grasp_cylinder", "grasp_1", true, false},
    {"grasp_cylinder", "grasp_2", false, false},
    {"grasp_cylinder", "grasp_3", false, false},
    {"grasp_cylinder", "grasp_4", false, false},
    {"grasp_cylinder", "grasp_5", false, false},
    {"grasp_cylinder", "grasp_6", true, true},
    {"place_cylinder", "place_1", true, false},
    {"place_cylinder", "place_2", true, false},
    {"place_cylinder", "place_3", true, true},
    {"place_cylinder", "place_4", true, false},
    {"place_cylinder", "place_5", true, false},
    {"place_cylinder", "place_6", false, false},
    {"homing", "home_1", true, true},
    {"homing", "home_2", true, true},
    {"homing", "home_3", true, true},
    {"homing", "home_4", true, true},
    {"homing", "home_5", true, true},
    {"homing", "home_6", true, true},
};

const Verdict& shipped(const std::string& scenario) {
  for (const Verdict& v : kShipped)
    if (scenario == v.scenario)
      return v;
  throw std::logic_error("no pinned verdict for " + scenario);
}
}  // namespace

// A plan that fails eq. 4.20 says which threshold it broke, with its value and limit (grasp_2:
// the fingers sweep into the obstacle cylinder), and the column is eq. 4.20's, not the trial's.
TEST(MotionCommand, AFailedPlanNamesTheBrokenThreshold) {
  ASSERT_FALSE(shipped("grasp_2").planned);
  const auto r =
      nidplan::testing::runNidplan("motion " + kPrimitives + "grasp_cylinder.yaml " + kPrimitives +
                                   "scenarios/grasp_2.yaml --planner aico");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.out.find("\neq. 4.20 "), std::string::npos) << r.out;
  const std::size_t at = r.out.find("eq. 4.20 fails: c = ");
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" >= max_collision 1\n", at), std::string::npos) << r.out;
  const auto executed =
      nidplan::testing::runNidplan("motion " + kPrimitives + "grasp_cylinder.yaml " + kPrimitives +
                                   "scenarios/grasp_2.yaml --planner aico --execute");
  EXPECT_NE(executed.out.find("trajectory measures fail eq. 4.20: c = "), std::string::npos)
      << executed.out;
}

// OMPL alone that finds no end configuration says so, and what it searched, instead of a row
// of zeros alone (grasp_2: every IK solution of the grasp collides).
TEST(MotionCommand, NoTrajectorySaysWhyAndWhatWasSearched) {
  const auto r =
      nidplan::testing::runNidplan("motion " + kPrimitives + "grasp_cylinder.yaml " + kPrimitives +
                                   "scenarios/grasp_2.yaml --planner ompl");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.out.find("planner none (asked ompl)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\nno trajectory: OMPL: no collision-free end configuration found: "
                       "inverse kinematics from the last via configuration and 10 seeded "
                       "perturbations of it (seed 1) all collide\n"),
            std::string::npos)
      << r.out;
}

// A physics blow-up is told apart from a push: in grasp_2 the fingers' contact with cyl2 throws
// it 13 m at 16 m/s, and the report warns first; grasp_1 and home_1 run quietly.
TEST(MotionCommand, AnUnstableSimulationIsWarnedOf) {
  const auto execute = [](const std::string& primitive, const std::string& scenario) {
    return nidplan::testing::runNidplan("motion " + kPrimitives + primitive + ".yaml " +
                                        kPrimitives + "scenarios/" + scenario +
                                        ".yaml --planner aico --execute");
  };
  const auto thrown = execute("grasp_cylinder", "grasp_2");
  EXPECT_NE(thrown.out.find("warning: the physics is unstable: cyl2 reached "), std::string::npos)
      << thrown.out;
  EXPECT_NE(thrown.out.find(" m/s, faster than any push"), std::string::npos);
  for (const auto& [primitive, scenario] :
       {std::pair<std::string, std::string>{"grasp_cylinder", "grasp_1"}, {"homing", "home_1"}}) {
    const auto quiet = execute(primitive, scenario);
    EXPECT_EQ(quiet.out.find("unstable"), std::string::npos) << scenario << "\n" << quiet.out;
  }
}

TEST(MotionCommand, ShippedScenariosGetTheirPinnedVerdicts) {
  for (const Verdict& v : kShipped) {
    SCOPED_TRACE(std::string(v.primitive) + " in " + v.scenario);
    const std::string args = "motion " + kPrimitives + v.primitive + ".yaml " + kPrimitives +
                             "scenarios/" + v.scenario + ".yaml --planner aico";
    const auto planned = nidplan::testing::runNidplan(args + " --json");
    EXPECT_EQ(planned.code, v.planned ? 0 : 1) << planned.err;
    const auto j = nlohmann::json::parse(planned.out, nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << planned.out;
    EXPECT_EQ(j.value("success", !v.planned), v.planned) << planned.out;
    const auto executed = nidplan::testing::runNidplan(args + " --execute");
    EXPECT_EQ(executed.code, v.executed ? 0 : 1) << executed.out << executed.err;
    EXPECT_NE(executed.out.find(v.executed ? "\naction succeeded" : "\naction failed"),
              std::string::npos)
        << executed.out;
  }
}

TEST(MotionCommand, PlansWritesTrajectoryAndMeasures) {
  const std::string out = ::testing::TempDir() + "nidplan-motion-" + std::to_string(::getpid());
  const auto r =
      nidplan::testing::runNidplan("motion " + kPrimitives + "grasp_cylinder.yaml " + kPrimitives +
                                   "scenarios/grasp_1.yaml --planner aico -o " + out + ".csv");
  ASSERT_EQ(r.code, shipped("grasp_1").planned ? 0 : 1) << r.err;
  EXPECT_NE(r.out.find("eq. 4.20 "), std::string::npos);  // the measures' column
  const auto j = nlohmann::json::parse(nidplan::testing::readText(out + ".json"));
  EXPECT_EQ(j["planner"], "aico");
  EXPECT_EQ(r.code, j["success"].get<bool>() ? 0 : 1);
  // the trajectory: a header and one row per time step, T = 100
  std::istringstream csv(nidplan::testing::readText(out + ".csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("t,a1,a2,", 0), 0u) << line;
  int rows = 0;
  while (std::getline(csv, line))
    ++rows;
  EXPECT_EQ(rows, 101);
  std::remove((out + ".csv").c_str());
  std::remove((out + ".json").c_str());
}

TEST(MotionCommand, AicoAndOmplSettingsByName) {
  const std::string args = "motion " + kPrimitives + "grasp_cylinder.yaml " + kPrimitives +
                           "scenarios/grasp_1.yaml --planner aico --json ";
  // two sweeps are not enough: AICO reports the limit, not convergence
  auto r = nidplan::testing::runNidplan(args + "--aico max_iterations=2");
  ASSERT_EQ(r.code, 1) << r.err;  // two sweeps do not reach the cylinder
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["i"], 2);
  EXPECT_EQ(j["converged"], false);
  r = nidplan::testing::runNidplan(args + "--aico bogus=1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--aico bogus=1: unknown parameter 'bogus' (AICO has: max_iterations, "
                       "tolerance"),
            std::string::npos)
      << r.err;
  r = nidplan::testing::runNidplan(args + "--aico tolerence=0.1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("did you mean 'tolerance'?"), std::string::npos) << r.err;
  r = nidplan::testing::runNidplan(args + "--aico max_iterations=2.5");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("whole number in [1, 1000]"), std::string::npos) << r.err;
  r = nidplan::testing::runNidplan(args + "--ompl time_limit=0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("parameter 'time_limit' of OMPL must lie in [0.01, 600]"), std::string::npos)
      << r.err;
  // --time-limit is the same setting, in the same range (1e10 s overflowed OMPL's timer into
  // an instant time-out)
  for (const char* limit : {"1e10", "0.001"}) {
    r = nidplan::testing::runNidplan(args + "--time-limit " + limit);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("--time-limit: parameter 'time_limit' of OMPL must lie in [0.01, 600]"),
              std::string::npos)
        << r.err;
  }
  r = nidplan::testing::runNidplan(args + "--aico tolerance");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--aico tolerance: expected NAME=VALUE"), std::string::npos) << r.err;
}

TEST(MotionCommand, BadFilesAreInputErrors) {
  auto r = nidplan::testing::runNidplan("motion " + kPrimitives + "no_such.yaml " + kPrimitives +
                                        "scenarios/grasp_1.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no_such.yaml"), std::string::npos) << r.err;
  r = nidplan::testing::runNidplan("motion " + kPrimitives + "grasp_cylinder.yaml " + kPrimitives +
                                   "scenarios/grasp_1.yaml --planner rrt");
  EXPECT_EQ(r.code, 2);
  r = nidplan::testing::runNidplan("motion " + kPrimitives + "grasp_cylinder.yaml " + kPrimitives +
                                   "scenarios/grasp_1.yaml --bind X=nothing");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("has no object 'nothing'"), std::string::npos) << r.err;
  r = nidplan::testing::runNidplan("motion " + kPrimitives + "grasp_cylinder.yaml " + kPrimitives +
                                   "scenarios/grasp_1.yaml --bind Z=cyl1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("has no argument 'Z' (its arguments: X)"), std::string::npos) << r.err;
  r = nidplan::testing::runNidplan("motion " + kPrimitives + "grasp_cylinder.yaml " + kPrimitives +
                                   "scenarios/grasp_1.yaml --bind X=cyl1 --bind X=cyl2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--bind X=cyl2: X is bound twice"), std::string::npos) << r.err;
  // placing: the held argument X is cyl0, in the hand; Y must be another object
  const std::string place =
      "motion " + kPrimitives + "place_cylinder.yaml " + kPrimitives + "scenarios/place_1.yaml ";
  r = nidplan::testing::runNidplan(place + "--bind Y=cyl0");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("X and Y are both bound to 'cyl0' (X by default: the object in the hand)"),
            std::string::npos)
      << r.err;
  r = nidplan::testing::runNidplan(place + "--bind X=box1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--bind X=box1: X is the object in the hand"), std::string::npos) << r.err;
}

// Without --bind the arguments take the scenario's targets in order; a scenario without one
// (its only cylinder an obstacle) is refused, where an obstacle or the table used to stand in.
TEST(MotionCommand, AnArgumentWithoutATargetIsRefused) {
  const std::string scenario =
      ::testing::TempDir() + "nidplan-no-target-" + std::to_string(::getpid()) + ".yaml";
  std::string text = nidplan::testing::readText(kPrimitives + "scenarios/grasp_1.yaml");
  text.replace(text.find("role: target"), 12, "role: obstacle");
  text.replace(text.find("../robots/"), 10, kPrimitives + "robots/");
  std::ofstream(scenario) << text;
  const auto r = nidplan::testing::runNidplan("motion " + kPrimitives + "grasp_cylinder.yaml " +
                                              scenario + " --planner aico");
  std::remove(scenario.c_str());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("grasp_cylinder.yaml:12: argument X of action graspCylinder is bound to "
                       "no object of scenario " +
                       scenario + ": the arguments take its objects of role target in order"),
            std::string::npos)
      << r.err;
}

TEST(MotionCommand, OutputIsBothFilesOrNeither) {
  const std::string dir = ::testing::TempDir() + "nidplan-motion-out-" + std::to_string(::getpid());
  std::filesystem::create_directories(dir + "/plan.json");  // a folder where the JSON goes
  const auto r =
      nidplan::testing::runNidplan("motion " + kPrimitives + "homing.yaml " + kPrimitives +
                                   "scenarios/home_1.yaml -o " + dir + "/plan.csv");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("plan.json: it is a folder"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/plan.csv"));
  // -o a folder would have written the hidden files .csv and .json in it
  for (const std::string& folder : {dir + "/", dir + "/.csv"}) {
    const auto f = nidplan::testing::runNidplan("motion " + kPrimitives + "homing.yaml " +
                                                kPrimitives + "scenarios/home_1.yaml -o " + folder);
    EXPECT_EQ(f.code, 2) << folder;
    EXPECT_NE(f.err.find("give a file name"), std::string::npos) << f.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/.csv"));
  std::filesystem::remove_all(dir);
}

TEST(MotionCommand, ExecuteReportsContactsTheGraspTestAndTheObservedState) {
  const auto r =
      nidplan::testing::runNidplan("motion " + kPrimitives + "grasp_cylinder.yaml " + kPrimitives +
                                   "scenarios/grasp_1.yaml --planner aico --execute --domain " +
                                   std::string(NIDPLAN_SOURCE_DIR) + "/domains/robot_table");
  ASSERT_EQ(r.code, shipped("grasp_1").executed ? 0 : 1) << r.out << r.err;
  EXPECT_NE(r.out.find("executed in Bullet: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("grasp test on cyl1: g = "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\nobserved start: on(cyl1 table) on(cyl2 table) "), std::string::npos)
      << r.out;
  EXPECT_EQ(r.code == 0, r.out.find("action succeeded") != std::string::npos) << r.out;
  // homing, with the primitive's own domain: observed to reach home, exit code 0
  const auto h = nidplan::testing::runNidplan("motion " + kPrimitives + "homing.yaml " +
                                              kPrimitives + "scenarios/home_1.yaml --execute");
  EXPECT_EQ(h.code, 0) << h.out << h.err;
  const auto end = h.out.find("observed end:");
  ASSERT_NE(end, std::string::npos) << h.out;
  EXPECT_EQ(h.out.substr(0, end).find("home(robot)"), std::string::npos) << h.out;
  EXPECT_NE(h.out.find("home(robot)", end), std::string::npos) << h.out;
  EXPECT_NE(h.out.find("action succeeded"), std::string::npos) << h.out;
  const auto j =
      nidplan::testing::runNidplan("motion " + kPrimitives + "grasp_cylinder.yaml " + kPrimitives +
                                   "scenarios/grasp_1.yaml --execute --json");
  EXPECT_EQ(j.code, 2);
}

// A start the action's rule does not cover (the cylinder stands on a box, the rule grasps from
// the table) is said in one line, the observed start state on its own line above it.
TEST(MotionCommand, AStartNoRuleCoversIsReportedWithTheObservedStartOnItsOwnLine) {
  const auto r = nidplan::testing::runNidplan(
      "motion " + kPrimitives + "grasp_cylinder.yaml " + std::string(NIDPLAN_TEST_DATA) +
      "/scenes/stacked_on_box.yaml --planner aico --execute");
  EXPECT_EQ(r.code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("\nobserved start: on(cyl1 box1) on(box1 table) cylinder(cyl1) "
                       "table(table) home(robot) robot(robot)\nobserved end:   "),
            std::string::npos)
      << r.out;
  const std::size_t failed = r.out.find("\naction failed:\n");
  ASSERT_NE(failed, std::string::npos) << r.out;
  EXPECT_NE(r.out.find(") covers graspCylinder(cyl1) in the observed start state\n", failed),
            std::string::npos)
      << r.out;
}
