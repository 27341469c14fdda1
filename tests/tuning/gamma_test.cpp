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
