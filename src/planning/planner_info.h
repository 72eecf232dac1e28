// What every planner is, independent of any one planner: its name, its description, its solve
// function, and the settings it takes as `--set name=value` strings.
#pragma once

#include <concepts>
#include <functional>
#include <initializer_list>
#include <map>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "common/rng.h"
#include "planning/plan_result.h"
#include "planning/planning_problem.h"
#include "planning/termination.h"

namespace jist {

/// Settings overrides as "name" -> "value" strings (from `--set name=value`); each planner
/// parses its own typed settings and rejects names it does not know, listing the valid ones.
using PlannerOptions = std::map<std::string, std::string>;

enum class SettingKind { kNumber, kInteger, kFlag };

/// One setting of a planner as `--set` takes it and `jist plan --help` lists it.
struct SettingInfo {
  std::string name;
  SettingKind kind = SettingKind::kNumber;
  double lo = 0, hi = 0;      ///< the inclusive range of a number or an integer
  std::string default_value;  ///< as `--set` takes it: "0.02", "40", "true"
  std::string meaning;        ///< one line

  /// "a number in [0.0001, 0.5]", "an integer in [0, 1000]", "true or false".
  std::string Accepts() const;
};

/// "a=1, b=2": the settings with their defaults.
std::string SettingsDefaults(const std::vector<SettingInfo>& settings);

/// A setting's value as `--set` takes it: the shortest text that parses back to the same
/// double ("0.02", "1e-4", "1e9"), "true" or "false" for a flag.
std::string FormatSettingValue(double value);
std::string FormatSettingValue(bool value);

struct PlannerInfo {
  std::string name;         ///< "jist", "grasp-rrt", ...
  std::string description;  ///< one line for `jist plan --help`, without the settings
  /// Solves the problem; creates its own per-call workspace.
  std::function<PlanResult(const PlanningProblem&, const PlannerOptions&, const Termination&,
                           Rng&)>
      solve;
  bool needs_roadmap = false;  ///< the problem must carry an end-effector roadmap
  /// What `--set` takes, in the order `jist plan --help` lists it (SettingsSchema::Describe).
  std::vector<SettingInfo> settings;
  /// The settings `solve` uses for these options: every setting by name, defaults filled in.
  /// Throws the InputError that `solve` would throw for them.
  std::function<PlannerOptions(const PlannerOptions&)> resolve_settings;
};

namespace internal {
[[noreturn]] void BadSettingValue(const std::string& planner, const SettingInfo& setting,
                                  const std::string& value);
/// Throws InputError naming the first option that is not one of the settings.
void RejectUnknownSettings(const std::string& planner, const std::vector<SettingInfo>& settings,
                           const PlannerOptions& options);
double ParseSettingNumber(const std::string& planner, const SettingInfo& setting,
                          const std::string& value);
bool ParseSettingFlag(const std::string& planner, const SettingInfo& setting,
                      const std::string& value);
}  // namespace internal

/// A member inside a member, for a setting of a nested struct:
/// Member(&JistSettings::steering, &SteeringSettings::max_steps).
template <typename Outer, typename Inner>
auto Member(Outer outer, Inner inner) {
  return [outer, inner](auto& s) -> auto& { return std::invoke(inner, std::invoke(outer, s)); };
}

/// A planner's settings struct T and the `--set` names it takes, each declared once: its name,
/// the member it sets (a pointer to member, or Member(...) for a nested one), its range and
/// its meaning; the default is the member's value in a default-constructed T. The parser, the
/// help text and the list of valid names all come from these declarations.
///
///   const SettingsSchema<StraightSettings> schema("straight", {
///       {"resolution", &StraightSettings::resolution, 1e-4, 0.5, "edge check step (rad)"},
///       {"attempts", &StraightSettings::attempts, 1, 1000, "IK tries per goal"},
///       {"simplify", &StraightSettings::simplify, "shortcut the path"}});
template <typename T>
class SettingsSchema {
 public:
  /// One declaration: a number or an integer (by the member's type) with its range, or a flag.
  class Setting {
   public:
    template <typename Access>
      requires std::same_as<std::invoke_result_t<Access, T&>, double&> ||
               std::same_as<std::invoke_result_t<Access, T&>, int&>
    Setting(std::string name, Access access, double lo, double hi, std::string meaning) {
      info_.name = std::move(name);
      info_.lo = lo;
      info_.hi = hi;
      info_.meaning = std::move(meaning);
      if constexpr (std::same_as<std::invoke_result_t<Access, T&>, double&>) {
        info_.kind = SettingKind::kNumber;
        number_ = access;
      } else {
        info_.kind = SettingKind::kInteger;
        integer_ = access;
      }
    }
    template <typename Access>
      requires std::same_as<std::invoke_result_t<Access, T&>, bool&>
    Setting(std::string name, Access access, std::string meaning) {
      info_.name = std::move(name);
      info_.kind = SettingKind::kFlag;
      info_.meaning = std::move(meaning);
      flag_ = access;
    }

   private:
    friend class SettingsSchema;
    SettingInfo info_;
    std::function<double&(T&)> number_;
    std::function<int&(T&)> integer_;
    std::function<bool&(T&)> flag_;
  };

  SettingsSchema(std::string planner, std::initializer_list<Setting> settings)
      : planner_(std::move(planner)), settings_(settings) {
    T defaults{};
    for (Setting& s : settings_) {
      s.info_.default_value = ValueOf(s, defaults);
      list_.push_back(s.info_);
    }
  }

  /// The settings for these options: defaults where an option is absent. Throws InputError
  /// for a name that is not a setting (listing the valid ones) and for a value of the wrong
  /// type or outside the range (naming the planner, the setting, the value and the range).
  T Parse(const PlannerOptions& options) const {
    internal::RejectUnknownSettings(planner_, list_, options);
    T result{};
    for (const Setting& s : settings_) {
      auto it = options.find(s.info_.name);
      if (it == options.end()) continue;
      const std::string& value = it->second;
      switch (s.info_.kind) {
        case SettingKind::kNumber:
          s.number_(result) = internal::ParseSettingNumber(planner_, s.info_, value);
          break;
        case SettingKind::kInteger:
          s.integer_(result) =
              static_cast<int>(internal::ParseSettingNumber(planner_, s.info_, value));
          break;
        case SettingKind::kFlag:
          s.flag_(result) = internal::ParseSettingFlag(planner_, s.info_, value);
          break;
      }
    }
    return result;
  }

  /// Every setting of `settings` by name, as `--set` takes it.
  PlannerOptions Format(const T& settings) const {
    T copy = settings;  // the accessors take a mutable T
    PlannerOptions out;
    for (const Setting& s : settings_) out[s.info_.name] = ValueOf(s, copy);
    return out;
  }

  const std::vector<SettingInfo>& List() const { return list_; }
  /// "a=1, b=2", for the help.
  std::string Defaults() const { return SettingsDefaults(list_); }
  const std::string& planner() const { return planner_; }

  /// Fills info->settings and info->resolve_settings; the schema must outlive info.
  void Describe(PlannerInfo* info) const {
    info->settings = list_;
    info->resolve_settings = [this](const PlannerOptions& options) {
      return Format(Parse(options));
    };
  }

 private:
  static std::string ValueOf(const Setting& s, T& settings) {
    switch (s.info_.kind) {
      case SettingKind::kNumber: return FormatSettingValue(s.number_(settings));
      case SettingKind::kInteger: return FormatSettingValue(double(s.integer_(settings)));
      case SettingKind::kFlag: return FormatSettingValue(s.flag_(settings));
    }
    return {};
  }

  std::string planner_;
  std::vector<Setting> settings_;
  std::vector<SettingInfo> list_;
};

}  // namespace jist
