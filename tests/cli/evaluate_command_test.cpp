// `nidplan evaluate`: the success rate per noise level, written as CSV and SVG.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/background_nidplan.h"
#include "support/run_nidplan.h"

namespace {
const std::string kPrimitives = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/";
}

TEST(EvaluateCommand, OneRowPerNoiseLevel) {
  const std::string out = ::testing::TempDir() + "nidplan-evaluate-" + std::to_string(::getpid());
  const auto r = nidplan::testing::runNidplan(
      "evaluate " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
      "scenarios/home_1.yaml --noise 0:0.1:0.05 --samples 2 --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(out + "/success_by_noise.csv");
  std::string line;
  std::vector<std::string> rows;
  while (std::getline(in, line))
    rows.push_back(line);
  ASSERT_EQ(rows.size(), 4u);  // header, 0, 0.05, 0.1
  EXPECT_EQ(rows[0],
            "noise,runs,expert_success,tuned_success,expert_low,expert_high,tuned_low,tuned_high");
  EXPECT_EQ(rows[1].rfind("0,2,", 0), 0u) << rows[1];
  EXPECT_EQ(rows[3].rfind("0.1,2,", 0), 0u) << rows[3];
  std::ifstream svg(out + "/success_by_noise.svg");
  std::stringstream ss;
  ss << svg.rdbuf();
  EXPECT_NE(ss.str().find("<polyline"), std::string::npos);
}

TEST(EvaluateCommand, BadNoiseSpecIsAnInputError) {
  const auto r =
      nidplan::testing::runNidplan("evaluate " + kPrimitives + "homing.yaml --scenarios " +
                                   kPrimitives + "scenarios/home_1.yaml --noise 0.5:0.1:0.1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--noise takes FROM:TO:STEP"), std::string::npos) << r.err;
  // a step that makes a billion levels is a typing error, not an experiment
  const auto many =
      nidplan::testing::runNidplan("evaluate " + kPrimitives + "homing.yaml --scenarios " +
                                   kPrimitives + "scenarios/home_1.yaml --noise 0:1:1e-9");
  EXPECT_EQ(many.code, 2);
  EXPECT_NE(many.err.find("--noise 0:1:1e-9 gives more than 10000 levels"), std::string::npos)
      << many.err;
  // a step below the rounding gap at FROM (16 at 1e17): stepping would never pass TO
  const auto lost = nidplan::testing::runNidplan(
      "evaluate " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
      "scenarios/home_1.yaml --noise 1e17:1.0000000000000002e17:1");
  EXPECT_EQ(lost.code, 2);
  EXPECT_NE(lost.err.find("the step is lost in rounding"), std::string::npos) << lost.err;
}

// Thesis table 5.5: the homing rule at the rates measured at the asked levels, from the CSV.
TEST(EvaluateCommand, RulesAtTheAskedLevelsCarryTheMeasuredRates) {
  const std::string out = ::testing::TempDir() + "nidplan-eval-rules-" + std::to_string(::getpid());
  const auto r = nidplan::testing::runNidplan(
      "evaluate " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
      "scenarios/home_1.yaml " + kPrimitives +
      "scenarios/home_2.yaml --noise 0:0.1:0.1 --samples 1 --rules-at 0.1 --out " + out);
  ASSERT_EQ(r.code, 0) << r.err;
  std::ifstream in(out + "/success_by_noise.csv");
  std::string line, at_01;
  while (std::getline(in, line))
    if (line.rfind("0.1,", 0) == 0)
      at_01 = line;
  ASSERT_FALSE(at_01.empty());
  // noise, runs, expert, tuned, then each one's Wilson interval
  std::vector<double> fields;
  std::istringstream row(at_01);
  for (std::string field; std::getline(row, field, ',');)
    fields.push_back(std::stod(field));
  ASSERT_EQ(fields.size(), 8u) << at_01;
  const double expert = fields[2];
  EXPECT_LE(fields[4], expert);
  EXPECT_GE(fields[5], expert);
  EXPECT_LT(fields[4], fields[5]);  // two runs: a wide interval, not a point
  char cell[160];
  std::snprintf(cell, sizeof cell,
                "| 0.1 | %.2f [%.2f, %.2f] | `homing(): robot(X) -home(X) -> %.2f home(X); %.2f "
                "<noise>` |",
                expert, fields[4], fields[5], expert, 1 - expert);
  const std::string md = nidplan::testing::readText(out + "/rules.md");
  EXPECT_NE(md.find(cell), std::string::npos) << md << "\n" << cell;
  EXPECT_EQ(md.find("| 0 |"), std::string::npos) << md;  // only the asked level
  std::filesystem::remove_all(out);
}

TEST(EvaluateCommand, TrailingTextLevelsThatAreNotAskedForAndFailedRunsLeaveNoFolder) {
  const std::string out = ::testing::TempDir() + "nidplan-eval-bad-" + std::to_string(::getpid());
  const std::string args = "evaluate " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
                           "scenarios/home_1.yaml --samples 1 --out " + out;
  auto r = nidplan::testing::runNidplan(args + " --noise 0:0.1:0.1junk");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--noise takes FROM:TO:STEP"), std::string::npos) << r.err;
  r = nidplan::testing::runNidplan(args + " --noise 0:0.1:0.1 --rules-at 0.3");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("is not one of the --noise levels"), std::string::npos) << r.err;
  // a level at which no object lands on the table in 10,000 draws: refused at the first
  // level, no folder left
  r = nidplan::testing::runNidplan(args + " --noise 1000:1000:1000");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no arrangement"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  // ... at the second: refused before the first level's trials too (each level's first
  // scenes are drawn before any trial)
  r = nidplan::testing::runNidplan(args + " --noise 0:1000:1000");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no arrangement with noise 1000"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));  // no level's checkpoint: none was measured
}

// An interrupted evaluation (here: its checkpoint cut back to the first level) resumes to the
// same CSV as the uninterrupted run; a resume with other settings, or of another noise
// sampler, is refused.
TEST(EvaluateCommand, ResumedRunEndsAsTheUninterruptedOne) {
  const std::string out =
      ::testing::TempDir() + "nidplan-eval-resume-" + std::to_string(::getpid());
  const std::string args = "evaluate " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
                           "scenarios/home_1.yaml " + kPrimitives +
                           "scenarios/home_2.yaml --noise 0:0.2:0.1 --samples 2 --out " + out;
  const auto whole = nidplan::testing::runNidplan(args);
  ASSERT_EQ(whole.code, 0) << whole.err;
  EXPECT_NE(whole.err.find("3 of 3 noise levels to run in this call"), std::string::npos)
      << whole.err;
  const std::string csv = nidplan::testing::readText(out + "/success_by_noise.csv");
  // resumed when finished, it runs no level (started over, it would write the same CSV)
  const auto finished = nidplan::testing::runNidplan(args + " --resume");
  ASSERT_EQ(finished.code, 0) << finished.err;
  EXPECT_NE(finished.err.find("0 of 3 noise levels to run in this call"), std::string::npos)
      << finished.err;
  EXPECT_EQ(nidplan::testing::readText(out + "/success_by_noise.csv"), csv);
  const std::string checkpoint = out + "/checkpoint-evaluate.json";
  nlohmann::json cp = nlohmann::json::parse(nidplan::testing::readText(checkpoint));
  ASSERT_EQ(cp["levels"].size(), 3u);
  cp["levels"].erase(1);
  cp["levels"].erase(1);
  std::ofstream(checkpoint) << cp.dump();
  std::filesystem::remove(out + "/success_by_noise.csv");
  const auto resumed = nidplan::testing::runNidplan(args + " --resume");
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("2 of 3 noise levels to run in this call"), std::string::npos)
      << resumed.err;
  EXPECT_EQ(nidplan::testing::readText(out + "/success_by_noise.csv"), csv);
  EXPECT_EQ(nlohmann::json::parse(nidplan::testing::readText(checkpoint))["levels"].size(), 3u);
  const auto other = nidplan::testing::runNidplan(
      "evaluate " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
      "scenarios/home_1.yaml --noise 0:0.2:0.1 --samples 2 --resume --out " + out);
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.err.find("other settings"), std::string::npos) << other.err;
  // a checkpoint of the earlier noise sampler (its key did not name one): other scenes
  const std::string key = cp["key"];
  const std::size_t named = key.find(";perturbation ");
  ASSERT_NE(named, std::string::npos) << key;
  cp["key"] = key.substr(0, named);
  std::ofstream(checkpoint) << cp.dump();
  const auto older = nidplan::testing::runNidplan(args + " --resume");
  EXPECT_EQ(older.code, 2);
  EXPECT_NE(older.err.find("other settings: none in the checkpoint, 'perturbation "),
            std::string::npos)
      << older.err;
  // counts that no run of these settings writes (2 scenarios x 2 samples = 4 runs a level):
  // refused before any trial, the results of the finished run left as they were
  cp["key"] = key;
  for (const char* level : {"[4, 5, 0, 4, 4, 0]", "[4, -1, 0, 4, 4, 0]", "[3, 1, 0, 4, 4, 0]",
                            "[4, 1.5, 0, 4, 4, 0]", "[4, 1, 0, 4, 4, 5]", "[4, 1, 4, 4]"}) {
    SCOPED_TRACE(level);
    cp["levels"] = nlohmann::json::array({nlohmann::json::parse(level)});
    std::ofstream(checkpoint) << cp.dump();
    const auto r = nidplan::testing::runNidplan(args + " --resume");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find(checkpoint + ": damaged checkpoint: level 1 "), std::string::npos)
        << r.err;
    EXPECT_EQ(nidplan::testing::readText(out + "/success_by_noise.csv"), csv);
  }
  // a checkpoint of an earlier nidplan, whose levels have no physics-unstable counts
  cp["version"] = 1;
  cp["levels"] = nlohmann::json::array({nlohmann::json::parse("[4, 1, 4, 4]")});
  std::ofstream(checkpoint) << cp.dump();
  const auto earlier = nidplan::testing::runNidplan(args + " --resume");
  EXPECT_EQ(earlier.code, 2);
  EXPECT_NE(earlier.err.find("a checkpoint of an earlier nidplan (version 1"), std::string::npos)
      << earlier.err;
  std::ofstream(checkpoint) << "[1]";
  const auto damaged = nidplan::testing::runNidplan(args + " --resume");
  EXPECT_EQ(damaged.code, 2);
  EXPECT_NE(damaged.err.find("not a checkpoint"), std::string::npos) << damaged.err;
  std::filesystem::remove_all(out);
}

// An evaluation killed before its first level's checkpoint (during that level's trials) leaves
// no folder; --resume says there is no checkpoint, and the evaluation started
// again writes the uninterrupted one's files.
TEST(EvaluateCommand, KilledBeforeItsFirstCheckpointItLeavesNoFolderAndRunsAgainAlike) {
  const std::string dir =
      ::testing::TempDir() + "nidplan-eval-killed-" + std::to_string(::getpid());
  std::string args = "evaluate " + kPrimitives + "homing.yaml --scenarios";
  for (int k = 1; k <= 6; ++k)
    args += " " + kPrimitives + "scenarios/home_" + std::to_string(k) + ".yaml";
  args += " --noise 0:0.1:0.05 --samples 2 --threads 1 --out ";
  const auto whole = nidplan::testing::runNidplan(args + dir + "/whole");
  ASSERT_EQ(whole.code, 0) << whole.err;
  const std::string out = dir + "/killed";
  {
    nidplan::testing::BackgroundNidplan run(args + out);
    ASSERT_TRUE(run.waitForText("noise levels to run in this call")) << run.err();
    // into its first trials (the first checkpoint comes some 40 trials, about 0.5 s, later):
    // killed at once, it would not yet have come to where it made its folder before
    ::usleep(50 * 1000);
    ASSERT_TRUE(run.kill()) << run.err();
  }
  // as for tune: no folder without a checkpoint (the kill all but always precedes the first)
  const bool checkpointed = std::filesystem::exists(out + "/checkpoint-evaluate.json");
  EXPECT_TRUE(checkpointed || !std::filesystem::exists(out));
  if (!checkpointed) {
    const auto resume = nidplan::testing::runNidplan(args + out + " --resume");
    EXPECT_EQ(resume.code, 2) << resume.err;
    EXPECT_NE(resume.err.find(out + "/checkpoint-evaluate.json: no checkpoint to resume"),
              std::string::npos)
        << resume.err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  const auto again = nidplan::testing::runNidplan(args + out + (checkpointed ? " --resume" : ""));
  ASSERT_EQ(again.code, 0) << again.err;
  for (const char* file :
       {"/success_by_noise.csv", "/success_by_noise.svg", "/checkpoint-evaluate.json"})
    EXPECT_EQ(nidplan::testing::readText(out + file),
              nidplan::testing::readText(dir + "/whole" + file))
        << file;
  std::filesystem::remove_all(dir);
}

// The homing on its six scenarios, one level, from the measures alone; and in `dir`
// precisions far from the expert's (the arm stops short), so that a file not applied shows.
struct LooseHoming {
  std::string dir, precisions, command;
};
LooseHoming looseHoming(const std::string& name) {
  LooseHoming h;
  h.dir = ::testing::TempDir() + "nidplan-evaluate-" + name + "-" + std::to_string(::getpid());
  std::filesystem::create_directories(h.dir);
  h.precisions = h.dir + "/precisions.yaml";
  std::ofstream(h.precisions) << "home.end: 0.1\nhome.mid: 0.0001\n";
  h.command = "evaluate " + kPrimitives +
              "homing.yaml --noise 0:0:1 --motion-only --motion-planner aico --scenarios";
  for (int k = 1; k <= 6; ++k)
    h.command += " " + kPrimitives + "scenarios/home_" + std::to_string(k) + ".yaml";
  return h;
}

TEST(EvaluateCommand, TunedTakesActionEqualsFileAsExportRulesAndRunDo) {
  const auto [dir, precisions, common] = looseHoming("tuned");
  const auto as_file =
      nidplan::testing::runNidplan(common + " --tuned " + precisions + " --out " + dir + "/a");
  ASSERT_EQ(as_file.code, 0) << as_file.err;
  const auto as_pair = nidplan::testing::runNidplan(common + " --tuned homing=" + precisions +
                                                    " --out " + dir + "/b");
  ASSERT_EQ(as_pair.code, 0) << as_pair.err;
  const std::string a = nidplan::testing::readText(dir + "/a/success_by_noise.csv");
  EXPECT_EQ(a, nidplan::testing::readText(dir + "/b/success_by_noise.csv"));
  // the tuned column is below the expert's: the file was applied
  std::istringstream row(a.substr(a.find('\n') + 1));
  double noise = 0, runs = 0, expert = 0, tuned = 0;
  char c1 = 0, c2 = 0, c3 = 0;
  ASSERT_TRUE(row >> noise >> c1 >> runs >> c2 >> expert >> c3 >> tuned) << a;
  EXPECT_EQ(runs, 6);
  EXPECT_LT(tuned, expert) << a;
  const auto wrong = nidplan::testing::runNidplan(common + " --tuned graspCylinder=" + precisions +
                                                  " --out " + dir + "/c");
  EXPECT_EQ(wrong.code, 2);
  EXPECT_NE(wrong.err.find("executes homing, not graspCylinder"), std::string::npos) << wrong.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/c"));
  std::filesystem::remove_all(dir);
}

TEST(EvaluateCommand, CompareAddsAColumnPerLabelledPrecisionsFile) {
  const auto [dir, loose, common] = looseHoming("compare");
  const auto r =
      nidplan::testing::runNidplan(common + " --compare loose=" + loose + " --out " + dir + "/a");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("   noise   runs   expert    tuned    loose  unstable\n"), std::string::npos)
      << r.out;
  // the loose column, after the others, is below the expert's: the file was applied to it alone
  const std::string csv = nidplan::testing::readText(dir + "/a/success_by_noise.csv");
  ASSERT_NE(csv.find(",tuned_high,loose_success,loose_low,loose_high\n"), std::string::npos) << csv;
  std::istringstream row(csv.substr(csv.find('\n') + 1));
  std::vector<double> v;
  for (std::string cell; std::getline(row, cell, ',');)
    v.push_back(std::stod(cell));
  ASSERT_EQ(v.size(), 11u) << csv;
  EXPECT_EQ(v[1], 6);
  EXPECT_EQ(v[2], v[3]);  // expert and tuned: no --tuned, both the expert's
  EXPECT_LT(v[8], v[2]) << csv;
  EXPECT_LE(v[9], v[8]);
  EXPECT_GE(v[10], v[8]);
  for (const std::string& bad :
       {"--compare " + loose, "--compare =" + loose, "--compare tuned=" + loose}) {
    const auto refused = nidplan::testing::runNidplan(common + " " + bad + " --out " + dir + "/b");
    EXPECT_EQ(refused.code, 2) << bad;
    EXPECT_NE(refused.err.find("--compare"), std::string::npos) << refused.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/b"));
  std::filesystem::remove_all(dir);
}

// Physics blow-ups are counted apart: in grasp_2 the fingers throw cyl2 (an unstable
// simulation), grasp_1 runs quietly; expert and tuned (the same precisions here) each run both.
TEST(EvaluateCommand, CountsPhysicsUnstableRunsApart) {
  const std::string dir =
      ::testing::TempDir() + "nidplan-evaluate-unstable-" + std::to_string(::getpid());
  const auto r = nidplan::testing::runNidplan(
      "evaluate " + kPrimitives + "grasp_cylinder.yaml --scenarios " + kPrimitives +
      "scenarios/grasp_1.yaml " + kPrimitives +
      "scenarios/grasp_2.yaml --noise 0:0:1 --motion-planner aico --out " + dir);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("   noise   runs   expert    tuned  unstable\n"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("   0.000      2    0.000    0.000       1/1\n"), std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("\n2 of 4 runs physics unstable (an object blew up in the simulation; "
                       "counted as failures)\n"),
            std::string::npos)
      << r.out;
  // the checkpoint keeps the counts, so a resumed evaluation reports them too
  const auto resumed = nidplan::testing::runNidplan(
      "evaluate " + kPrimitives + "grasp_cylinder.yaml --scenarios " + kPrimitives +
      "scenarios/grasp_1.yaml " + kPrimitives +
      "scenarios/grasp_2.yaml --noise 0:0:1 --motion-planner aico --resume --out " + dir);
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_NE(resumed.err.find("0 of 1 noise levels to run in this call"), std::string::npos);
  EXPECT_NE(resumed.out.find("\n2 of 4 runs physics unstable"), std::string::npos) << resumed.out;
  std::filesystem::remove_all(dir);
}
