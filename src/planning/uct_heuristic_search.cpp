// UCT's search with heuristic=1: MaxUCT with h_FF leaves (uct.h).

#include <algorithm>
#include <cmath>
#include <memory>
#include <unordered_map>

#include "nidplan/planning/uct.h"
#include "nidplan/util/stopwatch.h"

namespace nidplan::planning {

namespace {

struct Node;

// A sampled successor of an action, and how often it was sampled.
struct Successor {
  Node* node;
  std::size_t count;
  bool noise;
};

struct Node {
  std::vector<std::size_t> actions;  // applicable, in the (shuffled) order they are tried
  std::vector<double> q, reward;     // per action: value; summed immediate reward
  std::vector<std::size_t> n;
  std::vector<std::vector<Successor>> successors;
  std::size_t visits = 0, tried = 0;
  bool terminal = false;  // the goal: nothing follows
  double leaf = 0.0;      // its heuristic value, until an action is tried

  // V(s): the best tried action's value (Keller & Helmert 2013, MaxUCT's backup), or the
  // heuristic's before any
  double value() const {
    if (terminal)
      return 0.0;
    if (tried == 0)
      return leaf;
    double best = -INFINITY;
    for (std::size_t i = 0; i < tried; ++i)
      best = std::max(best, q[i]);
    return best;
  }
};

}  // namespace

double UctPlanner::leafValue(const State& s, std::size_t steps_after) {
  if (!relaxed_)
    relaxed_ = std::make_unique<RelaxedHeuristic>(*task_, s,
                                                  RelaxedHeuristic::Relaxation{0.0, true, true});
  // h_max bounds every plan's length from below: past the steps the trial has left, the goal
  // is out of reach from here
  if (steps_after > 0 && relaxed_->hMax(s) > static_cast<double>(steps_after))
    return 0.0;
  const double h = relaxed_->hFF(s);
  if (h == RelaxedHeuristic::kInfinity)
    return 0.0;
  return task_->domain().goal.reward * std::pow(discount_, h);
}

Decision UctPlanner::searchWithHeuristic(const State& state, const Budget& budget, int horizon,
                                         bool& reward_seen) {
  Decision d;
  const std::size_t episodes = sampleBudget(budget);
  const double c = c_, gamma = discount_, noise_scaling = noise_scaling_;
  const double goal_reward = task_->domain().goal.reward;
  util::Stopwatch clock;

  // levels 0 .. horizon; a node at the horizon is never expanded, only valued
  std::vector<std::unordered_map<State, Node, relational::StateHash>> tree(
      static_cast<std::size_t>(horizon) + 1);
  auto node = [&](int depth, const State& s, bool& fresh) -> Node& {
    auto& level = tree[static_cast<std::size_t>(depth)];
    auto it = level.find(s);
    fresh = it == level.end();
    if (!fresh)
      return it->second;
    Node made;
    made.terminal = task_->isGoal(s);
    if (!made.terminal) {
      made.actions = task_->applicableActions(s);
      for (std::size_t i = made.actions.size(); i > 1; --i)
        std::swap(made.actions[i - 1], made.actions[rng_.below(i)]);
      const std::size_t k = made.actions.size();
      made.q.assign(k, 0.0);
      made.reward.assign(k, 0.0);
      made.n.assign(k, 0);
      made.successors.resize(k);
      // the steps the trial has after this state (0: no end known)
      const auto at = static_cast<std::size_t>(depth);
      const bool bounded = budget.steps_left > 0, out_of_steps = bounded && budget.steps_left <= at;
      made.leaf = k == 0 || out_of_steps ? 0.0 : leafValue(s, bounded ? budget.steps_left - at : 0);
    }
    return level.emplace(s, std::move(made)).first->second;
  };

  bool fresh = false;
  Node& root = node(0, state, fresh);
  if (root.actions.empty()) {
    d.status = DecisionStatus::NoApplicableAction;
    d.reason = "no action is covered by a rule that changes something";
    return d;
  }
  reward_seen = false;  // some leaf or episode promised the goal or a reward
  struct Step {
    Node* node;
    std::size_t choice;
  };
  std::vector<Step> path;
  std::size_t used = 0;
  for (; used < episodes; ++used) {
    if (used > 0 && clock.seconds() > budget.seconds)
      break;
    path.clear();
    Node* nd = &root;
    State s = state;
    for (int depth = 0; depth < horizon && !nd->terminal && !nd->actions.empty(); ++depth) {
      const std::size_t choice =
          nd->tried < nd->actions.size() ? nd->tried++ : ucb1(nd->q, nd->n, nd->visits, c);
      Transition t = sim_.sample(s, task_->actions()[nd->actions[choice]], rng_);
      const bool goal = task_->isGoal(t.next);
      reward_seen = reward_seen || goal || t.reward > 0.0;
      nd->reward[choice] += t.reward + (goal ? goal_reward : 0.0);
      Node& next = node(depth + 1, t.next, fresh);
      auto& succ = nd->successors[choice];
      auto it = std::find_if(succ.begin(), succ.end(),
                             [&](const Successor& x) { return x.node == &next; });
      if (it == succ.end())
        succ.push_back({&next, 1, t.noise});
      else
        ++it->count;
      path.push_back({nd, choice});
      nd = &next;
      s = std::move(t.next);
      if (fresh)
        break;  // a new node: valued by the heuristic, expanded by a later episode
    }
    reward_seen = reward_seen || nd->value() > 0.0;
    // the values along the path, from its end (MaxUCT: Q(s,a) = mean reward + gamma * the
    // sampled successors' values, weighed by their counts)
    for (std::size_t i = path.size(); i-- > 0;) {
      Node& at = *path[i].node;
      const std::size_t a = path[i].choice;
      ++at.visits;
      const std::size_t k = ++at.n[a];
      double future = 0.0;
      for (const Successor& x : at.successors[a])
        future += static_cast<double>(x.count) * (x.noise ? noise_scaling : 1.0) * x.node->value();
      at.q[a] = (at.reward[a] + gamma * future) / static_cast<double>(k);
    }
  }
  Decision chosen =
      rootDecision(root.actions, root.q, root.n, reward_seen,
                   "no episode of " + std::to_string(horizon) +
                       " steps reached the goal or a state from which the determinization "
                       "reaches it (" +
                       std::to_string(used) + " episodes)");
  chosen.samples = used;
  return chosen;
}

}  // namespace nidplan::planning
