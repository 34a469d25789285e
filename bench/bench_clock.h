// Thread CPU time and peak memory for the benchmarks (robust to other processes on a shared
// machine: the ratios compare CPU seconds of work done in the same process).
#pragma once

#include <sys/resource.h>
#include <time.h>

#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>

namespace flowcert::bench {

inline double peak_memory_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

/// Wall-clock seconds (steady clock), for the multi-threaded runs.
inline double wall_seconds() {
  timespec t{};
  clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
inline double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// A count from the command line ("20000", "1e6"): a whole number in [minimum, 10⁹], or the usage
/// line on stderr and exit status 2.
inline std::size_t count_argument(const char* text, const char* usage, double minimum = 1) {
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || errno != 0 || !(value >= minimum) || value > 1e9 || value != std::floor(value)) {
    std::fprintf(stderr, "'%s' is not a count\nusage: %s\n", text, usage);
    std::exit(2);
  }
  return static_cast<std::size_t>(value);
}

/// A fraction from the command line ("0.01"): a number in (0, 1], or the usage line on stderr
/// and exit status 2.
inline double fraction_argument(const char* text, const char* usage) {
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text, &end);
  if (end == text || *end != '\0' || errno != 0 || !(value > 0.0) || !(value <= 1.0)) {
    std::fprintf(stderr, "'%s' is not a fraction in (0, 1]\nusage: %s\n", text, usage);
    std::exit(2);
  }
  return value;
}

}  // namespace flowcert::bench
