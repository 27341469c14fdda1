// The commands under mpirun (docs/cluster.md). `tune`: the same files, byte for byte, for one
// process without mpirun and for 2 and 3 ranks with 1 and 2 threads each; a worker rank or the
// whole job killed mid-run leaves the last checkpoint, from which --resume on another number of
// ranks (or without mpirun) ends with the uninterrupted run's files; SIGUSR1 to mpirun or
// SIGTERM to rank 0 stops the job at its next checkpoint with exit code 4. `run --trials`: the
// one process's stdout and files for 2 and 3 ranks with 1 and 2 threads, and a job whose rank 0
// is killed resumed on other ranks to them. `evaluate` and `export-rules`: the one process's
// files on 3 ranks; any other command is refused. Skipped, saying why, in a build without MPI
// or on a machine without mpirun.

#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "support/background_nidplan.h"
#include "support/run_nidplan.h"

namespace {

namespace fs = std::filesystem;

const std::string kPrimitives = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/";
const std::string kTune = "tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
                          "scenarios/home_1.yaml " + kPrimitives +
                          "scenarios/home_4.yaml --evaluations 16 --restarts 2 --lambda 5";

std::string mpirun(int ranks) {
  return std::string(NIDPLAN_MPIRUN) + " --allow-run-as-root --oversubscribe -np " +
         std::to_string(ranks) + " ";
}

std::string folder(const std::string& name) {
  const std::string dir =
      ::testing::TempDir() + "nidplan-mpi-" + std::to_string(::getpid()) + "-" + name;
  fs::remove_all(dir);
  return dir;
}

// Every file in `dir`, by name, with its contents.
std::map<std::string, std::string> folderFiles(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    out[e.path().filename().string()] = nidplan::testing::readText(e.path().string());
  return out;
}

// The rank `rank` of the job that `launcher` (mpirun's pid) started: a child whose environment
// says so; -1 if there is none (yet).
pid_t rankOf(pid_t launcher, int rank) {
  const std::string wanted = "OMPI_COMM_WORLD_RANK=" + std::to_string(rank);
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos)
      continue;
    std::ifstream stat(e.path() / "stat");
    std::string line;
    std::getline(stat, line);
    const auto close = line.rfind(')');
    if (close == std::string::npos)
      continue;
    std::istringstream rest(line.substr(close + 2));
    char state = 0;
    pid_t parent = 0;
    rest >> state >> parent;
    if (parent != launcher)
      continue;
    std::ifstream environ(e.path() / "environ");
    std::string variable;
    while (std::getline(environ, variable, '\0'))
      if (variable == wanted)
        return static_cast<pid_t>(std::stoi(name));
  }
  return -1;
}

// Rank `rank` of `job`, waited for from its start (so that a signal can follow the file the
// test waits for at once, not after a scan of /proc); -1 if the job ended first.
pid_t waitForRank(nidplan::testing::BackgroundNidplan& job, int rank) {
  for (;;) {
    if (job.ended())
      return -1;
    const pid_t found = rankOf(job.pid(), rank);
    if (found > 0)
      return found;
    ::usleep(2000);  // the ranks are starting: leave the cores to them
  }
}

// Starts `args` under `launcher`, sends `signal` to rank `rank` (-1: to the launcher) as soon as
// `checkpoint` exists, and waits for the job to end: its exit code and stderr. On a fast
// machine a small run can end between the checkpoint and the signal (`finished` exists then);
// such a try proves nothing about resuming, so it is made again (in `out`, emptied), up to
// five times in all.
struct Interrupted {
  int code = -1;
  std::string err;
};
Interrupted interruptOnceCheckpointed(const std::string& args, const std::string& launcher,
                                      int rank, int signal, const std::string& checkpoint,
                                      const std::string& finished, const std::string& out) {
  const bool folder_given = fs::exists(out);  // made by the caller: made again for each try
  for (int attempt = 0; attempt < 5; ++attempt) {
    fs::remove_all(out);
    if (folder_given)
      fs::create_directories(out);
    nidplan::testing::BackgroundNidplan job(args, launcher);
    const pid_t target = rank < 0 ? job.pid() : waitForRank(job, rank);
    if (target <= 0 || !job.waitForFile(checkpoint) || ::kill(target, signal) != 0) {
      if (fs::exists(finished))
        continue;
      ADD_FAILURE() << "no checkpoint " << checkpoint << " or rank " << rank << " gone:\n"
                    << job.err();
      return {};
    }
    Interrupted got{job.waitForExit(), job.err()};
    if (!fs::exists(finished))
      return got;
  }
  ADD_FAILURE() << "five runs ended before the signal reached them: " << args;
  return {};
}

// Skips without MPI or mpirun.
class Mpi : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!NIDPLAN_MPI_BUILD)
      GTEST_SKIP() << "this build has no MPI (NIDPLAN_MPI off): tools/deps.sh installs "
                      "libopenmpi-dev and openmpi-bin";
    if (!fs::exists(NIDPLAN_MPIRUN))
      GTEST_SKIP() << "no mpirun at " << NIDPLAN_MPIRUN << " (Debian's openmpi-bin)";
  }
};

class MpiTune : public Mpi {
 protected:
  static void SetUpTestSuite() {
    if (!NIDPLAN_MPI_BUILD || !fs::exists(NIDPLAN_MPIRUN))
      return;
    reference_dir_ = new std::string(folder("reference"));
    const auto r = nidplan::testing::runNidplan(kTune + " --threads 1 --out " + *reference_dir_);
    ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
    reference_ = new std::map<std::string, std::string>(folderFiles(*reference_dir_));
  }
  static void TearDownTestSuite() {
    if (reference_dir_)
      fs::remove_all(*reference_dir_);
    delete reference_dir_;
    delete reference_;
    reference_dir_ = nullptr;
    reference_ = nullptr;
  }
  void SetUp() override {
    Mpi::SetUp();
    if (!IsSkipped()) {
      ASSERT_NE(reference_, nullptr);
    }
  }

  // Kills rank `rank` (0: what a scheduler's kill of the job does to the search) once the
  // first checkpoint is there, and checks that the job ends, not finished, with it in place.
  void killMidRun(const std::string& out, int ranks, int rank, const std::string& extra = "") {
    const auto job =
        interruptOnceCheckpointed(kTune + " --threads 1 --out " + out + extra, mpirun(ranks), rank,
                                  SIGKILL, out + "/checkpoint-cma.json", out + "/summary.md", out);
    // Open MPI aborts the whole job when a rank dies: rank 0 does not wait for it for ever
    EXPECT_NE(job.code, 0) << job.err;
    const std::string checkpoint = nidplan::testing::readText(out + "/checkpoint-cma.json");
    EXPECT_NE(checkpoint.find("\"search\""), std::string::npos) << checkpoint;
  }

  static std::string* reference_dir_;
  static std::map<std::string, std::string>* reference_;
};

std::string* MpiTune::reference_dir_ = nullptr;
std::map<std::string, std::string>* MpiTune::reference_ = nullptr;

TEST_F(MpiTune, TwoAndThreeRanksWithOneAndTwoThreadsWriteTheOneProcessFiles) {
  EXPECT_GE(reference_->size(), 8u);  // log, checkpoint, summary, tuned file, ...
  for (int ranks : {2, 3})
    for (int threads : {1, 2}) {
      const std::string out = folder(std::to_string(ranks) + "x" + std::to_string(threads));
      const auto r =
          nidplan::testing::runCommand(mpirun(ranks) + NIDPLAN_BINARY + " " + kTune +
                                       " --threads " + std::to_string(threads) + " --out " + out);
      ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
      // the workers print nothing: one table, one progress header
      EXPECT_EQ(r.err.find("nidplan tune"), r.err.rfind("nidplan tune")) << r.err;
      const auto files = folderFiles(out);
      ASSERT_EQ(files.size(), reference_->size()) << out;
      for (const auto& [name, text] : *reference_)
        EXPECT_EQ(files.at(name), text)
            << name << " differs on " << ranks << " ranks x " << threads << " threads";
      fs::remove_all(out);
    }
}

TEST_F(MpiTune, AWorkerKilledMidRunThenResumedOnTwoRanksEndsAsTheUninterruptedRun) {
  const std::string out = folder("worker-killed");
  killMidRun(out, 3, 1);
  const auto r = nidplan::testing::runCommand(mpirun(2) + NIDPLAN_BINARY + " " + kTune +
                                              " --threads 2 --resume --out " + out);
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  EXPECT_EQ(folderFiles(out), *reference_);
  fs::remove_all(out);
}

TEST_F(MpiTune, AJobKilledMidRunThenResumedWithoutMpirunEndsAsTheUninterruptedRun) {
  const std::string out = folder("job-killed");
  killMidRun(out, 2, 0);
  const auto r = nidplan::testing::runNidplan(kTune + " --threads 2 --resume --out " + out);
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  EXPECT_EQ(folderFiles(out), *reference_);
  fs::remove_all(out);
}

// The restarts side by side: the files of one restart after another, in one process and on
// three ranks; killed mid-run (a version 2 checkpoint) and resumed one at a time on two ranks,
// the same again.
TEST_F(MpiTune, RestartsSideBySideWriteTheFilesOfOneAfterAnother) {
  for (const std::string& launcher : {std::string(), mpirun(3)}) {
    const std::string out = folder(launcher.empty() ? "at-once-1" : "at-once-3");
    const auto r = nidplan::testing::runCommand(launcher + NIDPLAN_BINARY + " " + kTune +
                                                " --restarts-at-once 0 --threads 2 --out " + out);
    ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
    EXPECT_EQ(folderFiles(out), *reference_) << launcher;
    fs::remove_all(out);
  }
  const std::string out = folder("at-once-killed");
  killMidRun(out, 3, 0, " --restarts-at-once 0");
  const auto r = nidplan::testing::runCommand(mpirun(2) + NIDPLAN_BINARY + " " + kTune +
                                              " --threads 1 --resume --out " + out);
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  EXPECT_EQ(folderFiles(out), *reference_);
  fs::remove_all(out);
}

// mpirun forwards SIGUSR1 to every rank and waits for them: rank 0 stops at its next
// checkpoint and exits 4, and so does the job; resumed on 3 ranks it ends as the uninterrupted
// run. SIGTERM to rank 0 alone does the same (SIGTERM to mpirun kills the ranks a second later).
TEST_F(MpiTune, SigusrToMpirunOrSigtermToRankZeroStopsAtTheNextCheckpointWithExitFour) {
  const std::string out = folder("signalled");
  for (const bool to_mpirun : {false, true}) {
    const auto job = interruptOnceCheckpointed(
        kTune + " --threads 1 --out " + out, mpirun(2), to_mpirun ? -1 : 0,
        to_mpirun ? SIGUSR1 : SIGTERM, out + "/checkpoint-cma.json", out + "/summary.md", out);
    EXPECT_EQ(job.code, 4) << job.err;
    EXPECT_NE(job.err.find(std::string("stopped by ") + (to_mpirun ? "SIGUSR1" : "SIGTERM") + ": " +
                           out + "/checkpoint-cma.json holds the run so far: the same " +
                           "command with --resume continues it"),
              std::string::npos)
        << job.err;
  }
  const auto r = nidplan::testing::runCommand(mpirun(3) + NIDPLAN_BINARY + " " + kTune +
                                              " --threads 1 --resume --out " + out);
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  EXPECT_EQ(folderFiles(out), *reference_);
  fs::remove_all(out);
}

// Six noisy trials of the stacking goal into `out` (made here): stdout, the experience and
// trajectories.
std::string runTrials(const std::string& out, const std::string& extra) {
  fs::create_directories(out);
  const std::string source = NIDPLAN_SOURCE_DIR;
  return "run " + source + "/domains/robot_table --world " + kPrimitives +
         "worlds/robot_table.yaml --primitives " + kPrimitives + " --reward " + source +
         "/domains/robot_table/reward-stack.dat --motion-planner aico --trials 6 --noise 0.02 " +
         "--experience " + out + "/experience.dat --trajectories " + out + "/trajectories " + extra;
}

// What a run of runTrials printed and wrote.
std::map<std::string, std::string> runOutputs(const std::string& out, const std::string& stdout) {
  std::map<std::string, std::string> files = folderFiles(out + "/trajectories");
  files["experience.dat"] = nidplan::testing::readText(out + "/experience.dat");
  files["stdout"] = stdout;
  return files;
}

// The run's JSON without the seconds (wall-clock: they differ from one run to the next).
std::string withoutSeconds(const std::string& text) {
  nlohmann::json j = nlohmann::json::parse(text);
  for (nlohmann::json& t : j["trials"])
    for (nlohmann::json& step : t["steps"])
      for (const char* key : {"decision_seconds", "motion_seconds", "physics_seconds"})
        step.erase(key);
  return j.dump(1);
}

TEST_F(Mpi, RunTrialsOnTwoAndThreeRanksWithOneAndTwoThreadsPrintAndWriteTheOneProcessOutputs) {
  const std::string one = folder("run-1");
  const auto r = nidplan::testing::runNidplan(runTrials(one, "--threads 1"));
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  const auto expected = runOutputs(one, r.out);
  EXPECT_EQ(expected.size(), 9u);  // six trajectories, objects.dat, experience, stdout
  for (int ranks : {1, 2, 3})
    for (int threads : {1, 2}) {
      if (ranks == 1 && threads == 1)
        continue;
      const std::string out =
          folder("run-" + std::to_string(ranks) + "x" + std::to_string(threads));
      const std::string args = runTrials(out, "--threads " + std::to_string(threads));
      const auto m =
          ranks == 1 ? nidplan::testing::runNidplan(args)
                     : nidplan::testing::runCommand(mpirun(ranks) + NIDPLAN_BINARY + " " + args);
      EXPECT_EQ(m.code, r.code) << m.err;
      const auto got = runOutputs(out, m.out);
      for (const auto& [name, text] : expected)
        EXPECT_EQ(got.at(name), text)
            << name << " differs on " << ranks << " ranks x " << threads << " threads";
      fs::remove_all(out);
    }
  const auto json = nidplan::testing::runNidplan(runTrials(one, "--threads 1 --json"));
  const std::string three = folder("run-json");
  const auto m = nidplan::testing::runCommand(mpirun(3) + NIDPLAN_BINARY + " " +
                                              runTrials(three, "--threads 2 --json"));
  EXPECT_EQ(m.code, json.code) << m.err;
  EXPECT_EQ(withoutSeconds(m.out), withoutSeconds(json.out));
  fs::remove_all(one);
  fs::remove_all(three);
}

// Rank 0 of a 3-rank run killed once its checkpoint holds a trial, before the run ended;
// resumed on 2 ranks it prints and writes what the run never killed does.
TEST_F(Mpi, RunTrialsKilledOnThreeRanksThenResumedOnTwoEndAsTheUninterruptedRun) {
  const std::string whole = folder("run-whole"), out = folder("run-killed");
  const auto r = nidplan::testing::runNidplan(runTrials(whole, "--threads 1"));
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  const std::string checkpoint = out + "/checkpoint-run.json";
  const auto job =
      interruptOnceCheckpointed(runTrials(out, "--threads 1 --checkpoint " + checkpoint), mpirun(3),
                                0, SIGKILL, checkpoint, out + "/experience.dat", out);
  EXPECT_NE(job.code, 0) << job.err;
  const auto kept = nlohmann::json::parse(nidplan::testing::readText(checkpoint));
  EXPECT_GE(kept["trials"].size(), 1u);
  EXPECT_LT(kept["trials"].size(), 6u);
  const auto m = nidplan::testing::runCommand(
      mpirun(2) + NIDPLAN_BINARY + " " +
      runTrials(out, "--threads 2 --checkpoint " + checkpoint + " --resume"));
  EXPECT_EQ(m.code, r.code) << m.err;
  EXPECT_EQ(runOutputs(out, m.out), runOutputs(whole, r.out));
  EXPECT_FALSE(fs::exists(checkpoint));
  fs::remove_all(whole);
  fs::remove_all(out);
}

TEST_F(Mpi, EvaluateAndExportRulesOnThreeRanksWriteTheOneProcessFiles) {
  const std::string one = folder("evaluate-1"), three = folder("evaluate-3");
  const std::string evaluate = "evaluate " + kPrimitives + "homing.yaml --scenarios " +
                               kPrimitives + "scenarios/home_1.yaml " + kPrimitives +
                               "scenarios/home_2.yaml --noise 0:0.1:0.05 --samples 2 --threads 2";
  auto r = nidplan::testing::runNidplan(evaluate + " --out " + one);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto m =
      nidplan::testing::runCommand(mpirun(3) + NIDPLAN_BINARY + " " + evaluate + " --out " + three);
  ASSERT_EQ(m.code, 0) << m.err;
  // the table, printed once; the last line names the output folder
  EXPECT_EQ(m.out.substr(0, m.out.rfind("wrote ")), r.out.substr(0, r.out.rfind("wrote ")));
  EXPECT_EQ(folderFiles(three), folderFiles(one));

  const std::string rules = "export-rules " + std::string(NIDPLAN_SOURCE_DIR) +
                            "/domains/robot_table --primitives " + kPrimitives + " --threads 1 -o ";
  r = nidplan::testing::runNidplan(rules + one + "/rules.dat");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto e =
      nidplan::testing::runCommand(mpirun(3) + NIDPLAN_BINARY + " " + rules + three + "/rules.dat");
  ASSERT_EQ(e.code, 0) << e.err;
  EXPECT_EQ(nidplan::testing::readText(three + "/rules.dat"),
            nidplan::testing::readText(one + "/rules.dat"));
  fs::remove_all(one);
  fs::remove_all(three);
}

TEST_F(Mpi, ACommandThatRunsInOneProcessIsRefusedUnderMpirun) {
  const auto r = nidplan::testing::runCommand(mpirun(2) + NIDPLAN_BINARY + " plan " +
                                              NIDPLAN_SOURCE_DIR + "/domains/robot_table");
  EXPECT_NE(r.code, 0);
  const std::string said = "plan runs in one process: run it without mpirun";
  const auto at = r.err.find(said);
  EXPECT_NE(at, std::string::npos) << r.err;
  EXPECT_EQ(r.err.rfind(said), at) << "said by rank 0 alone: " << r.err;
}

// Every rank reads the same command line and inputs: their errors are said once, by rank 0,
// with its exit code.
TEST_F(Mpi, ABadInputOrOptionIsSaidOnceUnderMpirun) {
  const std::string primitives = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/";
  struct Case {
    std::string args, said;
  };
  const Case cases[] = {
      {"tune " + primitives + "homing.yaml --scenarios " + primitives +
           "scenarios/no_such_scenario.yaml --evaluations 6 --out " + folder("bad-input"),
       "no_such_scenario.yaml"},
      {"evaluate " + primitives + "homing.yaml --scenarios " + primitives +
           "scenarios/home_1.yaml --noise 0:x --out " + folder("bad-option"),
       "--noise"},
      {"tune " + primitives + "homing.yaml --evaluatoins 6", "--evaluatoins"}};
  for (const Case& c : cases) {
    const auto r = nidplan::testing::runCommand(mpirun(3) + NIDPLAN_BINARY + " " + c.args);
    EXPECT_NE(r.code, 0) << c.args;
    const auto at = r.err.find(c.said);
    ASSERT_NE(at, std::string::npos) << c.args << "\n" << r.err;
    // the message's first line, once: rank 0's
    const std::string line =
        r.err.substr(r.err.rfind('\n', at) + 1, r.err.find('\n', at) - r.err.rfind('\n', at) - 1);
    EXPECT_EQ(r.err.find(line), r.err.rfind(line)) << "said by rank 0 alone: " << r.err;
  }
}

}  // namespace
