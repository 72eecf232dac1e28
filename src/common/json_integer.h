// Whole numbers from JSON documents read from outside, in their type's range. nlohmann's
// get<int>() and get<uint64_t>() convert a float with static_cast, which is undefined
// behaviour for one out of the type's range (1e300), and wrap negative integers.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include <nlohmann/json.hpp>

namespace jist {

/// The value of `j` as a T when it is a whole number T holds (3 or 3.0), else nullopt. Unlike
/// j.get<T>(), never converts a float out of T's range (undefined behaviour) nor wraps a
/// negative or too large integer.
template <class T>
std::optional<T> JsonInteger(const nlohmann::json& j) {
  static_assert(std::numeric_limits<T>::is_integer);
  using limits = std::numeric_limits<T>;
  if (j.is_number_unsigned()) {
    const uint64_t u = j.get<uint64_t>();
    if (u > static_cast<uint64_t>(limits::max())) return std::nullopt;
    return static_cast<T>(u);
  }
  if (j.is_number_integer()) {
    const int64_t i = j.get<int64_t>();
    if (i < 0 ? (!limits::is_signed || i < static_cast<int64_t>(limits::lowest()))
              : static_cast<uint64_t>(i) > static_cast<uint64_t>(limits::max())) {
      return std::nullopt;
    }
    return static_cast<T>(i);
  }
  if (j.is_number_float()) {
    // T's values are exactly [lowest, 2^digits), both bounds exact as doubles.
    const double d = j.get<double>();
    if (!std::isfinite(d) || d != std::floor(d) || d < static_cast<double>(limits::lowest()) ||
        d >= std::ldexp(1.0, limits::digits)) {
      return std::nullopt;
    }
    return static_cast<T>(d);
  }
  return std::nullopt;
}

}  // namespace jist
