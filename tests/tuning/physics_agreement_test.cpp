// Judging a physics by its statistics (tuning/physics_agreement.h): McNemar's exact p, the
// tallies of comparePhysics, and physics version 3 judged against version 2 on perturbed
// scenes of the grasp and of homing: its success rate within version 2's 95% Wilson interval,
// McNemar's test not against it, and its runs agreeing with version 2's at least as often as
// version 2's own with one settling step more.

#include "nidplan/tuning/physics_agreement.h"

#include <gtest/gtest.h>

#include <string>

#include "nidplan/motion/motion_report.h"
#include "nidplan/util/error.h"

namespace nidplan::tuning {
namespace {

TEST(PhysicsAgreement, McNemarsExactP) {
  VariantTally t;
  EXPECT_EQ(t.mcnemarP(), 1.0);  // never differ
  t.only_reference = 0;
  t.only_variant = 5;
  EXPECT_NEAR(t.mcnemarP(), 2.0 / 32.0, 1e-12);  // 2 P(X = 0), X ~ Bin(5, 1/2)
  t.only_reference = 1;
  EXPECT_NEAR(t.mcnemarP(), 2.0 * (1.0 + 6.0) / 64.0, 1e-12);  // 2 P(X <= 1), n = 6
  t.only_reference = 3;
  t.only_variant = 3;
  EXPECT_EQ(t.mcnemarP(), 1.0);  // capped
  t.only_reference = 900;        // large counts stay finite
  t.only_variant = 1000;
  EXPECT_GT(t.mcnemarP(), 0.0);
  EXPECT_LT(t.mcnemarP(), 0.05);
}

struct Judged {
  motion::MotionPrimitive primitive;
  TrialContext context;
};

Judged load(const std::string& name, const std::string& precisions = "") {
  const std::string dir = NIDPLAN_SOURCE_DIR "/primitives/";
  motion::MotionPrimitive p = motion::MotionPrimitive::fromFile(dir + name + ".yaml");
  if (!precisions.empty())
    motion::applyPrecisionsFile(p, dir + precisions);
  sim::TrialSettings t;
  t.aico.gauss_newton = 1;  // the fast motion layer
  t.aico.proximity_spheres = 0.003;
  return {p, TrialContext::load(p, p.scenarioFiles(), "", t)};
}

std::vector<PhysicsVariant> versions() {
  return {{"version 2", [](sim::TrialSettings t) { return t; }},
          {"version 2, one settling step more",
           [](sim::TrialSettings t) {
             t.execution.settle_steps += 1;
             t.execution.rest_steps = 0;
             return t;
           }},
          {"version 3", [](sim::TrialSettings t) { return sim::physicsVersion3(t); }}};
}

void expectVersionThreeAgrees(const Judged& j, int scenes) {
  AgreementSettings s;
  s.scenes = scenes;
  s.threads = 2;
  const AgreementResult r = comparePhysics(j.context, j.primitive, versions(), s);
  ASSERT_EQ(r.variants.size(), 3u);
  EXPECT_EQ(r.runs + r.skipped, j.context.scenes.size() * static_cast<std::size_t>(scenes));
  const VariantTally &v2 = r.variants[0], &floor = r.variants[1], &v3 = r.variants[2];
  // the reference against itself
  EXPECT_EQ(v2.same_physics, r.runs);
  EXPECT_EQ(v2.only_reference + v2.only_variant, 0u);
  EXPECT_EQ(v2.physics_cpu.size(), r.runs);
  const auto [lo, hi] = v2.success.wilson95();
  EXPECT_GE(v3.success.rate(), lo);
  EXPECT_LE(v3.success.rate(), hi);
  EXPECT_GT(v3.mcnemarP(), 0.05);
  EXPECT_GE(v3.same_physics, floor.same_physics);
  EXPECT_EQ(v3.success.unstable, v2.success.unstable);
}

TEST(PhysicsAgreement, VersionThreeGraspsAsVersionTwo) {
  expectVersionThreeAgrees(load("grasp_cylinder"), 4);
  expectVersionThreeAgrees(load("grasp_cylinder", "grasp_cylinder.tuned-by-hand.yaml"), 4);
}

TEST(PhysicsAgreement, VersionThreeHomesAndPlacesAsVersionTwo) {
  expectVersionThreeAgrees(load("homing"), 3);
  expectVersionThreeAgrees(load("place_cylinder"), 3);
}

TEST(PhysicsAgreement, RefusesBadSettings) {
  const Judged j = load("homing");
  AgreementSettings s;
  EXPECT_THROW(comparePhysics(j.context, j.primitive, {}, s), util::InputError);
  s.scenes = 0;
  EXPECT_THROW(comparePhysics(j.context, j.primitive, versions(), s), util::InputError);
  s.scenes = 1;
  s.noise_min = 0.2;
  s.noise_max = 0.1;
  EXPECT_THROW(comparePhysics(j.context, j.primitive, versions(), s), util::InputError);
}

}  // namespace
}  // namespace nidplan::tuning
