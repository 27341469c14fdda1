#include "nidplan/planning/uct.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "nidplan/util/stopwatch.h"

namespace nidplan::planning {

UctPlanner::UctPlanner(const PlanningTask& task) : Planner(task), sim_(task) {
  params_ = util::ParameterSet(name());
  params_.declare("horizon", "depth of an episode", &horizon_, 1, 1000);
  params_.declare("samples", "number of episodes per decision", &samples_, 1, 1e8);
  params_.declare("c", "exploration constant of the UCB1 bonus", &c_, 0, 1e6);
  params_.declare("discount", "discount factor gamma", &discount_, 0, 1);
  params_.declare("noise_scaling", "factor on the value of a noise successor", &noise_scaling_, 0,
                  1);
  params_.declare("deepen",
                  "1: when no episode reaches the goal, double the horizon up to max_horizon; "
                  "0: give up",
                  &deepen_);
  params_.declare("max_horizon",
                  "deepest horizon when deepening (0: the steps left in the trial, --max-steps)",
                  &max_horizon_, 0, 1000);
  params_.declare("heuristic",
                  "0: episodes run to the horizon and average their returns (libPRADA's UCT); "
                  "1: a state new to the tree ends the episode, valued goal reward x "
                  "discount^h_FF, and values are backed up by their best action (MaxUCT)",
                  &heuristic_, 0, 1);
}

namespace {

struct Node {
  std::vector<std::size_t> actions;  // applicable, in the (shuffled) order they are tried
  std::vector<double> q;
  std::vector<std::size_t> n;
  std::size_t visits = 0;
  std::size_t tried = 0;
};

}  // namespace

Decision UctPlanner::decide(const State& state, const Budget& budget) {
  if (task_->isGoal(state))
    return Decision{DecisionStatus::GoalReached, {}, {}, 0, 0, "the goal holds"};
  const util::Stopwatch clock;
  const std::size_t first = static_cast<std::size_t>(horizon_);
  const std::size_t limit = deepen_ ? std::max(first, depthLimit(budget, max_horizon_)) : first;
  std::size_t samples = 0;
  for (std::size_t depth = first;; depth = std::min(limit, 2 * depth)) {
    Budget left = budget;
    left.seconds = budget.seconds - clock.seconds();
    bool reward_seen = false;
    Decision d = heuristic_ ? searchWithHeuristic(state, left, static_cast<int>(depth), reward_seen)
                            : search(state, left, static_cast<int>(depth), reward_seen);
    samples += d.samples;
    d.samples = samples;
    if (d.status != DecisionStatus::NoSensibleAction || !deepen_)
      return d;
    if (depth >= limit || clock.seconds() > budget.seconds) {
      d.reason =
          explainNoPlan(state, budget.steps_left > 0 ? budget.steps_left : limit,
                        "no episode of up to " + std::to_string(depth) +
                            " steps reached the goal (" + std::to_string(samples) + " episodes)");
      return d;
    }
  }
}

Decision UctPlanner::search(const State& state, const Budget& budget, int horizon,
                            bool& reward_seen) {
  Decision d;
  const std::size_t episodes = sampleBudget(budget);
  const double c = c_, gamma = discount_, noise_scaling = noise_scaling_;
  util::Stopwatch clock;

  std::vector<std::unordered_map<State, Node, relational::StateHash>> tree(
      static_cast<std::size_t>(horizon));
  auto node = [&](int depth, const State& s) -> Node& {
    auto& level = tree[static_cast<std::size_t>(depth)];
    auto it = level.find(s);
    if (it != level.end())
      return it->second;
    Node fresh;
    fresh.actions = task_->applicableActions(s);
    for (std::size_t i = fresh.actions.size(); i > 1; --i)
      std::swap(fresh.actions[i - 1], fresh.actions[rng_.below(i)]);
    fresh.q.assign(fresh.actions.size(), 0.0);
    fresh.n.assign(fresh.actions.size(), 0);
    return level.emplace(s, std::move(fresh)).first->second;
  };

  Node& root = node(0, state);
  if (root.actions.empty()) {
    d.status = DecisionStatus::NoApplicableAction;
    d.reason = "no action is covered by a rule that changes something";
    return d;
  }
  struct Step {
    Node* node;
    std::size_t choice;
    double reward;
    bool noise;
  };
  std::vector<Step> path;
  std::size_t used = 0;
  const double goal_reward = task_->domain().goal.reward;
  reward_seen = false;  // some episode reached the goal or earned a positive reward
  for (; used < episodes; ++used) {
    if (used > 0 && clock.seconds() > budget.seconds)
      break;
    path.clear();
    State s = state;
    for (int depth = 0; depth < horizon; ++depth) {
      Node& nd = depth == 0 ? root : node(depth, s);
      if (nd.actions.empty())
        break;
      const std::size_t choice =
          nd.tried < nd.actions.size() ? nd.tried++ : ucb1(nd.q, nd.n, nd.visits, c);
      Transition t = sim_.sample(s, task_->actions()[nd.actions[choice]], rng_);
      const bool goal = task_->isGoal(t.next);
      reward_seen = reward_seen || goal || t.reward > 0.0;
      path.push_back({&nd, choice, t.reward + (goal ? goal_reward : 0.0), t.noise});
      if (goal)
        break;
      s = std::move(t.next);
    }
    double g = 0.0;
    for (std::size_t i = path.size(); i-- > 0;) {
      const Step& st = path[i];
      g = st.reward + gamma * (st.noise ? noise_scaling : 1.0) * g;
      Node& nd = *st.node;
      ++nd.visits;
      const std::size_t k = ++nd.n[st.choice];
      nd.q[st.choice] += (g - nd.q[st.choice]) / static_cast<double>(k);
    }
  }
  Decision chosen =
      rootDecision(root.actions, root.q, root.n, reward_seen,
                   "no episode of " + std::to_string(horizon) + " steps reached the goal (" +
                       std::to_string(used) + " episodes)");
  chosen.samples = used;
  return chosen;
}

std::size_t UctPlanner::ucb1(const std::vector<double>& q, const std::vector<std::size_t>& n,
                             std::size_t visits, double c) {
  const double log_n = std::log(static_cast<double>(visits));
  std::size_t choice = 0;
  double best = -INFINITY;
  for (std::size_t i = 0; i < q.size(); ++i) {
    const double u = q[i] + c * std::sqrt(log_n / static_cast<double>(n[i]));
    if (u > best) {
      best = u;
      choice = i;
    }
  }
  return choice;
}

Decision UctPlanner::rootDecision(const std::vector<std::size_t>& actions,
                                  const std::vector<double>& q, const std::vector<std::size_t>& n,
                                  bool reward_seen, const std::string& none) const {
  Decision d;
  std::size_t best = 0;
  for (std::size_t i = 1; i < actions.size(); ++i)
    if (n[i] > 0 && (n[best] == 0 || q[i] > q[best]))
      best = i;
  if (n[best] == 0 || !reward_seen) {
    d.status = DecisionStatus::NoSensibleAction;
    d.reason = none;
    return d;
  }
  d.status = DecisionStatus::Chosen;
  d.action = task_->actions()[actions[best]];
  d.value = q[best];
  return d;
}

}  // namespace nidplan::planning
