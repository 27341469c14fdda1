// A physics trial of a primitive: success needs the desired outcome in the observed state, the
// rule covering the observed start state, and nothing disturbed on the way.

#include "nidplan/sim/primitive_trial.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "nidplan/motion/motion_report.h"
#include "nidplan/relational/io/domain_folder.h"
#include "nidplan/relational/io/prada_files.h"
#include "nidplan/util/error.h"

namespace nidplan::sim {
namespace {

const std::string kPrimitives = NIDPLAN_SOURCE_DIR "/primitives/";

relational::Domain robotTable() {
  return relational::io::loadDomain(
      relational::io::DomainFiles::inFolder(NIDPLAN_SOURCE_DIR "/domains/robot_table"));
}

bool holds(const TrialResult& t, const relational::State& s, const std::string& symbol,
           const std::vector<std::string>& args) {
  std::vector<relational::ObjectIndex> o;
  for (const std::string& a : args)
    o.push_back(*t.domain.objects.find(a));
  return s.holds(
      relational::makeAtom(*t.domain.symbols.find(symbol), o.data(), static_cast<int>(o.size())));
}

bool mentions(const TrialResult& t, const std::string& text) {
  return std::any_of(t.failures.begin(), t.failures.end(),
                     [&](const std::string& f) { return f.find(text) != std::string::npos; });
}

struct Homing {
  motion::MotionPrimitive primitive =
      motion::MotionPrimitive::fromFile(kPrimitives + "homing.yaml");
  motion::Scene scene = motion::Scene::fromFile(kPrimitives + "scenarios/home_1.yaml");
  relational::Domain domain = robotTable();

  TrialResult run(const TrialSettings& settings = {}) const {
    return runTrial(primitive, scene, primitive.defaultBindings(scene), domain, settings, 1);
  }
};

TEST(PrimitiveTrial, HomingIsObservedToReachHome) {
  const Homing h;
  const TrialResult t = h.run();
  ASSERT_TRUE(t.executed);
  EXPECT_TRUE(t.motion_success);
  // home(robot) is false before (the arm starts after a grasp) and true after
  EXPECT_FALSE(holds(t, t.observed_start, "home", {"robot"}));
  EXPECT_TRUE(holds(t, t.observed_end, "home", {"robot"}));
  // the cylinders stand on the table in both states, under their scene names
  for (const char* c : {"cyl1", "cyl2"}) {
    EXPECT_TRUE(holds(t, t.observed_start, "on", {c, "table"}));
    EXPECT_TRUE(holds(t, t.observed_end, "on", {c, "table"}));
  }
  EXPECT_FALSE(t.domain.objects.find("a"));  // the domain file's own objects are not used
  EXPECT_TRUE(t.outcome_observed);
  EXPECT_TRUE(t.undisturbed);
  EXPECT_FALSE(t.grasp);  // homing puts nothing in the hand
  EXPECT_TRUE(t.success) << (t.failures.empty() ? "" : t.failures.front());
  EXPECT_TRUE(t.failures.empty());
}

TEST(PrimitiveTrial, AnObjectThatMovesOnTheWayFailsTheAction) {
  Homing h;
  // cyl2 starts 5 cm above the table, far from the arm: it falls during the execution
  for (motion::SceneObject& o : h.scene.objects)
    if (o.name == "cyl2")
      o.shape.origin.translation().z() += 0.05;
  const TrialResult t = h.run();
  EXPECT_TRUE(t.motion_success);  // the trajectory itself is fine
  EXPECT_TRUE(t.outcome_observed);
  EXPECT_FALSE(t.undisturbed);
  EXPECT_FALSE(t.success);
  EXPECT_TRUE(mentions(t, "cyl2")) << t.failures.size();
}

TEST(PrimitiveTrial, ARuleThatDoesNotCoverTheObservedStartFailsTheAction) {
  Homing h;
  // starting at home: the homing rule's context -home(R) does not hold
  h.scene.start = h.scene.home;
  const TrialResult t = h.run();
  EXPECT_FALSE(t.outcome_observed);
  EXPECT_FALSE(t.success);
  EXPECT_TRUE(mentions(t, "covers homing() in the observed start state"));
}

TEST(PrimitiveTrial, WithoutPhysicsTheTrajectoryDecidesAndNoRuleIsNeeded) {
  const Homing h;
  TrialSettings s;
  s.physics = false;
  // an empty domain: the motion layer alone needs no rule
  const TrialResult t =
      runTrial(h.primitive, h.scene, h.primitive.defaultBindings(h.scene), {}, s, 1);
  EXPECT_FALSE(t.executed);
  EXPECT_TRUE(t.plan.measures.s);
  EXPECT_TRUE(t.success);
  EXPECT_THROW(runTrial(h.primitive, h.scene, {}, {}, TrialSettings{}, 1), util::InputError);
}

TEST(PrimitiveTrial, AGraspThatHoldsIsObservedInTheHand) {
  motion::MotionPrimitive grasp =
      motion::MotionPrimitive::fromFile(kPrimitives + "grasp_cylinder.yaml");
  motion::applyPrecisionsFile(grasp, kPrimitives + "grasp_cylinder.tuned-by-hand.yaml");
  const motion::Scene scene = motion::Scene::fromFile(kPrimitives + "scenarios/grasp_1.yaml");
  const auto bindings = grasp.defaultBindings(scene);
  EXPECT_EQ(graspedObject(grasp, bindings), "cyl1");
  const TrialResult t = runTrial(grasp, scene, bindings, robotTable(), {}, 1);
  ASSERT_TRUE(t.grasp);
  EXPECT_EQ(t.grasp_object, "cyl1");
  // the start state is the grasp rule's context: cyl1 on the table, the arm at home
  EXPECT_TRUE(holds(t, t.observed_start, "on", {"cyl1", "table"}));
  EXPECT_TRUE(holds(t, t.observed_start, "home", {"robot"}));
  // its outcome inhand(X) -on(X Y) -home(R), the obstacle untouched
  EXPECT_EQ(t.grasp->g, 1000);
  EXPECT_TRUE(holds(t, t.observed_end, "inhand", {"cyl1"}));
  EXPECT_FALSE(holds(t, t.observed_end, "on", {"cyl1", "table"}));
  EXPECT_FALSE(holds(t, t.observed_end, "home", {"robot"}));
  EXPECT_TRUE(holds(t, t.observed_end, "on", {"cyl2", "table"}));
  EXPECT_TRUE(t.success) << (t.failures.empty() ? "" : t.failures.front());
}

TEST(PrimitiveTrial, TheExpertGraspThatDoesNotHoldFailsTheGraspTest) {
  const motion::MotionPrimitive grasp =
      motion::MotionPrimitive::fromFile(kPrimitives + "grasp_cylinder.yaml");
  const motion::Scene scene = motion::Scene::fromFile(kPrimitives + "scenarios/grasp_4.yaml");
  const TrialResult t = runTrial(grasp, scene, grasp.defaultBindings(scene), robotTable(), {}, 1);
  ASSERT_TRUE(t.grasp);
  ASSERT_LT(t.grasp->g, 1000);  // the expert precisions hold cyl1 for part of the test only
  EXPECT_GT(t.grasp->g, 0);
  EXPECT_FALSE(t.success);
  EXPECT_TRUE(mentions(t, "the grasp of cyl1 held"));
}

TEST(PrimitiveTrial, OnlyAPositiveInhandNamesTheGraspedObject) {
  const motion::MotionPrimitive place =
      motion::MotionPrimitive::fromFile(kPrimitives + "place_cylinder.yaml");
  EXPECT_EQ(graspedObject(place, {{"X", "cyl1"}, {"Y", "box1"}}), "");  // -inhand(X)
}

TEST(PrimitiveTrial, APlacedCylinderIsObservedOnItsSupport) {
  motion::MotionPrimitive place =
      motion::MotionPrimitive::fromFile(kPrimitives + "place_cylinder.yaml");
  motion::applyPrecisionsFile(place, NIDPLAN_TEST_DATA "/sim/place_upright_precisions.yaml");
  const motion::Scene scene = motion::Scene::fromFile(kPrimitives + "scenarios/place_1.yaml");
  const auto bindings = place.defaultBindings(scene);
  EXPECT_EQ(bindings.at("X"), "cyl0");  // the held argument binds to the held object
  EXPECT_EQ(bindings.at("Y"), "box1");
  const TrialResult t = runTrial(place, scene, bindings, robotTable(), {}, 1);
  EXPECT_FALSE(t.grasp);
  // the rule's context: X in the hand, Y on the table
  EXPECT_TRUE(holds(t, t.observed_start, "inhand", {"cyl0"}));
  EXPECT_TRUE(holds(t, t.observed_start, "on", {"box1", "table"}));
  // its outcome: X on Y, no longer in the hand
  EXPECT_TRUE(holds(t, t.observed_end, "on", {"cyl0", "box1"}));
  EXPECT_FALSE(holds(t, t.observed_end, "inhand", {"cyl0"}));
  EXPECT_TRUE(t.success) << (t.failures.empty() ? "" : t.failures.front());
}

TEST(PrimitiveTrial, AnOutcomeTheDomainLacksIsAnInputError) {
  Homing h;
  relational::Domain d = h.domain;
  for (relational::Rule& r : d.rules.rules)
    if (!r.is_default && d.symbols[r.action.symbol].name == "homing")
      r.outcomes.clear();
  EXPECT_THROW(runTrial(h.primitive, h.scene, {}, d, {}, 1), util::InputError);
}

// What only the domain shows wrong in a primitive file is reported at the entry's line:
// action: (line 3 of homing.yaml), outcome: (5) and domain: (6).
TEST(PrimitiveTrial, ErrorsFoundInTheDomainNameThePrimitivesLine) {
  const std::string file =
      ::testing::TempDir() + "nidplan-homing-" + std::to_string(::getpid()) + ".yaml";
  const std::string text = [] {
    std::stringstream b;
    b << std::ifstream(kPrimitives + "homing.yaml").rdbuf();
    return b.str();
  }();
  auto edited = [&](const std::string& from, const std::string& to) {
    std::string t = text;
    t.replace(t.find(from), from.size(), to);
    std::ofstream(file) << t;
    return motion::MotionPrimitive::fromFile(file);
  };
  const relational::Domain domain = robotTable();
  struct Case {
    std::string from, to;
    int line;
    std::string says;
  };
  for (const Case& c : std::vector<Case>{
           {"action: homing", "action: flying", 3, "the domain has no action 'flying'"},
           {"\"home(R)\"", "\"home(R\"", 5, "outcome 'home(R', column 7: "},
           {"\"home(R)\"", "\"fly(R)\"", 5, "unknown"},
           {"domain: ../domains/robot_table", "domain: ../nowhere", 6, "its domain: "}}) {
    SCOPED_TRACE(c.to);
    const motion::MotionPrimitive p = edited(c.from, c.to);
    try {
      if (c.line == 6)
        actionDomain(p, "");
      else
        desiredRules(p, domain);
      ADD_FAILURE() << "no error";
    } catch (const util::InputError& e) {
      EXPECT_EQ(e.where().file, file);
      EXPECT_EQ(e.where().line, c.line) << e.what();
      EXPECT_NE(e.message().find(c.says), std::string::npos) << e.message();
    }
  }
  std::remove(file.c_str());
}

}  // namespace
}  // namespace nidplan::sim
