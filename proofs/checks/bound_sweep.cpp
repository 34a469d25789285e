#include "flowcert/proofs/checks/bound_sweep.h"

#include <algorithm>

namespace flowcert::checks {

std::vector<double> eps_targets(double a, double b, long steps) {
  std::vector<double> out;
  for (long i = 0; i < steps; ++i)
    out.push_back(steps == 1 ? a : a + (b - a) * static_cast<double>(i) / static_cast<double>(steps - 1));
  return out;
}

SampleOptions sweep_options(std::uint64_t seed) {
  SampleOptions options;
  options.seed = seed;
  options.probes = 400;
  options.boundary_probes = 150;
  options.traced_lines = 20;
  return options;
}

bool is_separation_check(const std::string& check_id) { return check_id == "thm-3.3" || check_id == "cor-3.4"; }

std::vector<BoundRow> sweep_bound(const Check& check, std::shared_ptr<const Surface> surface,
                                  const std::vector<double>& targets, const SampleOptions& options,
                                  const Progress& progress) {
  std::vector<BoundRow> rows;
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const double e = targets[i];
    if (progress) progress(check.id + " at eps " + std::to_string(e), i, targets.size());
    auto sample = SampleContext::sample_surface(surface, e, 0, options);
    BoundRow row;
    row.eps_target = e;
    row.epsilon_upper = sample->epsilon()->upper;
    row.epsilon_lower = sample->epsilon()->lower;
    row.points = sample->points().size();
    row.critical_points = sample->critical_points().size();
    row.verdict = std::move(run_checks(*sample, {&check}).front());
    if (is_separation_check(check.id)) {
      double s_max = 0, m_max = 0;
      for (const CriticalTruth& t : sample->critical_truth()) {
        if (t.kind == CriticalClass::Surface) {
          ++row.surface_points;
          s_max = std::max(s_max, surfaces::upper_double(t.truth.distance / t.truth.feature_size));
        } else if (is_medial(t.kind)) {
          ++row.medial_points;
          if (t.truth.closest_status == GroundTruth::Closest::Unique)
            m_max = std::max(m_max, surfaces::upper_double(t.truth.m / t.truth.feature_size));
        }
      }
      row.max_s_over_f_surface = s_max;
      row.max_m_over_f_medial = m_max;
    }
    rows.push_back(std::move(row));
  }
  if (progress) progress("done", targets.size(), targets.size());
  return rows;
}

}  // namespace flowcert::checks
