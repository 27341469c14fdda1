#pragma once
// Integers read from JSON with their range checked. nlohmann's get<T>() for an integer T casts
// a floating-point number as it is, which is undefined behaviour past T's range: a damaged
// checkpoint's 1.1e20 where a seed was. These accept only a JSON integer that T holds.

#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>

namespace nidplan::util {

/// `v` as a T; nlohmann::json::type_error (302, as get<T>() throws for a wrong type) if it is
/// not an integer, or one past T's range (a negative one for an unsigned T).
template <class T>
T jsonInteger(const nlohmann::json& v) {
  static_assert(std::is_integral_v<T> && !std::is_same_v<T, bool>);
  using Limits = std::numeric_limits<T>;
  if (v.is_number_unsigned()) {
    const auto u = v.get<std::uint64_t>();
    if (u <= static_cast<std::uint64_t>(Limits::max()))
      return static_cast<T>(u);
  } else if (v.is_number_integer()) {
    const auto i = v.get<std::int64_t>();
    if constexpr (std::is_signed_v<T>) {
      if (i >= static_cast<std::int64_t>(Limits::min()) &&
          i <= static_cast<std::int64_t>(Limits::max()))
        return static_cast<T>(i);
    } else if (i >= 0 && static_cast<std::uint64_t>(i) <= Limits::max()) {
      return static_cast<T>(i);
    }
  }
  throw nlohmann::json::type_error::create(
      302,
      "type must be an integer from " + std::to_string(Limits::min()) + " to " +
          std::to_string(Limits::max()) + ", but is " + v.dump(),
      &v);
}

}  // namespace nidplan::util
