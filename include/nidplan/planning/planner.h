#pragma once
// One interface for every planner (after OMPL's Planner::solve): given a state and a budget,
// choose an action, or say why not. Planners are seeded and declare their parameters.

#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "nidplan/planning/task.h"
#include "nidplan/util/parameters.h"
#include "nidplan/util/random.h"

namespace nidplan::planning {

/// How much a decision may spend. `samples` = 0 means the planner's own "samples" parameter.
struct Budget {
  std::size_t samples = 0;
  double seconds = std::numeric_limits<double>::infinity();
  /// The steps the caller still allows (a trial's --max-steps less the steps taken); 0: not
  /// known. Planners that deepen their horizon go no deeper than this.
  std::size_t steps_left = 0;
};

enum class DecisionStatus {
  Chosen,              // `action` holds the chosen action
  GoalReached,         // the goal holds already: nothing to do
  NoApplicableAction,  // no action is covered by a rule that changes something
  NoSensibleAction,    // no action sequence found raises the reward (PRADA's threshold)
  OutOfTime,           // the time budget ran out before any action was evaluated
};
const char* toString(DecisionStatus s);

/// Where a round stands in its session: the rounds of one problem, played one after another by
/// the same planner (an IPPC session: 30 rounds in 15 minutes a problem).
struct Round {
  std::size_t index = 0;  // 0 for the first round
  std::size_t left = 1;   // the rounds left, this one included
  /// The session's seconds left, this round's included (infinity: not limited).
  double seconds_left = std::numeric_limits<double>::infinity();
};

struct Decision {
  DecisionStatus status = DecisionStatus::NoApplicableAction;
  std::optional<GroundAction> action;
  std::vector<GroundAction> plan;  // planners that find sequences (PRADA) give the whole plan
  double value = 0.0;              // the planner's estimate of the chosen action's value
  std::size_t samples = 0;         // sequences / episodes / successor samples used
  std::string reason;              // why nothing was chosen, for people
};

class Planner {
 public:
  explicit Planner(const PlanningTask& task) : task_(&task) {}
  virtual ~Planner() = default;
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  virtual std::string name() const = 0;
  virtual Decision decide(const State& state, const Budget& budget) = 0;

  /// Called before each round of a session (each trial of runTrials, each round of the IPPC
  /// client), before seed(). A planner keeps what it has learned about the problem across the
  /// rounds (none forgets it here); one that spreads the session's time over its rounds reads
  /// the time left here.
  virtual void beginRound(const Round& round) { (void)round; }
  void seed(std::uint64_t s) { rng_.seed(s); }
  /// Its settings, bound to the variables decide() reads.
  util::ParameterSet& parameters() { return params_; }
  const util::ParameterSet& parameters() const { return params_; }
  const PlanningTask& task() const { return *task_; }

 protected:
  /// The sample budget: the call's, else the "samples" parameter.
  std::size_t sampleBudget(const Budget& b) const;
  /// How deep a deepening planner may look: the budget's steps left, else `max_horizon`
  /// (a parameter; 0 there means the steps left, or kDefaultDepth when those are not known).
  static std::size_t depthLimit(const Budget& b, int max_horizon);
  static constexpr std::size_t kDefaultDepth = 50;  // nidplan plan's --max-steps default
  /// Why no plan was found after looking `depth` steps deep: "unreachable: ..." when the
  /// all-outcomes determinization proves that no plan of at most `steps` reaches the goal,
  /// else "not found: " + `searched`.
  std::string explainNoPlan(const State& state, std::size_t steps,
                            const std::string& searched) const;

  const PlanningTask* task_;
  util::ParameterSet params_;  // a derived planner declares its own, named after it
  util::Rng rng_{1234};
};

}  // namespace nidplan::planning
