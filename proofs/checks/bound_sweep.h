// Reproducing a thesis bound over a range of sampling densities (`flowcert bounds`, and the
// bound plots of `flowcert report`): one certified adapted sample per target ε, the check run
// on it through the suite runner, and for the separation theorem (Theorem 3.3 / Corollary 3.4)
// the measured max s(c)/f(ĉ) over surface critical points against ε² and max m(c)/f(ĉ) over
// medial-axis critical points against 2ε² (thesis.txt lines 3614-3756).
#pragma once

#include "flowcert/proofs/checks/suite.h"

#include <optional>

namespace flowcert::checks {

struct BoundRow {
  double eps_target = 0;                     ///< what the sampler was asked for
  double epsilon_upper = 0, epsilon_lower = 0;  ///< certified ε bounds of the sample
  std::size_t points = 0, critical_points = 0;
  Verdict verdict;
  /// Separation theorem only (upper ends of certified enclosures):
  std::optional<double> max_s_over_f_surface, max_m_over_f_medial;
  std::size_t surface_points = 0, medial_points = 0;
};

/// `steps` targets evenly spaced in [a, b] (a alone when steps = 1).
std::vector<double> eps_targets(double a, double b, long steps);

/// Whether `check_id` is the separation theorem (thm-3.3 / cor-3.4), whose rows carry s/f, m/f.
bool is_separation_check(const std::string& check_id);

/// The probe budget of a sweep (smaller than a suite's: a sweep has many samples).
SampleOptions sweep_options(std::uint64_t seed);

/// One row per target ε; `progress` is called before each sample.
std::vector<BoundRow> sweep_bound(const Check& check, std::shared_ptr<const Surface> surface,
                                  const std::vector<double>& targets, const SampleOptions& options,
                                  const Progress& progress = {});

}  // namespace flowcert::checks
