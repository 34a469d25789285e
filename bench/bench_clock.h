// Thread CPU time and peak memory for the benchmarks (robust to other processes on a shared
// machine: the ratios compare CPU seconds of work done in the same process).
#pragma once

#include <sys/resource.h>
#include <time.h>

namespace flowcert::bench {

inline double peak_memory_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

inline double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace flowcert::bench
