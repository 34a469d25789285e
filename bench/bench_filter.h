// Filter statistics every bench prints (issue [scale], deliverable 4): of the signs FlowCert
// decided, the share each stage decided — error-bounded doubles (semi-static), MPFI intervals,
// exact rationals — and the count of exact fallbacks, for the kernel's predicates and for the
// 3D constructions (kernel/filtered_geometry_3.h).
#pragma once

#include "flowcert/kernel/arithmetic.h"
#include "flowcert/kernel/filtered_geometry_3.h"

#include <cstdio>

namespace flowcert::bench {

inline void print_filter_stats(const char* what, const FilterStats& s) {
  if (s.evaluations == 0) {
    std::printf("  filter (%s): no filtered signs\n", what);
    return;
  }
  const double n = static_cast<double>(s.evaluations);
  const double semi_static = static_cast<double>(s.evaluations - s.semi_static_misses) / n;
  const double interval = static_cast<double>(s.semi_static_misses - s.failures) / n;
  const double exact = static_cast<double>(s.failures) / n;
  std::printf("  filter (%s): %llu signs; decided by doubles %.4f%%, by intervals %.4f%%, exactly %.4f%% "
              "(%llu exact fallbacks)\n",
              what, static_cast<unsigned long long>(s.evaluations), 100 * semi_static, 100 * interval, 100 * exact,
              static_cast<unsigned long long>(s.failures));
}

/// The kernel's predicates (the Kernel the bench ran) and the 3D constructions, one line each.
template <class KernelLike>
void print_filter_stats(const KernelLike& kernel) {
  print_filter_stats("kernel predicates", kernel.stats());
  print_filter_stats("3D constructions", geometry_3_filter_stats());
}

}  // namespace flowcert::bench
