#pragma once
// The scenario runs of a tuning run's generations on a thread pool, seeded from (seed, restart,
// evaluation, scenario), with adaptive capping: what a restart (restart_search.h) measures its
// candidates with. Each restart has its own, so that the failure counts that order its
// scenarios are its own, whatever runs beside it.

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <numeric>
#include <vector>

#include "nidplan/tuning/elitist_cma_es.h"
#include "nidplan/tuning/objective.h"
#include "nidplan/tuning/tuning_run.h"
#include "nidplan/util/random.h"
#include "nidplan/util/trial_executor.h"

namespace nidplan::tuning::detail {

// The scenario runs of a generation's candidates, and their gamma; a NaN or an overflow counts
// as the largest finite value, which no optimiser prefers and a checkpoint can hold (JSON has
// no infinity). With no cap, all runs go to the pool at once. With a finite cap, adaptive
// capping (Hutter, Hoos, Leyton-Brown & Stuetzle, ParamILS, JAIR 36, 2009): a candidate's
// scenarios run one after another, and once those already run prove its gamma above the cap,
// the rest are skipped and its gamma is given as that bound. The cap is the value the
// optimiser compares candidates with (see TuningRun::runGeneration), so it takes the same steps
// as with every run made.
class CandidateRuns {
 public:
  CandidateRuns(const ScenarioEvaluation& evaluate, const TuningSettings& s, const Box& box,
                TuningResult& counts, util::TrialExecutor& pool)
      : evaluate_(evaluate),
        s_(s),
        box_(box),
        pool_(pool),
        counts_(counts),
        failures_(s.scenarios, 0) {}

  /// One measurement to make: candidate y on all the scenarios, as the generation's
  /// `repeat`-th measurement (common seeds: the repeats of a generation share theirs).
  /// `counted`: an evaluation of the budget, not a re-measurement.
  struct Job {
    Eigen::VectorXd y;
    std::size_t repeat = 0;
    bool counted = true;
  };

  struct Scores {
    std::vector<double> gammas;
    std::vector<Measures> means;  // of the measurements not capped
    std::vector<Measures> sums;   // their scenario runs' sums (detail::Pool)
  };

  /// Candidates `ys` of restart `restart`, numbered first, first + 1, ... in it.
  Scores score(const std::vector<Eigen::VectorXd>& ys, std::size_t restart, std::size_t first,
               double cap, bool counted = true) {
    std::vector<Job> jobs;
    for (const Eigen::VectorXd& y : ys)
      jobs.push_back({y, 0, counted});
    return score(jobs, restart, first, cap);
  }

  /// Measurements `jobs` of the generation that starts at evaluation `first` of `restart`.
  /// With common seeds (TuningSettings::noise_handling), the seeds are the generation's (and
  /// the repeat's), the same for every candidate; else each candidate's own.
  Scores score(const std::vector<Job>& jobs, std::size_t restart, std::size_t first, double cap) {
    Batch b(jobs, s_.scenarios);
    const std::uint64_t stream = util::Rng::derive(s_.seed, restart);
    const std::uint64_t common = util::Rng::derive(s_.seed ^ 0xC0CA, restart);
    b.run = [&, stream, common](std::size_t c, std::size_t sc) {
      std::uint64_t seed = util::Rng::derive(stream, (first + c) * s_.scenarios + sc);
      if (commonSeeds(s_.noise_handling)) {
        seed = util::Rng::derive(common, first * s_.scenarios + sc);
        if (jobs[c].repeat > 0)  // the first repeat's seeds as before repeats existed
          seed = util::Rng::derive(seed, jobs[c].repeat);
      }
      return evaluate_(box_.project(jobs[c].y), sc, seed);
    };
    b.order = failingFirst();
    if (std::isfinite(cap))
      runCapped(b, cap);
    else
      runAll(b);
    return finish(b);
  }

 private:
  // One generation's runs in flight.
  struct Batch {
    Batch(const std::vector<Job>& measurements, std::size_t k)
        : ys(measurements),
          runs(ys.size() * k),
          done(ys.size(), 0),
          capped(ys.size(), 0),
          gammas(ys.size(), 0.0) {}
    const std::vector<Job>& ys;
    std::function<Measures(std::size_t candidate, std::size_t scenario)> run;
    std::vector<std::size_t> order;  // of the scenarios
    std::vector<Measures> runs;      // candidate-major
    std::vector<std::size_t> done;   // runs made per candidate
    std::vector<char> capped;
    std::vector<double> gammas;  // the bound, for a capped candidate
  };

  // The scenarios that failed most often so far come first: they raise the bound fastest.
  // Only how many runs are skipped depends on this order, not the result: a finished
  // candidate's mean adds its runs in scenario order, and the bound's own order is covered by
  // the margin in runCapped.
  std::vector<std::size_t> failingFirst() const {
    std::vector<std::size_t> order(s_.scenarios);
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return failures_[a] > failures_[b]; });
    return order;
  }

  void runAll(Batch& b) {
    const std::size_t k = s_.scenarios;
    pool_.parallelFor(b.runs.size(), [&](std::size_t j) { b.runs[j] = b.run(j / k, j % k); });
    b.done.assign(b.ys.size(), k);
  }

  // The next run goes to the candidate least far along, so that the candidates finish
  // together; as one candidate's runs are one after another, a pool of more threads than
  // candidates is not filled.
  void runCapped(Batch& b, double cap) {
    const std::size_t k = s_.scenarios, count = b.ys.size();
    std::vector<Measures> sums(count);  // of the runs so far
    std::vector<char> running(count, 0);
    std::mutex mutex;
    pool_.parallelFor(pool_.size(), [&](std::size_t) {
      std::unique_lock<std::mutex> lock(mutex);
      for (;;) {
        std::size_t c = count;
        for (std::size_t i = 0; i < count; ++i)
          if (!running[i] && !b.capped[i] && b.done[i] < k && (c == count || b.done[i] < b.done[c]))
            c = i;
        if (c == count)
          return;  // what is left runs on other threads
        running[c] = 1;
        const std::size_t sc = b.order[b.done[c]];
        lock.unlock();
        const Measures m = b.run(c, sc);
        lock.lock();
        running[c] = 0;
        b.runs[c * k + sc] = m;
        add(sums[c], m);
        ++b.done[c];
        if (b.done[c] < k) {
          const double bound = objectiveLowerBound(s_.objective, sums[c], b.done[c], k,
                                                   s_.thresholds, s_.constants) +
                               box_.penaltyOf(b.ys[c].y);
          // the margin covers pow(), which need not be correctly rounded, and the sum's order
          if (bound > cap + 1e-9 * std::fabs(cap)) {
            b.capped[c] = 1;
            b.gammas[c] = bound;
          }
        }
      }
    });
  }

  // The counts, each scenario's failures, and the gamma of every candidate not capped.
  Scores finish(Batch& b) {
    const std::size_t k = s_.scenarios, count = b.ys.size();
    Scores out{std::move(b.gammas), std::vector<Measures>(count), std::vector<Measures>(count)};
    for (std::size_t c = 0; c < count; ++c) {
      (b.ys[c].counted ? counts_.evaluations : counts_.reevaluations) += 1;
      counts_.scenario_runs += b.done[c];
      for (std::size_t i = 0; i < b.done[c]; ++i)
        failures_[b.order[i]] += b.runs[c * k + b.order[i]].s < 1.0;
      if (b.capped[c])
        continue;  // its means were not all measured; nothing reads them
      // eq. 4.11 as mean() makes it: the runs added in scenario order, then divided
      for (std::size_t sc = 0; sc < k; ++sc)
        add(out.sums[c], b.runs[c * k + sc]);
      out.means[c] = meanOf(out.sums[c], k);
      const double g =
          objectiveValue(s_.objective, out.means[c], s_.thresholds, s_.grasp, s_.constants) +
          box_.penaltyOf(b.ys[c].y);
      out.gammas[c] = std::isfinite(g) ? g : std::numeric_limits<double>::max();
    }
    return out;
  }

  const ScenarioEvaluation& evaluate_;
  const TuningSettings& s_;
  const Box& box_;
  util::TrialExecutor& pool_;
  TuningResult& counts_;               // evaluations and scenario runs of this call
  std::vector<std::size_t> failures_;  // per scenario, over this call's runs
};

}  // namespace nidplan::tuning::detail
