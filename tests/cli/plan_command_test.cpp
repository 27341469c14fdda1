// The nidplan program as a user runs it: output, JSON, and the documented exit codes.

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "support/ippc_problems.h"
#include "support/libprada_checks.h"
#include "support/run_nidplan.h"

namespace {

using nidplan::testing::CommandResult;
const auto run = nidplan::testing::runNidplan;

const std::string kDomains = std::string(NIDPLAN_SOURCE_DIR) + "/domains/";
const std::string kData = std::string(NIDPLAN_TEST_DATA) + "/";

}  // namespace

TEST(PlanCommand, JsonResultsMatchTheSummaryAndTheExitCode) {
  const CommandResult r = run("plan " + kDomains + "robot_table --trials 5 --seed 3 --json");
  ASSERT_TRUE(r.code == 0 || r.code == 1) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["planner"], "prada");
  EXPECT_EQ(j["parameters"]["horizon"], 4);
  EXPECT_EQ(j["trials"].size(), 5u);
  std::size_t successes = 0;
  for (const auto& t : j["trials"]) {
    successes += t["success"].get<bool>() ? 1 : 0;
    for (const auto& s : t["steps"]) {
      const std::string a = s["action"];
      EXPECT_TRUE(a.rfind("graspCylinder(", 0) == 0 || a.rfind("placeCylinder(", 0) == 0 ||
                  a == "homing()")
          << a;
    }
  }
  EXPECT_EQ(j["summary"]["successes"], successes);
  EXPECT_EQ(r.code, successes == 5 ? 0 : 1);
}

// One numbering: the JSON's outcome of a step is the text's "outcome k" (from 1), null for
// noise, step by step in the same seeded trials.
TEST(PlanCommand, JsonAndTextNumberOutcomesAlike) {
  const std::string call = "plan " + kDomains + "robot_table --trials 3 --seed 5";
  const CommandResult text = run(call);
  const CommandResult j = run(call + " --json");
  const auto result = nlohmann::json::parse(j.out);
  std::vector<std::string> from_text, from_json;
  std::istringstream lines(text.out);
  for (std::string line; std::getline(lines, line);) {
    const std::size_t at = line.find(" outcome ");
    if (at != std::string::npos)
      from_text.push_back(line.substr(at + 9, line.find(' ', at + 9) - at - 9));
    else if (line.find(" noise ") != std::string::npos)
      from_text.push_back("noise");
  }
  for (const auto& trial : result["trials"])
    for (const auto& step : trial["steps"])
      from_json.push_back(step["outcome"].is_null() ? "noise"
                                                    : std::to_string(step["outcome"].get<int>()));
  ASSERT_FALSE(from_text.empty()) << text.out;
  EXPECT_EQ(from_json, from_text);
  EXPECT_NE(std::find(from_json.begin(), from_json.end(), "1"), from_json.end());
}

// When PRADA gives up (deepening off) it says what it saw and what would help; the threshold it
// suggests does let it choose, and so do the deepening defaults, which lower it themselves.
TEST(PlanCommand, PradaGivingUpSaysWhatWouldHelp) {
  const std::string call = "plan " + kDomains + "robot_table --trials 1 --max-steps 3";
  const CommandResult deepening = run(call + " --set reward_threshold=0.9");
  EXPECT_NE(deepening.out.find("    1. "), std::string::npos) << deepening.out;
  const CommandResult stuck = run(call + " --set reward_threshold=0.9 --set deepen=0");
  EXPECT_EQ(stuck.code, 1);
  EXPECT_NE(stuck.out.find("no-sensible-action: no sampled sequence of 4 steps raises P(goal) or "
                           "the reward by more than the reward_threshold 0.9 (500 samples; the "
                           "best raised P(goal) by "),
            std::string::npos)
      << stuck.out;
  const std::string key = "--set reward_threshold=";
  const std::size_t at = stuck.out.find(key);
  ASSERT_NE(at, std::string::npos) << stuck.out;
  const std::string threshold =
      stuck.out.substr(at + key.size(), stuck.out.find(' ', at + key.size()) - at - key.size());
  EXPECT_NE(stuck.out.find("more --samples or a longer --horizon may find one, or --planner uct"),
            std::string::npos);
  const CommandResult moving = run(call + " --set reward_threshold=" + threshold);
  EXPECT_EQ(moving.out.find("after 0 steps"), std::string::npos) << threshold << moving.out;
  EXPECT_NE(moving.out.find("    1. "), std::string::npos) << threshold << "\n" << moving.out;
}

TEST(PlanCommand, PeopleGetPerTrialLinesAndASummaryTable) {
  const CommandResult r = run("plan " + kDomains + "desktop/p4 --planner uct --trials 2");
  EXPECT_NE(r.out.find("trial 1:"), std::string::npos);
  EXPECT_NE(r.out.find("grab("), std::string::npos);
  EXPECT_NE(r.out.find("mean reward"), std::string::npos);
}

TEST(PlanCommand, UnreachableWithinTheHorizonIsNotSolved) {
  // SST with libPRADA's horizon 2 cannot see a goal 4 steps away
  const CommandResult r = run("plan " + kDomains + "desktop/p4 --planner sst --trials 2 --json");
  EXPECT_EQ(r.code, 1);
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["trials"][0]["end"], "no-sensible-action");
}

TEST(PlanCommand, MalformedRulesFileIsAnInputErrorWithItsLocation) {
  const CommandResult r = run("plan " + kData + "broken_domain");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("broken_domain/rules.dat:1:1: outcome probabilities sum to 1.1 > 1"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(r.out.empty());
}

TEST(PlanCommand, PpddlPastItsBoundsIsAnInputErrorWithItsLocation) {
  // six-parameter atoms over 301 objects (at most 256), and factored effects for PRADA
  const std::string ppddl = kData + "ppddl/";
  CommandResult r = run("plan " + ppddl + "relay_domain.pddl " + ppddl + "relay_p300.pddl");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("relay_domain.pddl:7:16: predicate 'relayed' has 6 parameters: at that "
                       "arity nidplan names at most 256 objects, and this problem has 301"),
            std::string::npos)
      << r.err;
  r = run("plan " + ppddl + "sysadmin_domain.pddl " + ppddl + "sysadmin_ring10.pddl --trials 1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("sysadmin_domain.pddl:10:3: PRADA's network does not model"),
            std::string::npos)
      << r.err;
  r = run("plan " + ppddl + "sysadmin_domain.pddl " + ppddl +
          "sysadmin_ring10.pddl --planner replan --trials 2 --quiet");
  EXPECT_EQ(r.code, 0) << r.err;
}

TEST(PlanCommand, MissingFolderAndBadOptionsAreInputErrors) {
  CommandResult r = run("plan /nonexistent/domain");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("cannot read /nonexistent/domain/symbols.dat"), std::string::npos) << r.err;
  r = run("plan " + kDomains + "desktop/p4 --planner astar");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown planner 'astar' (known: prada, aprada, uct, sst, replan, "
                       "hindsight, lrtdp, random)"),
            std::string::npos)
      << r.err;
  r = run("plan " + kDomains + "desktop/p4 --discount 2");
  EXPECT_EQ(r.code, 2);
  // NaN passes every comparison CLI::Range makes
  r = run("plan " + kDomains + "desktop/p4 --discount nan");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("must be a number in [0, 1], got nan"), std::string::npos) << r.err;
  // a common option the planner has no setting for is ignored, and said to be (one command
  // line compares planners); the trials are those without it
  r = run("plan " + kDomains + "desktop/p4 --planner random --horizon 3 --trials 2 --json");
  EXPECT_NE(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("planner 'random' has no horizon setting: --horizon ignored"),
            std::string::npos)
      << r.err;
  const CommandResult plain =
      run("plan " + kDomains + "desktop/p4 --planner random --trials 2 --json");
  const auto strip = [](const std::string& j) {
    std::string out;
    std::istringstream in(j);
    for (std::string line; std::getline(in, line);)
      if (line.find("seconds") == std::string::npos && line.find("time") == std::string::npos)
        out += line + "\n";
    return out;
  };
  EXPECT_EQ(r.code, plain.code);
  EXPECT_EQ(strip(r.out), strip(plain.out));
  r = run("plan " + kDomains + "desktop/p4 --set c=2");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("unknown parameter 'c'"), std::string::npos) << r.err;
  r = run("frobnicate");
  EXPECT_EQ(r.code, 2);
}

TEST(PlanCommand, OptionsReachThePlanner) {
  const CommandResult r = run("plan " + kDomains +
                              "desktop/p4 --planner uct --horizon 5 --samples 300 "
                              "--set c=0.5 --trials 1 --json");
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["parameters"]["horizon"], 5);
  EXPECT_EQ(j["parameters"]["samples"], 300);
  EXPECT_EQ(j["parameters"]["c"], 0.5);
}

TEST(ConvertCommand, ConvertedFilesPlanLikeThePpddlFiles) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  const std::string ippc = nidplan::testing::ippcFile("ippc2008/");
  const std::string out = ::testing::TempDir() + "nidplan-convert-" + std::to_string(::getpid());
  const CommandResult c = run("convert " + ippc + "triangle-tireworld/p02.pddl -o " + out);
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_NE(c.out.find("ground actions"), std::string::npos);
  // in the form libPRADA reads: numbered objects (the names in objects.dat), a state without
  // an object list, negated context literals last
  using nidplan::testing::readText;
  EXPECT_EQ(nidplan::testing::pradaRulesProblems(readText(out + "/rules.dat"), true), "");
  EXPECT_EQ(nidplan::testing::pradaStateProblems(readText(out + "/state.dat"), true), "");
  EXPECT_NE(readText(out + "/state.dat").find("vehicle_at(60)"), std::string::npos);
  EXPECT_NE(readText(out + "/reward.dat").find("vehicle_at("), std::string::npos);
  EXPECT_EQ(readText(out + "/reward.dat").find("l_"), std::string::npos);
  EXPECT_NE(readText(out + "/objects.dat").find("\n60 l_1_1\n"), std::string::npos);
  // the same seed gives the same trials on the PPDDL files and on the converted ones, which
  // speak in the PPDDL names again
  const std::string opts = " --planner uct --trials 4 --seed 5 --json";
  const CommandResult a = run("plan " + ippc + "triangle-tireworld/p02.pddl" + opts);
  const CommandResult b = run("plan " + out + opts);
  ASSERT_TRUE(a.code == 0 || a.code == 1) << a.err;
  auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  for (auto* j : {&ja, &jb})
    for (auto& t : (*j)["trials"])
      for (auto& step : t["steps"])
        step.erase("decision_seconds");  // the only difference
  EXPECT_EQ(ja["trials"], jb["trials"]);
  EXPECT_NE(b.out.find("l_1_1"), std::string::npos);
  EXPECT_EQ(ja["summary"]["mean_reward"], jb["summary"]["mean_reward"]);
  // goal reward 100 carries over through the reward file
  if (ja["summary"]["successes"] > 0) {
    EXPECT_GT(ja["summary"]["mean_reward"].get<double>(), 1.0);
  }
  // a malformed PPDDL file: exit 2 and nothing written
  const std::string bad =
      std::string(NIDPLAN_TEST_DATA) + "/malformed_ppddl/unknown_predicate.pddl";
  const std::string out2 = out + "-bad";
  const CommandResult e = run("convert " + bad + " -o " + out2);
  EXPECT_EQ(e.code, 2);
  EXPECT_NE(e.err.find("unknown_predicate.pddl:5:25: unknown predicate 'q'"), std::string::npos)
      << e.err;
  EXPECT_FALSE(std::ifstream(out2 + "/rules.dat").good());
  // all five files or none: a folder where one goes leaves the others unwritten
  const std::string out3 = out + "-busy";
  std::filesystem::create_directories(out3 + "/reward.dat");
  const CommandResult busy = run("convert " + ippc + "triangle-tireworld/p02.pddl -o " + out3);
  EXPECT_EQ(busy.code, 2);
  EXPECT_NE(busy.err.find("reward.dat: it is a folder"), std::string::npos) << busy.err;
  for (const char* f : {"/symbols.dat", "/rules.dat", "/state.dat", "/objects.dat"})
    EXPECT_FALSE(std::filesystem::exists(out3 + f)) << f;
  std::filesystem::remove_all(out3);
  // an input where an output goes (a PPDDL problem saved as rules.dat): refused, kept
  const std::string out4 = out + "-own";
  std::filesystem::create_directories(out4);
  std::filesystem::copy_file(ippc + "triangle-tireworld/p02.pddl", out4 + "/rules.dat");
  const std::string problem = nidplan::testing::readText(out4 + "/rules.dat");
  const CommandResult own = run("convert " + out4 + "/rules.dat -o " + out4);
  EXPECT_EQ(own.code, 2);
  EXPECT_NE(own.err.find("it is the input " + out4 + "/rules.dat"), std::string::npos) << own.err;
  EXPECT_EQ(nidplan::testing::readText(out4 + "/rules.dat"), problem);
  EXPECT_FALSE(std::filesystem::exists(out4 + "/symbols.dat"));
  std::filesystem::remove_all(out4);
}

TEST(PlannersCommand, ListsEveryPlannerWithItsParameters) {
  const CommandResult r = run("planners");
  EXPECT_EQ(r.code, 0);
  for (const char* name :
       {"prada:", "aprada:", "uct:", "sst:", "random:", "context_cutoff", "noise_scaling"})
    EXPECT_NE(r.out.find(name), std::string::npos) << name;
}
