#include "nidplan/util/random.h"

#include <gtest/gtest.h>

#include <cmath>

using nidplan::util::Rng;

TEST(Rng, SameSeedSameStream) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    differs = differs || x != c.next();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, KnownFirstValueOfMt19937_64) {
  // The C++ standard fixes mt19937_64's 10000th output for the default seed 5489.
  Rng r(5489);
  std::uint64_t x = 0;
  for (int i = 0; i < 10000; ++i)
    x = r.next();
  EXPECT_EQ(x, 9981545732273789042ULL);
}

TEST(Rng, UniformAndBelowStayInRange) {
  Rng r(7);
  for (int i = 0; i < 10000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    ASSERT_LT(r.below(7), 7u);
  }
}

TEST(Rng, CategoricalFrequenciesMatchWeights) {
  Rng r(11);
  const std::vector<double> w = {0.5, 0.0, 1.5, 2.0};
  std::vector<int> counts(4, 0);
  const int n = 40000;
  for (int i = 0; i < n; ++i)
    ++counts[r.categorical(w)];
  EXPECT_EQ(counts[1], 0);
  for (int k : {0, 2, 3}) {
    const double p = w[k] / 4.0;
    const double sigma = std::sqrt(n * p * (1 - p));
    EXPECT_NEAR(counts[k], n * p, 5 * sigma) << k;
  }
}

TEST(Rng, NormalHasUnitVariance) {
  Rng r(3);
  double s = 0, s2 = 0;
  const int n = 50000;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    s += x;
    s2 += x * x;
  }
  EXPECT_NEAR(s / n, 0.0, 0.03);
  EXPECT_NEAR(s2 / n, 1.0, 0.03);
}

TEST(Rng, DerivedStreamsDiffer) {
  EXPECT_NE(Rng::derive(1, 0), Rng::derive(1, 1));
  EXPECT_NE(Rng::derive(1, 0), Rng::derive(2, 0));
  EXPECT_EQ(Rng::derive(5, 9), Rng::derive(5, 9));
}
