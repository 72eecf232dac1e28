// Two of the three kinds of failure (the third, expected outcomes, are status values):
//  - JIST_DEMAND: a broken invariant inside the library. Prints where and why, then aborts.
//  - InputError: bad user input (a file, a name, a number). Thrown at the API boundary with a
//    message that names the field, the value and what is allowed; only tools/ and tests catch.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace jist {

/// Bad user input. The message names the field, the offending value and what is allowed.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

namespace internal {
[[noreturn]] void DemandFailed(const char* condition, const char* file, int line,
                               const std::string& message);

inline void AppendAll(std::ostringstream&) {}
template <typename T, typename... Rest>
void AppendAll(std::ostringstream& out, const T& first, const Rest&... rest) {
  out << first;
  AppendAll(out, rest...);
}
}  // namespace internal

/// Concatenates the arguments with operator<< into one string.
template <typename... Args>
std::string StrCat(const Args&... args) {
  std::ostringstream out;
  internal::AppendAll(out, args...);
  return out.str();
}

/// v with `digits` digits after the point ("%.*f"): figures in messages and overlays.
std::string Fixed(double v, int digits);

/// "a, b, c": for error messages that list the valid names.
std::string JoinNames(const std::vector<std::string>& names, std::string_view separator = ", ");

/// The name of `names` nearest to `given` by edit distance (case-insensitive), when it is near
/// enough to be a misspelling of it (at most a third of its letters differ); "" otherwise.
std::string NearestName(std::string_view given, const std::vector<std::string>& names);

/// " (did you mean 'x'?)" for the nearest of `names`, or "" when none is near: the tail of an
/// error message about an unknown name.
std::string DidYouMean(std::string_view given, const std::vector<std::string>& names);

}  // namespace jist

/// Aborts with a message when an internal invariant does not hold. Not for user input.
#define JIST_DEMAND(condition, ...)                                                        \
  do {                                                                                     \
    if (!(condition)) [[unlikely]] {                                                       \
      ::jist::internal::DemandFailed(#condition, __FILE__, __LINE__,                       \
                                     ::jist::StrCat(__VA_ARGS__));                         \
    }                                                                                      \
  } while (false)
