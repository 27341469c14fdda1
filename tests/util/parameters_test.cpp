// Declared parameters: bound once to the variables they set, listed, set by name within their
// ranges (whole numbers for an integer, 0 or 1 for a switch), read from NAME=VALUE, with
// messages that name the known parameters and the one likely meant.

#include "nidplan/util/parameters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "nidplan/util/error.h"

namespace nidplan::util {
namespace {

// What a planner's options look like: a struct whose members the set is bound to.
struct Options {
  int horizon = 4;
  double c = 1.0;
  bool exact = false;
  double scaled = 0.5;  // set through a setter that stores twice the value
};

ParameterSet parametersOf(Options& o) {
  ParameterSet s("uct");
  s.declare("horizon", "depth", &o.horizon, 1, 100);
  s.declare("c", "exploration", &o.c, 0, 10);
  s.declare("exact", "exact inference", &o.exact);
  s.declare(
      "half", "half of scaled", ParameterKind::Real, 0, 1, [&o] { return o.scaled / 2; },
      [&o](double v) { o.scaled = 2 * v; });
  return s;
}

std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ParameterSet, DeclaresEachWithItsKindRangeAndMeaning) {
  Options o;
  const ParameterSet s = parametersOf(o);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s.names(), (std::vector<std::string>{"horizon", "c", "exact", "half"}));
  EXPECT_EQ(s[0].kind, ParameterKind::Integer);
  EXPECT_EQ(s[1].kind, ParameterKind::Real);
  EXPECT_EQ(s[2].kind, ParameterKind::Bool);
  EXPECT_EQ(s[2].min, 0.0);
  EXPECT_EQ(s[2].max, 1.0);
  EXPECT_EQ(s.at("c").doc, "exploration");
  EXPECT_EQ(s.at("c").owner, "uct");
  EXPECT_EQ(rangeText(s.at("horizon")), "[1, 100]");
  EXPECT_EQ(s.get("horizon"), 4.0);
  EXPECT_EQ(s.get("half"), 0.25);
}

TEST(ParameterSet, ASetChangesTheBoundVariable) {
  Options o;
  ParameterSet s = parametersOf(o);
  s.set("horizon", 7);
  s.set("c", 0.25);
  s.set("exact", 1);
  s.set("half", 0.4);
  EXPECT_EQ(o.horizon, 7);
  EXPECT_EQ(o.c, 0.25);
  EXPECT_TRUE(o.exact);
  EXPECT_DOUBLE_EQ(o.scaled, 0.8);
  // and a change of the variable is what the set reads
  o.horizon = 9;
  EXPECT_EQ(s.get("horizon"), 9.0);
}

TEST(ParameterSet, RangesAndKindsAreEnforcedAndARefusedValueChangesNothing) {
  Options o;
  ParameterSet s = parametersOf(o);
  EXPECT_EQ(errorOf([&] { s.set("horizon", 0); }),
            "parameter 'horizon' of uct must be a whole number in [1, 100], got 0");
  EXPECT_EQ(errorOf([&] { s.set("horizon", 2.5); }),
            "parameter 'horizon' of uct must be a whole number in [1, 100], got 2.5");
  EXPECT_EQ(errorOf([&] { s.set("c", 11); }), "parameter 'c' of uct must lie in [0, 10], got 11");
  EXPECT_EQ(errorOf([&] { s.set("exact", 0.5); }),
            "parameter 'exact' of uct must be 0 or 1 (false or true), got 0.5");
  EXPECT_NE(errorOf([&] { s.set("c", std::nan("")); }), "no error");
  // a number as big as it is read, not 9223372036854775808.000000, and no int overflow
  EXPECT_EQ(errorOf([&] { s.set("horizon", 9223372036854775808.0); }),
            "parameter 'horizon' of uct must be a whole number in [1, 100], got 9.22337e+18");
  EXPECT_EQ(o.horizon, 4);
  EXPECT_EQ(o.c, 1.0);
  EXPECT_FALSE(o.exact);
}

TEST(ParameterSet, AnUnknownNameListsTheKnownOnesAndTheOneLikelyMeant) {
  Options o;
  ParameterSet s = parametersOf(o);
  EXPECT_EQ(errorOf([&] { s.set("horizn", 3); }),
            "unknown parameter 'horizn' (uct has: horizon, c, exact, half); did you mean "
            "'horizon'?");
  EXPECT_EQ(errorOf([&] { s.set("depth", 3); }),
            "unknown parameter 'depth' (uct has: horizon, c, exact, half)");
  EXPECT_FALSE(s.has("depth"));
  EXPECT_EQ(errorOf([&] { ParameterSet().set("x", 1); }), "unknown parameter 'x' (known: none)");
}

TEST(ParameterSet, NameEqualsValueIsParsedWhole) {
  Options o;
  ParameterSet s = parametersOf(o);
  s.setFromString("c=2.5e-1");
  s.setFromString("exact=true");
  s.setFromString("horizon=12");
  EXPECT_EQ(o.c, 0.25);
  EXPECT_TRUE(o.exact);
  EXPECT_EQ(o.horizon, 12);
  s.setFromString("exact=false");
  EXPECT_FALSE(o.exact);
  EXPECT_EQ(errorOf([&] { s.setFromString("c"); }), "expected NAME=VALUE, got 'c'");
  EXPECT_EQ(errorOf([&] { s.setFromString("=2"); }), "expected NAME=VALUE, got '=2'");
  EXPECT_EQ(errorOf([&] { s.setFromString("c=abc"); }),
            "parameter 'c' of uct: 'abc' is not a number");
  EXPECT_EQ(errorOf([&] { s.setFromString("c="); }), "parameter 'c' of uct: '' is not a number");
  EXPECT_EQ(errorOf([&] { s.setFromString("c=2s"); }),
            "parameter 'c' of uct: '2s' is not a number");
  EXPECT_EQ(errorOf([&] { s.setFromString("c=true"); }),
            "parameter 'c' of uct: 'true' is not a number");  // words only for a switch
  EXPECT_NE(errorOf([&] { s.setFromString("cc=1"); }).find("unknown parameter 'cc'"),
            std::string::npos);
  EXPECT_EQ(errorOf([&] { s.setFromString("horizon=1000"); }),
            "parameter 'horizon' of uct must be a whole number in [1, 100], got 1000");
  EXPECT_EQ(o.c, 0.25);
  EXPECT_EQ(o.horizon, 12);
}

TEST(ParameterSet, AParameterFromAFileIsReportedThere) {
  double alpha = 1.0;
  ParameterSet s("the primitive", SourceLocation{"grasp.yaml", 0, 0});
  s.declare("reach.end", "precision", &alpha, 1, 10).where = SourceLocation{"grasp.yaml", 12, 0};
  try {
    s.set("reach.end", 20);
    FAIL() << "out of range and set";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 12);
    EXPECT_STREQ(
        e.what(),
        "grasp.yaml:12: parameter 'reach.end' of the primitive must lie in [1, 10], got 20");
  }
  EXPECT_EQ(errorOf([&] { s.set("reach.mid", 2); }),
            "grasp.yaml: unknown parameter 'reach.mid' (the primitive has: reach.end); did you "
            "mean 'reach.end'?");
}

TEST(ParameterSet, AReadOnlyViewReadsButDoesNotSet) {
  const Options o;
  ParameterSet s("view");
  s.declare("horizon", "depth", &o.horizon, 1, 100);
  EXPECT_TRUE(s.at("horizon").readOnly());
  EXPECT_EQ(s.get("horizon"), 4.0);
  EXPECT_THROW(s.set("horizon", 5), std::logic_error);
  EXPECT_THROW(s.set("horizon", 500), InputError);  // a bad value is still the user's error
}

TEST(ParameterSet, SetsCombineAndADuplicateNameIsAProgrammingError) {
  Options a, b;
  ParameterSet s("both");
  s.add(parametersOf(a));
  EXPECT_THROW(s.add(parametersOf(b)), std::logic_error);
  double x = 0;
  EXPECT_THROW(s.declare("c", "again", &x, 0, 1), std::logic_error);
  EXPECT_THROW(s.declare("huge", "an int cannot hold it", &a.horizon, 0, 1e10), std::logic_error);
  s.set("c", 3);  // bound to the same variables as the set it came from
  EXPECT_EQ(a.c, 3.0);
}

}  // namespace
}  // namespace nidplan::util
