// `nidplan tune` as a user runs it, on a small budget: the files it writes, that the tuned
// precisions load in `nidplan motion`, resuming a finished run, and bad input.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "support/background_nidplan.h"
#include "support/run_nidplan.h"

namespace {
const std::string kPrimitives = std::string(NIDPLAN_SOURCE_DIR) + "/primitives/";

// Every file in `dir`, by name, with its contents.
std::map<std::string, std::string> folderFiles(const std::string& dir) {
  std::map<std::string, std::string> out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    out[e.path().filename().string()] = nidplan::testing::readText(e.path().string());
  return out;
}

// The data of a report page (docs/viewer.md); null if the page holds none.
nlohmann::json reportData(const std::string& file) {
  const std::string page = nidplan::testing::readText(file);
  const std::string open = "<script type=\"application/json\" id=\"nidplan-data\">";
  const std::size_t from = page.find(open);
  if (from == std::string::npos)
    return nullptr;
  return nlohmann::json::parse(
      page.substr(from + open.size(), page.find("</script>", from) - from - open.size()));
}

}  // namespace

TEST(TuneCommand, SmallRunWritesItsFilesAndResumesToTheSameResult) {
  const std::string out = ::testing::TempDir() + "nidplan-tune-" + std::to_string(::getpid());
  const std::string args =
      "tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives + "scenarios/home_1.yaml " +
      kPrimitives + "scenarios/home_2.yaml --evaluations 21 --restarts 2 --lambda 5 --out " + out;
  const auto r = nidplan::testing::runNidplan(args);
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  EXPECT_NE(r.out.find("expert"), std::string::npos);
  // the log: per restart the first parent and 4 generations of 5
  std::istringstream log(nidplan::testing::readText(out + "/log-cma.csv"));
  std::string line;
  int rows = 0;
  while (std::getline(log, line))
    ++rows;
  EXPECT_EQ(rows, 1 + 2 * 5);
  // stderr is not a terminal here: a progress line at the end of each restart, as into a log
  EXPECT_NE(r.err.find("cma restart 1/2  generation 4  evaluations 21/42"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("cma restart 2/2  generation 4  evaluations 42/42"), std::string::npos)
      << r.err;
  // the first line has no rate to estimate the time left from; the last one has
  const std::size_t first = r.err.find("cma restart 1/2");
  ASSERT_NE(first, std::string::npos) << r.err;
  EXPECT_EQ(r.err.substr(r.err.find('\n', first) - 6, 7), "left ?\n") << r.err;
  const std::size_t last = r.err.find("evaluations 42/42  best gamma");
  ASSERT_NE(last, std::string::npos) << r.err;
  EXPECT_EQ(r.err.substr(r.err.find('\n', last) - 9, 10), "left 0:00\n") << r.err;
  EXPECT_NE(nidplan::testing::readText(out + "/gamma.svg").find("<svg"), std::string::npos);
  // resuming the finished run changes nothing
  const std::string precisions = nidplan::testing::readText(out + "/precisions.yaml");
  const std::string report = nidplan::testing::readText(out + "/report.html");
  const auto again = nidplan::testing::runNidplan(args + " --resume");
  EXPECT_EQ(again.code, r.code) << again.err;
  EXPECT_EQ(nidplan::testing::readText(out + "/precisions.yaml"), precisions);
  EXPECT_TRUE(nidplan::testing::readText(out + "/report.html") == report);  // the same page
  // ... and runs nothing (started over, it would have written the same files)
  EXPECT_NE(again.err.find("cma: 0 of the run's 42 evaluations and 0 scenario runs in this call"),
            std::string::npos)
      << again.err;
  // ... but a run whose trials plan otherwise is another run: refused, the files kept
  const auto other = nidplan::testing::runNidplan(args + " --resume --aico max_relocations=0");
  EXPECT_EQ(other.code, 2) << other.err;
  EXPECT_NE(other.err.find("other settings"), std::string::npos) << other.err;
  EXPECT_NE(other.err.find("in the checkpoint, 'aico max_relocations=0' now"), std::string::npos)
      << other.err;
  EXPECT_EQ(nidplan::testing::readText(out + "/precisions.yaml"), precisions);
  // the tuned precisions load in nidplan motion
  const auto m = nidplan::testing::runNidplan(
      "motion " + kPrimitives + "homing.yaml " + kPrimitives +
      "scenarios/home_1.yaml --planner aico --precisions " + out + "/precisions.yaml --json");
  EXPECT_TRUE(m.code == 0 || m.code == 1) << m.err;
  EXPECT_NE(m.out.find("\"planner\": \"aico\""), std::string::npos) << m.out;
}

// A checkpoint remembers what the trials depend on: the planner's settings by value (in any
// order on the command line) and the contents of the scenario files.
TEST(TuneCommand, ResumeIsRefusedWhenTheTrialsWouldDiffer) {
  const std::string dir = ::testing::TempDir() + "nidplan-tune-key-" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string scenario = dir + "/home_1.yaml";
  std::filesystem::copy_file(kPrimitives + "scenarios/home_1.yaml", scenario,
                             std::filesystem::copy_options::overwrite_existing);
  // the scenario names its robot relative to itself
  std::string text = nidplan::testing::readText(scenario);
  const std::string robot = "../robots/lwr_sdh.urdf";
  ASSERT_NE(text.find(robot), std::string::npos);
  text.replace(text.find(robot), robot.size(), kPrimitives + "robots/lwr_sdh.urdf");
  std::ofstream(scenario) << text;
  const std::string args = "tune " + kPrimitives + "homing.yaml --scenarios " + scenario +
                           " --evaluations 6 --restarts 1 --lambda 5 --out " + dir + "/out";
  const auto first =
      nidplan::testing::runNidplan(args + " --aico max_relocations=2 --aico tolerance=0.02");
  ASSERT_TRUE(first.code == 0 || first.code == 1) << first.err;
  const auto same = nidplan::testing::runNidplan(
      args + " --aico tolerance=2e-2 --aico max_relocations=2 --resume");
  EXPECT_EQ(same.code, first.code) << same.err;
  const auto other = nidplan::testing::runNidplan(args + " --aico max_relocations=2 --resume");
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.err.find("other settings"), std::string::npos) << other.err;
  std::ofstream(scenario, std::ios::app) << "# edited\n";
  const auto edited = nidplan::testing::runNidplan(
      args + " --aico max_relocations=2 --aico tolerance=0.02 --resume");
  EXPECT_EQ(edited.code, 2);
  EXPECT_NE(edited.err.find("other settings"), std::string::npos) << edited.err;
  std::filesystem::remove_all(dir);
}

// The robot and the domain's rules change the trials as much as the scenarios do.
TEST(TuneCommand, ResumeIsRefusedWhenTheRobotOrTheDomainChanged) {
  const std::string dir = ::testing::TempDir() + "nidplan-tune-files-" + std::to_string(::getpid());
  // The scenario names its robot as ../robots/lwr_sdh.urdf, relative to itself.
  std::filesystem::create_directories(dir + "/robots");
  std::filesystem::create_directories(dir + "/scenarios");
  std::filesystem::copy(kPrimitives + "../domains/robot_table", dir + "/domain");
  std::filesystem::copy_file(kPrimitives + "robots/lwr_sdh.urdf", dir + "/robots/lwr_sdh.urdf");
  std::filesystem::copy_file(kPrimitives + "scenarios/home_1.yaml", dir + "/scenarios/home_1.yaml");
  const std::string args = "tune " + kPrimitives + "homing.yaml --scenarios " + dir +
                           "/scenarios/home_1.yaml --domain " + dir + "/domain" +
                           " --evaluations 6 --restarts 1 --lambda 5 --out " + dir + "/out";
  const auto first = nidplan::testing::runNidplan(args);
  ASSERT_TRUE(first.code == 0 || first.code == 1) << first.err;
  EXPECT_EQ(nidplan::testing::runNidplan(args + " --resume").code, first.code);
  std::ofstream(dir + "/robots/lwr_sdh.urdf", std::ios::app) << "<!-- edited -->\n";
  const auto robot = nidplan::testing::runNidplan(args + " --resume");
  EXPECT_EQ(robot.code, 2);
  EXPECT_NE(robot.err.find("other settings"), std::string::npos) << robot.err;
  std::filesystem::copy_file(kPrimitives + "robots/lwr_sdh.urdf", dir + "/robots/lwr_sdh.urdf",
                             std::filesystem::copy_options::overwrite_existing);
  EXPECT_EQ(nidplan::testing::runNidplan(args + " --resume").code, first.code);
  std::ofstream(dir + "/domain/rules.dat", std::ios::app) << "# edited\n";
  const auto rules = nidplan::testing::runNidplan(args + " --resume");
  EXPECT_EQ(rules.code, 2);
  EXPECT_NE(rules.err.find("other settings"), std::string::npos) << rules.err;
  std::filesystem::copy_file(kPrimitives + "../domains/robot_table/rules.dat",
                             dir + "/domain/rules.dat",
                             std::filesystem::copy_options::overwrite_existing);
  EXPECT_EQ(nidplan::testing::runNidplan(args + " --resume").code, first.code);
  // a checkpoint of physics version 1, whose key named no physics: its trials ran otherwise
  const std::string checkpoint = dir + "/out/checkpoint-cma.json";
  nlohmann::json cp = nlohmann::json::parse(nidplan::testing::readText(checkpoint));
  const std::string key = cp["settings"]["evaluation"];
  const std::size_t named = key.find("physics ");
  ASSERT_NE(named, std::string::npos) << key;
  cp["settings"]["evaluation"] = key.substr(0, named) + key.substr(key.find(';', named) + 1);
  std::ofstream(checkpoint) << cp.dump();
  const auto physics1 = nidplan::testing::runNidplan(args + " --resume");
  EXPECT_EQ(physics1.code, 2);
  EXPECT_NE(physics1.err.find("other settings: none in the checkpoint, 'physics "),
            std::string::npos)
      << physics1.err;
  std::filesystem::remove_all(dir);
}

/// "TASK.FIELD: value" lines of a precisions file.
std::map<std::string, double> precisions(const std::string& file) {
  std::map<std::string, double> out;
  std::istringstream in(nidplan::testing::readText(file));
  for (std::string line; std::getline(in, line);) {
    const auto colon = line.find(": ");
    if (line.empty() || line[0] == '#' || colon == std::string::npos)
      continue;
    out[line.substr(0, colon)] = std::stod(line.substr(colon + 2));
  }
  return out;
}

TEST(TuneCommand, BothOptimizersTheTableAndTheTunedPrimitiveInPlace) {
  // a copy of homing.yaml, tuned in place; its domain named on the command line
  const std::string dir =
      ::testing::TempDir() + "nidplan-tune-inplace-" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string copy = dir + "/homing.yaml";
  std::filesystem::copy_file(kPrimitives + "homing.yaml", copy,
                             std::filesystem::copy_options::overwrite_existing);
  const auto r = nidplan::testing::runNidplan(
      "tune " + copy + " --domain " + std::string(NIDPLAN_SOURCE_DIR) + "/domains/robot_table" +
      " --scenarios " + kPrimitives + "scenarios/home_1.yaml --optimizer both --evaluations 11" +
      " --restarts 1 --lambda 5 --in-place --out " + dir + "/out");
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  // table 5.2's rows: CMA, MC, expert
  const auto cma = r.out.find("| CMA(1+5) |"), mc = r.out.find("| MC |"),
             expert = r.out.find("| expert |");
  ASSERT_NE(cma, std::string::npos) << r.out;
  ASSERT_NE(mc, std::string::npos) << r.out;
  ASSERT_NE(expert, std::string::npos) << r.out;
  EXPECT_LT(cma, mc);
  EXPECT_LT(mc, expert);
  const std::string summary = nidplan::testing::readText(dir + "/out/summary.md");
  EXPECT_NE(summary.find("| MC |"), std::string::npos);
  // the mean over restarts (here one) of each restart's final best, from the log's last row
  const std::string log = nidplan::testing::readText(dir + "/out/log-cma.csv");
  const std::string last_row = log.substr(log.rfind('\n', log.size() - 2) + 1);
  const double final_gamma = std::stod(last_row.substr(last_row.find(',', last_row.find(',') + 1) +
                                                       1));  // restart,evaluation,GAMMA,s
  char mean[64];
  std::snprintf(mean, sizeof mean, "CMA(1+5) %.3f (s ", final_gamma);
  EXPECT_NE(summary.find("Means over the restarts of each one's best"), std::string::npos)
      << summary;
  EXPECT_NE(summary.find(mean), std::string::npos) << summary;
  // its title names the run: budget and the physics the trials ran in, the version this
  // nidplan has
  const std::string version = nidplan::testing::runNidplan("--version").out;
  const std::size_t at = version.find("physics version ");
  ASSERT_NE(at, std::string::npos) << version;
  const std::string physics = version.substr(at, version.find_first_of("\n", at) - at);
  EXPECT_EQ(summary.substr(0, summary.find('\n')),
            "# homing: 1 scenarios, 11 evaluations x 1 restarts, " + physics);
  const std::string svg = nidplan::testing::readText(dir + "/out/gamma.svg");
  for (const char* series : {"cma", "mc", "expert"})
    EXPECT_NE(svg.find(series), std::string::npos) << series;
  // the file now holds the best precisions, its comments kept; it still plans
  const std::string tuned = nidplan::testing::readText(copy);
  EXPECT_NE(tuned.find("# Homing (thesis 5.3)"), std::string::npos);
  const std::map<std::string, double> best = precisions(dir + "/out/precisions.yaml");
  ASSERT_FALSE(best.empty());
  const std::string again = dir + "/again.yaml";
  {
    std::ofstream f(again);
    for (const auto& [name, value] : best)
      f << std::setprecision(17) << name << ": " << value << "\n";
  }
  const auto m1 = nidplan::testing::runNidplan("motion " + copy + " " + kPrimitives +
                                               "scenarios/home_1.yaml --planner aico --json");
  const auto m2 =
      nidplan::testing::runNidplan("motion " + kPrimitives + "homing.yaml " + kPrimitives +
                                   "scenarios/home_1.yaml --planner aico --json "
                                   "--precisions " +
                                   again);
  ASSERT_TRUE(m1.code == 0 || m1.code == 1) << m1.err;
  // the same plan from the tuned file as from the original with the tuned precisions
  const auto strip = [](std::string j) { return j.substr(0, j.find("\"seconds\"")); };
  EXPECT_EQ(strip(m1.out), strip(m2.out));
  std::filesystem::remove_all(dir);
}

// A summary made with the fast motion layer says so in its title, naming the AICO settings
// that are not the defaults (and the defaults' summaries name none: the test above).
TEST(TuneCommand, SummaryNamesTheMotionLayer) {
  const std::string dir = ::testing::TempDir() + "nidplan-tune-layer-" + std::to_string(::getpid());
  const auto r = nidplan::testing::runNidplan(
      "tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
      "scenarios/home_1.yaml --evaluations 6 --restarts 1 --lambda 5 --aico gauss_newton=1 "
      "--aico proximity_spheres=0.003 --out " +
      dir);
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  const std::string summary = nidplan::testing::readText(dir + "/summary.md");
  const std::string title = summary.substr(0, summary.find('\n'));
  const std::string tail = ", AICO gauss_newton=1 proximity_spheres=0.003";
  ASSERT_GE(title.size(), tail.size()) << title;
  EXPECT_EQ(title.substr(title.size() - tail.size()), tail) << title;
  std::filesystem::remove_all(dir);
}

// A second run into a folder that holds an earlier run's results is refused, the files left
// as they were, unless --force (or --resume) says what to do with them.
TEST(TuneCommand, AnEarlierRunIsNotOverwrittenWithoutForce) {
  const std::string dir = ::testing::TempDir() + "nidplan-tune-again-" + std::to_string(::getpid());
  const std::string call = "tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
                           "scenarios/home_1.yaml --evaluations 6 --restarts 1 --lambda 5 " +
                           "--motion-only --out " + dir;
  const auto first = nidplan::testing::runNidplan(call);
  ASSERT_TRUE(first.code == 0 || first.code == 1) << first.err;
  const std::string summary = nidplan::testing::readText(dir + "/summary.md");
  const auto again = nidplan::testing::runNidplan(call + " --seed 7");
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.err.find(dir + " holds an earlier run ("), std::string::npos) << again.err;
  EXPECT_NE(again.err.find("--resume continues it, --force overwrites it"), std::string::npos);
  EXPECT_EQ(nidplan::testing::readText(dir + "/summary.md"), summary);
  const auto forced = nidplan::testing::runNidplan(call + " --seed 7 --force");
  EXPECT_TRUE(forced.code == 0 || forced.code == 1) << forced.err;
  std::filesystem::remove_all(dir);
}

TEST(TuneCommand, OneAndTwoThreadsWriteTheSameLogFromPhysicsTrials) {
  const std::string out =
      ::testing::TempDir() + "nidplan-tune-threads-" + std::to_string(::getpid());
  const std::string args = "tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
                           "scenarios/home_1.yaml " + kPrimitives +
                           "scenarios/home_4.yaml --evaluations 16 --restarts 1 --lambda 5";
  const auto one = nidplan::testing::runNidplan(args + " --threads 1 --out " + out + "-1");
  const auto two = nidplan::testing::runNidplan(args + " --threads 2 --out " + out + "-2");
  ASSERT_TRUE(one.code == 0 || one.code == 1) << one.err;
  ASSERT_EQ(one.code, two.code) << two.err;
  const std::string log = nidplan::testing::readText(out + "-1/log-cma.csv");
  EXPECT_GT(std::count(log.begin(), log.end(), '\n'), 3);
  EXPECT_EQ(log, nidplan::testing::readText(out + "-2/log-cma.csv"));
  EXPECT_EQ(nidplan::testing::readText(out + "-1/precisions.yaml"),
            nidplan::testing::readText(out + "-2/precisions.yaml"));
  std::filesystem::remove_all(out + "-1");
  std::filesystem::remove_all(out + "-2");
}

TEST(TuneCommand, BadOptionsAndUnwritableOutputsAreRefusedBeforeAnyTrial) {
  const std::string dir =
      ::testing::TempDir() + "nidplan-tune-refuse-" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  const std::string args = "tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
                           "scenarios/home_1.yaml --evaluations 3 --restarts 1 --lambda 3";
  // a negative thread count used to wrap round to SIZE_MAX threads
  auto r = nidplan::testing::runNidplan(args + " --threads -1 --out " + dir + "/t");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--threads: must be a whole number from 0"), std::string::npos) << r.err;
  // a population no CMA-ES is run with: refused, not held in memory
  r = nidplan::testing::runNidplan("tune " + kPrimitives + "homing.yaml --scenarios " +
                                   kPrimitives + "scenarios/home_1.yaml --lambda 100000000 --out " +
                                   dir + "/t");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--lambda must be from 1 to 10000, got 100000000"), std::string::npos)
      << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/t"));
  // a precision map the tuned file's writer cannot edit: refused now, not after the trials
  {
    std::string homing = nidplan::testing::readText(kPrimitives + "homing.yaml");
    const std::string flow = "    precision: {mid: 1e-1, end: 1e1}\n";
    ASSERT_NE(homing.find(flow), std::string::npos);
    homing.replace(homing.find(flow), flow.size(),
                   "    precision:\n      mid: 1e-1\n      end: 1e1\n");
    // the primitive names its domain relative to itself
    homing.replace(homing.find("../domains"), 2, kPrimitives + "..");
    std::ofstream(dir + "/block.yaml") << homing;
    r = nidplan::testing::runNidplan("tune " + dir + "/block.yaml --scenarios " + kPrimitives +
                                     "scenarios/home_1.yaml --evaluations 3 --restarts 1 "
                                     "--lambda 3 --out " +
                                     dir + "/b");
    EXPECT_EQ(r.code, 2);
    EXPECT_NE(r.err.find("block.yaml:11: cannot find the entry 'end: value' of home.end"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(r.err.find("physics trials"), std::string::npos) << r.err;  // refused before them
    EXPECT_FALSE(std::filesystem::exists(dir + "/b"));
  }
  // --out under a plain file
  std::ofstream(dir + "/plain") << "x";
  r = nidplan::testing::runNidplan(args + " --out " + dir + "/plain/t");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("is not a folder"), std::string::npos) << r.err;
  // --resume without a checkpoint leaves no empty folder behind
  r = nidplan::testing::runNidplan(args + " --resume --out " + dir + "/none");
  EXPECT_EQ(r.code, 2);
  EXPECT_FALSE(std::filesystem::exists(dir + "/none"));
  // a folder where the summary goes: refused before the trials, nothing written
  std::filesystem::create_directories(dir + "/busy/summary.md");
  r = nidplan::testing::runNidplan(args + " --out " + dir + "/busy");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("summary.md: it is a folder"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("physics trials"), std::string::npos) << r.err;  // refused before them
  EXPECT_FALSE(std::filesystem::exists(dir + "/busy/precisions.yaml"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/busy/checkpoint-cma.json"));
  std::filesystem::remove_all(dir);
}

TEST(TuneCommand, DamagedCheckpointIsAnInputError) {
  const std::string dir =
      ::testing::TempDir() + "nidplan-tune-damaged-" + std::to_string(::getpid());
  const std::string args = "tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
                           "scenarios/home_1.yaml --evaluations 3 --restarts 1 --lambda 3 --out " +
                           dir;
  const auto first = nidplan::testing::runNidplan(args);
  ASSERT_TRUE(first.code == 0 || first.code == 1) << first.err;
  const std::string checkpoint = dir + "/checkpoint-cma.json";
  const std::string good = nidplan::testing::readText(checkpoint);
  std::ofstream(checkpoint) << "[1]";
  auto r = nidplan::testing::runNidplan(args + " --resume");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("not a checkpoint of nidplan tune"), std::string::npos) << r.err;
  // the right settings, a damaged log
  std::string bad = good;
  const std::size_t log = bad.find("\"log\":[[");
  ASSERT_NE(log, std::string::npos) << good;
  bad.insert(log + 8, "\"x\",");
  std::ofstream(checkpoint) << bad;
  r = nidplan::testing::runNidplan(args + " --resume");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("damaged checkpoint"), std::string::npos) << r.err;
  std::filesystem::remove_all(dir);
}

// A run killed before its first checkpoint (here during the expert's trials) leaves no folder, so
// nothing that --resume would find empty and refuse;
// --resume says there is no checkpoint, and the run started again ends as an uninterrupted one.
TEST(TuneCommand, KilledBeforeItsFirstCheckpointItLeavesNoFolderAndRunsAgainAlike) {
  const std::string dir =
      ::testing::TempDir() + "nidplan-tune-killed-" + std::to_string(::getpid());
  std::string args = "tune " + kPrimitives + "homing.yaml --scenarios";
  for (int k = 1; k <= 6; ++k)  // six scenarios: the expert's trials take a while
    args += " " + kPrimitives + "scenarios/home_" + std::to_string(k) + ".yaml";
  args += " --evaluations 11 --restarts 1 --lambda 5 --threads 1 --out ";
  const auto whole = nidplan::testing::runNidplan(args + dir + "/whole");
  ASSERT_TRUE(whole.code == 0 || whole.code == 1) << whole.err;
  const std::string out = dir + "/killed";
  {
    nidplan::testing::BackgroundNidplan run(args + out);
    ASSERT_TRUE(run.waitForText("nidplan tune homing: ")) << run.err();
    // into its first trials (the first checkpoint comes some 40 trials, about 0.5 s, later):
    // killed at once, it would not yet have come to where it made its folder before
    ::usleep(50 * 1000);
    ASSERT_TRUE(run.kill()) << run.err();
  }
  // Killed before its first checkpoint, as it all but always is here, it left no folder; in
  // the unlikely case that the kill came later, the folder holds the checkpoint to resume.
  const bool checkpointed = std::filesystem::exists(out + "/checkpoint-cma.json");
  EXPECT_TRUE(checkpointed || !std::filesystem::exists(out));
  if (!checkpointed) {
    const auto resume = nidplan::testing::runNidplan(args + out + " --resume");
    EXPECT_EQ(resume.code, 2) << resume.err;
    EXPECT_NE(resume.err.find(out + "/checkpoint-cma.json: no checkpoint to resume (a run "
                                    "stopped before its first checkpoint leaves none: start it "
                                    "again without --resume)"),
              std::string::npos)
        << resume.err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  const auto again = nidplan::testing::runNidplan(args + out + (checkpointed ? " --resume" : ""));
  EXPECT_EQ(again.code, whole.code) << again.err;
  EXPECT_EQ(folderFiles(out), folderFiles(dir + "/whole"));
  std::filesystem::remove_all(dir);
}

// A run killed after a checkpoint resumes to the uninterrupted run's files, making only the
// evaluations the checkpoint had not (a resume that started over would write the same files);
// the same checkpoint damaged is refused, named, before any trial.
TEST(TuneCommand, AResumeMakesOnlyTheEvaluationsLeftAndRefusesADamagedCheckpoint) {
  const std::string dir = ::testing::TempDir() + "nidplan-tune-part-" + std::to_string(::getpid());
  const std::string args = "tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
                           "scenarios/home_1.yaml --evaluations 61 --restarts 1 --lambda 5 " +
                           "--threads 1 --out ";
  const auto whole = nidplan::testing::runNidplan(args + dir + "/whole");
  ASSERT_TRUE(whole.code == 0 || whole.code == 1) << whole.err;
  const std::string out = dir + "/part", checkpoint = out + "/checkpoint-cma.json";
  {
    nidplan::testing::BackgroundNidplan run(args + out);
    ASSERT_TRUE(run.waitForFile(checkpoint)) << run.err();
    run.kill();
  }
  const std::string good = nidplan::testing::readText(checkpoint);
  const nlohmann::json cp = nlohmann::json::parse(good);
  ASSERT_TRUE(cp.contains("search")) << "the run ended before it was killed";
  const std::size_t done = cp["evaluations"].get<std::size_t>();
  ASSERT_LT(done, 61u);

  // the search state's header is "elitist-cma-es 1\nN LAMBDA GENERATION\n..."
  auto header = [&](const std::string& n) {
    nlohmann::json bad = cp;
    std::string state = bad["search"];
    const std::size_t line = state.find('\n') + 1;
    state.replace(line, state.find(' ', line) - line, n);
    bad["search"] = state;
    return bad;
  };
  nlohmann::json negative = cp, empty = cp, beyond = cp;
  negative["current"]["gamma"] = -1.0;
  empty["log"] = nlohmann::json::array();
  beyond["evaluations"] = done + 5;
  const std::vector<std::pair<nlohmann::json, std::string>> damaged = {
      {header("400000"), "the CMA-ES state is not of 4 precisions and lambda 5 (it says 400000"},
      {negative, "current.gamma -1 is not a gamma"},
      {empty, "the log has 0 rows"},
      {beyond, "the log has " + std::to_string(cp["log"].size()) + " rows, where 0 finished " +
                   "restarts and " + std::to_string(done + 5) + " evaluations write"},
  };
  for (const auto& [bad, says] : damaged) {
    SCOPED_TRACE(says);
    std::ofstream(checkpoint) << bad.dump();
    const auto r = nidplan::testing::runNidplan(args + out + " --resume");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(checkpoint + ": damaged checkpoint: " + says), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("cma restart"), std::string::npos) << r.err;  // before any trial
  }
  std::ofstream(checkpoint) << good;
  const auto resumed = nidplan::testing::runNidplan(args + out + " --resume");
  EXPECT_EQ(resumed.code, whole.code) << resumed.err;
  EXPECT_NE(resumed.err.find("cma: " + std::to_string(61 - done) + " of the run's 61 evaluations"),
            std::string::npos)
      << resumed.err;
  EXPECT_EQ(folderFiles(out), folderFiles(dir + "/whole"));
  std::filesystem::remove_all(dir);
}

TEST(TuneCommand, BadInputIsAnInputError) {
  auto r = nidplan::testing::runNidplan("tune " + kPrimitives + "nothing.yaml --scenarios " +
                                        kPrimitives + "scenarios/home_1.yaml");
  EXPECT_EQ(r.code, 2);
  r = nidplan::testing::runNidplan("tune " + kPrimitives + "homing.yaml --scenarios " +
                                   kPrimitives +
                                   "scenarios/home_1.yaml --optimizer annealing --out " +
                                   ::testing::TempDir() + "nidplan-tune-bad");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--optimizer is cma, mc or both"), std::string::npos) << r.err;
  r = nidplan::testing::runNidplan("tune " + kPrimitives + "homing.yaml --scenarios " +
                                   kPrimitives + "scenarios/home_1.yaml --planner ompl");
  EXPECT_EQ(r.code, 2);  // OMPL alone would not use the precisions it tunes
  EXPECT_NE(r.err.find("--planner"), std::string::npos) << r.err;
}

// summary.md says which scenario each precisions succeeded in and why the others failed, and
// stderr how the run's trials ended.
TEST(TuneCommand, TheSummaryGivesEachScenarioAndTheRunCountsHowTrialsEnded) {
  const std::string out =
      ::testing::TempDir() + "nidplan-tune-by-scenario-" + std::to_string(::getpid());
  std::filesystem::remove_all(out);
  const auto r = nidplan::testing::runNidplan(
      "tune " + kPrimitives + "grasp_cylinder.yaml --scenarios " + kPrimitives +
      "scenarios/grasp_1.yaml " + kPrimitives +
      "scenarios/grasp_2.yaml --motion-only --evaluations 5 --restarts 1 --lambda 4 --out " + out);
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  const std::string summary = nidplan::testing::readText(out + "/summary.md");
  const std::size_t table = summary.find("## By scenario");
  ASSERT_NE(table, std::string::npos) << summary;
  for (const char* row : {"| grasp_1.yaml | tuned |", "| grasp_1.yaml | expert |",
                          "| grasp_2.yaml | tuned |", "| grasp_2.yaml | expert |"})
    EXPECT_NE(summary.find(row, table), std::string::npos) << row << "\n" << summary;
  // the expert's grasp_2 collides: its row names the broken limit, value and threshold
  const std::size_t expert2 = summary.find("| grasp_2.yaml | expert | 0 |", table);
  ASSERT_NE(expert2, std::string::npos) << summary;
  const std::string row = summary.substr(expert2, summary.find('\n', expert2) - expert2);
  EXPECT_NE(row.find("trajectory measures fail eq. 4.20: c = "), std::string::npos) << row;
  EXPECT_NE(row.find(">= max_collision 1 |"), std::string::npos) << row;
  // every scenario run of the call, counted by how it ended
  const std::size_t ended = r.err.find("cma: how this call's runs ended: ");
  ASSERT_NE(ended, std::string::npos) << r.err;
  const std::string counts = r.err.substr(ended, r.err.find('\n', ended) - ended);
  EXPECT_NE(counts.find("eq. 4.20 (max_collision"), std::string::npos) << counts;
  // "4 eq. 4.20 (max_collision), 2 success, 1 eq. 4.20 (max_distance, max_collision)"
  std::size_t total = 0;
  const std::regex item("(?:: |, )([0-9]+) ");
  for (auto m = std::sregex_iterator(counts.begin(), counts.end(), item);
       m != std::sregex_iterator(); ++m)
    total += std::stoul((*m)[1].str());
  const std::size_t runs_at = r.err.find(" scenario runs in this call");
  ASSERT_NE(runs_at, std::string::npos) << r.err;
  const std::size_t number = r.err.rfind(' ', r.err.rfind("and", runs_at) + 4);
  EXPECT_EQ(std::to_string(total), r.err.substr(number + 1, runs_at - number - 1)) << r.err;
  std::filesystem::remove_all(out);
}

// Robust tuning: candidates measured on perturbed copies of the scenarios, the same log on any
// number of threads, and a checkpoint of another noise level not resumed.
TEST(TuneCommand, NoiseAndSamplesTuneOnPerturbedScenesAlikeOnAnyThreadCount) {
  const std::string base =
      ::testing::TempDir() + "nidplan-tune-noise-" + std::to_string(::getpid());
  const std::string args = "tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
                           "scenarios/home_1.yaml " + kPrimitives +
                           "scenarios/home_2.yaml --evaluations 11 --restarts 1 --lambda 5 "
                           "--noise 0.02 --samples 2";
  std::filesystem::remove_all(base);
  const auto one = nidplan::testing::runNidplan(args + " --threads 1 --out " + base + "/1");
  ASSERT_TRUE(one.code == 0 || one.code == 1) << one.err;
  const auto two = nidplan::testing::runNidplan(args + " --threads 2 --out " + base + "/2");
  ASSERT_EQ(two.code, one.code) << two.err;
  EXPECT_EQ(nidplan::testing::readText(base + "/1/log-cma.csv"),
            nidplan::testing::readText(base + "/2/log-cma.csv"));
  const std::string summary = nidplan::testing::readText(base + "/1/summary.md");
  EXPECT_NE(summary.find("noise 0.02 m x 2 samples"), std::string::npos) << summary;
  // 2 scenarios x 2 samples per candidate, and the parent measured again each generation
  EXPECT_NE(one.err.find("11 of the run's 11 evaluations"), std::string::npos) << one.err;
  // the exact-scene run is another run
  const auto exact = nidplan::testing::runNidplan(
      "tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives + "scenarios/home_1.yaml " +
      kPrimitives + "scenarios/home_2.yaml --evaluations 11 --restarts 1 --lambda 5 --out " + base +
      "/3");
  ASSERT_TRUE(exact.code == 0 || exact.code == 1) << exact.err;
  EXPECT_NE(nidplan::testing::readText(base + "/3/log-cma.csv"),
            nidplan::testing::readText(base + "/1/log-cma.csv"));
  const auto other = nidplan::testing::runNidplan(
      "tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives + "scenarios/home_1.yaml " +
      kPrimitives + "scenarios/home_2.yaml --evaluations 11 --restarts 1 --lambda 5 " +
      "--noise 0.03 --samples 2 --resume --out " + base + "/1");
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.err.find("'noise 0.02' in the checkpoint, 'noise 0.03' now"), std::string::npos)
      << other.err;
  const auto zero = nidplan::testing::runNidplan(
      "tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
      "scenarios/home_1.yaml --noise 0.02 --samples 0 --out " + base + "/4");
  EXPECT_EQ(zero.code, 2) << zero.err;
  EXPECT_NE(zero.err.find("--samples"), std::string::npos) << zero.err;
  EXPECT_FALSE(std::filesystem::exists(base + "/4"));
  std::filesystem::remove_all(base);
}

// --objective success-first: named in the summary and the report, its value beside gamma in
// their tables and in the progress lines; a checkpoint of it not resumed under gamma; an unknown
// one refused.
TEST(TuneCommand, TheObjectiveIsChosenNamedAndKeptWithTheCheckpoint) {
  const std::string out =
      ::testing::TempDir() + "nidplan-tune-objective-" + std::to_string(::getpid());
  std::filesystem::remove_all(out);
  const std::string args = "tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
                           "scenarios/home_1.yaml --evaluations 11 --restarts 1 --lambda 5";
  const auto r = nidplan::testing::runNidplan(args + " --objective success-first --out " + out);
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  const std::string summary = nidplan::testing::readText(out + "/summary.md");
  EXPECT_NE(summary.find(", objective success-first\n"), std::string::npos) << summary;
  EXPECT_NE(summary.find("| | gamma | success-first | s |"), std::string::npos) << summary;
  EXPECT_NE(r.err.find("evaluations 11/11  best success-first "), std::string::npos) << r.err;
  // the report names it and gives each contestant's value, the summary's
  const nlohmann::json report = reportData(out + "/report.html");
  ASSERT_FALSE(report.is_null());
  EXPECT_EQ(report.at("objective"), "success-first");
  EXPECT_NE(report.at("title").get<std::string>().find(", objective success-first"),
            std::string::npos);
  for (const nlohmann::json& c : report.at("contestants")) {
    char value[32];
    std::snprintf(value, sizeof value, " %.6f |", c.at("objective").get<double>());
    EXPECT_NE(summary.find(value), std::string::npos) << c.at("name") << value << summary;
  }
  const auto under_gamma = nidplan::testing::runNidplan(args + " --resume --out " + out);
  EXPECT_EQ(under_gamma.code, 2) << under_gamma.err;
  EXPECT_NE(under_gamma.err.find("objective \"success-first\" in the checkpoint, none now"),
            std::string::npos)
      << under_gamma.err;
  const auto unknown =
      nidplan::testing::runNidplan(args + " --objective success --out " + out + "-unknown");
  EXPECT_EQ(unknown.code, 2) << unknown.err;
  EXPECT_NE(unknown.err.find("--objective"), std::string::npos) << unknown.err;
  EXPECT_FALSE(std::filesystem::exists(out + "-unknown"));
  std::filesystem::remove_all(out);
}

// report.html goes with the run's files unless --no-report; a folder in its way is refused
// before any trial, with nothing written; without physics it shows the plans.
TEST(TuneCommand, TheReportIsWrittenWithTheFilesUnlessNoReport) {
  const std::string dir =
      ::testing::TempDir() + "nidplan-tune-report-" + std::to_string(::getpid());
  std::filesystem::remove_all(dir);
  const std::string call = "tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
                           "scenarios/home_1.yaml " + kPrimitives +
                           "scenarios/home_2.yaml --evaluations 6 --restarts 1 --lambda 5 "
                           "--motion-only --out ";
  const auto with = nidplan::testing::runNidplan(call + dir + "/with");
  ASSERT_TRUE(with.code == 0 || with.code == 1) << with.err;
  EXPECT_NE(with.out.find(",report.html}"), std::string::npos) << with.out;
  const nlohmann::json data = reportData(dir + "/with/report.html");
  ASSERT_FALSE(data.is_null());
  EXPECT_FALSE(data.at("physics").get<bool>());
  EXPECT_EQ(data.at("objective"), "gamma");
  EXPECT_EQ(data.at("title").get<std::string>().find("objective"), std::string::npos);
  ASSERT_EQ(data.at("scenarios").size(), 2u);
  EXPECT_EQ(data.at("scenarios")[1].at("name"), "home_2.yaml");
  for (const char* who : {"best", "expert"}) {
    const nlohmann::json& trial = data.at("scenarios")[0].at(who);
    EXPECT_FALSE(trial.at("physics").get<bool>()) << who;  // the plan's rows, not executed
    EXPECT_FALSE(trial.contains("execution")) << who;
    EXPECT_GT(trial.at("frames").size(), 10u) << who;
  }
  EXPECT_EQ(data.at("plots")[0].at("svg").get<std::string>(),
            nidplan::testing::readText(dir + "/with/gamma.svg"));
  for (const auto& e : std::filesystem::directory_iterator(dir + "/with"))  // no temporary left
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();

  const auto without = nidplan::testing::runNidplan(call + dir + "/without --no-report");
  ASSERT_EQ(without.code, with.code) << without.err;
  EXPECT_TRUE(std::filesystem::exists(dir + "/without/summary.md"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/without/report.html"));
  EXPECT_EQ(without.out.find("report.html"), std::string::npos) << without.out;

  std::filesystem::create_directories(dir + "/busy/report.html");
  const auto busy = nidplan::testing::runNidplan(call + dir + "/busy");
  EXPECT_EQ(busy.code, 2);
  EXPECT_NE(busy.err.find("report.html: it is a folder"), std::string::npos) << busy.err;
  EXPECT_FALSE(std::filesystem::exists(dir + "/busy/summary.md"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/busy/checkpoint-cma.json"));
  std::filesystem::remove_all(dir);
}

// tune runs on AICO with the OMPL fallback by default, as motion and run; a checkpoint made with
// AICO alone (chapter V's) is not resumed on it, and the refusal says how to resume it.
TEST(TuneCommand, ACheckpointOfAicoAloneIsResumedWithMotionPlannerAico) {
  const std::string out = ::testing::TempDir() + "nidplan-tune-aico-" + std::to_string(::getpid());
  std::filesystem::remove_all(out);
  const std::string args = "tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
                           "scenarios/home_1.yaml --evaluations 6 --restarts 1 --lambda 5 --out " +
                           out;
  const auto aico = nidplan::testing::runNidplan(args + " --motion-planner aico");
  ASSERT_TRUE(aico.code == 0 || aico.code == 1) << aico.err;
  const auto refused = nidplan::testing::runNidplan(args + " --resume");
  EXPECT_EQ(refused.code, 2) << refused.err;
  EXPECT_NE(refused.err.find("'planner aico+ompl' now"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("resume it with --motion-planner aico"), std::string::npos)
      << refused.err;
  const auto resumed = nidplan::testing::runNidplan(args + " --resume --motion-planner aico");
  EXPECT_EQ(resumed.code, aico.code) << resumed.err;
  std::filesystem::remove_all(out);
}

// A noise handling's setting is checked against its declaration before any trial.
TEST(TuneCommand, ANoiseSettingIsCheckedBeforeAnyTrial) {
  const std::string out =
      ::testing::TempDir() + "nidplan-tune-noise-setting-" + std::to_string(::getpid());
  const auto typo = nidplan::testing::runNidplan(
      "tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
      "scenarios/home_1.yaml --noise 0.02 --noise-setting max_measurment=4 --out " + out);
  EXPECT_EQ(typo.code, 2) << typo.err;
  EXPECT_NE(typo.err.find("did you mean 'max_measurements'?"), std::string::npos) << typo.err;
  const auto range = nidplan::testing::runNidplan(
      "tune " + kPrimitives + "homing.yaml --scenarios " + kPrimitives +
      "scenarios/home_1.yaml --noise 0.02 --noise-setting max_measurements=0 --out " + out);
  EXPECT_EQ(range.code, 2) << range.err;
  EXPECT_NE(range.err.find("[1, 1000]"), std::string::npos) << range.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}
