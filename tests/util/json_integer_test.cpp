#include "nidplan/util/json_integer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

namespace {

using nidplan::util::jsonInteger;
using nlohmann::json;

TEST(JsonInteger, ReadsEveryIntegerTheTypeHolds) {
  EXPECT_EQ(jsonInteger<std::uint64_t>(json::parse("18446744073709551615")),
            std::numeric_limits<std::uint64_t>::max());
  EXPECT_EQ(jsonInteger<int>(json::parse("-2147483648")), std::numeric_limits<int>::min());
  EXPECT_EQ(jsonInteger<int>(json::parse("2147483647")), 2147483647);
  EXPECT_EQ(jsonInteger<std::uint8_t>(json::parse("255")), 255);
  EXPECT_EQ(jsonInteger<std::size_t>(json(std::int64_t{7})), 7u);  // a signed 7 is a size
}

TEST(JsonInteger, RefusesNumbersPastTheRangeAndNonIntegers) {
  // the damaged checkpoint's case: past 2^64 the parser keeps a double, and a cast would be
  // undefined behaviour
  EXPECT_THROW(jsonInteger<std::uint64_t>(json::parse("110451873649185427311")), json::type_error);
  EXPECT_THROW(jsonInteger<int>(json::parse("2147483648")), json::type_error);
  EXPECT_THROW(jsonInteger<int>(json::parse("-2147483649")), json::type_error);
  EXPECT_THROW(jsonInteger<std::size_t>(json::parse("-1")), json::type_error);
  EXPECT_THROW(jsonInteger<std::uint8_t>(json::parse("256")), json::type_error);
  EXPECT_THROW(jsonInteger<int>(json::parse("3.5")), json::type_error);
  EXPECT_THROW(jsonInteger<int>(json::parse("\"3\"")), json::type_error);
  try {
    jsonInteger<std::uint8_t>(json::parse("1e30"));
    FAIL() << "1e30 read as a byte";
  } catch (const json::type_error& e) {
    EXPECT_NE(std::string(e.what()).find("an integer from 0 to 255, but is 1e+30"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
