#include "planning/planner_info.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "common/check.h"

namespace jist {

double OptionReader::Number(const std::string& name, double fallback, double lo, double hi) {
  known_.push_back(name);
  auto it = options_.find(name);
  if (it == options_.end()) return fallback;
  char* end = nullptr;
  const double value = std::strtod(it->second.c_str(), &end);
  if (end == it->second.c_str() || *end != '\0' || !std::isfinite(value) || value < lo ||
      value > hi) {
    throw InputError(StrCat(planner_, " setting ", name, "='", it->second,
                            "': expected a number in [", lo, ", ", hi, "]"));
  }
  return value;
}

int OptionReader::Integer(const std::string& name, int fallback, int lo, int hi) {
  const double v = Number(name, fallback, lo, hi);
  if (v != std::floor(v)) {
    throw InputError(StrCat(planner_, " setting ", name, "=", v, ": expected an integer"));
  }
  return static_cast<int>(v);
}

bool OptionReader::Flag(const std::string& name, bool fallback) {
  known_.push_back(name);
  auto it = options_.find(name);
  if (it == options_.end()) return fallback;
  if (it->second == "1" || it->second == "true" || it->second == "on") return true;
  if (it->second == "0" || it->second == "false" || it->second == "off") return false;
  throw InputError(StrCat(planner_, " setting ", name, "='", it->second,
                          "': expected true or false"));
}

void OptionReader::Finish() const {
  for (const auto& [name, value] : options_) {
    if (std::find(known_.begin(), known_.end(), name) == known_.end()) {
      throw InputError(StrCat(planner_, " has no setting '", name, "'; its settings: ",
                              JoinNames(known_)));
    }
  }
}

}  // namespace jist
