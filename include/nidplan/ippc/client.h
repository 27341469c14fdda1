#pragma once
// An IPPC client session (mdpsim's XML protocol, docs/planners.md): request a session
// for a problem, then round after round let the planner choose the actions for the states the
// server sends, until the server ends the round; then read the session's summary.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "nidplan/ippc/connection.h"
#include "nidplan/ippc/state_mapping.h"
#include "nidplan/planning/planner.h"

namespace nidplan::ippc {

struct ClientSettings {
  std::string client_name = "nidplan";
  std::string problem;  // the problem's name on the server
  std::uint64_t seed = 1234;
  /// Per decision; its seconds are also capped at the session's time left (<round-init>).
  planning::Budget budget;
  /// How long to wait for any one server message (and to send one).
  double io_timeout_seconds = 60.0;
};

/// <session-init>
struct SessionSetting {
  std::string session_id;
  int rounds = 0;
  long long allowed_time_ms = 0;  // for the whole session
  int allowed_turns = 0;          // per round
};

struct RoundRecord {
  int round = 0;  // as the server numbers it
  std::uint64_t seed = 0;
  std::optional<long long> time_left_ms;  // from <round-init>: the session's time left
  // from <end-round>
  bool goal_reached = false;
  int turns_used = 0;
  long long time_spent_ms = 0;
  double reward = 0.0;  // the reward fluent in the final state
  // the client's side
  std::vector<std::string> actions;  // sent, as "(name args)"
  /// Why the round ended: "goal", "turn-limit" (the server stopped sending states), "done"
  /// (the planner chose nothing and the client sent <done/>), "disabled action" or
  /// "bad action" (the server's error ended it).
  std::string end;
  std::string error;              // the server's <error> text, if any
  std::string planner_status;     // the planner's DecisionStatus when it chose nothing
  std::string reason;             // the planner's reason
  double decision_seconds = 0.0;  // summed over the round's decisions
};

/// <end-session>
struct SessionSummary {
  int rounds = 0;
  int successes = 0;
  int failed = 0;
  std::optional<double> time_average;  // over the successful rounds (ms); absent if none
  std::optional<double> turn_average;  // over the successful rounds; absent if none
  std::optional<double> metric_average;
};

struct SessionResult {
  SessionSetting setting;
  std::vector<RoundRecord> rounds;
  SessionSummary summary;
};

/// Runs a whole session on `connection`. InputError before anything is sent if the client or
/// problem name is empty (mdpsim would silently drop such a request). The planner is seeded per
/// round with Rng::derive(settings.seed, round). `after_round` (optional) is called after each
/// round. Throws util::InputError when the server refuses the problem (<error>bad problem ...) or
/// breaks the protocol, util::IoError on socket errors and timeouts.
SessionResult runSession(Connection& connection, const StateMapping& mapping,
                         planning::Planner& planner, const ClientSettings& settings,
                         const std::function<void(const RoundRecord&)>& after_round = {});

}  // namespace nidplan::ippc
