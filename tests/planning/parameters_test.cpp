#include "nidplan/planning/parameters.h"

#include <gtest/gtest.h>

#include "nidplan/util/error.h"

using namespace nidplan::planning;

TEST(ParameterSet, DeclaredRangesAreEnforced) {
  ParameterSet p;
  p.declare("horizon", "depth", 4, 1, 100, true);
  p.declare("c", "exploration", 1.0, 0, 10);
  EXPECT_EQ(p.get("horizon"), 4);
  p.set("horizon", 7);
  EXPECT_EQ(p.get("horizon"), 7);
  EXPECT_THROW(p.set("horizon", 0), nidplan::util::InputError);
  EXPECT_THROW(p.set("horizon", 2.5), nidplan::util::InputError);
  EXPECT_THROW(p.set("depth", 2), nidplan::util::InputError);
  p.setFromString("c=0.25");
  EXPECT_EQ(p.get("c"), 0.25);
  EXPECT_THROW(p.setFromString("c=abc"), nidplan::util::InputError);
  EXPECT_THROW(p.setFromString("c"), nidplan::util::InputError);
  EXPECT_EQ(p.get("horizon"), 7);  // failed sets change nothing
  try {
    p.set("x", 1);
  } catch (const nidplan::util::InputError& e) {
    EXPECT_STREQ(e.what(), "unknown parameter 'x' (this planner has: horizon, c)");
  }
  p.declare("samples", "sequences", 500, 1, 1e8, true);
  try {  // a number as big as it is read, not 9223372036854775808.000000
    p.set("samples", 9223372036854775808.0);
    ADD_FAILURE() << "out of range and set";
  } catch (const nidplan::util::InputError& e) {
    EXPECT_STREQ(e.what(), "parameter 'samples' must lie in [1, 1e+08], got 9.22337e+18");
  }
}
