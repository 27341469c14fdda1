// The readers' bounds (read_limits.h, ConversionLimits::max_ground_actions): a file at its bound
// is read whole, one item beyond it is refused at the line where the bound is crossed, with the
// setting that raises it named. Small bounds stand for the defaults, which are too large for a
// test.

#include <gtest/gtest.h>

#include "nidplan/relational/io/experience_file.h"
#include "nidplan/relational/io/ppddl.h"
#include "nidplan/relational/io/ppddl_to_nid.h"
#include "nidplan/relational/io/prada_files.h"
#include "nidplan/relational/io/trajectory_file.h"
#include "nidplan/util/error.h"

namespace {

using namespace nidplan;
using namespace nidplan::relational;

const char* kSymbols = "move 2 action binary\non 2 primitive binary\nclear 1 primitive binary\n";

// The default rule and two move rules: the second move rule's ACTION: is on line 14.
const char* kRules =
    "ACTION:\n  default()\nCONTEXT:\n  --\nOUTCOMES:\n  1 <no-change>\n\n"
    "ACTION:\n  move(X Y)\nCONTEXT:\n  clear(X)\nOUTCOMES:\n  1 on(X Y)\n"
    "ACTION:\n  move(X Y)\nCONTEXT:\n  clear(X) clear(Y)\nOUTCOMES:\n  0.5 on(X Y)\n  0.5 "
    "<noise>\n";

// Three transitions; the third starts on line 10.
const char* kExperience =
    "[a b]\n"
    "# 1\nclear(a)\nmove(a b)\non(a b)\n"
    "# 2\non(a b)\nmove(b a)\non(b a)\n"
    "# 3\non(b a)\nmove(a b)\non(a b)\n";

// A trajectory of three actions; the third is on line 9.
const char* kTrajectory =
    "# t=0\nclear(a)\nmove(a b)\n# t=1\non(a b)\nmove(b a)\n# t=2\non(b a)\nmove(a b)\non(a b)\n";

// Every place joined to every other: 3 places, 6 ground moves.
const char* kRoads =
    "(define (domain roads) (:requirements :typing :probabilistic-effects)\n"
    " (:types place) (:predicates (at ?p - place) (road ?a ?b - place))\n"
    " (:action move :parameters (?a ?b - place) :precondition (and (at ?a) (road ?a ?b))\n"
    "  :effect (probabilistic 0.9 (and (not (at ?a)) (at ?b)))))\n";
const char* kMap =
    "\n(define (problem map) (:domain roads) (:objects p0 p1 p2 - place)\n"
    " (:init (at p0) (road p0 p1) (road p0 p2) (road p1 p0) (road p1 p2) (road p2 p0)\n"
    "  (road p2 p1))\n (:goal (at p2)))\n";

// The error `read` throws; fails the test if it throws none.
template <typename F>
util::InputError refusal(F read) {
  try {
    read();
  } catch (const util::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "not refused";
  return util::InputError("none");
}

TEST(ReadLimits, RulesBeyondTheBoundAreRefusedAtTheFirstRuleBeyond) {
  const SymbolTable symbols = io::readSymbols(kSymbols, "symbols.dat");
  ObjectTable objects;
  EXPECT_EQ(
      io::readRules(kRules, "rules.dat", symbols, objects, io::NewObjects::Add, 3).rules.size(),
      3u);
  const util::InputError e = refusal(
      [&] { io::readRules(kRules, "rules.dat", symbols, objects, io::NewObjects::Add, 2); });
  EXPECT_EQ(e.where().file, "rules.dat");
  EXPECT_EQ(e.where().line, 14);
  EXPECT_NE(e.message().find("more than 2 rules"), std::string::npos) << e.message();
  EXPECT_NE(e.message().find("relational::io::kMaxRules"), std::string::npos) << e.message();
}

// The reader checks its one default rule without indexing the rules after each one.
TEST(ReadLimits, ASecondDefaultRuleIsStillRefused) {
  const SymbolTable symbols = io::readSymbols(kSymbols, "symbols.dat");
  ObjectTable objects;
  const std::string twice =
      std::string(kRules) + "\nACTION:\n  default()\nCONTEXT:\n  --\nOUTCOMES:\n  1 <no-change>\n";
  const util::InputError e = refusal([&] { io::readRules(twice, "rules.dat", symbols, objects); });
  EXPECT_EQ(e.where().line, 22);
  EXPECT_NE(e.message().find("a second default rule"), std::string::npos) << e.message();
}

TEST(ReadLimits, TransitionsBeyondTheBoundAreRefusedAtTheFirstOneBeyond) {
  const SymbolTable symbols = io::readSymbols(kSymbols, "symbols.dat");
  {
    ObjectTable objects;
    EXPECT_EQ(io::readExperiences(kExperience, "experience.dat", symbols, objects, 3).size(), 3u);
  }
  ObjectTable objects;
  const util::InputError e =
      refusal([&] { io::readExperiences(kExperience, "experience.dat", symbols, objects, 2); });
  EXPECT_EQ(e.where().file, "experience.dat");
  EXPECT_EQ(e.where().line, 11);
  EXPECT_NE(e.message().find("more than 2 transitions"), std::string::npos) << e.message();
}

TEST(ReadLimits, TrajectoryActionsBeyondTheBoundAreRefused) {
  const SymbolTable symbols = io::readSymbols(kSymbols, "symbols.dat");
  const std::string whole = kTrajectory;
  {
    ObjectTable objects;
    EXPECT_EQ(io::readLearningData(whole, "trial.dat", symbols, objects, nullptr, 3).size(), 3u);
  }
  ObjectTable objects;
  const util::InputError e =
      refusal([&] { io::readLearningData(whole, "trial.dat", symbols, objects, nullptr, 2); });
  EXPECT_EQ(e.where().file, "trial.dat");
  EXPECT_EQ(e.where().line, 9);
  EXPECT_NE(e.message().find("more than 2 transitions"), std::string::npos) << e.message();
}

TEST(ReadLimits, GroundActionsBeyondTheBoundAreRefusedAtTheProblem) {
  const io::ppddl::Domain d = io::ppddl::parseDomain(kRoads, "roads.pddl");
  const io::ppddl::Problem p = io::ppddl::parseProblem(kMap, "map.pddl", d);
  io::ConversionLimits limits;
  limits.max_ground_actions = 6;
  EXPECT_EQ(io::convertToNid(d, p, limits).ground_actions, 6u);
  limits.max_ground_actions = 5;
  const util::InputError e = refusal([&] { io::convertToNid(d, p, limits); });
  EXPECT_EQ(e.where().file, "map.pddl");
  EXPECT_EQ(e.where().line, 2);
  EXPECT_NE(e.message().find("more than 5 reachable ground actions (grounding move)"),
            std::string::npos)
      << e.message();
  EXPECT_NE(e.message().find("ConversionLimits::max_ground_actions"), std::string::npos)
      << e.message();
}

}  // namespace
