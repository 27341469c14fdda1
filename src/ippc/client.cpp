#include "nidplan/ippc/client.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>

#include "nidplan/util/stopwatch.h"

namespace nidplan::ippc {

namespace {

bool startsWith(const std::string& s, const char* prefix) {
  return s.rfind(prefix, 0) == 0;
}

class Session {
 public:
  Session(Connection& c, const StateMapping& m, planning::Planner& p, const ClientSettings& s)
      : c_(c), mapping_(m), planner_(p), settings_(s) {}

  SessionResult run(const std::function<void(const RoundRecord&)>& after_round);

 private:
  [[noreturn]] void protocolError(const std::string& message) const {
    throw util::InputError(util::SourceLocation{c_.endpoint(), 0, 0}, message);
  }
  xml::Element receive() { return c_.receive(settings_.io_timeout_seconds); }
  void send(const xml::Element& e) { c_.send(e, settings_.io_timeout_seconds); }

  // The server's <error> outside a round: the session is over.
  [[noreturn]] void sessionError(const xml::Element& e) const {
    const std::string text = e.trimmedText();
    if (startsWith(text, "bad problem"))
      protocolError("the server refused the problem: " + text);
    protocolError("the server sent an error: " + text);
  }
  long long integer(const xml::Element& e, const std::string& child) const {
    if (!e.has(child))
      protocolError("<" + e.name + "> from the server has no <" + child + ">");
    const std::string t = e.childText(child);
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(t.c_str(), &end, 10);
    if (t.empty() || end != t.c_str() + t.size() || errno == ERANGE)
      protocolError("<" + child + "> in <" + e.name + "> is \"" + t + "\", not an integer");
    return v;
  }
  double number(const xml::Element& e, const std::string& child) const {
    if (!e.has(child))
      protocolError("<" + e.name + "> from the server has no <" + child + ">");
    try {
      return parseNumber(e.childText(child), "<" + child + "> in <" + e.name + ">");
    } catch (const util::InputError& err) {
      protocolError(err.message());
    }
  }
  int smallInteger(const xml::Element& e, const std::string& child) const {
    const long long v = integer(e, child);
    if (v < -2147483647LL || v > 2147483647LL)
      protocolError("<" + child + "> in <" + e.name + "> is out of range");
    return static_cast<int>(v);
  }

  SessionSetting readSessionInit(const xml::Element& e) const;
  SessionSummary readEndSession(const xml::Element& e) const;
  RoundRecord playRound(int round, bool& session_over, SessionSummary& summary);

  Connection& c_;
  const StateMapping& mapping_;
  planning::Planner& planner_;
  const ClientSettings& settings_;
  SessionSetting setting_;
};

SessionSetting Session::readSessionInit(const xml::Element& e) const {
  if (e.name == "error")
    sessionError(e);
  if (e.name != "session-init")
    protocolError("expected <session-init> from the server, got <" + e.name + ">");
  const xml::Element* s = e.child("setting");
  if (s == nullptr)
    protocolError("<session-init> from the server has no <setting>");
  SessionSetting out;
  out.session_id = e.has("sessionID") ? e.childText("sessionID") : std::string();
  out.rounds = smallInteger(*s, "rounds");
  out.allowed_time_ms = integer(*s, "allowed-time");
  out.allowed_turns = smallInteger(*s, "allowed-turns");
  if (out.rounds < 0)
    protocolError("<rounds> in <session-init> is negative");
  return out;
}

SessionSummary Session::readEndSession(const xml::Element& e) const {
  SessionSummary out;
  out.rounds = smallInteger(e, "rounds");
  const xml::Element* goals = e.child("goals");
  if (goals == nullptr)
    protocolError("<end-session> from the server has no <goals>");
  out.failed = smallInteger(*goals, "failed");
  const xml::Element* reached = goals->child("reached");
  if (reached == nullptr)
    protocolError("<goals> in <end-session> has no <reached>");
  out.successes = smallInteger(*reached, "successes");
  if (reached->has("time-average"))
    out.time_average = number(*reached, "time-average");
  if (reached->has("turn-average"))
    out.turn_average = number(*reached, "turn-average");
  if (e.has("metric-average"))
    out.metric_average = number(e, "metric-average");
  return out;
}

RoundRecord Session::playRound(int round, bool& session_over, SessionSummary& summary) {
  RoundRecord r;
  r.round = round;
  send(xml::Element("round-request"));
  const xml::Element init = receive();
  if (init.name == "end-session") {
    // the server ends the session early (mdpsim does not, but the protocol allows it)
    session_over = true;
    summary = readEndSession(init);
    return r;
  }
  if (init.name == "error")
    sessionError(init);
  if (init.name != "round-init")
    protocolError("expected <round-init> for round " + std::to_string(round) + ", got <" +
                  init.name + ">");
  if (init.has("round"))
    r.round = smallInteger(init, "round");
  if (init.has("time-left"))
    r.time_left_ms = integer(init, "time-left");
  const util::Stopwatch round_clock;
  r.seed = util::Rng::derive(settings_.seed, static_cast<std::uint64_t>(round));
  planning::Round where;
  where.index = static_cast<std::size_t>(std::max(0, round - 1));
  where.left = static_cast<std::size_t>(std::max(1, setting_.rounds - round + 1));
  if (r.time_left_ms)
    where.seconds_left = static_cast<double>(*r.time_left_ms) / 1000.0;
  planner_.beginRound(where);
  planner_.seed(r.seed);

  // The server sends at most one state per turn, and one more when the turn limit is not the
  // reason the round ends; more is a broken server, not a reason to loop on.
  const long long max_states = std::max(0, setting_.allowed_turns) + 1LL;
  long long states = 0;
  bool ending = false;  // after <done/> or an <error>, only <end-round> may come
  while (true) {
    const xml::Element m = receive();
    if (m.name == "state") {
      if (ending)
        protocolError("a <state> after the round ended (" + r.end + ")");
      if (++states > max_states)
        protocolError("more states in round " + std::to_string(r.round) + " than its " +
                      std::to_string(setting_.allowed_turns) + " turns");
      const ServerState s = mapping_.toState(m);
      util::Stopwatch clock;
      planning::Budget budget = settings_.budget;
      if (r.time_left_ms) {
        // past the session's time the server ends the round anyway: do not think beyond it
        const double left = static_cast<double>(*r.time_left_ms) / 1000.0 - round_clock.seconds();
        budget.seconds = std::min(budget.seconds, std::max(left, 0.001));
      }
      const planning::Decision d = planner_.decide(s.state, budget);
      r.decision_seconds += clock.seconds();
      if (d.status == planning::DecisionStatus::Chosen && d.action) {
        send(mapping_.actMessage(*d.action));
        r.actions.push_back(mapping_.actionText(*d.action));
      } else {
        send(xml::Element("done"));
        r.end = "done";
        r.planner_status = planning::toString(d.status);
        r.reason = d.reason;
        ending = true;
      }
    } else if (m.name == "error") {
      if (!r.error.empty())  // one error ends the round; a stream of them is a broken server
        protocolError("a second <error> in round " + std::to_string(r.round) + ": " +
                      m.trimmedText());
      r.error = m.trimmedText();
      if (startsWith(r.error, "bad problem"))
        sessionError(m);
      r.end = startsWith(r.error, "disabled action") ? "disabled action"
              : startsWith(r.error, "bad action")    ? "bad action"
                                                     : "error";
      ending = true;
    } else if (m.name == "end-round") {
      r.goal_reached = m.has("goal-reached");
      r.turns_used = smallInteger(m, "turns-used");
      r.time_spent_ms = integer(m, "time-spent");
      if (const xml::Element* final_state = m.child("state"))
        r.reward = mapping_.toState(*final_state).reward;
      if (r.end.empty())
        r.end = r.goal_reached                           ? "goal"
                : r.turns_used >= setting_.allowed_turns ? "turn-limit"
                                                         : "time-limit";
      return r;
    } else if (m.name == "end-session") {
      session_over = true;
      summary = readEndSession(m);
      if (r.end.empty())
        r.end = "session ended";
      return r;
    } else {
      protocolError("unexpected <" + m.name + "> in round " + std::to_string(r.round));
    }
  }
}

SessionResult Session::run(const std::function<void(const RoundRecord&)>& after_round) {
  SessionResult out;
  if (settings_.client_name.empty() || settings_.problem.empty())
    throw util::InputError("the client name and the problem name must not be empty");
  xml::Element request("session-request");
  request.add("name", settings_.client_name);
  request.add("problem", settings_.problem);
  send(request);
  setting_ = readSessionInit(receive());
  out.setting = setting_;
  bool session_over = false;
  for (int round = 1; round <= setting_.rounds && !session_over; ++round) {
    RoundRecord r = playRound(round, session_over, out.summary);
    if (r.end.empty())
      break;  // the session ended before the round began
    if (after_round)
      after_round(r);
    out.rounds.push_back(std::move(r));
  }
  if (!session_over) {
    const xml::Element end = receive();
    if (end.name == "error")
      sessionError(end);
    if (end.name != "end-session")
      protocolError("expected <end-session> after the last round, got <" + end.name + ">");
    out.summary = readEndSession(end);
  }
  // the server never closes: the client does, once the session is over
  c_.close();
  return out;
}

}  // namespace

SessionResult runSession(Connection& connection, const StateMapping& mapping,
                         planning::Planner& planner, const ClientSettings& settings,
                         const std::function<void(const RoundRecord&)>& after_round) {
  return Session(connection, mapping, planner, settings).run(after_round);
}

}  // namespace nidplan::ippc
