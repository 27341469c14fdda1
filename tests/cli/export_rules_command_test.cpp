// `nidplan export-rules`: measured success rates land in the rules, the result plans, and a bad
// call changes nothing.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "support/run_nidplan.h"

namespace {
const std::string kSource = std::string(NIDPLAN_SOURCE_DIR);
}  // namespace

TEST(ExportRulesCommand, MeasuredRatesPlan) {
  const std::string out =
      ::testing::TempDir() + "nidplan-export-" + std::to_string(::getpid()) + ".dat";
  const auto r = nidplan::testing::runNidplan("export-rules " + kSource +
                                              "/domains/robot_table --primitives " + kSource +
                                              "/primitives -o " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  // one line per primitive with its runs and rate; the rules carry the rates
  for (const char* action : {"graspCylinder", "placeCylinder", "homing"})
    EXPECT_NE(r.out.find(action), std::string::npos) << r.out;
  const std::string rules = nidplan::testing::readText(out);
  EXPECT_EQ(rules.find("0.5 inhand(X)"), std::string::npos);  // the uninformed 0.5 is gone
  // the exported rules load and plan
  const auto p = nidplan::testing::runNidplan("plan " + kSource + "/domains/robot_table --rules " +
                                              out + " --trials 3 --json");
  EXPECT_TRUE(p.code == 0 || p.code == 1) << p.err;
  std::remove(out.c_str());
}

TEST(ExportRulesCommand, NeedsOneTarget) {
  const std::string rules = nidplan::testing::readText(kSource + "/domains/robot_table/rules.dat");
  const auto r = nidplan::testing::runNidplan(
      "export-rules " + kSource + "/domains/robot_table --primitives " + kSource + "/primitives");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("give either -o FILE or --in-place"), std::string::npos) << r.err;
  EXPECT_EQ(nidplan::testing::readText(kSource + "/domains/robot_table/rules.dat"), rules);
}

TEST(ExportRulesCommand, BadPrimitivesFolderTunedActionSamplesAndTargetAreRefusedFirst) {
  const std::string rules = nidplan::testing::readText(kSource + "/domains/robot_table/rules.dat");
  const std::string dir = ::testing::TempDir() + "nidplan-export-bad-" + std::to_string(::getpid());
  std::filesystem::create_directories(dir + "/primitives");
  const std::string call = "export-rules " + kSource + "/domains/robot_table";
  auto r =
      nidplan::testing::runNidplan(call + " --primitives " + dir + "/none -o " + dir + "/r.dat");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("not a folder"), std::string::npos) << r.err;
  r = nidplan::testing::runNidplan(call + " --primitives " + kSource +
                                   "/primitives --tuned homng=" + kSource +
                                   "/primitives/homing.yaml -o " + dir + "/r.dat");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("executes the action 'homng'"), std::string::npos) << r.err;
  r = nidplan::testing::runNidplan(call + " --primitives " + kSource +
                                   "/primitives --samples -3 -o " + dir + "/r.dat");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--samples: must be a number of 0 or more, got -3"), std::string::npos)
      << r.err;
  // -o into a folder that does not exist: found before the trials (export-rules makes none)
  r = nidplan::testing::runNidplan(call + " --primitives " + kSource + "/primitives -o " + dir +
                                   "/none/r.dat");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("graspCylinder"), std::string::npos) << r.out;  // no trial ran
  // an unwritable target is found before the trials
  std::ofstream(dir + "/plain") << "x";
  r = nidplan::testing::runNidplan(call + " --primitives " + kSource + "/primitives -o " + dir +
                                   "/plain/r.dat");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("is not a folder"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("graspCylinder"), std::string::npos) << r.out;  // no trial ran
  // a noise no scenario can be arranged under: refused before the first primitive's trials
  r = nidplan::testing::runNidplan(call + " --primitives " + kSource +
                                   "/primitives --noise 1000 -o " + dir + "/r.dat");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no arrangement with noise 1000"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");  // not even the table's head: every primitive's scenes were drawn first
  EXPECT_FALSE(std::filesystem::exists(dir + "/r.dat"));
  // -o one of the primitives: refused before the trials, the primitive kept
  std::filesystem::create_directories(dir + "/own");
  const std::string place = nidplan::testing::readText(kSource + "/primitives/place_cylinder.yaml");
  std::ofstream(dir + "/own/place_cylinder.yaml") << place;
  r = nidplan::testing::runNidplan(call + " --primitives " + dir + "/own -o " + dir +
                                   "/own/place_cylinder.yaml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("it is the input " + dir + "/own/place_cylinder.yaml"), std::string::npos)
      << r.err;
  EXPECT_EQ(nidplan::testing::readText(dir + "/own/place_cylinder.yaml"), place);
  // -o a scenario or a robot the trials read: refused the same way (in a copy of the tree, so
  // a failure harms no source file)
  namespace fs = std::filesystem;
  const std::string tree = dir + "/tree";
  fs::create_directories(tree + "/domains");
  fs::copy(kSource + "/primitives", tree + "/primitives", fs::copy_options::recursive);
  fs::copy(kSource + "/domains/robot_table", tree + "/domains/robot_table",
           fs::copy_options::recursive);
  for (const char* input :
       {"/primitives/scenarios/grasp_1.yaml", "/primitives/robots/lwr_sdh.urdf"}) {
    SCOPED_TRACE(input);
    const std::string before = nidplan::testing::readText(tree + input);
    r = nidplan::testing::runNidplan("export-rules " + tree + "/domains/robot_table --primitives " +
                                     tree + "/primitives -o " + tree + input);
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("cannot write " + tree + input + ": it is the input"), std::string::npos)
        << r.err;
    EXPECT_EQ(r.out.find("graspCylinder"), std::string::npos) << r.out;  // no trial ran
    EXPECT_EQ(nidplan::testing::readText(tree + input), before);
  }
  // a primitive whose action key is misspelt is not skipped in silence
  std::string homing = nidplan::testing::readText(kSource + "/primitives/homing.yaml");
  homing.replace(homing.find("action:"), 7, "acton:");
  std::ofstream(dir + "/primitives/homing.yaml") << homing;
  r = nidplan::testing::runNidplan(call + " --primitives " + dir + "/primitives -o " + dir +
                                   "/r.dat");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("homing.yaml:3:1: a primitive: unknown key 'acton'"), std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/r.dat"));
  // a folder named *.yaml holds no primitive: passed over, not read as one
  std::filesystem::remove(dir + "/primitives/homing.yaml");
  std::filesystem::create_directories(dir + "/primitives/homing.yaml");
  r = nidplan::testing::runNidplan(call + " --primitives " + dir + "/primitives --tuned homing=" +
                                   kSource + "/primitives/homing.yaml -o " + dir + "/r.dat");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no primitive in " + dir + "/primitives executes the action 'homing'"),
            std::string::npos)
      << r.err;
  EXPECT_EQ(nidplan::testing::readText(kSource + "/domains/robot_table/rules.dat"), rules);
  std::filesystem::remove_all(dir);
}

// A user's own scenarios: each primitive measured on those whose targets and held object bind
// its arguments (two grasp scenarios: the grasp alone, on 2 runs instead of its own 6; placing
// and homing keep their rules), the physics blow-up in grasp_2 counted apart; a scenario no
// primitive is for (the loop's world: two targets, nothing in the hand) is refused at its file.
TEST(ExportRulesCommand, MeasuresTheGivenScenarios) {
  const std::string dir =
      ::testing::TempDir() + "nidplan-export-scenarios-" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string call = "export-rules " + kSource + "/domains/robot_table --primitives " +
                           kSource + "/primitives --planner aico --scenarios " + kSource +
                           "/primitives/scenarios/grasp_1.yaml " + kSource +
                           "/primitives/scenarios/grasp_2.yaml";
  const auto r = nidplan::testing::runNidplan(call + " -o " + dir + "/rules.dat");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(
      r.out.find(
          "\ngraspCylinder    inhand(X) -on(X Y) -home(R)                 2  0.000         1\n"),
      std::string::npos)
      << r.out;
  for (const char* kept : {"placeCylinder", "homing"}) {
    const std::size_t at = r.out.find(std::string("\n") + kept + " ");
    ASSERT_NE(at, std::string::npos) << r.out;
    EXPECT_NE(r.out.substr(at, r.out.find('\n', at + 1) - at)
                  .find("(no --scenarios scenario is for it: its rule is kept)"),
              std::string::npos)
        << r.out;
  }
  EXPECT_NE(r.out.find("\n1 of 2 runs physics unstable"), std::string::npos) << r.out;
  const std::string rules = nidplan::testing::readText(dir + "/rules.dat");
  EXPECT_EQ(rules.find("0.5 inhand(X)"), std::string::npos) << rules;           // measured: s = 0
  EXPECT_NE(rules.find("0.5 on(X Y) -inhand(X)"), std::string::npos) << rules;  // kept
  const auto unbound = nidplan::testing::runNidplan(
      call + " " + kSource + "/primitives/worlds/robot_table.yaml -o " + dir + "/other.dat");
  EXPECT_EQ(unbound.code, 2);
  EXPECT_NE(unbound.err.find("/primitives/worlds/robot_table.yaml: no primitive of " + kSource +
                             "/primitives is for this scenario: it has 2 targets and nothing in "
                             "the hand; "),
            std::string::npos)
      << unbound.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/other.dat"));
  std::filesystem::remove_all(dir);
}
