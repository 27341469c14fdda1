// The words that say why a checkpoint does not resume.

#include "nidplan/util/key_difference.h"

#include <gtest/gtest.h>

namespace nidplan::util {
namespace {

TEST(KeyDifference, NamesTheItemThatChanged) {
  EXPECT_EQ(keyDifference("physics 1;aico tolerance=0.01;inputs 3f2a",
                          "physics 2;aico tolerance=0.01;inputs 3f2a"),
            "'physics 1' in the checkpoint, 'physics 2' now");
  // an item the older key did not have
  EXPECT_EQ(
      keyDifference("aico tolerance=0.01;inputs 3f2a", "physics 2;aico tolerance=0.01;inputs 3f2a"),
      "none in the checkpoint, 'physics 2' now");
  EXPECT_EQ(keyDifference("planner ompl;inputs 3f2a", "inputs 3f2a"),
            "'planner ompl' in the checkpoint, none now");
}

TEST(KeyDifference, TheSameItemsAreNoDifference) {
  EXPECT_EQ(keyDifference("a 1;b 2", "a 1;b 2"), "");
  EXPECT_EQ(keyDifference("", ""), "");
  // empty items (a trailing ';') are no items
  EXPECT_EQ(keyDifference("a 1;", "a 1"), "");
}

}  // namespace
}  // namespace nidplan::util
