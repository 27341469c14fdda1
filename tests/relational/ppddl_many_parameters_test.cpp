// PPDDL: actions and predicates of more than four parameters, grounded through relaxed
// reachability (only the bindings whose precondition the relaxed problem reaches), and the
// documented bounds: too many objects for the arity, too many ground actions.

#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "nidplan/planning/registry.h"
#include "nidplan/planning/trials.h"
#include "nidplan/relational/io/ppddl.h"
#include "nidplan/relational/io/ppddl_to_nid.h"
#include "nidplan/relational/io/prada_files.h"
#include "nidplan/util/error.h"

using namespace nidplan;
using namespace nidplan::relational;
using namespace nidplan::relational::io;

namespace {

const std::string kData = std::string(NIDPLAN_TEST_DATA) + "/ppddl/";

ConvertedProblem relay(const std::string& problem, const ConversionLimits& limits = {}) {
  const auto [d, p] = ppddl::readPpddl(kData + "relay_domain.pddl", kData + problem);
  return convertToNid(d, p, limits);
}

std::set<std::string> groundActionNames(const ConvertedProblem& c) {
  std::set<std::string> out;
  for (const GroundAction& a : c.domain.groundActions())
    out.insert(toString(a, c.domain.symbols, c.domain.objects));
  return out;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const util::InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(WideAtoms, PackAndUnpackEveryArity) {
  for (int arity = 0; arity <= kMaxArity; ++arity) {
    SCOPED_TRACE(arity);
    const auto top = static_cast<ObjectIndex>(maxObjectsForArity(arity) - 1);
    std::array<ObjectIndex, kMaxArity> args{};
    for (int k = 0; k < arity; ++k)
      args[k] = static_cast<ObjectIndex>(k % 2 ? top : k);  // the largest object and small ones
    const GroundAtom a = makeAtom(4095, args.data(), arity);
    EXPECT_EQ(atomSymbol(a), 4095);
    for (int k = 0; k < arity; ++k)
      EXPECT_EQ(atomArg(a, k), args[k]);
  }
  // the full-width layout is unchanged: 12 bits symbol, 12 bits per argument
  const std::array<ObjectIndex, 4> four = {1, 2, 3, 4095};
  EXPECT_EQ(makeAtom(7, four.data(), 4), 0x0007'001'002'003'FFFull);
  EXPECT_EQ(maxObjectsForArity(5), 512u);
  EXPECT_EQ(maxObjectsForArity(6), 256u);
  EXPECT_EQ(maxObjectsForArity(8), 64u);
  // atoms of one symbol that differ in one argument differ
  std::array<ObjectIndex, kMaxArity> x{}, y{};
  y[5] = 1;
  EXPECT_NE(makeAtom(1, x.data(), 6), makeAtom(1, y.data(), 6));
}

TEST(PpddlManyParameters, GroundsOnlyTheRelaxedReachableBindings) {
  const ConvertedProblem c = relay("relay_p1.pddl");
  // relay from n0 .. n5 (a stretch of four links starting where the token can be) and a step
  // over each of the nine links: out of 10^5 typed bindings of relay's nodes
  std::set<std::string> expected;
  for (int a = 0; a <= 5; ++a) {
    std::string name = "relay(t";
    for (int k = 0; k < 5; ++k)
      name += " n" + std::to_string(a + k);
    expected.insert(name + ")");
  }
  for (int a = 0; a < 9; ++a)
    expected.insert("step(t n" + std::to_string(a) + " n" + std::to_string(a + 1) + ")");
  EXPECT_EQ(groundActionNames(c), expected);
  EXPECT_EQ(c.ground_actions, 15u);
  const auto relayed = c.domain.symbols.find("relayed");
  ASSERT_TRUE(relayed);
  EXPECT_EQ(c.domain.symbols[*relayed].arity, 6);
  // the rules' text names every argument and reads back to the same rules
  const std::string text = writeRules(c.domain.rules, c.domain.symbols, c.domain.objects);
  EXPECT_NE(text.find("relay(t n4 n5 n6 n7 n8)"), std::string::npos) << text;
  EXPECT_NE(text.find("relayed(t n4 n5 n6 n7 n8)"), std::string::npos) << text;
  ObjectTable objects = c.domain.objects;
  const RuleSet back = readRules(text, "relay", c.domain.symbols, objects, NewObjects::Reject);
  EXPECT_EQ(writeRules(back, c.domain.symbols, objects), text);
}

TEST(PpddlManyParameters, ThePlannersRelayTheTokenToTheGoal) {
  const ConvertedProblem c = relay("relay_p1.pddl");
  planning::PlanningTask task(c.domain);
  planning::TrialSettings settings;
  settings.trials = 5;
  settings.max_steps = 20;
  for (const std::string name : {"replan", "hindsight", "uct"}) {
    SCOPED_TRACE(name);
    auto planner = planning::makePlanner(name, task);
    if (name == "uct")
      planner->parameters().set("horizon", 8);
    const planning::TrialResults r = planning::runTrials(task, *planner, c.domain.state, settings);
    EXPECT_EQ(r.summary.successes, 5u);
  }
  // FF-Replan's plan from the start: two relays of four links and a step (in an order its
  // search's ties decide: the step between the relays or after them)
  auto replan = planning::makePlanner("replan", task);
  const planning::Decision d = replan->decide(c.domain.state, {});
  ASSERT_EQ(d.status, planning::DecisionStatus::Chosen);
  EXPECT_EQ(toString(*d.action, c.domain.symbols, c.domain.objects), "relay(t n0 n1 n2 n3 n4)");
  std::vector<std::string> plan;
  for (const GroundAction& a : d.plan)
    plan.push_back(toString(a, c.domain.symbols, c.domain.objects));
  const std::vector<std::vector<std::string>> shortest = {
      {"relay(t n0 n1 n2 n3 n4)", "relay(t n4 n5 n6 n7 n8)", "step(t n8 n9)"},
      {"relay(t n0 n1 n2 n3 n4)", "step(t n4 n5)", "relay(t n5 n6 n7 n8 n9)"}};
  EXPECT_NE(std::find(shortest.begin(), shortest.end(), plan), shortest.end())
      << ::testing::PrintToString(plan);
}

TEST(PpddlManyParameters, MoreObjectsThanTheArityCanNameAreRefusedAtTheSymbol) {
  // 301 objects; relay's six parameters name at most 256
  EXPECT_EQ(errorOf([] { relay("relay_p300.pddl"); }),
            kData +
                "relay_domain.pddl:7:16: predicate 'relayed' has 6 parameters: at that arity "
                "nidplan names at most 256 objects, and this problem has 301");
}

TEST(PpddlManyParameters, TooManyGroundActionsAreRefusedBeforeTheyAreMade) {
  // eight parameters of any node, no precondition: 10^8 bindings, refused at the bound
  const std::string domain =
      "(define (domain free) (:requirements :typing) (:types node)\n"
      "  (:predicates (seen ?a - node))\n"
      "  (:action touch :parameters (?a ?b ?c ?d ?e ?f ?g ?h - node) :effect (seen ?a)))\n";
  const std::string problem =
      "(define (problem free1) (:domain free)\n"
      "  (:objects n0 n1 n2 n3 n4 n5 n6 n7 n8 n9 - node) (:goal (seen n1)))\n";
  const ppddl::Domain d = ppddl::parseDomain(domain, "free.pddl");
  const ppddl::Problem p = ppddl::parseProblem(problem, "free1.pddl", d);
  ConversionLimits limits;
  limits.max_ground_actions = 1000;
  EXPECT_EQ(errorOf([&] { convertToNid(d, p, limits); }),
            "free1.pddl:1:1: more than 1000 reachable ground actions (grounding touch): refused "
            "before it fills the memory (the bound is ConversionLimits::max_ground_actions)");
  limits.max_ground_actions = 1000000;
  limits.max_bindings = 5000;
  EXPECT_EQ(errorOf([&] { convertToNid(d, p, limits); }),
            "free.pddl:3:3: grounding tries more than 5000 bindings of the actions' parameters: "
            "too large to ground");
  // nine parameters: past kMaxArity
  const std::string nine =
      "(define (domain nine) (:predicates (seen ?a))\n"
      "  (:action touch :parameters (?a ?b ?c ?d ?e ?f ?g ?h ?i) :effect (seen ?a)))\n";
  const ppddl::Domain d9 = ppddl::parseDomain(nine, "nine.pddl");
  const ppddl::Problem p9 = ppddl::parseProblem(
      "(define (problem n1) (:domain nine) (:objects a b) (:goal (seen a)))", "n1.pddl", d9);
  EXPECT_EQ(errorOf([&] { convertToNid(d9, p9); }),
            "nine.pddl:2:3: action 'touch' has 9 parameters: nidplan supports at most 8");
}
