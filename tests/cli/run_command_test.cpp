// `nidplan run`: the integrated loop from the command line, its exit codes and its JSON.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "support/run_nidplan.h"

namespace {

const std::string kSource = std::string(NIDPLAN_SOURCE_DIR);

std::string runArgs(const std::string& extra) {
  return "run " + kSource + "/domains/robot_table --world " + kSource +
         "/primitives/worlds/robot_table.yaml --primitives " + kSource +
         "/primitives --tuned graspCylinder=" + kSource +
         "/primitives/grasp_cylinder.tuned-by-hand.yaml " + extra;
}

TEST(RunCommand, StacksTheCylinderAndSaysSo) {
  const auto r = nidplan::testing::runNidplan(
      runArgs("--reward " + kSource + "/domains/robot_table/reward-stack.dat"));
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("graspCylinder(a)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("placeCylinder(a b)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("goal reached after 2 actions (2 with the desired outcome)"),
            std::string::npos)
      << r.out;
}

TEST(RunCommand, JsonHasEveryStep) {
  const auto r = nidplan::testing::runNidplan(
      runArgs("--json --reward " + kSource + "/domains/robot_table/reward-stack.dat"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["trials"].size(), 1u);
  const auto& t = j["trials"][0];
  EXPECT_EQ(t["status"], "goal reached");
  ASSERT_EQ(t["steps"].size(), 2u);
  EXPECT_EQ(t["steps"][0]["grasp"]["g"], 1000);
  EXPECT_EQ(t["steps"][0]["observed_change"], "-on(a table) inhand(a) -home(robot)");
  EXPECT_EQ(t["steps"][1]["bindings"]["Y"], "b");
  EXPECT_TRUE(t["steps"][1]["succeeded"].get<bool>());
  EXPECT_EQ(t["objects"]["a"][0], 0.65);  // no noise: the world file's positions
  EXPECT_EQ(j["summary"]["goal_reached"], 1);
  EXPECT_EQ(j["summary"]["actions"].size(), 2u);
}

TEST(RunCommand, TrialsOnNoisyWorldsGetATallyEach) {
  const auto r = nidplan::testing::runNidplan(runArgs(
      "--trials 2 --noise 0.02 --reward " + kSource + "/domains/robot_table/reward-stack.dat"));
  // the verdict the shipped world gets now, pinned: both noisy trials stack the cylinder (a
  // deliberate change of the motion layer's defaults may change it: update these lines then)
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  for (const char* line :
       {"trial 1: goal reached after 2 actions: graspCylinder(a) placeCylinder(a b)\n",
        "trial 2: goal reached after 2 actions: graspCylinder(a) placeCylinder(a b)\n",
        "  trials     goal  mean actions   (noise 0.02 m)\n       2   100.0%          2.00\n",
        // observed 2 of 2 (Wilson's 95% interval [0.34, 1]) beside the rules' 0.5
        "graspCylinder         2        2   1.00     [0.34, 1.00]       0.50   within\n",
        "placeCylinder         2        2   1.00     [0.34, 1.00]       0.50   within\n"})
    EXPECT_NE(r.out.find(line), std::string::npos) << line << r.out;
  const auto bad = nidplan::testing::runNidplan(runArgs("--trials 0"));
  EXPECT_EQ(bad.code, 2);
}

TEST(RunCommand, WritesTheObservedExperience) {
  const std::string file = ::testing::TempDir() + "nidplan-run-experience.dat";
  std::remove(file.c_str());
  const auto r = nidplan::testing::runNidplan(runArgs(
      "--experience " + file + " --reward " + kSource + "/domains/robot_table/reward-stack.dat"));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string text = nidplan::testing::readText(file);
  EXPECT_EQ(text.substr(0, text.find('\n')), "[a b c table robot]");
  EXPECT_NE(text.find("# trial 1, step 1: -on(a table) inhand(a) -home(robot)\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("\ngraspCylinder(a)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nplaceCylinder(a b)\n"), std::string::npos) << text;
  std::remove(file.c_str());
  // an experience file that cannot be written is refused before the loop runs
  const auto bad = nidplan::testing::runNidplan(runArgs("--experience /nonexistent/dir/x.dat"));
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.out, "");
}

TEST(RunCommand, WritesEachTrialAsALibpradaTrajectory) {
  // the trials as libPRADA's learning data (numbered objects, objects.dat naming them), and as
  // nidplan's experience file: the same data, so learn gives the same rules from either
  const std::string base = ::testing::TempDir() + "nidplan-run-" + std::to_string(::getpid());
  const std::string dir = base + "-trajectories";
  std::filesystem::remove_all(dir);
  const auto r = nidplan::testing::runNidplan(
      runArgs("--trials 2 --noise 0.02 --trajectories " + dir + " --experience " + base +
              "-experience.dat --reward " + kSource + "/domains/robot_table/reward-stack.dat"));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string first = nidplan::testing::readText(dir + "/trial-01.dat");
  EXPECT_EQ(first.substr(0, 6), "# t=0\n") << first;
  EXPECT_EQ(first.find('['), std::string::npos) << first;                      // no object list
  EXPECT_NE(first.find("\ngraspCylinder(60)\n"), std::string::npos) << first;  // a is 60
  const std::string names = nidplan::testing::readText(dir + "/objects.dat");
  for (const char* line : {"60 a\n", "61 b\n", "63 table\n", "64 robot\n"})
    EXPECT_NE(names.find(line), std::string::npos) << names;
  const std::string learn = " --symbols " + kSource + "/domains/robot_table/symbols.dat -o ";
  ASSERT_EQ(nidplan::testing::runNidplan("learn " + dir + "/trial-01.dat " + dir + "/trial-02.dat" +
                                         learn + base + "-from-trajectories")
                .code,
            0);
  ASSERT_EQ(nidplan::testing::runNidplan("learn " + base + "-experience.dat" + learn + base +
                                         "-from-experience")
                .code,
            0);
  EXPECT_EQ(nidplan::testing::readText(base + "-from-trajectories"),
            nidplan::testing::readText(base + "-from-experience"));
  // a folder that cannot be made is refused before the loop runs
  const auto bad = nidplan::testing::runNidplan(
      runArgs("--trajectories " + kSource + "/README.md/trajectories"));
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.out, "");
  std::filesystem::remove_all(dir);
  for (const char* f : {"-experience.dat", "-from-trajectories", "-from-experience"})
    std::remove((base + f).c_str());
}

// --scenes: each step's scene as a scenario of its primitive, the same files from one thread
// and two (the scenes come back from a thread in the trial's checkpoint form), which
// export-rules measures each primitive on: as many runs as the loop took of the action.
TEST(RunCommand, WritesEachStepsSceneAsAScenarioOfItsPrimitive) {
  const std::string base =
      ::testing::TempDir() + "nidplan-run-scenes-" + std::to_string(::getpid());
  std::filesystem::remove_all(base);
  const std::string args = "--trials 2 --noise 0.02 --reward " + kSource +
                           "/domains/robot_table/reward-stack.dat --scenes " + base;
  const auto one = nidplan::testing::runNidplan(runArgs(args + "/1 --threads 1"));
  ASSERT_EQ(one.code, 0) << one.err;
  EXPECT_NE(one.out.find("wrote 4 scenes to " + base + "/1"), std::string::npos) << one.out;
  const auto two = nidplan::testing::runNidplan(runArgs(args + "/2 --threads 2"));
  ASSERT_EQ(two.code, 0) << two.err;
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(base + "/1")) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(nidplan::testing::readText(e.path().string()),
              nidplan::testing::readText(base + "/2/" + name))
        << name;
    ++files;
  }
  EXPECT_EQ(files, 4u);
  const std::string place =
      nidplan::testing::readText(base + "/1/trial-02-step-2-placeCylinder.yaml");
  EXPECT_EQ(place.rfind("# trial 2, step 2, placeCylinder(a b) of `nidplan run`", 0), 0u) << place;
  EXPECT_NE(place.find("{name: b, shape: box"), std::string::npos) << place;
  EXPECT_NE(place.find("role: held, link: grasp_center"), std::string::npos) << place;
  const auto rates = nidplan::testing::runNidplan(
      "export-rules " + kSource + "/domains/robot_table --primitives " + kSource +
      "/primitives --scenarios " + base + "/1 --tuned graspCylinder=" + kSource +
      "/primitives/grasp_cylinder.tuned-by-hand.yaml -o " + base + "/rules.dat");
  ASSERT_EQ(rates.code, 0) << rates.err;
  const std::regex grasp_runs("graspCylinder +inhand\\(X\\)[^\\n]* 2 +[01]\\.");
  EXPECT_TRUE(std::regex_search(rates.out, grasp_runs)) << rates.out;
  const std::regex place_runs("placeCylinder +on\\(X Y\\)[^\\n]* 2 +[01]\\.");
  EXPECT_TRUE(std::regex_search(rates.out, place_runs)) << rates.out;
  // a folder that cannot be made is refused before the loop runs
  const auto bad =
      nidplan::testing::runNidplan(runArgs("--scenes " + kSource + "/README.md/scenes"));
  EXPECT_EQ(bad.code, 2);
  EXPECT_EQ(bad.out, "");
  std::filesystem::remove_all(base);
}

TEST(RunCommand, OutOfStepsIsNotSolved) {
  const auto r = nidplan::testing::runNidplan(runArgs("--max-steps 1"));
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.out.find("out of steps after 1 actions"), std::string::npos) << r.out;
}

// The objects are the world's: a goal about d, which the world has and the domain's state file
// lacks, is accepted (here it holds at the start: on(d table)), and the observed start, on its
// own line, names d; a renamed object's message names the world's object the domain lacks.
TEST(RunCommand, TakesTheObjectsFromTheWorld) {
  const std::string worlds = kSource + "/tests/data/worlds/";
  const auto r =
      nidplan::testing::runNidplan("run " + kSource + "/domains/robot_table --world " + worlds +
                                   "robot_table_with_d.yaml --primitives " + kSource +
                                   "/primitives --reward " + worlds + "reward_d_on_table.dat");
  ASSERT_EQ(r.code, 0) << r.out << r.err;
  const std::size_t start = r.out.find("\nobserved start: ");
  ASSERT_NE(start, std::string::npos) << r.out;
  const std::string line = r.out.substr(start + 1, r.out.find('\n', start + 1) - start - 1);
  EXPECT_NE(line.find("on(d table)"), std::string::npos) << line;
  EXPECT_NE(line.find("cylinder(d)"), std::string::npos) << line;
  EXPECT_NE(r.out.find("(the state file's start differs by: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("goal reached after 0 actions"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("not in the domain, physics only"), std::string::npos) << r.out;
  const auto renamed = nidplan::testing::runNidplan(
      "run " + kSource + "/domains/robot_table --world " + worlds +
      "robot_table_renamed_c.yaml --primitives " + kSource + "/primitives");
  EXPECT_EQ(renamed.code, 2);
  EXPECT_EQ(renamed.out, "");
  EXPECT_NE(renamed.err.find("robot_table_renamed_c.yaml: the domain's object 'c' is not in the "
                             "world; the world has 'cc', not in the domain's state\n"),
            std::string::npos)
      << renamed.err;
}

TEST(RunCommand, BadInputIsAnInputError) {
  auto r = nidplan::testing::runNidplan("run " + kSource + "/domains/robot_table --world " +
                                        kSource + "/tests/data/worlds/robot_table_without_c.yaml" +
                                        " --primitives " + kSource + "/primitives");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("robot_table_without_c.yaml"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("the domain's object 'c' is not in the world"), std::string::npos) << r.err;
  r = nidplan::testing::runNidplan("run " + kSource +
                                   "/domains/robot_table --world /nonexistent/world.yaml "
                                   "--primitives " +
                                   kSource + "/primitives");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("/nonexistent/world.yaml"), std::string::npos) << r.err;
  r = nidplan::testing::runNidplan(runArgs("--motion-planner rrt"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("rrt"), std::string::npos) << r.err;
  r = nidplan::testing::runNidplan(runArgs("--tuned nosuchaction=x.yaml"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("nosuchaction"), std::string::npos) << r.err;
  // --experience into the rules it plans with (a copy of the domain): refused, rules kept
  const std::string dir = ::testing::TempDir() + "nidplan-run-in-" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::filesystem::copy(kSource + "/domains/robot_table", dir + "/domain",
                        std::filesystem::copy_options::recursive);
  const std::string rules = nidplan::testing::readText(dir + "/domain/rules.dat");
  r = nidplan::testing::runNidplan("run " + dir + "/domain --world " + kSource +
                                   "/primitives/worlds/robot_table.yaml --primitives " + kSource +
                                   "/primitives --experience " + dir + "/domain/rules.dat");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("it is the input " + dir + "/domain/rules.dat"), std::string::npos) << r.err;
  EXPECT_EQ(nidplan::testing::readText(dir + "/domain/rules.dat"), rules);
  // ... or into the world's robot (a copy of the primitives' tree, which the world names)
  std::filesystem::copy(kSource + "/primitives", dir + "/primitives",
                        std::filesystem::copy_options::recursive);
  const std::string urdf = dir + "/primitives/robots/lwr_sdh.urdf";
  const std::string robot = nidplan::testing::readText(urdf);
  r = nidplan::testing::runNidplan("run " + dir + "/domain --world " + dir +
                                   "/primitives/worlds/robot_table.yaml --primitives " + dir +
                                   "/primitives --experience " + urdf);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("cannot write " + urdf + ": it is the input"), std::string::npos) << r.err;
  EXPECT_EQ(nidplan::testing::readText(urdf), robot);
  std::filesystem::remove_all(dir);
}

}  // namespace
