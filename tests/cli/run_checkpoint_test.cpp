// `nidplan run --trials N --checkpoint FILE [--resume]`: the trials ended so far kept after each
// one, a run stopped by SIGTERM (exit 4) resumed to the outputs of the run never stopped, and a
// checkpoint of other settings, a missing one or a wrong combination of options refused.

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "support/background_nidplan.h"
#include "support/run_nidplan.h"

namespace {

namespace fs = std::filesystem;
const std::string kSource = std::string(NIDPLAN_SOURCE_DIR);

std::string folder() {
  return ::testing::TempDir() + "nidplan-run-checkpoint-" + std::to_string(::getpid());
}

// Three noisy trials of the stacking goal; `extra` after them.
std::string runArgs(const std::string& extra) {
  return "run " + kSource + "/domains/robot_table --world " + kSource +
         "/primitives/worlds/robot_table.yaml --primitives " + kSource + "/primitives --reward " +
         kSource +
         "/domains/robot_table/reward-stack.dat --motion-planner aico --trials 3 --noise 0.02 " +
         extra;
}

TEST(RunCheckpoint, AStoppedRunResumesToTheOutputsOfTheWholeRun) {
  const std::string dir = folder() + "-resume";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string checkpoint = dir + "/checkpoint.json";
  const auto whole = nidplan::testing::runNidplan(runArgs("--experience " + dir + "/whole.dat"));
  ASSERT_TRUE(whole.code == 0 || whole.code == 1) << whole.err;
  // the checkpoint changes nothing the run prints or writes, and is gone at its end
  const auto kept = nidplan::testing::runNidplan(
      runArgs("--experience " + dir + "/kept.dat --checkpoint " + checkpoint));
  EXPECT_EQ(kept.code, whole.code) << kept.err;
  EXPECT_EQ(kept.out, whole.out);
  EXPECT_EQ(nidplan::testing::readText(dir + "/kept.dat"),
            nidplan::testing::readText(dir + "/whole.dat"));
  EXPECT_FALSE(fs::exists(checkpoint));

  const std::string args =
      runArgs("--experience " + dir + "/resumed.dat --checkpoint " + checkpoint);
  nidplan::testing::BackgroundNidplan stopped(args);
  ASSERT_TRUE(stopped.waitForFile(checkpoint)) << stopped.err();
  const int code = stopped.stop(SIGTERM);
  if (code == 4) {  // it had not ended yet: stopped at a trial's checkpoint
    EXPECT_NE(stopped.err().find("stopped by SIGTERM: " + checkpoint + " holds "),
              std::string::npos)
        << stopped.err();
    EXPECT_NE(stopped.err().find("of 3 trials: the same command with --resume continues it"),
              std::string::npos)
        << stopped.err();
    EXPECT_FALSE(fs::exists(dir + "/resumed.dat"));  // nothing but the checkpoint is written
    ASSERT_TRUE(fs::exists(checkpoint));
  }
  const auto resumed = nidplan::testing::runNidplan(args + " --resume");
  EXPECT_EQ(resumed.code, whole.code) << resumed.err;
  EXPECT_EQ(resumed.out, whole.out);
  EXPECT_EQ(nidplan::testing::readText(dir + "/resumed.dat"),
            nidplan::testing::readText(dir + "/whole.dat"));
  EXPECT_FALSE(fs::exists(checkpoint));
  fs::remove_all(dir);
}

TEST(RunCheckpoint, AResumeIsRefusedWithoutItsCheckpointOrWithOtherSettings) {
  const std::string dir = folder() + "-refused";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string checkpoint = dir + "/checkpoint.json";
  auto r = nidplan::testing::runNidplan(runArgs("--resume"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--resume continues from the file of --checkpoint FILE"), std::string::npos)
      << r.err;
  r = nidplan::testing::runNidplan(runArgs("--checkpoint " + checkpoint + " --resume"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(checkpoint + ": no checkpoint to resume"), std::string::npos) << r.err;
  r = nidplan::testing::runNidplan(
      runArgs("--checkpoint " + checkpoint + " --html " + dir + "/page.html"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--html and --checkpoint"), std::string::npos) << r.err;

  // a checkpoint of the first trial, left by a run stopped after it
  nidplan::testing::BackgroundNidplan stopped(runArgs("--checkpoint " + checkpoint));
  ASSERT_TRUE(stopped.waitForFile(checkpoint)) << stopped.err();
  ASSERT_EQ(stopped.stop(SIGTERM), 4) << stopped.err();
  r = nidplan::testing::runNidplan(runArgs("--seed 2 --checkpoint " + checkpoint + " --resume"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("the checkpoint belongs to a run with other settings"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("seed"), std::string::npos) << r.err;
  // the trials it holds are taken as they are, not run again: a step's text edited in it is
  // what the resumed run prints
  const std::string text_kept = nidplan::testing::readText(checkpoint);
  std::string edited = text_kept;
  const std::string grasp = "\"action_text\":\"graspCylinder(a)\"";
  const std::size_t step = edited.find(grasp);
  ASSERT_NE(step, std::string::npos) << edited;
  edited.replace(step, grasp.size(), "\"action_text\":\"graspCylinder(kept)\"");
  { std::ofstream(checkpoint) << edited; }
  r = nidplan::testing::runNidplan(runArgs("--checkpoint " + checkpoint + " --resume"));
  EXPECT_TRUE(r.code == 0 || r.code == 1) << r.err;
  EXPECT_NE(r.out.find("trial 1: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("graspCylinder(kept)"), std::string::npos) << r.out;
  EXPECT_FALSE(fs::exists(checkpoint));
  // a damaged trial: its seed is not the run's
  std::string text = text_kept;
  const std::size_t seed = text.find("\"seed\":");
  ASSERT_NE(seed, std::string::npos);
  text.insert(seed + 7, "1");
  { std::ofstream(checkpoint) << text; }
  r = nidplan::testing::runNidplan(runArgs("--checkpoint " + checkpoint + " --resume"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("damaged checkpoint: trial 1"), std::string::npos) << r.err;
  fs::remove_all(dir);
}

}  // namespace
