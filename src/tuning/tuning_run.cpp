#include "nidplan/tuning/tuning_run.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <thread>

#include "nidplan/util/error.h"
#include "nidplan/util/stop_request.h"
#include "restart_search.h"
#include "tuning_checkpoint.h"

namespace nidplan::tuning {

const BestCandidate& TuningResult::best() const {
  if (restarts.empty())
    throw std::logic_error("no finished restart");
  std::size_t b = 0;
  for (std::size_t i = 1; i < restarts.size(); ++i)
    if (restarts[i].gamma < restarts[b].gamma)
      b = i;
  return restarts[b];
}

void checkResumable(const TuningSettings& settings, const SearchBox& box) {
  detail::readCheckpoint(settings, box);
}

namespace {

using detail::RestartSearch;
using detail::RestartState;
using Phase = RestartState::Phase;

// A tuning run's restarts, one after another or side by side (TuningSettings::
// restarts_at_once), each checkpointed after every generation.
class TuningRun {
 public:
  TuningRun(const ScenarioEvaluation& evaluate, const SearchBox& box, const TuningSettings& s,
            const std::function<void(const TuningProgress&)>& progress)
      : evaluate_(evaluate),
        box_(box),
        s_(s),
        progress_(progress),
        penalty_box_{box.lower, box.upper, s.box_penalty},
        settings_(detail::settingsJson(s, box)),
        own_(s.executor ? nullptr : util::makeLocalExecutor(s.threads)),
        pool_(s.executor ? *s.executor : *own_),
        states_(s.restarts),
        logs_(s.restarts),
        evaluations_(s.restarts, 0) {}

  void resumeFrom(std::vector<RestartState> states) {
    states_ = std::move(states);
    for (std::size_t r = 0; r < states_.size(); ++r) {
      logs_[r] = states_[r].log;
      evaluations_[r] =
          states_[r].phase == Phase::Finished ? s_.evaluations : states_[r].evaluations;
    }
  }

  TuningResult run() {
    const std::size_t side_by_side =
        std::min(s_.restarts, s_.restarts_at_once == 0 ? s_.restarts : s_.restarts_at_once);
    if (side_by_side <= 1) {
      for (std::size_t r = 0; r < s_.restarts; ++r)
        if (!runRestart(r))
          break;
    } else {
      runSideBySide(side_by_side);
    }
    return result();
  }

 private:
  // `lanes` threads, each taking the next restart not yet taken, until all are done or one
  // stops; the first exception is rethrown once all have ended.
  void runSideBySide(std::size_t lanes) {
    std::atomic<std::size_t> next{0};
    std::exception_ptr error;
    std::vector<std::thread> threads;
    for (std::size_t l = 0; l < lanes; ++l)
      threads.emplace_back([&] {
        try {
          for (std::size_t r; (r = next++) < s_.restarts;)
            if (!runRestart(r))
              return;
        } catch (...) {
          std::lock_guard<std::mutex> lock(mutex_);
          if (!error)
            error = std::current_exception();
          failed_ = true;
        }
      });
    for (std::thread& t : threads)
      t.join();
    if (error)
      std::rethrow_exception(error);
  }

  // Restart r to its end; false if the run stops before (stop_after_generations, or another
  // restart failed).
  bool runRestart(std::size_t r) {
    if (states_[r].phase == Phase::Finished)
      return true;
    RestartSearch restart(evaluate_, s_, box_, penalty_box_, pool_, r);
    if (states_[r].phase == Phase::Running)
      restart.resume(states_[r]);
    struct Tally {  // this call's counts and log, however the restart ends
      TuningRun& run;
      RestartSearch& restart;
      std::size_t r;
      ~Tally() {
        std::lock_guard<std::mutex> lock(run.mutex_);
        run.logs_[r] = restart.log();
        const TuningResult& c = restart.counts();
        run.counts_.evaluations += c.evaluations;
        run.counts_.scenario_runs += c.scenario_runs;
        run.counts_.reevaluations += c.reevaluations;
      }
    } tally{*this, restart, r};
    if (!restart.started())
      restart.start();
    while (!restart.finished()) {
      if (stopping())
        return false;
      restart.generation();
      checkpoint(r, restart);
    }
    return true;
  }

  bool stopping() {
    if (failed_)
      return true;
    return s_.stop_after_generations > 0 && generations_++ >= s_.stop_after_generations;
  }

  // Restart r's generation done: its progress said, and the checkpoint written with every
  // restart as it stands.
  void checkpoint(std::size_t r, const RestartSearch& restart) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      evaluations_[r] = restart.evaluations();
      if (progress_) {
        std::size_t done = 0;
        for (std::size_t e : evaluations_)
          done += e;
        progress_({r, restart.evaluations(), s_.evaluations * s_.restarts, restart.best().gamma,
                   restart.best().measures.s, done});
      }
      states_[r] = restart.state();
      if (s_.checkpoint.empty())
        return;
      detail::checkpointFile(s_).write(detail::checkpointJson(settings_, states_, s_));
    }
    util::stopIfAsked(s_.checkpoint + " holds the run so far: the same command with --resume " +
                      "continues it");
  }

  // The log and bests in restart order, as one restart after another gives them.
  TuningResult result() {
    TuningResult out = counts_;
    out.finished = true;
    for (std::size_t r = 0; r < s_.restarts; ++r) {
      out.log.insert(out.log.end(), logs_[r].begin(), logs_[r].end());
      if (states_[r].phase == Phase::Finished)
        out.restarts.push_back(states_[r].best);
      else
        out.finished = false;
    }
    return out;
  }

  const ScenarioEvaluation& evaluate_;
  const SearchBox& box_;
  const TuningSettings& s_;
  const std::function<void(const TuningProgress&)>& progress_;
  const Box penalty_box_;
  const nlohmann::json settings_;
  std::unique_ptr<util::TrialExecutor> own_;  // without TuningSettings::executor
  util::TrialExecutor& pool_;
  std::mutex mutex_;                       // guards what follows, written by the restarts' threads
  std::vector<RestartState> states_;       // as the checkpoint holds them
  std::vector<std::vector<LogRow>> logs_;  // this call's rows included
  std::vector<std::size_t> evaluations_;
  TuningResult counts_;  // this call's, over the restarts
  std::atomic<bool> failed_{false};
  std::atomic<std::size_t> generations_{0};  // started in this call
};

}  // namespace

TuningResult tune(const ScenarioEvaluation& evaluate, const SearchBox& box, const TuningSettings& s,
                  bool resume, const std::function<void(const TuningProgress&)>& progress) {
  const auto n = box.lower.size();
  if (n == 0 || box.upper.size() != n || (box.upper - box.lower).minCoeff() <= 0.0)
    throw util::InputError("the search box is empty");
  if (s.scenarios == 0)
    throw util::InputError("tuning needs at least one scenario");
  TuningRun run(evaluate, box, s, progress);
  if (resume)
    run.resumeFrom(detail::readCheckpoint(s, box));
  return run.run();
}

std::string logCsv(const TuningResult& r, Objective objective) {
  std::string column = objectiveName(objective);
  std::replace(column.begin(), column.end(), '-', '_');
  std::string out = "restart,evaluation,best_" + column + ",best_success\n";
  char line[128];
  for (const LogRow& row : r.log) {
    std::snprintf(line, sizeof line, "%zu,%zu,%.10g,%.6g\n", row.restart, row.evaluation,
                  row.best_gamma, row.best_success);
    out += line;
  }
  return out;
}

}  // namespace nidplan::tuning
