#pragma once
// One restart of a tuning run (tuning_run.h): its first parent, then generation after
// generation of the elitist CMA-ES (or Monte Carlo) with the run's noise handling, measured by
// its own CandidateRuns on the run's executor. A restart depends on nothing but the settings
// and its number, so restarts give the same results one after another or side by side.

#include <Eigen/Dense>
#include <memory>
#include <vector>

#include "candidate_runs.h"
#include "measurement_pool.h"
#include "nidplan/tuning/elitist_cma_es.h"
#include "nidplan/tuning/monte_carlo_search.h"
#include "nidplan/tuning/tuning_run.h"
#include "tuning_checkpoint.h"

namespace nidplan::tuning::detail {

class RestartSearch {
 public:
  RestartSearch(const ScenarioEvaluation& evaluate, const TuningSettings& s, const SearchBox& box,
                const Box& penalty_box, util::TrialExecutor& executor, std::size_t restart);

  /// Continues from a checkpoint's running restart.
  void resume(const RestartState& state);
  bool started() const { return search_.cma || search_.mc; }
  bool finished() const { return started() && evals_ >= s_.evaluations; }
  /// The first parent, uniform in the box (thesis chapter V); Monte Carlo has none.
  void start();
  /// One generation, and its log row.
  void generation();

  std::size_t evaluations() const { return evals_; }
  const std::vector<LogRow>& log() const { return log_; }
  /// The best so far.
  const BestCandidate& best() const { return current_; }
  /// This call's evaluations, scenario runs and measurements again (TuningResult's counts).
  const TuningResult& counts() const { return counts_; }
  /// As a checkpoint holds it: running, or, once finished, its best and log.
  RestartState state() const;

 private:
  using Job = CandidateRuns::Job;

  /// The optimiser, behind one face.
  struct Search {
    std::unique_ptr<ElitistCmaEs> cma;
    std::unique_ptr<MonteCarloSearch> mc;
    const std::vector<Eigen::VectorXd>& ask() { return cma ? cma->ask() : mc->ask(); }
    void tell(const std::vector<double>& f) { cma ? cma->tell(f) : mc->tell(f); }
    std::string save() const { return cma ? cma->save() : mc->save(); }
    /// What the next candidates must beat: CMA's parent, MC's best so far.
    const Eigen::VectorXd& incumbent() const { return cma ? cma->parent() : mc->best(); }
    void rescore(double f) { cma ? cma->rescoreParent(f) : mc->rescoreBest(f); }
  };

  bool hasIncumbent() const { return current_.y.size() > 0; }
  void measureOnce(const std::vector<Eigen::VectorXd>& ys);
  void measureIncumbentAgain();
  double fitness(const Pool& p, const Eigen::VectorXd& y) const;
  void rescoreIncumbent();
  void adopt(const std::vector<Eigen::VectorXd>& ys, const std::vector<Pool>& pooled,
             const std::vector<double>& fitness_of);
  void tellSearch(std::vector<double> fitness_of);
  void measureUncertain(const std::vector<Eigen::VectorXd>& ys);
  void race(const std::vector<Eigen::VectorXd>& ys);
  void consider(const std::vector<Eigen::VectorXd>& ys, const CandidateRuns::Scores& scores);

  const TuningSettings& s_;
  const SearchBox& box_;
  const Box& penalty_box_;
  const std::size_t restart_;
  TuningResult counts_;
  CandidateRuns runs_;
  std::size_t evals_ = 0;
  Search search_;
  std::vector<LogRow> log_;
  BestCandidate current_;  // the best of the restart
  Pool incumbent_;         // the search's incumbent's measurements (pooling handlings)
  Uncertainty uncertain_;  // UH-CMA-ES's
};

}  // namespace nidplan::tuning::detail
