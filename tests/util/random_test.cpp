#include "nidplan/util/random.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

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

// The values themselves, not only their range: each distribution against the standard's
// mt19937_64 (whose raw stream KnownFirstValueOfMt19937_64 pins) transformed by hand, and its
// moments, so that a generator returning 0 or a constant fails.
TEST(Rng, RawStreamIsMt19937_64) {
  Rng r(5489);
  EXPECT_EQ(r.next(), 14514284786278117030ULL);  // mt19937_64's first output for seed 5489
  Rng a(77);
  std::mt19937_64 e(77);
  for (int i = 0; i < 1000; ++i)
    ASSERT_EQ(a.next(), e()) << i;
}

TEST(Rng, UniformIsTheTop53BitsAndHasTheMomentsOfU01) {
  Rng r(7);
  std::mt19937_64 e(7);
  for (int i = 0; i < 1000; ++i)
    ASSERT_EQ(r.uniform(), static_cast<double>(e() >> 11) / 9007199254740992.0) << i;  // 2^53
  Rng scaled(7);
  std::mt19937_64 f(7);
  EXPECT_EQ(scaled.uniform(-2.0, 6.0), -2.0 + 8.0 * (static_cast<double>(f() >> 11) / 0x1p53));
  // mean 1/2 and variance 1/12, within 5 standard errors of 100,000 draws
  double sum = 0, sum2 = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n, variance = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 5 * std::sqrt(1.0 / 12.0 / n));
  EXPECT_NEAR(variance, 1.0 / 12.0, 5 * std::sqrt(1.0 / 180.0 / n));  // var of (u - 1/2)^2
}

TEST(Rng, BelowRejectsTheTopRemainderAndKeepsTheRest) {
  // n = 2^63 + 1: 2^64 mod n = 2^63 - 1, so outputs below that are drawn again (about half),
  // and an accepted x gives x mod n, i.e. x itself below n and x - n above
  const std::uint64_t n = (1ULL << 63) + 1, threshold = (1ULL << 63) - 1;
  Rng r(9);
  std::mt19937_64 e(9);
  int rejected = 0;
  for (int i = 0; i < 200; ++i) {
    std::uint64_t x = e();
    for (; x < threshold; x = e())
      ++rejected;
    ASSERT_EQ(r.below(n), x >= n ? x - n : x) << i;
  }
  EXPECT_GT(rejected, 50);  // the rejection was exercised
  // n = 7: every value equally often (5 standard deviations of 70,000 draws)
  std::vector<int> counts(7, 0);
  for (int i = 0; i < 70000; ++i)
    ++counts[r.below(7)];
  for (int k = 0; k < 7; ++k)
    EXPECT_NEAR(counts[k], 10000, 5 * std::sqrt(70000 * (1.0 / 7) * (6.0 / 7))) << k;
}

TEST(Rng, NormalIsThePolarMethodWithTheMomentsOfN01) {
  // the first pair by hand: uniforms in [-1, 1) from the raw stream until u^2 + v^2 < 1
  std::mt19937_64 e(3);
  auto uniform = [&] { return -1.0 + 2.0 * (static_cast<double>(e() >> 11) / 0x1p53); };
  double u, v, q;
  do {
    u = uniform();
    v = uniform();
    q = u * u + v * v;
  } while (q >= 1.0 || q == 0.0);
  const double f = std::sqrt(-2.0 * std::log(q) / q);
  Rng r(3);
  EXPECT_DOUBLE_EQ(r.normal(), u * f);
  EXPECT_DOUBLE_EQ(r.normal(), v * f);  // the spare
  // P(|x| < 1) = 0.6827 and E[x^4] = 3, within 5 standard errors of 50,000 draws
  const int n = 50000;
  int within = 0;
  double m4 = 0;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    within += std::fabs(x) < 1.0;
    m4 += x * x * x * x;
  }
  EXPECT_NEAR(within / static_cast<double>(n), 0.682689, 5 * std::sqrt(0.6827 * 0.3173 / n));
  EXPECT_NEAR(m4 / n, 3.0, 5 * std::sqrt(96.0 / n));  // var of x^4: 105 - 9
}

TEST(Rng, DeriveIsSplitMix64OfTheSeedAdvancedByTheStream) {
  // SplitMix64's first three outputs from state 0, as the reference splitmix64.c gives them
  EXPECT_EQ(Rng::derive(0, 0), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(Rng::derive(0, 1), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(Rng::derive(0, 2), 0x06C45D188009454FULL);
  // and from state 12345 advanced by 8 golden-ratio steps
  EXPECT_EQ(Rng::derive(12345, 7), 0x6E7411B06820371CULL);
}
