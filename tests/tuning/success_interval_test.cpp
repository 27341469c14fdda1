// The Wilson score interval of a success rate, against the values Newcombe (Statistics in
// Medicine 17, 1998, table I, method 3) gives for his examples.

#include <gtest/gtest.h>

#include "nidplan/tuning/primitive_trials.h"

using nidplan::tuning::SuccessCount;

TEST(SuccessInterval, WilsonMatchesNewcombesTable) {
  struct Case {
    std::size_t successes, runs;
    double low, high;
  };
  for (const Case& c : {Case{81, 263, 0.2553, 0.3662}, Case{15, 148, 0.0624, 0.1605},
                        Case{0, 20, 0.0, 0.1611}, Case{1, 29, 0.0061, 0.1718}}) {
    const auto [low, high] = SuccessCount{c.runs, c.successes}.wilson95();
    EXPECT_NEAR(low, c.low, 1e-4) << c.successes << "/" << c.runs;
    EXPECT_NEAR(high, c.high, 1e-4) << c.successes << "/" << c.runs;
  }
}

TEST(SuccessInterval, StaysInTheUnitIntervalAndIsSymmetric) {
  const auto [all_low, all_high] = SuccessCount{20, 20}.wilson95();
  EXPECT_NEAR(all_low, 1.0 - 0.1611, 1e-4);  // the mirror of 0 of 20
  EXPECT_EQ(all_high, 1.0);
  const auto [low, high] = SuccessCount{10, 5}.wilson95();
  EXPECT_NEAR(low + high, 1.0, 1e-12);  // half the runs: centred on 0.5
  const auto [none_low, none_high] = SuccessCount{}.wilson95();
  EXPECT_EQ(none_low, 0.0);
  EXPECT_EQ(none_high, 1.0);
}
