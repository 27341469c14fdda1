// "Did you mean": the nearest known name, only when it is close enough to be a typo.

#include "nidplan/util/nearest_name.h"

#include <gtest/gtest.h>

#include "nidplan/util/error.h"

namespace nidplan::util {
namespace {

TEST(NearestName, EditDistanceCountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(editDistance("trials", "trials"), 0u);
  EXPECT_EQ(editDistance("trails", "trials"), 2u);
  EXPECT_EQ(editDistance("horizn", "horizon"), 1u);
  EXPECT_EQ(editDistance("", "abc"), 3u);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3u);
}

TEST(NearestName, ATypoGetsTheNearestAndAnUnrelatedNameNothing) {
  const std::vector<std::string> known = {"horizon", "samples", "discount"};
  EXPECT_EQ(nearestName("horizn", known), std::optional<std::string>("horizon"));
  EXPECT_EQ(nearestName("sampels", known), std::optional<std::string>("samples"));
  EXPECT_EQ(nearestName("depth", known), std::nullopt);
  EXPECT_EQ(nearestName("c", {"cc"}), std::nullopt);  // one edit is most of a one-letter word
  EXPECT_EQ(nearestName("x", {}), std::nullopt);
}

TEST(NearestName, AChoiceIsFoundOrRefusedWithTheListAndTheOneMeant) {
  const std::vector<std::string> choices = {"gamma", "success-first"};
  EXPECT_EQ(choiceIndex("--objective", "success-first", choices), 1u);
  try {
    choiceIndex("--objective", "gama", choices);
    FAIL() << "an unknown choice was taken";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(),
              "--objective is one of gamma, success-first, got 'gama' (did you mean 'gamma'?)");
  }
  try {
    choiceIndex("--objective", "speed", choices);
    FAIL() << "an unknown choice was taken";
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "--objective is one of gamma, success-first, got 'speed'");
  }
}

}  // namespace
}  // namespace nidplan::util
