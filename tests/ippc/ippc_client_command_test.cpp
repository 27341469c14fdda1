// `nidplan ippc-client` as a user runs it, against the in-test server: output, JSON, and the
// documented exit codes.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "nidplan/relational/io/ppddl.h"
#include "nidplan/relational/io/ppddl_to_nid.h"
#include "support/ippc_problems.h"
#include "support/run_nidplan.h"
#include "test_server.h"

namespace {

using namespace nidplan;

const std::string kP01 = nidplan::testing::ippcFile("ippc2008/triangle-tireworld/p01.pddl");

using nidplan::testing::CommandResult;
CommandResult nidplanRun(const std::string& args) {
  return nidplan::testing::runNidplan(args);
}

const relational::io::ConvertedProblem& p01() {
  static const relational::io::ConvertedProblem c = [] {
    auto [d, p] = relational::io::ppddl::readPpddl(kP01, "");
    return relational::io::convertToNid(d, p);
  }();
  return c;
}

TEST(IppcClientCommand, JsonResultsMatchTheServerAndTheExitCode) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  ippc_test::ServerConfig cfg;
  cfg.rounds = 4;
  cfg.turns = 12;
  ippc_test::TestServer server(p01(), cfg);
  const CommandResult r =
      nidplanRun("ippc-client " + kP01 + " --port " + std::to_string(server.port()) +
                 " --planner random --seed 5 --name cli --json");
  const ippc_test::ServerLog& log = server.join();
  EXPECT_EQ(log.failure, "");
  EXPECT_EQ(log.client_name, "cli");
  EXPECT_EQ(log.problem, "p01");  // the name inside the file
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["planner"], "random");
  EXPECT_EQ(j["setting"]["rounds"], 4);
  EXPECT_EQ(j["setting"]["allowed_turns"], 12);
  ASSERT_EQ(j["rounds"].size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(j["rounds"][i]["goal_reached"].get<bool>(), log.rounds[i].goal);
    EXPECT_EQ(j["rounds"][i]["turns_used"].get<int>(), log.rounds[i].turns_used);
    EXPECT_EQ(j["rounds"][i]["reward"].get<double>(), log.rounds[i].metric);
  }
  EXPECT_DOUBLE_EQ(j["summary"]["mean_reward"].get<double>(), log.metric_total / 4);
  EXPECT_EQ(j["summary"]["successes"], log.successes);
  EXPECT_EQ(j["summary"]["failed"], 4 - log.successes);
  EXPECT_EQ(r.code, log.successes == 4 ? 0 : 1);
}

TEST(IppcClientCommand, PrintsARoundLineEachAndASummaryTable) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  ippc_test::ServerConfig cfg;
  cfg.rounds = 2;
  cfg.turns = 1;  // one move cannot reach l-1-3: every round fails at the turn limit
  ippc_test::TestServer server(p01(), cfg);
  const CommandResult r = nidplanRun("ippc-client " + kP01 + " --port " +
                                     std::to_string(server.port()) + " --planner random");
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.out.find("round 1: goal NOT reached after 1 turn, 3 ms, reward 0 (turn-limit)\n"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("round 2: goal NOT reached after 1 turn"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("metric-average"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("random           2          0       2               0             -"),
            std::string::npos)
      << r.out;
}

TEST(IppcClientCommand, AnUnknownProblemExitsWithTheInputErrorCode) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  ippc_test::TestServer server(p01(), ippc_test::ServerConfig{});
  const CommandResult r = nidplanRun("ippc-client " + kP01 + " --port " +
                                     std::to_string(server.port()) + " --problem nope");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err, "127.0.0.1:" + std::to_string(server.port()) +
                       ": the server refused the problem: bad problem \"nope\"\n");
}

TEST(IppcClientCommand, BadInputExitsWithTheInputErrorCode) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  EXPECT_EQ(nidplanRun("ippc-client " + kP01).code, 2);  // no --port
  const CommandResult missing = nidplanRun("ippc-client /nonexistent/p.pddl --port 1");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.err.find("/nonexistent/p.pddl"), std::string::npos) << missing.err;
}

}  // namespace
