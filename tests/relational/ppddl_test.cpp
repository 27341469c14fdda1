// PPDDL: reading every IPPC file, the exactness of the conversion into NID rules (against a
// direct interpreter of PPDDL, by a chi-squared test), known conversions, and the errors.

#include "nidplan/relational/io/ppddl.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <map>
#include <sstream>

#include "nidplan/relational/coverage.h"
#include "nidplan/relational/io/ppddl_to_nid.h"
#include "nidplan/relational/io/prada_files.h"
#include "nidplan/relational/io/sexpr.h"
#include "nidplan/util/atomic_file.h"
#include "ppddl_reference_semantics.h"
#include "support/ippc_problems.h"

namespace fs = std::filesystem;
using namespace nidplan;
using namespace nidplan::relational;
using namespace nidplan::relational::io;

namespace {

const std::string kIppc = nidplan::testing::ippcDir();

/// The domain a problem file is read with: its own (the 2008 files hold one) or domain.pddl.
std::string domainFor(const std::string& problem) {
  const std::string text = util::readFile(problem);
  if (text.find("(define (domain") != std::string::npos)
    return problem;
  return (fs::path(problem).parent_path() / "domain.pddl").string();
}

std::vector<std::string> ippcProblems() {
  std::vector<std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(kIppc))
    if (e.path().extension() == ".pddl" && e.path().filename() != "domain.pddl")
      out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

// The chi-squared quantile for p = 1e-4 (Wilson & Hilferty's approximation).
double chi2Critical(int dof) {
  const double k = dof, z = 3.719;
  return k * std::pow(1.0 - 2.0 / (9.0 * k) + z * std::sqrt(2.0 / (9.0 * k)), 3.0);
}

}  // namespace

TEST(Ppddl, ParsesAndGroundsEveryIppcFile) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  const auto problems = ippcProblems();
  ASSERT_EQ(problems.size(), 56u) << "expected the 56 IPPC problems in " << kIppc;
  for (const std::string& f : problems) {
    SCOPED_TRACE(f);
    const auto [d, p] = ppddl::readPpddl(domainFor(f), f);
    const ConvertedProblem c = convertToNid(d, p);
    EXPECT_EQ(c.domain.objects.size(), p.objects.size() + d.constants.size());
    EXPECT_GT(c.ground_actions, 0u);
    EXPECT_GT(c.domain.rules.rules.size(), c.ground_actions / 2);
    EXPECT_FALSE(c.domain.goal.literals.empty());
    EXPECT_FALSE(c.domain.goal.holds(c.domain.state));
    if (p.goal_reward) {
      EXPECT_EQ(c.domain.goal.reward, *p.goal_reward);
    }
    // the converted files read back to the same rules
    const std::string text = writeRules(c.domain.rules, c.domain.symbols, c.domain.objects);
    ObjectTable objects = c.domain.objects;
    const RuleSet back =
        readRules(text, "converted", c.domain.symbols, objects, NewObjects::Reject);
    ASSERT_EQ(back.rules.size(), c.domain.rules.rules.size());
    EXPECT_EQ(writeRules(back, c.domain.symbols, objects), text);
  }
}

TEST(Ppddl, TireworldGroundingIsExact) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  // p01 of 2006: every road gives one move-car, every spare one loadtire, plus changetire
  const std::string f = kIppc + "/ippc2006/tireworld/p01.pddl";
  const auto [d, p] = ppddl::readPpddl(kIppc + "/ippc2006/tireworld/domain.pddl", f);
  const ConvertedProblem c = convertToNid(d, p);
  std::size_t roads = 0, spares = 0;
  for (const auto& g : p.init) {
    roads += g.predicate == "road" ? 1 : 0;
    spares += g.predicate == "spare-in" ? 1 : 0;
  }
  EXPECT_EQ(c.ground_actions, roads + spares + 1);
  EXPECT_EQ(c.static_facts, roads);
  EXPECT_EQ(c.domain.rules.rules.size(), roads + spares + 1 + 1);  // + the default rule
  EXPECT_EQ(c.name, "tire_17_0_28460");
}

TEST(Ppddl, NestedProbabilitiesAndConditionsConvertToKnownRules) {
  const std::string domain = R"((define (domain toy)
  (:requirements :typing :conditional-effects :probabilistic-effects :rewards :negative-preconditions)
  (:types thing)
  (:predicates (a ?x - thing) (b ?x - thing) (c ?x - thing) (d))
  (:action act :parameters (?x - thing)
    :precondition (not (c ?x))
    :effect (and (increase (reward) 3)
                 (probabilistic 1/2 (and (a ?x) (probabilistic 0.4 (b ?x))) 0.2 (c ?x))
                 (when (d) (not (d)))))))";
  const std::string problem = R"((define (problem toy1) (:domain toy) (:objects t - thing)
  (:init (d)) (:goal (and (a t) (b t))) (:goal-reward 10)))";
  const ppddl::Domain d = ppddl::parseDomain(domain, "toy.pddl");
  const ppddl::Problem p = ppddl::parseProblem(problem, "toy1.pddl", d);
  const ConvertedProblem c = convertToNid(d, p);
  const Domain& dom = c.domain;
  ASSERT_EQ(dom.rules.rules.size(), 3u);  // default; act(t) with d; act(t) without d
  const std::string text = writeRules(dom.rules, dom.symbols, dom.objects);
  // the negated context literal after the positive one, as libPRADA's reader needs
  EXPECT_NE(text.find("ACTION:\n  act(t)\nCONTEXT:\n  d() -c(t)\nOUTCOMES:\n"
                      "  0.2 a(t) b(t) -d()\n  = REWARD 3\n"
                      "  0.3 a(t) -d()\n  = REWARD 3\n"
                      "  0.2 c(t) -d()\n  = REWARD 3\n"
                      "  0.3 -d()\n  = REWARD 3\n"
                      "  0 <noise>\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("CONTEXT:\n  -c(t) -d()\nOUTCOMES:\n"
                      "  0.2 a(t) b(t)\n  = REWARD 3\n"
                      "  0.3 a(t)\n  = REWARD 3\n"
                      "  0.2 c(t)\n  = REWARD 3\n"
                      "  0.3 <no-change>\n  = REWARD 3\n"),
            std::string::npos)
      << text;
  EXPECT_EQ(dom.goal.reward, 10.0);
  EXPECT_EQ(writeGoal(dom.goal, dom.symbols, dom.objects), "1\na(t)\nb(t)\n= REWARD 10\n");
}

TEST(Ppddl, ConvertedRulesSampleLikeThePpddlSemantics) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  // Random reachable states; for each, every ground action: the same applicability, and the
  // PPDDL interpreter's successors fit the rules' exact distribution (chi-squared, p = 1e-4).
  const std::vector<std::string> files = {
      kIppc + "/ippc2006/tireworld/p01.pddl", kIppc + "/ippc2008/triangle-tireworld/p02.pddl",
      kIppc + "/ippc2008/ex-blocksworld/p01.pddl", kIppc + "/ippc2008/blocksworld/p04.pddl"};
  for (const std::string& f : files) {
    SCOPED_TRACE(f);
    const auto [d, p] = ppddl::readPpddl(domainFor(f), f);
    const ConvertedProblem c = convertToNid(d, p);
    const Domain& dom = c.domain;
    const CoverageChecker cc(dom.rules);
    const nidplan::testing::PpddlInterpreter ref(d, p);
    std::set<std::string> statics = ref.initial();
    for (GroundAtom a : dom.state.facts()) {  // static facts: the initial ones no rule is about
      std::string s = c.symbol_names[atomSymbol(a)];
      for (int k = 0; k < dom.symbols[atomSymbol(a)].arity; ++k)
        s += " " + c.object_names[atomArg(a, k)];
      statics.erase(s);
    }
    auto toPpddl = [&](const State& s) {
      nidplan::testing::PpddlInterpreter::State out = statics;
      for (GroundAtom a : s.facts()) {
        std::string x = c.symbol_names[atomSymbol(a)];
        for (int k = 0; k < dom.symbols[atomSymbol(a)].arity; ++k)
          x += " " + c.object_names[atomArg(a, k)];
        out.insert(x);
      }
      return out;
    };
    auto keyOf = [](const nidplan::testing::PpddlInterpreter::State& s, double reward) {
      std::string k;
      for (const auto& x : s)
        k += x + ";";
      return k + "r=" + std::to_string(reward);
    };
    ASSERT_EQ(toPpddl(dom.state), ref.initial());
    const std::vector<GroundAction> actions = dom.groundActions();
    util::Rng walk(17), rng(23);
    State s = dom.state;
    std::size_t tested = 0, altered_checks = 0;
    for (int step = 0; step < 16; ++step) {
      const auto ps = toPpddl(s);
      std::vector<std::size_t> applicable;
      for (std::size_t i = 0; i < actions.size(); ++i) {
        const GroundAction& a = actions[i];
        const ppddl::Action* pa = ref.action(c.symbol_names[a.symbol]);
        ASSERT_NE(pa, nullptr);
        std::vector<std::string> args;
        for (int k = 0; k < a.arity; ++k)
          args.push_back(c.object_names[a.args[k]]);
        const Covering cov = cc.cover(s, a);
        ASSERT_EQ(ref.applicable(ps, *pa, args), !cov.by_default)
            << toString(a, dom.symbols, dom.objects);
        if (cov.by_default)
          continue;
        applicable.push_back(i);
        // the rule's exact distribution over PPDDL successor states
        std::map<std::string, double> expected;
        const Rule& r = dom.rules.rules[cov.rule];
        for (const Outcome& o : r.outcomes)
          expected[keyOf(toPpddl(applyOutcome(s, o, cov.sub, dom.symbols)),
                         o.reward.value_or(0.0))] += o.probability;
        const int n = 2000;
        std::map<std::string, int> observed;
        for (int k = 0; k < n; ++k) {
          const auto [next, reward] = ref.sample(ps, *pa, args, rng);
          ++observed[keyOf(next, reward)];
        }
        for (const auto& [k, cnt] : observed)
          ASSERT_TRUE(expected.count(k)) << "a successor the rules do not have: " << k;
        auto chi2Of = [&](const std::map<std::string, double>& probabilities) {
          double chi2 = 0.0;
          for (const auto& [k, prob] : probabilities) {
            const double e = n * prob;
            const double o = observed.count(k) ? observed[k] : 0;
            chi2 += (o - e) * (o - e) / e;
          }
          return chi2;
        };
        if (expected.size() > 1) {
          const double critical = chi2Critical(static_cast<int>(expected.size()) - 1);
          EXPECT_LT(chi2Of(expected), critical) << toString(a, dom.symbols, dom.objects);
          // the test has teeth: 0.1 moved from the likeliest successor to the least likely
          // one is caught
          std::map<std::string, double> altered = expected;
          auto cmp = [](const auto& x, const auto& y) { return x.second < y.second; };
          const auto most = std::max_element(altered.begin(), altered.end(), cmp);
          auto least = altered.begin() == most ? std::next(most) : altered.begin();
          for (auto it = altered.begin(); it != altered.end(); ++it)
            if (it != most && it->second < least->second)
              least = it;
          most->second -= 0.1;
          least->second += 0.1;
          EXPECT_GT(chi2Of(altered), critical) << toString(a, dom.symbols, dom.objects);
          ++altered_checks;
        }
        ++tested;
      }
      if (applicable.empty()) {  // a dead end: walk again from the start
        s = dom.state;
        continue;
      }
      const GroundAction& a = actions[applicable[walk.below(applicable.size())]];
      const Covering cov = cc.cover(s, a);
      const Rule& r = dom.rules.rules[cov.rule];
      std::vector<double> w;
      for (const Outcome& o : r.outcomes)
        w.push_back(o.probability);
      s = applyOutcome(s, r.outcomes[walk.categorical(w)], cov.sub, dom.symbols);
    }
    EXPECT_GT(tested, 10u);
    EXPECT_GT(altered_checks, 0u);
  }
}

// Every reader of the lists recurses once per level: a goal nested 50,000 deep crashed the
// reader's stack before the lists' depth was bounded.
TEST(Ppddl, ListsNestedBeyondAnyDomainAreAnInputError) {
  const std::string deep = "(define (problem p) (:domain d) (:goal " + std::string(50000, '(') +
                           "at l3" + std::string(50000, ')') + "))";
  try {
    readSExprs(deep, "deep.pddl");
    FAIL() << "no error";
  } catch (const util::InputError& e) {
    EXPECT_EQ(e.where().line, 1);
    EXPECT_EQ(e.where().column, 39 + 999);  // the 1001st open list
    EXPECT_NE(std::string(e.what()).find("nested more than 1000 deep"), std::string::npos);
  }
  EXPECT_EQ(readSExprs(std::string(999, '(') + std::string(999, ')'), "ok.pddl").size(), 1u);
}

// What mdpsim, the IPPC's parser, reads without complaint reads here too: a parent type that
// (:types) names but does not declare (a subtype of object), a name repeated with its type, an
// object that repeats a constant. A repeat with another type is two things under one name.
TEST(Ppddl, AcceptsWhatMdpsimAcceptsAndRefusesTwoTypesForOneName) {
  const std::string domain = R"((define (domain cars) (:requirements :typing)
  (:types car car - vehicle place) (:constants home - place)
  (:predicates (at ?v - vehicle ?p - place))
  (:action park :parameters (?v - vehicle) :effect (at ?v home))))";
  const ppddl::Domain d = ppddl::parseDomain(domain, "cars.pddl");
  ASSERT_EQ(d.types.size(), 3u);  // car (once), place, and vehicle as a subtype of object
  EXPECT_EQ(d.types[0].name, "car");
  EXPECT_EQ(d.types[0].type, "vehicle");
  EXPECT_EQ(d.types[2].name, "vehicle");
  EXPECT_EQ(d.types[2].type, "object");
  const ppddl::Problem p = ppddl::parseProblem(
      "(define (problem p) (:domain cars) (:objects c1 c2 c1 - car home - place) (:init) "
      "(:goal (at c1 home)))",
      "p.pddl", d);
  ASSERT_EQ(p.objects.size(), 2u);  // c1 once; home is the domain's constant
  EXPECT_EQ(p.objects[1].name, "c2");
  const ConvertedProblem c = convertToNid(d, p);
  EXPECT_EQ(c.domain.objects.size(), 3u);
  try {
    ppddl::parseProblem(
        "(define (problem p) (:domain cars) (:objects c1 - car home) (:init) "
        "(:goal (at c1 home)))",
        "q.pddl", d);
    FAIL() << "home read as an object and a place";
  } catch (const util::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "q.pddl:1:55: object 'home' of type 'object' is a constant of the domain of "
                 "type 'place'");
  }
}

// A lone \r (old Mac files) ends a line as \n and \r\n do, so the positions of errors match
// what an editor shows; a ';' comment ends there too.
TEST(Ppddl, EveryKindOfLineEndCountsOneLine) {
  try {
    readSExprs("(define ; c\r(domain d)\r\n(:requirements))\r )", "mac.pddl");
    FAIL() << "no error";
  } catch (const util::InputError& e) {
    EXPECT_EQ(e.where().line, 4);
    EXPECT_EQ(e.where().column, 2);
  }
  const std::vector<SExpr> lists = readSExprs("(a ; b\r c)", "mac.pddl");
  ASSERT_EQ(lists.size(), 1u);
  EXPECT_EQ(lists[0].items.size(), 2u);  // 'b' was inside the comment, 'c' was not
}

TEST(Ppddl, MalformedFilesGiveTheirExpectedErrors) {
  // each file: "; expect: LINE:COL: message" (a domain) or "; problem-of: FILE" (a problem,
  // read with that domain from the same folder)
  const std::string dir = std::string(NIDPLAN_TEST_DATA) + "/malformed_ppddl";
  std::size_t checked = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string path = e.path().string();
    const std::string text = util::readFile(path);
    auto header = [&](const std::string& key) {
      std::istringstream in(text);
      std::string line;
      const std::string tag = "; " + key + ": ";
      while (std::getline(in, line))
        if (line.rfind(tag, 0) == 0)
          return line.substr(tag.size());
      return std::string();
    };
    const std::string expect = header("expect");
    if (expect.empty())
      continue;  // a valid domain that problems use
    const std::string domain_of = header("problem-of");
    try {
      if (domain_of.empty()) {
        const ppddl::Domain d = ppddl::parseDomain(text, path);
        const ppddl::Problem p = ppddl::parseProblem(text, path, d);
        convertToNid(d, p);
      } else {
        const auto [d, p] = ppddl::readPpddl(dir + "/" + domain_of, path);
        convertToNid(d, p);
      }
      ADD_FAILURE() << path << ": no error, expected " << expect;
    } catch (const util::InputError& err) {
      const std::string want = path + ":" + expect;
      EXPECT_EQ(std::string(err.what()).substr(0, want.size()), want);
    }
    ++checked;
  }
  EXPECT_GE(checked, 12u);
}
