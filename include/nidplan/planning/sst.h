#pragma once
// Sparse sampling trees (Kearns, Mansour & Ng 2002), as libPRADA runs SST:
// V(s, d) = max_a mean over b sampled successors s' of [r + gamma V(s', d - 1)], a noise
// successor's value scaled by the noise scaling factor, goal states absorbing with reward 1.
// Samples that land on the same outcome are evaluated once and weighted by their count: the
// one-level mean is the same as Kearns et al.'s, but the repeated samples share one subtree
// instead of growing independent ones, so the estimate has more variance than theirs for the
// same b, at a cost that does not grow with b.

#include "nidplan/planning/planner.h"
#include "nidplan/planning/simulator.h"
#include "nidplan/util/stopwatch.h"

namespace nidplan::planning {

class SstPlanner : public Planner {
 public:
  explicit SstPlanner(const PlanningTask& task);
  std::string name() const override { return "sst"; }
  Decision decide(const State& state, const Budget& budget) override;

 private:
  double value(const State& s, int depth);
  double qValue(const State& s, const relational::Covering& c, int depth);

  RuleSimulator sim_;
  int horizon_ = 2, samples_ = 3;
  std::size_t branching_ = 3;  // this decision's: the budget's samples, else samples_
  double gamma_ = 0.95, noise_scaling_ = 0.75;
  std::size_t samples_used_ = 0;
  double deadline_ = 0.0;
  bool out_of_time_ = false;
  bool reward_seen_ = false;  // some sampled successor reached the goal or earned a reward
  util::Stopwatch clock_;
};

}  // namespace nidplan::planning
