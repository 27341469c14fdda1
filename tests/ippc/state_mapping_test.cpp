// Server states <-> relational states, and ground actions -> <act>, on a converted IPPC problem
// (triangle tireworld p01).

#include "nidplan/ippc/state_mapping.h"

#include <gtest/gtest.h>

#include <string>

#include "nidplan/relational/io/ppddl.h"
#include "nidplan/relational/io/ppddl_to_nid.h"
#include "tireworld_fixture.h"

namespace {

using namespace nidplan;
using ippc::xml::parse;
using ippc::xml::write;

using nidplan::ippc_test::kP01;
using nidplan::ippc_test::tireworld;
using nidplan::ippc_test::Tireworld;

std::string stateError(const ippc::StateMapping& m, const std::string& xml) {
  try {
    m.toState(parse(xml));
  } catch (const util::InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(IppcStateMapping, StartStateAsTheServerSendsItWithoutStaticFacts) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  const Tireworld& t = tireworld();
  const ippc::StateMapping m(t.problem, ippc::staticPredicates(t.ppddl, t.problem));
  const std::string x = write(m.toXml(t.problem.domain.state, 0.0));
  EXPECT_EQ(x.find("road"), std::string::npos) << x;
  EXPECT_NE(x.find("<atom><predicate>vehicle-at</predicate><term>l-1-1</term></atom>"),
            std::string::npos)
      << x;
  EXPECT_NE(x.find("<atom><predicate>not-flattire</predicate></atom>"), std::string::npos) << x;
  EXPECT_NE(x.find("<fluent><function>reward</function><value>0</value></fluent></state>"),
            std::string::npos)
      << x;
  // 1 vehicle-at, 3 spare-in (l-3-1 is listed twice in the file), not-flattire
  EXPECT_EQ(m.toXml(t.problem.domain.state).children.size(), 5u);
  const ippc::ServerState back = m.toState(m.toXml(t.problem.domain.state, 0.0));
  EXPECT_EQ(back.state, t.problem.domain.state);
  EXPECT_TRUE(back.has_reward);
  EXPECT_EQ(back.reward, 0.0);
  EXPECT_FALSE(back.is_goal);
}

TEST(IppcStateMapping, ReadsServerStatesCaseInsensitively) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  const Tireworld& t = tireworld();
  const ippc::StateMapping m(t.problem, ippc::staticPredicates(t.ppddl, t.problem));
  const ippc::ServerState s = m.toState(
      parse("<state><is-goal/><atom><predicate>VEHICLE-AT</predicate><term>L-1-3</term></atom>"
            "<atom><predicate>Not-FlatTire</predicate></atom>"
            "<atom><predicate>road</predicate><term>l-1-1</term><term>l-1-2</term></atom>"
            "<fluent><function>reward</function><value>-5/2</value></fluent></state>"));
  ASSERT_EQ(s.state.facts().size(), 2u);
  EXPECT_TRUE(s.state.holds(t.atom("vehicle_at", "l_1_3")));
  EXPECT_TRUE(s.state.holds(t.atom("not_flattire")));
  EXPECT_FALSE(s.state.holds(t.atom("hasspare")));
  EXPECT_EQ(s.state.objectCount(), t.problem.domain.objects.size());
  EXPECT_TRUE(s.is_goal);
  EXPECT_EQ(s.reward, -2.5);
  EXPECT_TRUE(t.problem.domain.goal.holds(s.state));
}

TEST(IppcStateMapping, UnknownNamesInAServerStateAreErrors) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  const Tireworld& t = tireworld();
  const ippc::StateMapping m(t.problem, ippc::staticPredicates(t.ppddl, t.problem));
  EXPECT_EQ(stateError(m,
                       "<state><atom><predicate>flying</predicate><term>l-1-1</term></atom>"
                       "</state>"),
            "server state: unknown predicate \"flying\" in (flying l-1-1)");
  EXPECT_EQ(stateError(m,
                       "<state><atom><predicate>vehicle-at</predicate><term>l-9-9</term>"
                       "</atom></state>"),
            "server state: unknown object \"l-9-9\" in (vehicle-at l-9-9)");
  EXPECT_EQ(stateError(m, "<state><atom><predicate>vehicle-at</predicate></atom></state>"),
            "server state: (vehicle-at) has 0 terms; \"vehicle-at\" takes 1");
  EXPECT_EQ(stateError(m,
                       "<state><fluent><function>fuel</function><value>1</value></fluent>"
                       "</state>"),
            "server state: unknown function \"fuel\" (only the reward fluent is supported)");
  EXPECT_EQ(stateError(m,
                       "<state><fluent><function>reward</function><value>x</value></fluent>"
                       "</state>"),
            "server state: the reward: \"x\" is not a number");
  EXPECT_EQ(stateError(m, "<state><atom><term>l-1-1</term></atom></state>"),
            "<atom> has no <predicate>");
  EXPECT_EQ(stateError(m, "<round-init/>"), "expected a <state> from the server, got <round-init>");
  EXPECT_EQ(stateError(m, "<state><blob/></state>"), "server state: unexpected <blob>");
  // a static predicate is only skipped when the mapping is told it is one
  const ippc::StateMapping strict(t.problem);
  EXPECT_EQ(stateError(strict,
                       "<state><atom><predicate>road</predicate><term>l-1-1</term>"
                       "<term>l-1-2</term></atom></state>"),
            "server state: unknown predicate \"road\" in (road l-1-1 l-1-2)");
}

TEST(IppcStateMapping, ActionsBecomeCompactActMessages) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  const Tireworld& t = tireworld();
  const ippc::StateMapping m(t.problem);
  const relational::GroundAction move = t.action("move_car", {"l_1_1", "l_1_2"});
  EXPECT_EQ(write(m.actMessage(move)),
            "<act><action><name>move-car</name><term>l-1-1</term><term>l-1-2</term></action>"
            "</act>");
  EXPECT_EQ(m.actionText(move), "(move-car l-1-1 l-1-2)");
  const relational::GroundAction change = t.action("changetire", {});
  EXPECT_EQ(write(m.actMessage(change)), "<act><action><name>changetire</name></action></act>");
  EXPECT_EQ(m.toAction(m.actMessage(move)), move);
  EXPECT_EQ(m.toAction(m.actMessage(change)), change);
  EXPECT_EQ(m.toAction(parse("<act><action><name>MOVE-CAR</name><term>L-1-1</term>"
                             "<term>l-1-2</term></action></act>")),
            move);
  EXPECT_FALSE(m.toAction(parse("<act><action><name>fly</name></action></act>")));
  EXPECT_FALSE(
      m.toAction(parse("<act><action><name>move-car</name><term>l-1-1</term>"
                       "</action></act>")));
  EXPECT_FALSE(
      m.toAction(parse("<act><action><name>loadtire</name><term>x</term></action>"
                       "</act>")));
}

TEST(IppcStateMapping, StaticPredicatesAreTheCompiledAwayOnes) {
  NIDPLAN_SKIP_WITHOUT_IPPC();
  const Tireworld& t = tireworld();
  EXPECT_EQ(ippc::staticPredicates(t.ppddl, t.problem), std::vector<std::string>{"road"});
}

TEST(IppcStateMapping, NumbersAsTheServerPrintsThem) {
  EXPECT_EQ(ippc::parseNumber("3", "v"), 3.0);
  EXPECT_EQ(ippc::parseNumber("-2", "v"), -2.0);
  EXPECT_EQ(ippc::parseNumber("5/2", "v"), 2.5);
  EXPECT_EQ(ippc::parseNumber("6.5", "v"), 6.5);
  EXPECT_THROW(ippc::parseNumber("1/0", "v"), util::InputError);
  EXPECT_THROW(ippc::parseNumber("", "v"), util::InputError);
  EXPECT_THROW(ippc::parseNumber("3x", "v"), util::InputError);
  EXPECT_THROW(ippc::parseNumber("nan", "v"), util::InputError);
}

}  // namespace
