#pragma once
// PRADA and A-PRADA (Lang & Toussaint, JAIR 2010): sample action sequences in the grounded DBN,
// weighting each action by the probability that a rule which changes something uniquely
// covers it; propagate the marginals by the factored frontier; keep the sequence of highest
// discounted reward, sum_t gamma^t P(goal at t). A-PRADA then drops actions from the best
// plan while the value rises, up to three rounds. When no sampled sequence raises the goal
// probability enough, the horizon is doubled (up to the steps left), and at the deepest the
// threshold is lowered to half the best raise seen.

#include <memory>

#include "nidplan/planning/planner.h"
#include "nidplan/planning/prada_model.h"
#include "nidplan/util/stopwatch.h"

namespace nidplan::planning {

class PradaPlanner : public Planner {
 public:
  /// `adaptive` makes it A-PRADA.
  explicit PradaPlanner(const PlanningTask& task, bool adaptive = false);
  std::string name() const override { return adaptive_ ? "aprada" : "prada"; }
  Decision decide(const State& state, const Budget& budget) override;

  /// Value of a fixed action sequence (indices into task.actions()) by the same inference,
  /// padded with "do nothing" up to the horizon so that shorter plans compare fairly.
  double sequenceValue(const State& state, const std::vector<std::size_t>& actions);

  const PradaModel& model(const State& state);

 private:
  struct Sequence {
    std::vector<std::size_t> actions;
    double value = 0.0;
    bool sensible = false;
    double raise = 0.0;  // of P(goal) or the reward, whichever is larger
  };
  // The sampled sequences that raised P(goal) or the reward at all, below the threshold or not:
  // what a lowered threshold chooses from.
  struct Raising {
    double best = 0.0;
    std::vector<Sequence> sequences;
  };
  // One horizon: PRADA, or A-PRADA's rounds and drops.
  Decision attempt(const State& state, const Budget& budget, Raising& raising);
  Decision prada(const State& state, const Budget& budget, Raising& raising);
  // A-PRADA's drops (Lang & Toussaint 2010, section 5), while `clock` is within `seconds`.
  Decision prune(const State& state, Decision d, const util::Stopwatch& clock, double seconds);
  std::vector<std::size_t> indices(const std::vector<GroundAction>& plan) const;

  bool adaptive_;
  // the parameters, declared (bound) in the constructor
  int horizon_ = 4, samples_ = 500, rounds_ = 3;
  double discount_ = 0.95, reward_threshold_ = 0.05, context_cutoff_ = 0.03, noop_weight_ = 0.0;
  bool context_conditioning_ = false;
  bool deepen_ = true;
  int max_horizon_ = 0;
  std::size_t depth_ = 0;  // the horizon of the decision under way (0: horizon_)
  std::unique_ptr<PradaModel> model_;
  PradaModel::Settings model_settings_;
};

}  // namespace nidplan::planning
