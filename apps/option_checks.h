// Ranges of the numeric options (issue [hostile]): every numeric option carries one, shown in its
// --help; a value outside it (a negative count, a huge one, ε ∉ (0, 1)) is a usage error naming
// the option (exit 2), before any work.
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
#include <string>

namespace flowcert::app {

/// A density ε or a ratio in the open interval (0, 1).
inline CLI::Validator open_unit_interval() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value))
          return "'" + text + "' is not a number";
        if (!(value > 0 && value < 1)) return "'" + text + "' is not in (0, 1)";
        return "";
      },
      "in (0, 1)", "open unit interval");
}

/// Integers (or reals) in [lo, hi]; CLI11 prints "in [lo - hi]" in --help.
template <class T>
CLI::Range within(T lo, T hi) {
  return CLI::Range(lo, hi);
}

// The upper ends: large enough for any run this machine can finish, small enough that a typo does
// not ask for all its memory.
inline constexpr long kMaxProbes = 10'000'000;
inline constexpr long kMaxPoints = 100'000'000;
inline constexpr long kMaxSeeds = 10'000;
inline constexpr long kMaxThreads = 1024;
inline constexpr long kMaxCriticalId = 2'000'000'000;

}  // namespace flowcert::app
