// Fault test: a long run killed with SIGKILL (which no program can catch) at ten random moments
// in a row, each time started again with --resume once its checkpoint exists, ends with the
// same files, byte for byte, as the run that was never interrupted.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <map>
#include <random>
#include <string>

#include "support/background_nidplan.h"
#include "support/run_nidplan.h"

namespace {

namespace fs = std::filesystem;
const std::string kPrimitives = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/";

// Every file in `dir`, by name, with its contents; the temporaries a killed atomic write leaves
// (NAME.tmp.XXXXXX) apart, since they are no output.
std::map<std::string, std::string> outputFiles(const std::string& dir) {
  std::map<std::string, std::string> out;
  if (!fs::exists(dir))
    return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") == std::string::npos)
      out[e.path().filename().string()] = nidplan::testing::readText(e.path().string());
  return out;
}

// The names on which two folders' files differ.
std::string differences(const std::map<std::string, std::string>& a,
                        const std::map<std::string, std::string>& b) {
  std::string names;
  for (const auto& [name, text] : a)
    if (!b.count(name) || b.at(name) != text)
      names += " " + name;
  for (const auto& [name, text] : b)
    if (!a.count(name))
      names += " " + name;
  return names;
}

// Waits until the run has checkpointed since it started (the checkpoint's text is not `before`)
// or has ended.
void waitForProgress(nidplan::testing::BackgroundNidplan& run, const std::string& checkpoint,
                     const std::string& before) {
  while (!run.ended() && nidplan::testing::readText(checkpoint) == before)
    ::usleep(1000);
}

// Runs `command(out)` whole in the background, counting the checkpoints it writes (each new
// text of `checkpoint`, in out): its files, its exit code, its seconds.
struct WholeRun {
  int code = -1;
  std::string err;
  std::map<std::string, std::string> files;
  int checkpoints = 0;
  double seconds = 0;
};
WholeRun runWhole(const std::string& command, const std::string& out,
                  const std::string& checkpoint) {
  fs::remove_all(out);
  fs::create_directories(out);
  WholeRun whole;
  const auto started = std::chrono::steady_clock::now();
  nidplan::testing::BackgroundNidplan run(command);
  std::string last;
  while (!run.endedReading()) {
    const std::string text = nidplan::testing::readText(out + "/" + checkpoint);
    whole.checkpoints += !text.empty() && text != last;
    last = text;
    ::usleep(1000);
  }
  whole.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  whole.code = run.waitForExit();
  whole.err = run.err();
  whole.files = outputFiles(out);
  return whole;
}

// Runs `command(out)` whole, then again ten times, each killed at a moment drawn from `seed`
// after its first new checkpoint (so that every start makes progress, and a kill lands anywhere
// in the steps after it: a trial, a checkpoint's write, the outputs' writes), started with
// --resume once `checkpoint`, in out, exists; expects the same files in out. The kill moment is
// drawn within a tenth of the whole run, or within its mean checkpoint interval where that is
// shorter: a wider window lets a start pass several checkpoints, and ten starts could then use
// the run up before ten kills, on a machine of any speed.
void expectKilledRunsEndAsTheWholeOne(const std::function<std::string(const std::string&)>& command,
                                      const std::string& out, const std::string& checkpoint,
                                      unsigned seed, int min_kills) {
  const WholeRun whole = runWhole(command(out), out, checkpoint);
  ASSERT_TRUE(whole.code == 0 || whole.code == 1) << whole.err;
  const auto& expected = whole.files;
  ASSERT_FALSE(expected.empty()) << out;
  ASSERT_GE(whole.checkpoints, 1) << "checkpoints the whole run wrote";
  fs::remove_all(out);
  fs::create_directories(out);

  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> moment(0.0,
                                                whole.seconds / std::max(10, whole.checkpoints));
  const std::string path = out + "/" + checkpoint;
  int killed = 0, resumed = 0;
  for (int k = 0; k < 10; ++k) {
    const bool resume = fs::exists(path);
    resumed += resume;
    const std::string before = nidplan::testing::readText(path);
    nidplan::testing::BackgroundNidplan run(command(out) + (resume ? " --resume" : ""));
    waitForProgress(run, path, before);
    ::usleep(static_cast<useconds_t>(moment(rng) * 1e6));
    killed += run.kill();
  }
  const auto last =
      nidplan::testing::runNidplan(command(out) + (fs::exists(path) ? " --resume" : ""));
  EXPECT_EQ(last.code, whole.code) << last.err;
  EXPECT_GE(killed, min_kills) << "kills that landed while the run ran, of a run of "
                               << whole.checkpoints << " checkpoints";
  EXPECT_GE(resumed, min_kills - 1) << "starts that resumed a checkpoint";
  const auto got = outputFiles(out);
  EXPECT_TRUE(got == expected) << "files that differ:" << differences(expected, got);
  fs::remove_all(out);
}

// tune and evaluate into the folder.
std::function<std::string(const std::string&)> into(const std::string& args) {
  return [args](const std::string& out) { return args + " --out " + out; };
}

std::string folder(const std::string& name) {
  return ::testing::TempDir() + "nidplan-kill-" + name + "-" + std::to_string(::getpid());
}

}  // namespace

TEST(KillResume, TuneEndsAsTheUninterruptedRun) {
  expectKilledRunsEndAsTheWholeOne(
      into("tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
           "scenarios/home_1.yaml " + kPrimitives +
           "scenarios/home_2.yaml --evaluations 41 --restarts 2 --lambda 5 --planner aico "
           "--threads 1"),
      folder("tune"), "checkpoint-cma.json", 29, 8);
}

// Three restarts side by side: killed, the checkpoint holds several running (version 2).
TEST(KillResume, TuneWithRestartsSideBySideEndsAsTheUninterruptedRun) {
  expectKilledRunsEndAsTheWholeOne(
      into("tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
           "scenarios/home_1.yaml " + kPrimitives +
           "scenarios/home_2.yaml --evaluations 31 --restarts 3 --restarts-at-once 0 --lambda 5 "
           "--planner aico --threads 2"),
      folder("tune-at-once"), "checkpoint-cma.json", 37, 6);
}

TEST(KillResume, TuneWithUhCmaEsEndsAsTheUninterruptedRun) {
  expectKilledRunsEndAsTheWholeOne(
      into("tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
           "scenarios/home_1.yaml --samples 2 --noise-handling uh-cma-es --evaluations 26 "
           "--restarts 2 --lambda 5 --planner aico --threads 1"),
      folder("tune-uh"), "checkpoint-cma.json", 31, 5);
}

// On perturbed scenes the grasp's measurements disagree, and with these settings (the rank
// change of every offspring, unsmoothed, against the limit 0) UH-CMA-ES raises its measurements
// per candidate after the first generation: a resume that does not restore the uncertainty
// level measures fewer and ends elsewhere (without noise the level never moves from 1, so the
// test above cannot tell).
TEST(KillResume, TuneWithUhCmaEsUnderNoiseEndsAsTheUninterruptedRun) {
  expectKilledRunsEndAsTheWholeOne(
      into("tune " + kPrimitives + "grasp_cylinder.yaml --scenarios " + kPrimitives +
           "scenarios/grasp_1.yaml --noise 0.03 --samples 2 --noise-handling uh-cma-es "
           "--noise-setting theta=0 --noise-setting smoothing=1 --noise-setting "
           "reevaluated_fraction=1 --evaluations 21 --restarts 1 --lambda 5 --planner aico "
           "--threads 1"),
      folder("tune-uh-noise"), "checkpoint-cma.json", 47, 2);
}

TEST(KillResume, EvaluateEndsAsTheUninterruptedRun) {
  expectKilledRunsEndAsTheWholeOne(
      into("evaluate " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
           "scenarios/home_1.yaml " + kPrimitives +
           "scenarios/home_2.yaml --noise 0:0.4:0.01 --planner aico --threads 1"),
      folder("evaluate"), "checkpoint-evaluate.json", 37, 8);
}

// Four trials of the loop, each a checkpoint; its stdout and experience file the outputs. The
// checkpoint goes once the outputs are written, so a start after a run that ended begins anew.
TEST(KillResume, RunTrialsEndAsTheUninterruptedRun) {
  const std::string source = NIDPLAN_SOURCE_DIR;
  expectKilledRunsEndAsTheWholeOne(
      [source](const std::string& out) {
        return "run " + source + "/domains/robot_table --world " + kPrimitives +
               "worlds/robot_table.yaml --primitives " + kPrimitives + " --reward " + source +
               "/domains/robot_table/reward-stack.dat --motion-planner aico --trials 4 --noise "
               "0.02 --experience " +
               out + "/experience.dat --checkpoint " + out + "/checkpoint-run.json > " + out +
               "/stdout.txt";
      },
      folder("run"), "checkpoint-run.json", 43, 5);
}

// The checkpoint goes with the rules written: the folder then holds the rules alone. Three
// primitives, so three checkpoints: at least two of the kills land mid-run.
TEST(KillResume, ExportRulesEndsAsTheUninterruptedRun) {
  const std::string source = NIDPLAN_SOURCE_DIR;
  expectKilledRunsEndAsTheWholeOne(
      [source](const std::string& out) {
        return "export-rules " + source + "/domains/robot_table --primitives " + source +
               "/primitives --planner aico --threads 1 --scenarios " + kPrimitives +
               "scenarios/home_1.yaml " + kPrimitives + "scenarios/home_2.yaml " + kPrimitives +
               "scenarios/grasp_1.yaml --noise 0.02 --samples 2 -o " + out + "/rules.dat";
      },
      folder("export"), "rules.dat.checkpoint.json", 41, 2);
}
