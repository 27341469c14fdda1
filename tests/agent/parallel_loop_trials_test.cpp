// The loop's trials spread over an executor's threads: the same trials as one after another,
// reported in trial order (one that ends early waits for those before it); a stop or a failure ends
// the run as it would one after another; a trial's input error travels through the result's bytes
// as it was thrown.

#include "nidplan/agent/parallel_loop_trials.h"

#include <gtest/gtest.h>

#include <condition_variable>
#include <mutex>

#include "nidplan/agent/primitive_folder.h"
#include "nidplan/planning/registry.h"
#include "nidplan/relational/io/domain_folder.h"
#include "nidplan/util/error.h"
#include "nidplan/util/random.h"

namespace nidplan::agent {
namespace {

const std::string kSource = NIDPLAN_SOURCE_DIR;

// The stacking goal on the robot_table world, with the shipped folder of primitives.
struct StackingRun {
  relational::Domain domain;
  planning::PlanningTask task;
  ActionPrimitives primitives;
  motion::Scene world = motion::Scene::fromFile(kSource + "/primitives/worlds/robot_table.yaml");
  LoopSettings settings;

  StackingRun() : domain(load()), task(domain), primitives(folder(domain), domain) {
    settings.trial.planner = "aico";
    settings.max_steps = 4;
  }
  static relational::Domain load() {
    relational::io::DomainFiles files =
        relational::io::DomainFiles::inFolder(kSource + "/domains/robot_table");
    files.reward = kSource + "/domains/robot_table/reward-stack.dat";
    return relational::io::loadDomain(files);
  }
  static std::vector<motion::MotionPrimitive> folder(const relational::Domain& d) {
    std::vector<motion::MotionPrimitive> out;
    for (FolderPrimitive& p : loadPrimitiveFolder(kSource + "/primitives", {}, d.symbols))
      out.push_back(std::move(p.primitive));
    return out;
  }
  // Each trial's extra: its number of actions.
  LoopTrialServer server(double noise) const {
    return LoopTrialServer(
        [this] { return planning::makePlanner("prada", task); }, domain, primitives, world,
        settings, noise, [](const LoopTrial& t) { return std::to_string(t.result.steps.size()); });
  }
};

TEST(ParallelLoopTrials, TwoThreadsRunTheTrialsOfOneAfterAnotherAndReportThemInOrder) {
  const StackingRun run;
  auto planner = planning::makePlanner("prada", run.task);
  const std::vector<LoopTrial> one =
      runLoopTrials(*planner, run.primitives, run.world, run.settings, 4, 0.02);
  const LoopTrialServer server = run.server(0.02);
  const auto executor = util::makeLocalExecutor(
      2, [&server](const std::string& trial) { return server.serve(trial); });
  std::vector<int> reported;
  std::size_t steps_seen = 0;
  LoopTrialsReport report;
  report.on_trial = [&](const CheckpointedTrial& c, int k) {
    reported.push_back(k);
    EXPECT_EQ(c.extra, std::to_string(c.trial.result.steps.size()));
  };
  report.whole_first = true;
  report.on_step = [&](const LoopStep&) { ++steps_seen; };
  const std::vector<LoopTrial> two = runLoopTrials(*executor, server, 4, report);
  EXPECT_EQ(reported, (std::vector<int>{0, 1, 2, 3}));
  ASSERT_EQ(two.size(), one.size());
  for (std::size_t k = 0; k < one.size(); ++k) {
    const LoopResult &a = one[k].result, &b = two[k].result;
    EXPECT_EQ(two[k].seed, one[k].seed);
    EXPECT_EQ(b.status, a.status) << "trial " << k;
    EXPECT_TRUE(b.final_state == a.final_state) << "trial " << k;
    ASSERT_EQ(b.steps.size(), a.steps.size()) << "trial " << k;
    for (std::size_t i = 0; i < a.steps.size(); ++i) {
      EXPECT_EQ(b.steps[i].action_text, a.steps[i].action_text);
      EXPECT_EQ(b.steps[i].observed_change, a.steps[i].observed_change);
      EXPECT_EQ(b.steps[i].predicted_probability, a.steps[i].predicted_probability);
      // trial 0 ran here, whole; the others came back in checkpoint form, without motions
      EXPECT_EQ(b.steps[i].plan.trajectory.size() == 0, k > 0);
    }
  }
  EXPECT_EQ(steps_seen, one[0].result.steps.size());  // trial 0's steps as they ended
  EXPECT_FALSE(two[0].world.objects.empty());
  EXPECT_TRUE(two[1].world.objects.empty());
}

// Two threads whose trial 0 starts only once trial 1 has ended: trial 1 ends first.
class TrialOneFirst : public util::TrialExecutor {
 public:
  explicit TrialOneFirst(const LoopTrialServer& server)
      : threads_(util::makeLocalExecutor(
            2, [&server](const std::string& trial) { return server.serve(trial); })) {}
  std::size_t size() const override { return threads_->size(); }
  void parallelFor(std::size_t n, const std::function<void(std::size_t)>& f) override {
    threads_->parallelFor(n, f);
  }
  std::string run(const std::string& trial) override {
    if (trial == LoopTrialServer::request(0)) {
      std::unique_lock<std::mutex> lock(mutex_);
      one_ended_.wait(lock, [&] { return ended_; });
    }
    std::string result = threads_->run(trial);
    if (trial == LoopTrialServer::request(1)) {
      std::lock_guard<std::mutex> lock(mutex_);
      ended_ = true;
      one_ended_.notify_all();
    }
    return result;
  }

 private:
  std::unique_ptr<util::TrialExecutor> threads_;
  std::mutex mutex_;
  std::condition_variable one_ended_;
  bool ended_ = false;
};

TEST(ParallelLoopTrials, ATrialThatEndsBeforeOneBeforeItWaitsForIt) {
  const StackingRun run;
  const LoopTrialServer server = run.server(0.02);
  TrialOneFirst executor(server);
  std::vector<int> reported;
  LoopTrialsReport report;
  report.on_trial = [&](const CheckpointedTrial& c, int k) {
    reported.push_back(k);
    EXPECT_EQ(c.trial.seed, util::Rng::derive(run.settings.seed, static_cast<std::uint64_t>(k)));
  };
  const std::vector<LoopTrial> trials = runLoopTrials(executor, server, 3, report);
  EXPECT_EQ(reported, (std::vector<int>{0, 1, 2}));
  ASSERT_EQ(trials.size(), 3u);
  EXPECT_EQ(trials[1].seed, util::Rng::derive(run.settings.seed, 1));
}

TEST(ParallelLoopTrials, AStopAfterATrialStartsNoMoreAndDropsThoseUnderWay) {
  const StackingRun run;
  const LoopTrialServer server = run.server(0.0);
  const auto executor = util::makeLocalExecutor(
      2, [&server](const std::string& trial) { return server.serve(trial); });
  std::vector<int> reported;
  LoopTrialsReport report;
  report.on_trial = [&](const CheckpointedTrial&, int k) {
    reported.push_back(k);
    if (k == 1)
      throw util::IoError("stopped after trial 2");
  };
  std::vector<CheckpointedTrial> resumed(1);
  resumed[0].trial.seed = 7;  // resumed trials are taken as they are
  EXPECT_THROW(runLoopTrials(*executor, server, 6, report, resumed), util::IoError);
  EXPECT_EQ(reported, (std::vector<int>{0, 1}));
}

// With 1 km of noise no object lands on the table: no trial's world can be drawn.
TEST(ParallelLoopTrials, ATrialsInputErrorTravelsInItsResultAsItWasThrown) {
  const StackingRun run;
  const LoopTrialServer server = run.server(1000.0);
  std::string here;
  try {
    server.runHere(2, {});
    FAIL() << "no admissible world under 1 km of noise";
  } catch (const util::InputError& e) {
    here = e.what();
  }
  try {
    server.read(server.serve(LoopTrialServer::request(2)));
    FAIL() << "the error did not travel";
  } catch (const util::InputError& e) {
    EXPECT_EQ(e.what(), here);
  }
  const auto executor = util::makeLocalExecutor(
      2, [&server](const std::string& trial) { return server.serve(trial); });
  int reported = 0;
  LoopTrialsReport report;
  report.on_trial = [&](const CheckpointedTrial&, int) { ++reported; };
  EXPECT_THROW(runLoopTrials(*executor, server, 3, report), util::InputError);
  EXPECT_EQ(reported, 0);
  EXPECT_THROW(LoopTrialServer({}, run.domain, run.primitives, run.world, run.settings, -1, {}),
               util::InputError);
}

}  // namespace
}  // namespace nidplan::agent
