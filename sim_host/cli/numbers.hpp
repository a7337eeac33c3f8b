// Numeric flag checks for every command line (vertebra, rulemine). CLI::Range lets NaN through (every
// comparison with NaN is false, so "nan" is neither below the minimum nor above the maximum) and treats the
// infinities as ordinary numbers; a value that is not a finite number in range is refused here, before the
// option's own conversion, with the flag's name in CLI11's message. Each flag states its range once, in its
// add_option() call; nothing else checks it again.
#pragma once

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <string>
#include <type_traits>

#include <CLI/CLI.hpp>

namespace vertebra::cli_checks {

template <class T>
std::string number_text(T v) {
  std::ostringstream s;
  s.precision(std::numeric_limits<double>::digits10);
  s << v;
  return s.str();
}

// "" when `text` is, whole, a finite number in [min, max] (integral T: a whole number); else the problem.
template <class T>
std::string check_finite_range(const std::string& text, T min, T max) {
  if (text.empty()) return "empty value: a number is needed";
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  if constexpr (std::is_integral_v<T>) {
    const long double v = std::is_signed_v<T> ? static_cast<long double>(std::strtoll(begin, &end, 10))
                                              : static_cast<long double>(std::strtoull(begin, &end, 10));
    if (end == begin || *end != '\0') return "'" + text + "' is not a whole number";
    if (!std::is_signed_v<T> && text.find('-') != std::string::npos) return "'" + text + "' is negative";
    if (errno == ERANGE || v < static_cast<long double>(min) || v > static_cast<long double>(max)) {
      return "'" + text + "' is outside " + number_text(min) + ".." + number_text(max);
    }
  } else {
    const double v = std::strtod(begin, &end);
    if (end == begin || *end != '\0') return "'" + text + "' is not a number";
    if (!std::isfinite(v)) return "'" + text + "' is not a finite number";
    if (v < static_cast<double>(min) || v > static_cast<double>(max)) {
      return "'" + text + "' is outside [" + number_text(min) + ", " + number_text(max) + "]";
    }
  }
  return {};
}

// The check for add_option(...)->check(finite_range(min, max)).
template <class T>
CLI::Validator finite_range(T min, T max) {
  return CLI::Validator([min, max](std::string& text) { return check_finite_range(text, min, max); },
                        "[" + number_text(min) + " - " + number_text(max) + "]");
}

// Any finite number >= 0.
inline CLI::Validator finite_non_negative() {
  return finite_range(0.0, std::numeric_limits<double>::max());
}

// Any finite number (e.g. a gait parameter, whose own range is checked where the gait is built).
inline CLI::Validator finite_number() {
  return finite_range(-std::numeric_limits<double>::max(), std::numeric_limits<double>::max());
}

// A seed: digits only, 0 .. 2^64-1 (a leading '-' would wrap around to a huge unsigned value).
inline CLI::Validator unsigned_integer() {
  return CLI::Validator(
      [](std::string& text) {
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) {
          return "not a non-negative integer: " + text;
        }
        errno = 0;
        (void)std::strtoull(text.c_str(), nullptr, 10);
        return errno == ERANGE ? "larger than 2^64-1: " + text : std::string();
      },
      "UINT64");
}

}  // namespace vertebra::cli_checks
