// Round trips of libPRADA's four file kinds, and reading files in the form libPRADA writes.

#include "nidplan/relational/io/prada_files.h"

#include <gtest/gtest.h>

#include "nidplan/relational/io/domain_folder.h"
#include "nidplan/relational/io/experience_file.h"
#include "nidplan/util/atomic_file.h"

using namespace nidplan::relational;
using namespace nidplan::relational::io;
using nidplan::util::readFile;

namespace {

const std::string kData = NIDPLAN_TEST_DATA;
const std::string kDomains = std::string(NIDPLAN_SOURCE_DIR) + "/domains";

struct Loaded {
  SymbolTable symbols;
  ObjectTable objects;
  RuleSet rules;
  State state;
  Goal goal;
};

Loaded load(const std::string& symbols, const std::string& rules, const std::string& state,
            const std::string& reward) {
  Loaded l;
  l.symbols = readSymbols(readFile(symbols), symbols);
  l.state = readState(readFile(state), state, l.symbols, l.objects);
  l.rules = readRules(readFile(rules), rules, l.symbols, l.objects, NewObjects::Reject);
  l.goal = readGoal(readFile(reward), reward, l.symbols, l.objects);
  return l;
}

void expectRoundTrip(const Loaded& a) {
  // write -> read gives the same objects; write(read(write)) gives the same text
  const std::string sym_text = writeSymbols(a.symbols);
  const SymbolTable symbols = readSymbols(sym_text, "written-symbols");
  ASSERT_EQ(symbols.size(), a.symbols.size());
  for (std::size_t i = 0; i < symbols.size(); ++i)
    EXPECT_TRUE(symbols.all()[i] == a.symbols.all()[i]) << a.symbols.all()[i].name;
  EXPECT_EQ(writeSymbols(symbols), sym_text);

  ObjectTable objects;
  const std::string state_text = writeState(a.state, a.symbols, a.objects);
  const State state = readState(state_text, "written-state", symbols, objects);
  EXPECT_EQ(objects.names(), a.objects.names());
  EXPECT_TRUE(state == a.state);
  EXPECT_EQ(writeState(state, symbols, objects), state_text);

  const std::string rules_text = writeRules(a.rules, a.symbols, a.objects);
  const RuleSet rules =
      readRules(rules_text, "written-rules", symbols, objects, NewObjects::Reject);
  ASSERT_EQ(rules.rules.size(), a.rules.rules.size());
  for (std::size_t i = 0; i < rules.rules.size(); ++i)
    EXPECT_TRUE(rules.rules[i] == a.rules.rules[i]) << "rule " << i;
  EXPECT_EQ(rules.trailing_comments, a.rules.trailing_comments);
  EXPECT_EQ(writeRules(rules, symbols, objects), rules_text);

  const std::string goal_text = writeGoal(a.goal, a.symbols, a.objects);
  const Goal goal = readGoal(goal_text, "written-reward", symbols, objects);
  EXPECT_EQ(goal.kind, a.goal.kind);
  EXPECT_EQ(goal.literals, a.goal.literals);
  EXPECT_EQ(writeGoal(goal, symbols, objects), goal_text);
}

}  // namespace

TEST(PradaFiles, DesktopDomainRoundTrips) {
  const std::string d = kDomains + "/desktop/";
  expectRoundTrip(
      load(d + "symbols.dat", d + "rules.dat", d + "p6/state.dat", d + "p6/reward.dat"));
}

TEST(PradaFiles, RobotTableDomainRoundTrips) {
  // numbered files, the names in objects.dat: read with it, the objects have their names
  const Domain dom = loadDomain(DomainFiles::inFolder(kDomains + "/robot_table/"));
  const Loaded l{dom.symbols, dom.objects, dom.rules, dom.state, dom.goal};
  EXPECT_EQ(l.objects.names(), (std::vector<std::string>{"a", "b", "c", "table", "robot"}));
  expectRoundTrip(l);
}

TEST(PradaFiles, LibpradaStyleFilesReadIn) {
  const std::string d = kData + "/libprada/";
  const Loaded l = load(d + "symbols.dat", d + "rules.dat", d + "state.dat", d + "reward.dat");

  // symbols: the types block is skipped; kinds and definitions as written
  ASSERT_EQ(l.symbols.size(), 16u);
  const Symbol& size = l.symbols[*l.symbols.find("size")];
  EXPECT_EQ(size.range, RangeKind::IntegerSet);
  EXPECT_EQ(size.values, (std::vector<int>{1, 2, 3}));
  const Symbol& clear = l.symbols[*l.symbols.find("clear")];
  EXPECT_EQ(clear.def().quantifier, Definition::Quantifier::ForAll);
  EXPECT_EQ(clear.def().quantified, (std::vector<int>{1}));
  const Symbol& diff = l.symbols[*l.symbols.find("diff")];
  EXPECT_FALSE(diff.isEvaluated());
  EXPECT_EQ(diff.def().text, "height");

  // rules: header dropped, comments kept, commas, '--', missing noise line = 1 - sum
  ASSERT_EQ(l.rules.rules.size(), 4u);
  EXPECT_TRUE(l.rules.rules[0].is_default);
  EXPECT_EQ(l.rules.rules[0].comments,
            (std::vector<std::string>{
                "# written by a learner: comments like this one stay with the rule below"}));
  EXPECT_EQ(l.rules.rules[1].comments, (std::vector<std::string>{"# rule 1"}));
  EXPECT_EQ(l.rules.rules[1].context.size(), 4u);
  EXPECT_EQ(l.rules.rules[1].outcomes[1].changes.size(), 2u);
  const Rule& puton = l.rules.rules[2];
  EXPECT_EQ(puton.context[1].relation, Relation::GreaterEqual);
  EXPECT_EQ(puton.context[2].relation, Relation::False);
  ASSERT_TRUE(puton.outcomes[0].reward.has_value());
  EXPECT_EQ(*puton.outcomes[0].reward, 0.5);
  EXPECT_TRUE(puton.outcomes[1].changes.empty());  // <no-change>
  EXPECT_NEAR(puton.noise_probability, 0.1, 1e-12);
  EXPECT_EQ(l.rules.rules[3].outcomes[0].changes[2].relation, Relation::Increase);
  EXPECT_EQ(l.rules.trailing_comments, (std::vector<std::string>{"# the end"}));

  // state: derived literals given in the file are recomputed; values kept
  const ObjectIndex o61 = *l.objects.find("61"), o62 = *l.objects.find("62");
  const SymbolId sz = *l.symbols.find("size");
  EXPECT_EQ(l.state.value(makeAtom(sz, &o61, 1)), 2.0);
  const SymbolId cl = *l.symbols.find("clear");
  EXPECT_TRUE(l.state.holds(makeAtom(cl, &o62, 1)));
  EXPECT_FALSE(l.state.holds(makeAtom(cl, &o61, 1)));

  // reward: the count line libPRADA's writer emits
  EXPECT_EQ(l.goal.literals.size(), 2u);
  EXPECT_EQ(l.goal.literals[1].relation, Relation::False);
  expectRoundTrip(l);
}

TEST(PradaFiles, GoalOfTypeZeroAndWithoutCountLine) {
  SymbolTable symbols = readSymbols("on 2 primitive binary\n", "s");
  ObjectTable objects;
  objects.intern("a");
  objects.intern("b");
  const Goal one = readGoal("0\non(a b)\n", "r", symbols, objects);
  EXPECT_EQ(one.kind, Goal::Kind::Literal);
  EXPECT_EQ(writeGoal(one, symbols, objects), "0\non(a b)\n");
  const Goal list = readGoal("1\non(a b) -on(b a)\n", "r", symbols, objects);
  EXPECT_EQ(list.literals.size(), 2u);
}

TEST(PradaFiles, MissingDefaultRuleIsGenerated) {
  SymbolTable symbols = readSymbols("go 0 action binary\nat 0 primitive binary\n", "s");
  ObjectTable objects;
  RuleSet rules =
      readRules("ACTION:\n go()\nCONTEXT:\n --\nOUTCOMES:\n 0.8 at()\n", "r", symbols, objects);
  EXPECT_FALSE(rules.hasDefaultRule());
  EXPECT_NEAR(rules.rules[0].noise_probability, 0.2, 1e-12);  // 1 - sum, no noise line
  rules.ensureDefaultRule();
  ASSERT_TRUE(rules.hasDefaultRule());
  EXPECT_EQ(rules.defaultRule(), 0u);
  EXPECT_EQ(rules.rulesFor(*symbols.find("go")), (std::vector<std::size_t>{1}));
}

// An 'integers' function holds whole numbers: a state or an outcome that gives it 1.5 is
// refused where the number stands; a comparison in a context may still name any number.
TEST(PradaFiles, IntegerFunctionsRefuseFractions) {
  const SymbolTable symbols = readSymbols("go 0 action binary\nlevel 0 primitive integers\n", "s");
  ObjectTable objects;
  EXPECT_EQ(readState("level()=2\n", "st", symbols, objects).values().size(), 1u);
  try {
    readState("level()=1.5\n", "st", symbols, objects);
    FAIL() << "1.5 read as an integer";
  } catch (const nidplan::util::InputError& e) {
    EXPECT_STREQ(e.what(), "st:1:9: 'level' has integer values, not 1.5");
  }
  try {
    readRules("ACTION:\n go()\nCONTEXT:\n level()>1.5\nOUTCOMES:\n 1 level()=2.5\n", "r", symbols,
              objects);
    FAIL() << "an outcome set 2.5";
  } catch (const nidplan::util::InputError& e) {
    EXPECT_STREQ(e.what(), "r:6:12: 'level' has integer values, not 2.5");
  }
}

// Old Mac files end lines with a lone \r: each is one line, so errors name the line an editor
// shows.
TEST(PradaFiles, LoneCarriageReturnsEndLines) {
  const SymbolTable symbols = readSymbols("go 0 action binary\rat 0 primitive binary\r", "s");
  ObjectTable objects;
  const RuleSet rules =
      readRules("ACTION:\r go()\r\nCONTEXT:\r --\rOUTCOMES:\r 0.8 at()\r", "r", symbols, objects);
  ASSERT_EQ(rules.rules.size(), 1u);
  EXPECT_EQ(rules.rules[0].outcomes.size(), 1u);
  try {
    readRules("ACTION:\r go()\rCONTEXT:\r --\rOUTCOMES:\r 0.8 nothere()\r", "r", symbols, objects);
    FAIL() << "no error";
  } catch (const nidplan::util::InputError& e) {
    EXPECT_EQ(e.where().line, 6);
  }
}

TEST(PradaFiles, LoadDomainRejectsRuleObjectsOutsideTheState) {
  // the rules name object 60, which this state does not have: refused at its place
  const std::string d = kData + "/libprada/";
  const DomainFiles files{d + "symbols.dat", d + "rules.dat", d + "state_without_60.dat",
                          d + "reward.dat", ""};
  try {
    loadDomain(files);
    FAIL() << "no error";
  } catch (const nidplan::util::InputError& e) {
    EXPECT_EQ(std::string(e.what()), d + "rules.dat:19:21: unknown object '60' (not in the state)");
  }
}

namespace {

// domains/robot_table (its objects named through objects.dat), and its start state after a
// grasp of a
Loaded robotTable() {
  const Domain dom = loadDomain(DomainFiles::inFolder(kDomains + "/robot_table"));
  return {dom.symbols, dom.objects, dom.rules, dom.state, dom.goal};
}

State afterGraspingA(const Loaded& d) {
  ObjectTable objects = d.objects;
  return readState(
      "cylinder(a) cylinder(c) table(table) robot(robot) inhand(a) on(b table) "
      "on(c table)",
      "grasped", d.symbols, objects, NewObjects::Reject);
}

}  // namespace

TEST(StateChange, IsWrittenAsAnOutcomeAndReadsBackAsOne) {
  const Loaded d = robotTable();
  const State grasped = afterGraspingA(d);
  EXPECT_EQ(writeStateChange(d.state, grasped, d.symbols, d.objects),
            "-on(a table) inhand(a) -home(robot)");
  EXPECT_EQ(writeStateChange(grasped, d.state, d.symbols, d.objects),
            "on(a table) -inhand(a) home(robot)");
  EXPECT_EQ(writeStateChange(d.state, d.state, d.symbols, d.objects), "<no-change>");
}

TEST(StateChange, FunctionValuesThatChangeOrDisappear) {
  const Loaded c = load(kData + "/coins/symbols.dat", kData + "/coins/rules.dat",
                        kData + "/coins/state.dat", kData + "/coins/reward.dat");
  ObjectTable objects = c.objects;
  // count(a) from 1 to 2, count(b) newly 3; then count(a) unset (libPRADA's 0)
  const State more = readState("coin(a) coin(b) coin(c) heads(b) count(a)=2 count(b)=3", "more",
                               c.symbols, objects, NewObjects::Reject);
  const State none =
      readState("coin(a) coin(b) coin(c) heads(b)", "none", c.symbols, objects, NewObjects::Reject);
  EXPECT_EQ(writeStateChange(c.state, more, c.symbols, c.objects), "count(a)=2 count(b)=3");
  EXPECT_EQ(writeStateChange(c.state, none, c.symbols, c.objects), "count(a)=0");
}

TEST(ExperienceFile, RoundTripsAndNamesTheLineOfABrokenTriple) {
  const Loaded d = robotTable();
  const State grasped = afterGraspingA(d);
  GroundAction grasp;
  grasp.symbol = *d.symbols.find("graspCylinder");
  grasp.arity = 1;
  grasp.args[0] = *d.objects.find("a");
  GroundAction home;
  home.symbol = *d.symbols.find("homing");
  const std::vector<Experience> written = {{d.state, grasp, grasped, "trial 1, step 1"},
                                           {grasped, home, grasped, "trial 1, step 2"}};
  const std::string text = writeExperiences(written, d.symbols, d.objects);
  EXPECT_EQ(text.substr(0, text.find('\n')), "[a b c table robot]");
  EXPECT_NE(text.find("\n# trial 1, step 2\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\ngraspCylinder(a)\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\nhoming()\n"), std::string::npos) << text;

  ObjectTable read_objects;
  const std::vector<Experience> read =
      readExperiences(text, "experience.dat", d.symbols, read_objects);
  EXPECT_EQ(read_objects.names(), d.objects.names());
  ASSERT_EQ(read.size(), 2u);
  for (std::size_t i = 0; i < read.size(); ++i) {
    EXPECT_TRUE(read[i].before == written[i].before) << i;
    EXPECT_TRUE(read[i].action == written[i].action) << i;
    EXPECT_TRUE(read[i].after == written[i].after) << i;
    EXPECT_EQ(read[i].comment, written[i].comment);
  }
  EXPECT_EQ(writeExperiences(read, d.symbols, read_objects), text);

  auto errorOf = [&](const std::string& broken) {
    ObjectTable o;
    try {
      readExperiences(broken, "experience.dat", d.symbols, o);
    } catch (const nidplan::util::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  // cut short after the action (line 4 is the last), a state where the action belongs, an
  // object the list does not have
  EXPECT_NE(errorOf("[a b]\n# x\non(a b)\ngraspCylinder(a)\n").find("experience.dat:4:"),
            std::string::npos);
  EXPECT_NE(errorOf("[a b]\non(a b)\non(b a)\non(a b)\n").find("experience.dat:3:"),
            std::string::npos);
  EXPECT_NE(errorOf("[a b]\non(a b)\ngraspCylinder(q)\non(a b)\n").find("unknown object 'q'"),
            std::string::npos);
}
