#include "planning/planner_info.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "common/check.h"

namespace jist {

std::string FormatSettingValue(double value) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  if (ec != std::errc()) return StrCat(value);
  std::string text(buffer, end);
  // to_chars writes "1e-04" and "1e+09"; "1e-4" and "1e9" parse the same and read better.
  const size_t e = text.find('e');
  if (e != std::string::npos) {
    std::string exponent = text.substr(e + 1);
    const bool negative = exponent[0] == '-';
    if (exponent[0] == '-' || exponent[0] == '+') exponent.erase(0, 1);
    exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
    text = text.substr(0, e + 1) + (negative ? "-" : "") + exponent;
  }
  return text;
}

std::string FormatSettingValue(bool value) { return value ? "true" : "false"; }

std::string SettingInfo::Accepts() const {
  switch (kind) {
    case SettingKind::kNumber:
      return StrCat("a number in [", FormatSettingValue(lo), ", ", FormatSettingValue(hi), "]");
    case SettingKind::kInteger:
      return StrCat("an integer in [", FormatSettingValue(lo), ", ", FormatSettingValue(hi), "]");
    case SettingKind::kFlag:
      return "true or false";
  }
  return {};
}

std::string SettingsDefaults(const std::vector<SettingInfo>& settings) {
  std::vector<std::string> pairs;
  pairs.reserve(settings.size());
  for (const SettingInfo& s : settings) pairs.push_back(s.name + "=" + s.default_value);
  return JoinNames(pairs);
}

namespace internal {

void BadSettingValue(const std::string& planner, const SettingInfo& setting,
                     const std::string& value) {
  throw InputError(StrCat(planner, " setting ", setting.name, "='", value, "': expected ",
                          setting.Accepts()));
}

void RejectUnknownSettings(const std::string& planner, const std::vector<SettingInfo>& settings,
                           const PlannerOptions& options) {
  for (const auto& [name, value] : options) {
    bool known = false;
    for (const SettingInfo& s : settings) known = known || s.name == name;
    if (known) continue;
    std::vector<std::string> names;
    names.reserve(settings.size());
    for (const SettingInfo& s : settings) names.push_back(s.name);
    throw InputError(names.empty()
                         ? StrCat(planner, " has no setting '", name, "'; it has no settings")
                         : StrCat(planner, " has no setting '", name, "'; its settings: ",
                                  JoinNames(names)));
  }
}

double ParseSettingNumber(const std::string& planner, const SettingInfo& setting,
                          const std::string& value) {
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (end == value.c_str() || *end != '\0' || !std::isfinite(v) || v < setting.lo ||
      v > setting.hi || (setting.kind == SettingKind::kInteger && v != std::floor(v))) {
    BadSettingValue(planner, setting, value);
  }
  return v;
}

bool ParseSettingFlag(const std::string& planner, const SettingInfo& setting,
                      const std::string& value) {
  if (value == "1" || value == "true" || value == "on") return true;
  if (value == "0" || value == "false" || value == "off") return false;
  BadSettingValue(planner, setting, value);
}

}  // namespace internal
}  // namespace jist
