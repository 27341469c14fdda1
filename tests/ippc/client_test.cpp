// A whole IPPC session against the in-test server (test_server.h) on triangle tireworld p01:
// the client's records equal the server's counts, errors end rounds as the protocol says, a
// refused problem and a silent server give clean errors.

#include "nidplan/ippc/client.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "nidplan/planning/registry.h"
#include "nidplan/relational/io/ppddl.h"
#include "nidplan/relational/io/ppddl_to_nid.h"
#include "test_server.h"
#include "tireworld_fixture.h"

namespace {

using namespace nidplan;
using ippc_test::ServerConfig;
using ippc_test::TestServer;

using nidplan::ippc_test::kP01;
using nidplan::ippc_test::tireworld;
using nidplan::ippc_test::Tireworld;

// Chooses the actions of a fixed script in turn ("" = choose nothing), whatever the state.
class ScriptedPlanner : public planning::Planner {
 public:
  ScriptedPlanner(const planning::PlanningTask& task, std::vector<std::string> script)
      : Planner(task), script_(std::move(script)) {}
  std::string name() const override { return "scripted"; }
  planning::Decision decide(const planning::State&, const planning::Budget&) override {
    planning::Decision d;
    const std::string& next = script_[calls_++ % script_.size()];
    if (next.empty()) {
      d.status = planning::DecisionStatus::NoApplicableAction;
      d.reason = "the script says so";
      return d;
    }
    for (const auto& a : task().actions())
      if (task().actionName(a) == next) {
        d.status = planning::DecisionStatus::Chosen;
        d.action = a;
      }
    if (!d.action)
      throw std::logic_error("no action " + next);
    return d;
  }

 private:
  std::vector<std::string> script_;
  std::size_t calls_ = 0;
};

struct Client {
  const Tireworld& t = tireworld();
  planning::PlanningTask task{t.problem.domain};
  ippc::StateMapping mapping{t.problem, ippc::staticPredicates(t.ppddl, t.problem)};
  ippc::ClientSettings settings;
  Client() {
    settings.client_name = "nidplan-test";
    settings.problem = "p01";
    settings.seed = 11;
    settings.io_timeout_seconds = 10;
  }
  ippc::SessionResult run(int port, planning::Planner& planner) {
    ippc::Connection c = ippc::Connection::open("127.0.0.1", port, 5.0);
    return ippc::runSession(c, mapping, planner, settings);
  }
};

void expectMatchesServer(const ippc::SessionResult& r, const ippc_test::ServerLog& log,
                         int rounds) {
  EXPECT_EQ(log.failure, "");
  EXPECT_TRUE(log.client_closed);
  EXPECT_EQ(r.setting.rounds, rounds);
  ASSERT_EQ(r.rounds.size(), log.rounds.size());
  ASSERT_EQ(static_cast<int>(r.rounds.size()), rounds);
  int successes = 0;
  for (std::size_t i = 0; i < r.rounds.size(); ++i) {
    SCOPED_TRACE("round " + std::to_string(i + 1));
    EXPECT_EQ(r.rounds[i].round, static_cast<int>(i) + 1);
    EXPECT_EQ(r.rounds[i].goal_reached, log.rounds[i].goal);
    EXPECT_EQ(r.rounds[i].turns_used, log.rounds[i].turns_used);
    EXPECT_EQ(r.rounds[i].reward, log.rounds[i].metric);
    EXPECT_EQ(r.rounds[i].error, log.rounds[i].error);
    EXPECT_EQ(r.rounds[i].time_spent_ms, 3);
    successes += log.rounds[i].goal ? 1 : 0;
  }
  EXPECT_EQ(successes, log.successes);
  EXPECT_EQ(r.summary.rounds, rounds);
  EXPECT_EQ(r.summary.successes, log.successes);
  EXPECT_EQ(r.summary.failed, rounds - log.successes);
  ASSERT_TRUE(r.summary.metric_average.has_value());
  EXPECT_EQ(*r.summary.metric_average, std::stod(log.metric_average));
  EXPECT_NEAR(*r.summary.metric_average, log.metric_total / rounds, 1e-4 * 100);
  ASSERT_EQ(r.summary.turn_average.has_value(), log.successes > 0);
  if (log.successes > 0) {
    EXPECT_EQ(*r.summary.turn_average, std::stod(log.turn_average));
  }
}

TEST(IppcClient, ASessionWithAPlannerMatchesTheServersCounts) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  Client c;
  ServerConfig cfg;
  cfg.rounds = 6;
  cfg.turns = 12;
  TestServer server(c.t.problem, cfg);
  auto planner = planning::makePlanner("random", c.task);
  const ippc::SessionResult r = c.run(server.port(), *planner);
  const ippc_test::ServerLog& log = server.join();
  expectMatchesServer(r, log, 6);
  EXPECT_EQ(log.client_name, "nidplan-test");
  EXPECT_EQ(log.problem, "p01");
  for (const ippc::RoundRecord& round : r.rounds) {
    // every action the random planner sends is applicable, so each one is a turn, and a
    // round ends at the goal, at the turn limit, or with <done/> at a dead end
    if (round.end == "done") {
      EXPECT_EQ(static_cast<int>(round.actions.size()), round.turns_used);
      EXPECT_EQ(round.planner_status, "no-applicable-action");
    } else {
      EXPECT_EQ(static_cast<int>(round.actions.size()), round.turns_used);
      EXPECT_TRUE(round.end == "goal" || round.end == "turn-limit") << round.end;
      EXPECT_EQ(round.end == "goal", round.goal_reached);
      if (round.end == "turn-limit") {
        EXPECT_EQ(round.turns_used, 12);
      }
    }
    EXPECT_EQ(round.seed, util::Rng::derive(11, static_cast<std::uint64_t>(round.round)));
  }
  // the client's messages are compact: no white space anywhere
  EXPECT_EQ(log.received.find_first_of(" \n\t\r"), std::string::npos);
}

TEST(IppcClient, TheSameSeedSendsTheSameActions) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  std::vector<std::vector<std::string>> runs;
  for (int k = 0; k < 2; ++k) {
    Client c;
    ServerConfig cfg;
    cfg.rounds = 3;
    TestServer server(c.t.problem, cfg);
    auto planner = planning::makePlanner("random", c.task);
    const ippc::SessionResult r = c.run(server.port(), *planner);
    std::vector<std::string> actions;
    for (const auto& round : r.rounds)
      actions.insert(actions.end(), round.actions.begin(), round.actions.end());
    runs.push_back(actions);
  }
  EXPECT_FALSE(runs[0].empty());
  EXPECT_EQ(runs[0], runs[1]);
}

TEST(IppcClient, ADisabledActionEndsTheRound) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  Client c;
  ServerConfig cfg;
  cfg.rounds = 2;
  TestServer server(c.t.problem, cfg);
  // changetire needs a spare, which the car does not have yet
  ScriptedPlanner planner(c.task, {"move_car(l_1_1 l_1_2)", "changetire()"});
  const ippc::SessionResult r = c.run(server.port(), planner);
  const ippc_test::ServerLog& log = server.join();
  expectMatchesServer(r, log, 2);
  for (const ippc::RoundRecord& round : r.rounds) {
    EXPECT_EQ(round.end, "disabled action");
    EXPECT_EQ(round.error, "disabled action \"(changetire)\"");
    EXPECT_EQ(round.turns_used, 1);
    EXPECT_FALSE(round.goal_reached);
    EXPECT_EQ(round.actions, (std::vector<std::string>{"(move-car l-1-1 l-1-2)", "(changetire)"}));
  }
  EXPECT_EQ(r.summary.successes, 0);
  EXPECT_EQ(r.summary.failed, 2);
  EXPECT_FALSE(r.summary.turn_average.has_value());
  const std::string round_messages =
      "<round-request/><act><action><name>move-car</name><term>l-1-1</term><term>l-1-2</term>"
      "</action></act><act><action><name>changetire</name></action></act>";
  EXPECT_EQ(log.received,
            "<session-request><name>nidplan-test</name><problem>p01</problem></session-request>" +
                round_messages + round_messages);
}

TEST(IppcClient, ABadActionEndsTheRound) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  Client c;
  ServerConfig cfg;
  cfg.rounds = 2;
  cfg.unknown_action = "move-car";
  TestServer server(c.t.problem, cfg);
  ScriptedPlanner planner(c.task, {"move_car(l_1_1 l_2_1)"});
  const ippc::SessionResult r = c.run(server.port(), planner);
  expectMatchesServer(r, server.join(), 2);
  for (const ippc::RoundRecord& round : r.rounds) {
    EXPECT_EQ(round.end, "bad action");
    EXPECT_EQ(round.error, "bad action \"(move-car l-1-1 l-2-1)\"");
    EXPECT_EQ(round.turns_used, 0);
  }
}

TEST(IppcClient, ThePlannerChoosingNothingSendsDone) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  Client c;
  ServerConfig cfg;
  cfg.rounds = 1;
  TestServer server(c.t.problem, cfg);
  ScriptedPlanner planner(c.task, {""});
  const ippc::SessionResult r = c.run(server.port(), planner);
  const ippc_test::ServerLog& log = server.join();
  expectMatchesServer(r, log, 1);
  ASSERT_EQ(r.rounds.size(), 1u);
  EXPECT_EQ(r.rounds[0].end, "done");
  EXPECT_EQ(r.rounds[0].turns_used, 0);
  EXPECT_EQ(r.rounds[0].reason, "the script says so");
  EXPECT_EQ(log.received,
            "<session-request><name>nidplan-test</name><problem>p01</problem></session-request>"
            "<round-request/><done/>");
}

TEST(IppcClient, TheServerEnforcesTheTurnLimit) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  Client c;
  ServerConfig cfg;
  cfg.rounds = 2;
  cfg.turns = 1;
  TestServer server(c.t.problem, cfg);
  ScriptedPlanner planner(c.task, {"move_car(l_1_1 l_1_2)"});
  const ippc::SessionResult r = c.run(server.port(), planner);
  expectMatchesServer(r, server.join(), 2);
  for (const ippc::RoundRecord& round : r.rounds) {
    EXPECT_EQ(round.end, "turn-limit");
    EXPECT_EQ(round.turns_used, 1);
    EXPECT_EQ(round.actions.size(), 1u);
  }
}

TEST(IppcClient, NoTimeLeftMeansNoTurns) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  Client c;
  ServerConfig cfg;
  cfg.rounds = 2;
  cfg.allowed_time_ms = 0;
  TestServer server(c.t.problem, cfg);
  ScriptedPlanner planner(c.task, {"move_car(l_1_1 l_1_2)"});
  const ippc::SessionResult r = c.run(server.port(), planner);
  expectMatchesServer(r, server.join(), 2);
  for (const ippc::RoundRecord& round : r.rounds) {
    EXPECT_EQ(round.end, "time-limit");
    EXPECT_EQ(round.turns_used, 0);
    EXPECT_TRUE(round.actions.empty());
    ASSERT_TRUE(round.time_left_ms.has_value());
    EXPECT_EQ(*round.time_left_ms, 0);
  }
}

TEST(IppcClient, AnEmptyProblemNameIsRefusedBeforeSending) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  Client c;
  c.settings.problem = "";
  TestServer server(c.t.problem, ServerConfig{});
  ScriptedPlanner planner(c.task, {""});
  EXPECT_THROW(c.run(server.port(), planner), util::InputError);
  EXPECT_EQ(server.join().received, "");
}

TEST(IppcClient, AnUnknownProblemIsACleanError) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  Client c;
  c.settings.problem = "nope";
  TestServer server(c.t.problem, ServerConfig{});
  ScriptedPlanner planner(c.task, {""});
  try {
    c.run(server.port(), planner);
    FAIL() << "no error";
  } catch (const util::InputError& e) {
    EXPECT_EQ(std::string(e.what()), "127.0.0.1:" + std::to_string(server.port()) +
                                         ": the server refused the problem: bad problem \"nope\"");
  }
  const ippc_test::ServerLog& log = server.join();
  EXPECT_EQ(log.problem, "nope");
  EXPECT_TRUE(log.client_closed);
}

TEST(IppcClient, AServerThatStopsAnsweringTimesOut) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  Client c;
  c.settings.io_timeout_seconds = 0.3;
  ServerConfig cfg;
  cfg.silent_after_init = true;
  TestServer server(c.t.problem, cfg);
  ScriptedPlanner planner(c.task, {""});
  try {
    c.run(server.port(), planner);
    FAIL() << "no error";
  } catch (const util::IoError& e) {
    EXPECT_EQ(std::string(e.what()), "127.0.0.1:" + std::to_string(server.port()) +
                                         ": timed out: no message from the server within 0.3 s");
  }
  EXPECT_TRUE(server.join().client_closed);
}

TEST(IppcClient, AServerThatClosesMidMessageIsAnError) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  Client c;
  ServerConfig cfg;
  cfg.close_mid_state = true;
  TestServer server(c.t.problem, cfg);
  ScriptedPlanner planner(c.task, {""});
  try {
    c.run(server.port(), planner);
    FAIL() << "no error";
  } catch (const util::IoError& e) {
    EXPECT_EQ(std::string(e.what()), "127.0.0.1:" + std::to_string(server.port()) +
                                         ": the server closed the connection in the middle of "
                                         "a message");
  }
}

std::string brokenServerError(const std::string& raw_round) {
  Client c;
  ServerConfig cfg;
  cfg.raw_round = raw_round;
  TestServer server(c.t.problem, cfg);
  ScriptedPlanner planner(c.task, {"move_car(l_1_1 l_1_2)"});
  try {
    c.run(server.port(), planner);
  } catch (const util::InputError& e) {
    std::string what = e.what();
    const std::string endpoint = "127.0.0.1:" + std::to_string(server.port());
    if (what.rfind(endpoint, 0) == 0)
      what = "SERVER" + what.substr(endpoint.size());
    return what;
  }
  return "no error";
}

TEST(IppcClient, AServerThatBreaksTheProtocolIsAnInputError) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  const std::string init = "<round-init><round>1</round></round-init>\n";
  EXPECT_EQ(brokenServerError(init + "<banana/>\n"), "SERVER: unexpected <banana> in round 1");
  EXPECT_EQ(brokenServerError(init + "<state><atom></state>\n"),
            "SERVER:3:14: malformed XML: expected </atom> (opened at 3:8), found </state>");
  EXPECT_EQ(brokenServerError("<end-round/>\n"),
            "SERVER: expected <round-init> for round 1, got <end-round>");
  EXPECT_EQ(brokenServerError(init + "<end-round><turns-used>x</turns-used></end-round>\n"),
            "SERVER: <turns-used> in <end-round> is \"x\", not an integer");
  EXPECT_EQ(
      brokenServerError(init + "<error>disabled action \"(a)\"</error>\n<error>again</error>\n"),
      "SERVER: a second <error> in round 1: again");
  EXPECT_EQ(brokenServerError(init + "<state><atom><predicate>flying</predicate></atom></state>\n"),
            "server state: unknown predicate \"flying\" in (flying)");
}

TEST(IppcClient, NoServerListeningIsAConnectionError) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  // a port that was just free: bind, read its number, close
  int port = 0;
  {
    Tireworld const& t = tireworld();
    TestServer probe(t.problem, ServerConfig{});
    port = probe.port();
    ippc::Connection::open("127.0.0.1", port, 5.0).close();  // lets the probe finish
  }
  try {
    ippc::Connection::open("127.0.0.1", port, 5.0);
    FAIL() << "no error";
  } catch (const util::IoError& e) {
    EXPECT_EQ(std::string(e.what()),
              "127.0.0.1:" + std::to_string(port) + ": cannot connect: Connection refused");
  }
  EXPECT_THROW(ippc::Connection::open("127.0.0.1", 0, 1.0), util::IoError);
}

}  // namespace
