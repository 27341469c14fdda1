// The tuning run on a synthetic primitive: the same log for any thread count, an interrupted and
// resumed run ending exactly like an uninterrupted one, and CMA-ES ahead of Monte Carlo.

#include "nidplan/tuning/tuning_run.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <tuple>

#include "nidplan/tuning/elitist_cma_es.h"
#include "nidplan/tuning/monte_carlo_search.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "synthetic_primitive.h"

using namespace nidplan;
using namespace nidplan::tuning;

namespace {

Measures synthetic(const Eigen::VectorXd& y, std::size_t k, std::uint64_t seed) {
  return nidplan::tuning::testing::syntheticRun(y, k, seed, 0.001);
}

SearchBox box() {
  return nidplan::tuning::testing::syntheticBox();
}

TuningSettings settings() {
  TuningSettings s;
  s.lambda = 10;
  s.evaluations = 301;
  s.restarts = 2;
  s.scenarios = 3;
  s.seed = 77;
  s.thresholds.d = 0.05;
  return s;
}

std::string tempFile(const std::string& name) {
  return ::testing::TempDir() + "nidplan-" + name + "-" + std::to_string(::getpid()) + ".json";
}

// The checkpoint a run with `s` leaves after three generations, parsed; `s` is left to resume.
nlohmann::json midRunCheckpoint(TuningSettings& s) {
  s.stop_after_generations = 3;
  tune(synthetic, box(), s);
  s.stop_after_generations = 0;
  std::stringstream saved;
  saved << std::ifstream(s.checkpoint).rdbuf();
  return nlohmann::json::parse(saved.str());
}

// A copy of checkpoint `cp` whose search state has field `field` of line `line` replaced (the
// state's lines: tag, "n lambda generation" (CMA) or "n batch has_best best_f" (MC), ...).
nlohmann::json withSearchField(const nlohmann::json& cp, std::size_t line, std::size_t field,
                               const std::string& value) {
  std::vector<std::string> lines;
  std::istringstream in(cp.at("search").get<std::string>());
  for (std::string l; std::getline(in, l);)
    lines.push_back(l);
  std::istringstream fields(lines.at(line));
  std::vector<std::string> f;
  for (std::string w; fields >> w;)
    f.push_back(w);
  f.at(field) = value;
  std::string joined;
  for (const std::string& w : f)
    joined += (joined.empty() ? "" : " ") + w;
  lines[line] = joined;
  std::string text;
  for (const std::string& l : lines)
    text += l + "\n";
  nlohmann::json out = cp;
  out["search"] = text;
  return out;
}

// What `what` returns when run in a child process whose address space may grow by at most
// `headroom` bytes: an allocation beyond that fails there (std::bad_alloc) and says so.
std::string underAddressSpaceLimit(std::size_t headroom, const std::function<std::string()>& what) {
  int fds[2];
  if (::pipe(fds) != 0)
    return "no pipe";
  const pid_t child = ::fork();
  if (child == 0) {
    ::close(fds[0]);
    std::string said;
    long pages = 0;
    std::ifstream("/proc/self/statm") >> pages;  // the address space in use, in pages
    const rlim_t limit =
        static_cast<rlim_t>(pages) * static_cast<rlim_t>(::sysconf(_SC_PAGESIZE)) + headroom;
    const rlimit rl{limit, limit};
    if (pages <= 0 || ::setrlimit(RLIMIT_AS, &rl) != 0)
      said = "no limit set";
    else
      try {
        said = what();
      } catch (const std::exception& e) {
        said = std::string("exception: ") + e.what();
      }
    if (::write(fds[1], said.data(), said.size()) < 0)
      ::_exit(1);
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string said;
  char buf[512];
  for (ssize_t got; (got = ::read(fds[0], buf, sizeof buf)) > 0;)
    said.append(buf, static_cast<std::size_t>(got));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) && WEXITSTATUS(status) == 0 ? said : "the child died: " + said;
}

}  // namespace

TEST(TuningRun, OneAndTwoThreadsGiveIdenticalLogs) {
  TuningSettings a = settings(), b = settings();
  a.threads = 1;
  b.threads = 2;
  const TuningResult ra = tune(synthetic, box(), a), rb = tune(synthetic, box(), b);
  EXPECT_TRUE(ra.finished);
  EXPECT_EQ(logCsv(ra), logCsv(rb));
  EXPECT_EQ(ra.best().y, rb.best().y);
  EXPECT_EQ(ra.log.size(),
            2u * (1 + 30));  // per restart: the first parent, then 30 generations of 10
  EXPECT_EQ(ra.log.back().evaluation, 301u);
}

// Both searches: Chapter V's runs resume Monte Carlo mid-restart as often as CMA-ES.
TEST(TuningRun, InterruptedAndResumedEndsLikeUninterrupted) {
  for (const OptimizerKind kind : {OptimizerKind::Cma, OptimizerKind::MonteCarlo}) {
    const std::string name = kind == OptimizerKind::Cma ? "cma" : "mc";
    SCOPED_TRACE(name);
    TuningSettings whole = settings();
    whole.optimizer = kind;
    whole.checkpoint = tempFile("whole-" + name);
    const TuningResult uninterrupted = tune(synthetic, box(), whole);

    TuningSettings part = settings();
    part.optimizer = kind;
    part.checkpoint = tempFile("part-" + name);
    part.stop_after_generations = 7;
    const TuningResult first = tune(synthetic, box(), part);
    EXPECT_FALSE(first.finished);
    part.stop_after_generations = 35;  // into the second restart
    const TuningResult second = tune(synthetic, box(), part, true);
    EXPECT_FALSE(second.finished);
    part.stop_after_generations = 0;
    const TuningResult resumed = tune(synthetic, box(), part, true);
    EXPECT_TRUE(resumed.finished);
    EXPECT_EQ(logCsv(resumed), logCsv(uninterrupted));
    EXPECT_EQ(resumed.best().y, uninterrupted.best().y);
    EXPECT_EQ(resumed.best().gamma, uninterrupted.best().gamma);
    // a checkpoint of a run with other settings is refused
    TuningSettings other = settings();
    other.optimizer = kind;
    other.checkpoint = part.checkpoint;
    other.lambda = 12;
    EXPECT_THROW(tune(synthetic, box(), other, true), util::InputError);
    std::remove(whole.checkpoint.c_str());
    std::remove(part.checkpoint.c_str());
  }
}

// A checkpoint whose settings match but whose search state could not have been saved by this
// run (another lambda, a dimension of its own, sigma 0) is refused as damaged before any trial:
// restored as it was, lambda 999999999 would allocate its candidates until memory ran out.
TEST(TuningRun, RefusesADamagedSearchStateBeforeAnyTrial) {
  TuningSettings part = settings();
  part.checkpoint = tempFile("damaged");
  const nlohmann::json good = midRunCheckpoint(part);
  // the state's lines: tag, "n lambda generation", "f sigma p_s", x, p_c, C rows, engine
  auto damaged = [&](std::size_t line, std::size_t field, const std::string& value) {
    std::ofstream(part.checkpoint) << withSearchField(good, line, field, value).dump();
  };
  std::atomic<int> trials{0};
  auto counting = [&](const Eigen::VectorXd& y, std::size_t k, std::uint64_t seed) {
    ++trials;
    return synthetic(y, k, seed);
  };
  auto refused = [&](const std::string& says) {
    // what `nidplan tune --resume` asks before the expert's trials, and tune() itself
    for (int call = 0; call < 2; ++call)
      try {
        if (call == 0)
          checkResumable(part, box());
        else
          tune(counting, box(), part, true);
        ADD_FAILURE() << "a damaged search state was resumed";
      } catch (const util::InputError& e) {
        EXPECT_EQ(e.where().file, part.checkpoint);
        EXPECT_NE(e.message().find("damaged checkpoint"), std::string::npos) << e.message();
        EXPECT_NE(e.message().find(says), std::string::npos) << e.message();
      }
    EXPECT_EQ(trials.load(), 0);
  };
  const std::vector<std::tuple<std::size_t, std::size_t, std::string, std::string>> cases = {
      {1, 1, "999999999", "lambda 10"},  // lambda
      {1, 1, "3", "lambda 10"},         {2, 1, "0", "sigma"},
      {2, 1, "-1e-3", "sigma"},         {2, 2, "1.5", "success rate"},
  };
  for (const auto& [line, field, value, says] : cases) {
    SCOPED_TRACE(value);
    damaged(line, field, value);
    refused(says);
  }
  {  // a whole, valid state of another dimension (4 precisions, not 3)
    SCOPED_TRACE("dimension");
    nlohmann::json cp = good;
    cp["search"] = ElitistCmaEs(Eigen::VectorXd::Zero(4), 1.0, 0.5, 10, 1).save();
    std::ofstream(part.checkpoint) << cp.dump();
    refused("not of 3 precisions");
  }
  std::ofstream(part.checkpoint) << good.dump();  // the intact one still resumes
  EXPECT_TRUE(tune(counting, box(), part, true).finished);
  EXPECT_GT(trials.load(), 0);
  std::remove(part.checkpoint.c_str());

  // Monte Carlo: a state of another box or batch
  TuningSettings mc = settings();
  mc.optimizer = OptimizerKind::MonteCarlo;
  mc.checkpoint = tempFile("damaged-mc");
  const nlohmann::json mc_good = midRunCheckpoint(mc);
  const SearchBox b = box();
  for (const MonteCarloSearch& other :
       {MonteCarloSearch(b.lower, Eigen::VectorXd::Constant(3, 8.0), 10, 1),
        MonteCarloSearch(b.lower, b.upper, 12, 1)}) {
    nlohmann::json cp = mc_good;
    cp["search"] = other.save();
    std::ofstream(mc.checkpoint) << cp.dump();
    try {
      checkResumable(mc, b);
      ADD_FAILURE() << "a Monte Carlo state of another run was resumed";
    } catch (const util::InputError& e) {
      EXPECT_NE(e.message().find("not of this run's box and batch"), std::string::npos)
          << e.message();
    }
  }
  std::ofstream(mc.checkpoint) << mc_good.dump();
  EXPECT_NO_THROW(checkResumable(mc, b));
  std::remove(mc.checkpoint.c_str());
}

// fuzz/tune_checkpoint's input: a log row whose restart is past 2^64, which the JSON parser
// keeps as a double. Cast to an integer that was undefined behaviour (UBSan stopped the
// fuzzer); it is refused as a damaged checkpoint at the file. The run it describes is taken
// from its own settings, so that the settings match and the reader reaches the log.
TEST(TuningRun, RefusesAnIntegerPastItsTypeInACheckpoint) {
  TuningSettings t;
  t.checkpoint = std::string(NIDPLAN_TEST_DATA) + "/checkpoints/tune_log_restart_past_2_64.json";
  const nlohmann::json s = nlohmann::json::parse(util::readFile(t.checkpoint))["settings"];
  t.optimizer = OptimizerKind::MonteCarlo;
  t.lambda = s["lambda"].get<int>();
  t.evaluations = s["evaluations"].get<std::size_t>();
  t.restarts = s["restarts"].get<std::size_t>();
  t.seed = s["seed"].get<std::uint64_t>();
  t.scenarios = s["scenarios"].get<std::size_t>();
  t.sigma0 = s["sigma0"].get<double>();
  t.evaluation_key = s["evaluation"].get<std::string>();
  const auto vector = [](const nlohmann::json& v) {
    const std::vector<double> x = v.get<std::vector<double>>();
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(x.data(), x.size()));
  };
  const SearchBox b{vector(s["lower"]), vector(s["upper"])};
  try {
    checkResumable(t, b);
    ADD_FAILURE() << "a restart of 1.8e20 was read";
  } catch (const util::InputError& e) {
    EXPECT_EQ(e.where().file, t.checkpoint);
    EXPECT_NE(
        e.message().find("an integer from 0 to 18446744073709551615, but is 1.844674407370955e+20"),
        std::string::npos)
        << e.message();
  }
}

// A size in the search state is compared with the run's before anything of that size is
// allocated: under an address-space limit of 256 MB more than in use, a state claiming 20,000 or
// 400,000 precisions (a 3.2 GB or 1.3 TB covariance) or 10^11 Monte Carlo rows is refused for
// its size, where allocating first would fail with std::bad_alloc (or abort a sanitizer).
TEST(TuningRun, AnOversizedSearchStateIsRefusedBeforeAnyAllocationOfItsSize) {
  for (const OptimizerKind kind : {OptimizerKind::Cma, OptimizerKind::MonteCarlo}) {
    const bool cma = kind == OptimizerKind::Cma;
    TuningSettings s = settings();
    s.optimizer = kind;
    s.checkpoint = tempFile(cma ? "oversized-cma" : "oversized-mc");
    const nlohmann::json good = midRunCheckpoint(s);
    const std::vector<std::string> sizes =
        cma ? std::vector<std::string>{"20000", "400000"}
            : std::vector<std::string>{"20000000", "100000000000"};
    for (const std::string& n : sizes) {
      SCOPED_TRACE(n);
      std::ofstream(s.checkpoint) << withSearchField(good, 1, 0, n).dump();
      const std::string said = underAddressSpaceLimit(256u << 20, [&]() -> std::string {
        try {
          checkResumable(s, box());
          return "resumed";
        } catch (const util::InputError& e) {
          return e.message();
        }
      });
      EXPECT_NE(said.find("damaged checkpoint"), std::string::npos) << said;
      EXPECT_NE(said.find(cma ? "not of 3 precisions" : "not of this run's box"), std::string::npos)
          << said;
      EXPECT_NE(said.find("it says " + n), std::string::npos) << said;
      EXPECT_EQ(said.find("bad_alloc"), std::string::npos) << said;
    }
    // the limit itself is no obstacle to a resume: the intact state restores under it
    std::ofstream(s.checkpoint) << good.dump();
    EXPECT_EQ(underAddressSpaceLimit(256u << 20,
                                     [&]() -> std::string {
                                       checkResumable(s, box());
                                       return "resumable";
                                     }),
              "resumable");
    std::remove(s.checkpoint.c_str());
  }
}

// A checkpoint is written whole by one run, so parts that disagree are damage, refused before
// any trial and named, where resuming them would change the result in silence (a best gamma of
// -1 in the summary, a log cut short, a restart ending early).
TEST(TuningRun, RefusesACheckpointWhosePartsDisagree) {
  for (const OptimizerKind kind : {OptimizerKind::Cma, OptimizerKind::MonteCarlo}) {
    const bool cma = kind == OptimizerKind::Cma;
    SCOPED_TRACE(cma ? "cma" : "mc");
    TuningSettings s = settings();
    s.optimizer = kind;
    s.checkpoint = tempFile(cma ? "disagree-cma" : "disagree-mc");
    // three generations into the second restart
    s.stop_after_generations = 33;
    tune(synthetic, box(), s);
    s.stop_after_generations = 0;
    const nlohmann::json good = nlohmann::json::parse(util::readFile(s.checkpoint));
    ASSERT_EQ(good.at("restart"), 1);
    const double g = good.at("current").at("gamma").get<double>();
    const std::size_t evals = good.at("evaluations").get<std::size_t>();
    using Edit = std::function<void(nlohmann::json&)>;
    const std::vector<std::tuple<std::string, Edit, std::string>> cases = {
        {"negative gamma", [](nlohmann::json& cp) { cp["current"]["gamma"] = -1.0; },
         "current.gamma -1 is not a gamma"},
        {"a gamma its measures do not give",
         [&](nlohmann::json& cp) { cp["current"]["gamma"] = g / 2; }, "is not the gamma of its"},
        {"a finished restart's gamma",
         [](nlohmann::json& cp) { cp["restarts"][0]["gamma"] = -0.5; },
         "restart 1's best.gamma -0.5 is not a gamma"},
        {"a success rate of no 3 scenarios",
         [](nlohmann::json& cp) { cp["current"]["measures"][6] = 0.5; },
         "success rate 0.5 that 3 scenarios cannot give"},
        {"a negative measure", [](nlohmann::json& cp) { cp["current"]["measures"][0] = -0.1; },
         "measure -0.1 that is not finite and non-negative"},
        {"an empty log", [](nlohmann::json& cp) { cp["log"] = nlohmann::json::array(); },
         "the log has 0 rows"},
        {"a log a row short", [](nlohmann::json& cp) { cp["log"].erase(cp["log"].size() - 1); },
         "the log has " + std::to_string(good.at("log").size() - 1) + " rows"},
        {"evaluations a generation beyond the log",
         [&](nlohmann::json& cp) { cp["evaluations"] = evals + 10; },
         "the log has " + std::to_string(good.at("log").size()) + " rows, where 1 finished " +
             "restarts and " + std::to_string(evals + 10) + " evaluations write"},
        {"evaluations no generation ends at",
         [&](nlohmann::json& cp) { cp["evaluations"] = evals + 1; },
         std::to_string(evals + 1) + " evaluations, a count no generation"},
        {"a log row of another evaluation",
         [](nlohmann::json& cp) { cp["log"][2][1] = cp["log"][2][1].get<int>() + 1; },
         "log row 3 is at restart 0"},
        {"a best gamma that grows",
         [](nlohmann::json& cp) { cp["log"][2][2] = cp["log"][1][2].get<double>() * 2 + 1; },
         "log row 3's best gamma is worse than the row before"},
        {"a log whose last row is not current",
         [](nlohmann::json& cp) {
           auto& last = cp["log"][cp["log"].size() - 1];
           last[2] = last[2].get<double>() * 0.999;
         },
         "current (gamma"},
        {"a finished restart's best not its last row",
         [](nlohmann::json& cp) {
           auto& last = cp["log"][30];  // the first restart's: 31 rows of 301 evaluations
           last[3] = 1.0 - last[3].get<double>();
         },
         "restart 1's best (gamma"},
        {"a search without its best", [](nlohmann::json& cp) { cp.erase("current"); },
         "a search without its current best"},
        {"evaluations between restarts",
         [](nlohmann::json& cp) {
           cp.erase("current");
           cp.erase("search");
         },
         "evaluations between restarts, where a run writes 0"},
        {"a search whose fitness is not current's",
         [&](nlohmann::json& cp) {
           cp = withSearchField(cp, cma ? 2 : 1, cma ? 0 : 3, std::to_string(g * 3));
         },
         "the search's fitness"},
    };
    std::vector<std::tuple<std::string, Edit, std::string>> all = cases;
    if (cma)  // the CMA-ES counts its generations
      all.emplace_back(
          "a generation count of another log",
          [](nlohmann::json& cp) { cp = withSearchField(cp, 1, 2, "7"); },
          "the CMA-ES state is at generation 7, the log at 3");
    std::atomic<int> trials{0};
    auto counting = [&](const Eigen::VectorXd& y, std::size_t k, std::uint64_t seed) {
      ++trials;
      return synthetic(y, k, seed);
    };
    for (const auto& [name, edit, says] : all) {
      SCOPED_TRACE(name);
      trials = 0;
      nlohmann::json cp = good;
      edit(cp);
      std::ofstream(s.checkpoint) << cp.dump();
      try {
        tune(counting, box(), s, true);
        ADD_FAILURE() << "resumed";
      } catch (const util::InputError& e) {
        EXPECT_EQ(e.where().file, s.checkpoint);
        EXPECT_NE(e.message().find("damaged checkpoint: "), std::string::npos) << e.message();
        EXPECT_NE(e.message().find(says), std::string::npos) << e.message();
      }
      EXPECT_EQ(trials.load(), 0);
    }
    std::ofstream(s.checkpoint) << good.dump();  // the intact one resumes
    EXPECT_TRUE(tune(counting, box(), s, true).finished);
    std::remove(s.checkpoint.c_str());
  }
}

// What a resume saves: each call makes only the evaluations its checkpoint had not, so that a
// resume that threw the checkpoint away and started over (whose log would be the same) fails.
TEST(TuningRun, AResumedCallMakesOnlyTheEvaluationsLeft) {
  for (const bool capping : {false, true})
    for (const OptimizerKind kind : {OptimizerKind::Cma, OptimizerKind::MonteCarlo}) {
      const bool cma = kind == OptimizerKind::Cma;
      SCOPED_TRACE(std::string(cma ? "cma" : "mc") + (capping ? ", capping" : ""));
      TuningSettings s = settings();
      s.optimizer = kind;
      s.capping = capping;
      s.checkpoint = tempFile("remainder");
      const std::size_t all = s.restarts * s.evaluations;  // 602
      s.stop_after_generations = 7;
      const TuningResult first = tune(synthetic, box(), s);
      // CMA-ES: the first parent and 7 generations of 10; MC: 7 generations
      EXPECT_EQ(first.evaluations, cma ? 71u : 70u);
      s.stop_after_generations = 30;  // the rest of the first restart and into the second
      const TuningResult second = tune(synthetic, box(), s, true);
      // CMA-ES: 23 generations end the first restart (71 + 230 = 301), then the second's first
      // parent and 7 generations; MC: 24 generations to 301 (the last of 1), then 6
      EXPECT_EQ(second.evaluations, cma ? 230u + 71u : 231u + 60u);
      s.stop_after_generations = 0;
      const TuningResult last = tune(synthetic, box(), s, true);
      EXPECT_TRUE(last.finished);
      EXPECT_EQ(last.evaluations, all - first.evaluations - second.evaluations);
      for (const TuningResult* r : {&first, &second, &last}) {
        if (capping)
          EXPECT_LE(r->scenario_runs, r->evaluations * s.scenarios);
        else
          EXPECT_EQ(r->scenario_runs, r->evaluations * s.scenarios);
      }
      // resuming the finished run makes none
      const TuningResult again = tune(synthetic, box(), s, true);
      EXPECT_EQ(again.evaluations, 0u);
      EXPECT_EQ(again.scenario_runs, 0u);
      EXPECT_EQ(logCsv(again), logCsv(last));
      std::remove(s.checkpoint.c_str());
    }
}

// The checkpoint's folder is made with the first checkpoint, so that a run stopped before it
// leaves nothing that --resume would find and refuse; resuming where there is none says so.
TEST(TuningRun, TheCheckpointsFolderIsMadeWithTheFirstCheckpoint) {
  const std::string dir = tempFile("folder");
  TuningSettings s = settings();
  s.checkpoint = dir + "/inner/checkpoint.json";
  try {
    tune(synthetic, box(), s, true);
    ADD_FAILURE() << "resumed without a checkpoint";
  } catch (const util::InputError& e) {
    EXPECT_EQ(e.where().file, s.checkpoint);
    EXPECT_NE(e.message().find("no checkpoint to resume"), std::string::npos) << e.message();
  }
  std::atomic<int> before{0}, runs{0};
  auto watching = [&](const Eigen::VectorXd& y, std::size_t k, std::uint64_t seed) {
    // the first parent's runs and the first generation's come before the first checkpoint
    if (++runs <= 3 * 11 && std::filesystem::exists(dir))
      ++before;
    return synthetic(y, k, seed);
  };
  s.capping = false;
  s.stop_after_generations = 1;
  tune(watching, box(), s);
  EXPECT_EQ(before.load(), 0);
  EXPECT_TRUE(std::ifstream(s.checkpoint).good());
  std::remove(s.checkpoint.c_str());
  std::remove((dir + "/inner").c_str());
  std::remove(dir.c_str());
}

TEST(TuningRun, CmaEsFindsTheSuccessfulRegionAndBeatsMonteCarlo) {
  TuningSettings cma = settings(), mc = settings();
  mc.optimizer = OptimizerKind::MonteCarlo;
  const TuningResult a = tune(synthetic, box(), cma), b = tune(synthetic, box(), mc);
  EXPECT_EQ(a.best().measures.s, 1.0);  // every scenario within 0.05
  EXPECT_LT(a.best().gamma, b.best().gamma);
  for (const auto& r : a.restarts)
    EXPECT_TRUE(((r.y.array() >= -3.0) && (r.y.array() <= 9.0)).all());
}
