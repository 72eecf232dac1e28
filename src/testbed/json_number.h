// A number for JSON output: JSON has no NaN or infinity, so a value not measured (NaN) or
// unbounded (inf) is written as null.
#pragma once

#include <cmath>

#include <nlohmann/json.hpp>

namespace jist {

inline nlohmann::json JsonNumber(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

}  // namespace jist
