// The beta -> gamma mapping of thesis 4.3.2 on values worked out by hand.

#include "nidplan/tuning/gamma.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace nidplan::tuning;

TEST(Gamma, HandComputedGraspValue) {
  Thresholds t;
  t.d = 0.1;
  t.c = 1.0;
  t.m = 0.1;
  t.i = 100;
  t.g = 300;
  Measures b{0.05, 0.5, 0.05, 25, 10, 600, 1.0};
  // f1 = 10 (1 - 1 + 0.2) = 2; f2 = 0.5^5; f3 = 0.5^3; f4 = 0.5^2; f5 = 0.5^1.1; f6 = 0.2^1.1;
  // f7 = ((600 - 1000) / (200 - 1000))^2 = 0.25
  const double expect =
      2.0 * (0.03125 + 0.125 + 0.25 + std::pow(0.5, 1.1) + std::pow(0.2, 1.1) + 0.25);
  EXPECT_NEAR(gamma(b, t, true), expect, 1e-12);
  EXPECT_NEAR(gamma(b, t, false), expect - 2.0 * 0.25, 1e-12);  // placing/homing: no f7
  EXPECT_TRUE(successful(b, t, true));
}

// One term at a time, every other measure 0 (g at g_m), so that each published constant
// (thesis 4.3.2) has a hand-computed value of its own: with s = 1, f1 = eps_s eps_offset = 2.
TEST(Gamma, EachTermOnItsOwnByHand) {
  Thresholds t;
  t.d = 0.025;
  t.c = 0.5;
  t.m = 0.05;
  auto only = [](auto set) {
    Measures b{0.0, 0.0, 0.0, 0.0, 0.0, 1000.0, 1.0};
    set(b);
    return b;
  };
  // f2 = (d / theta_d)^n_d = 0.5^5
  EXPECT_NEAR(gamma(only([](Measures& b) { b.d = 0.0125; }), t, true), 2.0 * 0.03125, 1e-15);
  // f3 = (c / theta_c)^n_c = 0.5^3
  EXPECT_NEAR(gamma(only([](Measures& b) { b.c = 0.25; }), t, true), 2.0 * 0.125, 1e-15);
  // f4 = (m / theta_m)^n_m = 0.5^2
  EXPECT_NEAR(gamma(only([](Measures& b) { b.m = 0.025; }), t, true), 2.0 * 0.25, 1e-15);
  // f5 = (l / eta_l)^n_l = (100 / 50)^1.1 = 2.1435469250725863
  EXPECT_NEAR(gamma(only([](Measures& b) { b.l = 100.0; }), t, true), 4.2870938501451725, 1e-14);
  // f6 = (i / eta_i)^n_i = (25 / 50)^1.1 = 0.4665164957684037
  EXPECT_NEAR(gamma(only([](Measures& b) { b.i = 25.0; }), t, true), 0.9330329915368074, 1e-14);
  // f7 = ((g - g_m) / (eta_g - g_m))^n_g = (-600 / -800)^2 = 0.5625; placing has no f7
  const Measures g400 = only([](Measures& b) { b.g = 400.0; });
  EXPECT_NEAR(gamma(g400, t, true), 2.0 * 0.5625, 1e-15);
  EXPECT_EQ(gamma(g400, t, false), 0.0);
  // f1 = eps_s (1 - s + eps_offset): 10 * 1.2 at s = 0, 10 * (1/3 + 0.2) at s = 2/3
  const Measures failed = only([](Measures& b) {
    b.d = 0.0125;
    b.s = 0.0;
  });
  EXPECT_NEAR(gamma(failed, t, true), 12.0 * 0.03125, 1e-15);
  Measures two_thirds = failed;
  two_thirds.s = 2.0 / 3.0;
  EXPECT_NEAR(gamma(two_thirds, t, true), (10.0 / 3.0 + 2.0) * 0.03125, 1e-14);
}

TEST(Gamma, FailureCostsSixTimesMoreAndAHeldGraspCostsNothing) {
  Thresholds t;
  Measures ok{0.0, 0.0, 0.0, 0.0, 0.0, 1000.0, 1.0};
  EXPECT_EQ(gamma(ok, t, true), 0.0);  // every term 0: g at g_m
  Measures a{0.01, 0.2, 0.0, 10, 5, 1000, 1.0};
  Measures f = a;
  f.s = 0.0;
  // f1 goes from 10 * 0.2 to 10 * 1.2
  EXPECT_NEAR(gamma(f, t, true) / gamma(a, t, true), 6.0, 1e-12);
}

TEST(Gamma, SuccessFollowsTheThresholds) {
  Thresholds t;  // d 0.05, c 1, m 0.1, i 100, g 1000
  Measures b{0.01, 0.9, 0.0, 3, 20, 1000, 0};
  EXPECT_TRUE(successful(b, t, true));
  b.c = 1.0;  // contact
  EXPECT_FALSE(successful(b, t, true));
  b.c = 0.5;
  b.g = 999;  // the grasp did not hold for the whole test
  EXPECT_FALSE(successful(b, t, true));
  EXPECT_TRUE(successful(b, t, false));  // not a grasp: g does not count
  b.i = 100;
  EXPECT_FALSE(successful(b, t, false));
}

TEST(Measures, MeanOverScenariosGivesTheSuccessRate) {
  const Measures m = mean({{0.1, 1, 0, 10, 5, 100, 1},
                           {0.3, 3, 0.2, 30, 15, 300, 0},
                           {0.2, 2, 0.1, 20, 10, 200, 1},
                           {0.0, 0, 0.1, 0, 10, 0, 1}});
  EXPECT_NEAR(m.d, 0.15, 1e-12);
  EXPECT_NEAR(m.c, 1.5, 1e-12);
  EXPECT_NEAR(m.m, 0.1, 1e-12);
  EXPECT_NEAR(m.s, 0.75, 1e-12);
  EXPECT_NEAR(m.g, 150, 1e-12);
}
