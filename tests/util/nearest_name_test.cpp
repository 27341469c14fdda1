// "Did you mean": the nearest known name, only when it is close enough to be a typo.

#include "nidplan/util/nearest_name.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace nidplan::util
