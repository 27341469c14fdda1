#pragma once
// Delete-relaxation heuristics over the all-outcomes determinization of the rules: every outcome
// of every ground rule is an operator whose preconditions are the rule's positive context
// literals and whose effects are the outcome's positive changes. h_add (Bonet & Geffner 2001)
// sums the relaxed costs of the goal atoms; h_FF (Hoffmann & Nebel 2001) counts the operators of
// a relaxed plan extracted from h_add's best supporters. Literals over derived symbols are not
// relaxed (they are dropped, which keeps both optimistic), nor are negative ones.

#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "nidplan/planning/task.h"

namespace nidplan::planning {

class RelaxedHeuristic {
 public:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  RelaxedHeuristic(const PlanningTask& task, const State& reference);

  double hAdd(const State& s);
  double hFF(const State& s);
  /// h_max: the costliest goal atom's relaxed cost, a lower bound on the length of any plan in
  /// the determinization (kInfinity: the goal is unreachable whatever the outcomes).
  double hMax(const State& s);
  std::size_t operatorCount() const { return ops_.size(); }

 private:
  struct Op {
    std::vector<std::uint32_t> pre, add;
  };
  void propagate(const State& s, bool max = false);
  std::uint32_t atomId(relational::GroundAtom a);

  std::unordered_map<relational::GroundAtom, std::uint32_t> ids_;
  std::vector<Op> ops_;
  std::vector<std::vector<std::uint32_t>> ops_needing_;  // atom -> ops with it as a precondition
  std::vector<std::uint32_t> goal_;
  // scratch of the last evaluation
  std::vector<double> cost_;
  std::vector<std::int64_t> supporter_;
  std::vector<std::uint32_t> remaining_;
  std::vector<double> sum_;
};

}  // namespace nidplan::planning
