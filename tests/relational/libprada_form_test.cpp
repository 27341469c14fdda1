// The files nidplan writes, held to what libPRADA's own readers take (variables X Y Z V W U,
// negated context literals last, numbered objects, a state without an object list), and read
// back by nidplan to the same domain, on which seeded trials are the same.

#include "nidplan/relational/io/libprada_form.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "nidplan/planning/registry.h"
#include "nidplan/planning/trials.h"
#include "nidplan/relational/io/domain_folder.h"
#include "nidplan/relational/io/object_numbers.h"
#include "nidplan/relational/io/prada_files.h"
#include "nidplan/util/atomic_file.h"
#include "nidplan/util/error.h"
#include "support/libprada_checks.h"

using namespace nidplan;
using namespace nidplan::relational;
using namespace nidplan::relational::io;
using nidplan::testing::pradaRulesProblems;
using nidplan::testing::pradaStateProblems;

namespace {

const std::string kData = NIDPLAN_TEST_DATA;
const std::string kDomains = std::string(NIDPLAN_SOURCE_DIR) + "/domains/";

// robot_table with the rules as nidplan's users write them: the robot is R, and the homing
// rule's context starts with the negated -home(R)
Domain robotTableOwnNames() {
  DomainFiles f = DomainFiles::inFolder(kDomains + "robot_table");
  f.rules = kData + "/libprada/robot_table_own_names.dat";
  return loadDomain(f);
}

std::string tempFolder(const std::string& name) {
  const std::string d = ::testing::TempDir() + "nidplan-" + name + "-" + std::to_string(::getpid());
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// The same trials step by step (decision times aside): what "plans the same" means.
void expectSameTrials(const Domain& a, const Domain& b, const std::string& planner) {
  planning::TrialSettings ts;
  ts.trials = 5;
  ts.seed = 1234;
  const planning::PlanningTask ta(a), tb(b);
  auto pa = planning::makePlanner(planner, ta), pb = planning::makePlanner(planner, tb);
  const planning::TrialResults ra = planning::runTrials(ta, *pa, a.state, ts);
  const planning::TrialResults rb = planning::runTrials(tb, *pb, b.state, ts);
  ASSERT_EQ(ra.trials.size(), rb.trials.size());
  std::size_t steps = 0;
  for (std::size_t t = 0; t < ra.trials.size(); ++t) {
    const auto &x = ra.trials[t], &y = rb.trials[t];
    EXPECT_EQ(x.success, y.success) << planner << " trial " << t;
    EXPECT_EQ(x.reward, y.reward) << planner << " trial " << t;
    EXPECT_EQ(x.end, y.end) << planner << " trial " << t;
    ASSERT_EQ(x.steps.size(), y.steps.size()) << planner << " trial " << t;
    for (std::size_t s = 0; s < x.steps.size(); ++s) {
      EXPECT_EQ(x.steps[s].action_name, y.steps[s].action_name) << planner << " " << t << "/" << s;
      EXPECT_EQ(x.steps[s].rule, y.steps[s].rule);
      EXPECT_EQ(x.steps[s].outcome, y.steps[s].outcome);
      EXPECT_EQ(x.steps[s].noise, y.steps[s].noise);
      EXPECT_EQ(x.steps[s].value, y.steps[s].value);
    }
    steps += x.steps.size();
  }
  EXPECT_GT(steps, 0u) << "the trials must do something to compare";
}

}  // namespace

TEST(LibpradaForm, WrittenRulesUseLibpradasVariablesAndPutNegatedLiteralsLast) {
  const Domain d = robotTableOwnNames();
  const std::string original = util::readFile(kData + "/libprada/robot_table_own_names.dat");
  // the checks see what libPRADA halts on in the rules as written by hand ...
  EXPECT_NE(pradaRulesProblems(original, false).find("variable R"), std::string::npos);
  EXPECT_NE(pradaRulesProblems(original, false).find("positive context literal after a negated"),
            std::string::npos);
  // ... and nothing of it in the rules nidplan writes
  const std::string written = writeRules(d.rules, d.symbols, d.objects);
  EXPECT_EQ(pradaRulesProblems(written, true), "") << written;
  EXPECT_NE(written.find("  on(X Y) cylinder(X) table(Y) robot(Z)\nOUTCOMES:\n"
                         "  0.5 inhand(X) -on(X Y) -home(Z)\n"),
            std::string::npos)
      << written;
  EXPECT_NE(written.find("  inhand(X) on(Y Z) table(Z) cylinder(X) robot(V)\nOUTCOMES:\n"
                         "  0.5 on(X Y) -inhand(X) -home(V)\n"),
            std::string::npos)
      << written;
  EXPECT_NE(written.find("  homing()\nCONTEXT:\n  robot(X) -home(X)\nOUTCOMES:\n  0.5 home(X)\n"),
            std::string::npos)
      << written;
  // the shipped rules are in that form already: written as they are
  EXPECT_EQ(pradaRulesProblems(util::readFile(kDomains + "robot_table/rules.dat"), true), "");
  EXPECT_EQ(pradaRulesProblems(util::readFile(kDomains + "desktop/rules.dat"), true), "");
}

TEST(LibpradaForm, NegatedLiteralsMoveLastInTheirOrderAndVariablesFollowFirstAppearance) {
  const SymbolTable symbols = readSymbols(util::readFile(kDomains + "desktop/symbols.dat"), "s");
  ObjectTable objects;
  const RuleSet rules = readRules(
      "ACTION:\n  puton(B)\nCONTEXT:\n  -inhand(A) size(B)>1 -on(B A) block(B) inhand(C) "
      "-ball(C)\nOUTCOMES:\n  0.7 on(C B) -inhand(C)\n  0.3 <noise>\n",
      "r", symbols, objects);
  const std::string written = writeRules(rules, symbols, objects);
  // B is the action's argument (X); in the reordered context C comes before A
  EXPECT_NE(written.find("  puton(X)\nCONTEXT:\n  size(X)>1 block(X) inhand(Y) -inhand(Z) "
                         "-on(X Z) -ball(Y)\nOUTCOMES:\n  0.7 on(Y X) -inhand(Y)\n"),
            std::string::npos)
      << written;
  EXPECT_EQ(pradaRulesProblems(written, true), "");
}

TEST(LibpradaForm, WrittenRulesReadBackToTheSameRulesUpToVariableNames) {
  const Domain d = robotTableOwnNames();
  ObjectTable objects = d.objects;
  const RuleSet back = readRules(writeRules(d.rules, d.symbols, d.objects), "written", d.symbols,
                                 objects, NewObjects::Reject);
  ASSERT_EQ(back.rules.size(), d.rules.rules.size());
  for (std::size_t i = 0; i < back.rules.size(); ++i) {
    const Rule& a = d.rules.rules[i];
    const Rule& b = back.rules[i];
    // the written rule is the original with its context reordered and its variables renamed
    EXPECT_TRUE(toPradaForm(a).rule == b) << "rule " << i;
    EXPECT_EQ(a.context.size(), b.context.size());
    EXPECT_EQ(a.outcomes.size(), b.outcomes.size());
    EXPECT_EQ(a.deicticVariables().size(), b.deicticVariables().size());
  }
  // and the form is a fixed point: writing what was read gives the same text
  EXPECT_EQ(writeRules(back, d.symbols, objects), writeRules(d.rules, d.symbols, d.objects));
}

TEST(LibpradaForm, PlansOnTheWrittenRulesAreTheSameSeededTrials) {
  const Domain own = robotTableOwnNames();
  Domain written = own;
  ObjectTable objects = own.objects;
  written.rules = readRules(writeRules(own.rules, own.symbols, own.objects), "written", own.symbols,
                            objects, NewObjects::Reject);
  written.rules.ensureDefaultRule();
  for (const char* planner : {"prada", "aprada", "uct"})
    expectSameTrials(own, written, planner);
}

TEST(LibpradaForm, ARuleWithMoreThanSixVariablesKeepsItsNamesAndIsNamedOnStderr) {
  const SymbolTable symbols = readSymbols(util::readFile(kDomains + "desktop/symbols.dat"), "s");
  ObjectTable objects;
  const RuleSet rules = readRules(
      "ACTION:\n  default()\nCONTEXT:\n  --\nOUTCOMES:\n  1 <no-change>\n\n"
      "ACTION:\n  grab(X)\nCONTEXT:\n  -inhand(X) on(X Y) on(Y Z) on(Z V) on(V W) on(W U) "
      "on(U A)\nOUTCOMES:\n  1 inhand(X)\n",
      "big.dat", symbols, objects);
  ::testing::internal::CaptureStderr();
  const std::string written = writeRules(rules, symbols, objects);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("warning: rule 2 (grab(X), read from big.dat:8"), std::string::npos) << err;
  EXPECT_NE(err.find("more than 6 variables"), std::string::npos) << err;
  // its own names, its negated literal last all the same
  EXPECT_NE(written.find("  on(X Y) on(Y Z) on(Z V) on(V W) on(W U) on(U A) -inhand(X)\n"),
            std::string::npos)
      << written;
  ObjectTable o2;
  const RuleSet back = readRules(written, "w", symbols, o2);
  EXPECT_TRUE(back.rules[1] == toPradaForm(rules.rules[1]).rule);
  // a rule that fits says nothing
  ::testing::internal::CaptureStderr();
  writeRules(readRules(util::readFile(kDomains + "desktop/rules.dat"), "d", symbols, o2), symbols,
             o2);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

TEST(LibpradaForm, NumberedFilesWithObjectNamesReadBackToTheNamedDomainAndPlanTheSame) {
  // robot_table's objects have names; written numbered, with the names in objects.dat
  const Domain named = loadDomain(DomainFiles::inFolder(kDomains + "robot_table"));
  const ObjectTable numbers = numberedObjects(named.objects);
  const std::string dir = tempFolder("numbered");
  const DomainFiles f = DomainFiles::inFolder(dir);
  const std::string state = writePradaState(named.state, named.symbols, numbers);
  const std::string reward = writeGoal(named.goal, named.symbols, numbers);
  util::writeFilesAtomically({{f.symbols, writeSymbols(named.symbols)},
                              {f.rules, writeRules(named.rules, named.symbols, numbers)},
                              {f.state, state},
                              {f.reward, reward},
                              {f.objects, writeObjectNames(named.objects)}});
  EXPECT_EQ(pradaStateProblems(state, true), "") << state;
  EXPECT_EQ(pradaStateProblems(reward.substr(reward.find('\n')), true), "") << reward;
  EXPECT_EQ(util::readFile(f.objects).substr(util::readFile(f.objects).find('\n') + 1),
            "60 a\n61 b\n62 c\n63 table\n64 robot\n");

  const Domain back = loadDomain(f);
  EXPECT_EQ(back.objects.names(), named.objects.names());
  EXPECT_TRUE(back.state == named.state);
  EXPECT_EQ(back.goal.literals, named.goal.literals);
  ASSERT_EQ(back.rules.rules.size(), named.rules.rules.size());
  for (std::size_t i = 0; i < back.rules.rules.size(); ++i)
    EXPECT_TRUE(back.rules.rules[i] == named.rules.rules[i]) << "rule " << i;
  for (const char* planner : {"prada", "uct"})
    expectSameTrials(named, back, planner);

  // without the names the literals alone decide the objects and their order: the state's
  // atoms are written sorted (on(a table) first), so table would come second. The names
  // file is what keeps the order.
  DomainFiles bare = f;
  bare.objects.clear();
  const Domain unnamed = loadDomain(bare);
  EXPECT_EQ(unnamed.objects.name(0), "60");
  EXPECT_EQ(unnamed.objects.name(1), "63");
  std::filesystem::remove_all(dir);
}

TEST(LibpradaForm, StatesReadInBothFormsWithAndWithoutTheObjectList) {
  const SymbolTable symbols =
      readSymbols(util::readFile(kDomains + "robot_table/symbols.dat"), "s");
  ObjectTable with, without;
  const State a =
      readState("[a table]\ncylinder(a) on(a table) table(table)\n", "with", symbols, with);
  const State b = readState("cylinder(a) on(a table) table(table)\n", "without", symbols, without);
  EXPECT_EQ(with.names(), without.names());
  EXPECT_TRUE(a == b);
  EXPECT_EQ(writePradaState(a, symbols, with), writeStateLiterals(a, symbols, with) + "\n");
  // the shipped states and goals are in libPRADA's form (robot_table's numbered)
  for (const char* s : {"robot_table/state.dat", "desktop/p4/state.dat", "desktop/p6/state.dat",
                        "desktop/p10/state.dat", "desktop/p20/state.dat"})
    EXPECT_EQ(pradaStateProblems(util::readFile(kDomains + s), true), "") << s;
  for (const char* s : {"robot_table/reward.dat", "robot_table/reward-stack.dat"})
    EXPECT_EQ(pradaStateProblems(util::readFile(kDomains + s), true), "") << s;
}

TEST(LibpradaForm, ABrokenObjectsFileIsRefusedAtItsPlace) {
  const auto error = [](const std::string& text) {
    ObjectTable objects;
    try {
      readObjectNames(text, "objects.dat", objects);
    } catch (const util::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("60 a\n60 b\n").find("objects.dat:2:1: number 60 is given twice"),
            std::string::npos)
      << error("60 a\n60 b\n");
  EXPECT_NE(error("60 a\n61 a\n").find("objects.dat:2:4: object 'a' is named twice"),
            std::string::npos)
      << error("60 a\n61 a\n");
  EXPECT_NE(error("a 60\n").find("objects.dat:1:1: expected an object's number"), std::string::npos)
      << error("a 60\n");
  EXPECT_NE(error("60\n").find("objects.dat:1:3: expected the name of object 60"),
            std::string::npos)
      << error("60\n");
  EXPECT_NE(error("60 a b\n").find("objects.dat:1:6: unexpected"), std::string::npos)
      << error("60 a b\n");
  EXPECT_EQ(error("# the objects\n\n60 a # the first\n"), "no error");
  ObjectTable objects;
  readObjectNames("# the objects\n60 a\n61 60\n", "objects.dat", objects);
  EXPECT_EQ(objects.names(), (std::vector<std::string>{"a", "60"}));
  // a number wins over a name that looks like one: 60 is a, the object named 60 is 61
  EXPECT_EQ(objects.find("60"), std::optional<ObjectIndex>(0));
  EXPECT_EQ(objects.find("61"), std::optional<ObjectIndex>(1));
}
