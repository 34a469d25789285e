// Proposition 6.1 (thesis.txt lines 7170-7179): "The surface critical points of h_Q1 contained in
// Σ_ε² are exactly the same as the (surface) critical points of h_Q contained in Σ_ε²."
//
// Q1, Q are the weighted Voronoi vertices of P1 = P ∪ P0 and of P; their critical points are those
// of h_P1 and h_P (Sec. 6.1), computed exactly (find_critical_points). P0 is the sphere ∂B(c, R0) of
// Sec. 6.2 (`simulate_infinity`: R0 = 2R + 2 max{R_D, F}, F ≤ 2R) with ⌈2π/ε⌉ points in the plane and
// ⌈8/ε²⌉ (at most 20000) in space — about an ε-sample of Σ0, not certified as one: the proof only
// uses that P0 lies far from Σ. Site ids of P are kept in P1, so a critical point is the same in
// both iff its critical simplex is. Instances: every critical simplex of exactly one of the two
// functions; it must lie outside Σ_ε², i.e. s(c)/f(ĉ) ≥ ε² certified (violated if certainly < ε²,
// inconclusive if the enclosure straddles ε²). Critical simplices of both hold by equality.
// `tamper_prop_6_1_critical` lets tests doctor P1's critical simplices (a counterexample).
#include "flowcert/proofs/checks/wrap_common.h"
#include "flowcert/proofs/checks/testing/doctors.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace flowcert::checks {

namespace {
std::function<void(std::vector<Simplex>&)>& critical_doctor() {
  static std::function<void(std::vector<Simplex>&)> d;
  return d;
}
}  // namespace

void testing::tamper_prop_6_1_critical(std::function<void(std::vector<Simplex>&)> doctor) { critical_doctor() = std::move(doctor); }

static Verdict run_proposition_6_1(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (missing_surface(v, sample)) return v;
  v.hypotheses.push_back(sample.samples_on_surface());
  v.hypotheses.push_back(sample.general_position());
  v.quantity = "min s(c)/(ε² f(ĉ)) over critical points of only one of h_Q, h_Q1 (≥ 1: outside Σ_ε²)";
  v.bound = 1;
  InstanceTally tally(Bound::AtLeast);
  const Rational e = sample.epsilon_rational();
  const ExtendedComplex& p1 = extended_complex(sample);
  const InfinitySimulation& sim = p1.sim;
  const CriticalAnalysis& extended = p1.pipeline->critical();
  v.hypotheses.push_back({"general position of P1 = P ∪ P0", "no degeneracy of h_P1",
                          std::to_string(extended.degeneracies.size()) + " degeneracies", extended.general_position(),
                          HypothesisKind::GeneralPosition});
  std::vector<Simplex> critical1 = extended.critical;
  if (critical_doctor()) critical_doctor()(critical1);
  const std::set<Simplex> of_p(sample.analysis().critical.begin(), sample.analysis().critical.end());
  const std::set<Simplex> of_p1(critical1.begin(), critical1.end());
  const Kernel& kernel1 = p1.kernel();
  const Ival eps2 = Ival(e) * Ival(e);
  std::size_t common = 0, only_p = 0, only_p1 = 0;
  auto measure = [&](const Simplex& sigma, const char* which) {
    const ExactPoint c = sigma.dimension() == 0 ? sim.points.exact_point(sigma[0]) : kernel1.weighted_circumcenter(sigma);
    const GroundTruth t = sample.truth_at(c);
    if (t.closest_status != GroundTruth::Closest::Unique) {
      tally.skip("critical point on the medial axis (outside Σ_ε²)");
      return;
    }
    tally.record(t.distance / (eps2 * t.feature_size), Ival(1), [&, c] {
      return nlohmann::json{{"critical_simplex", site_list(sigma)}, {"critical_of", which}, {"location", point_json(c)},
                            {"s", interval_json(t.distance)}, {"f_hat", interval_json(t.feature_size)},
                            {"sites_of_P0", std::count_if(sigma.begin(), sigma.end(), [&](SiteId q) {
                               return q.value() >= sim.original;
                             })}};
    });
  };
  for (const Simplex& sigma : of_p) {
    if (of_p1.count(sigma)) {
      ++common;  // the same critical point of both: nothing to measure
      continue;
    }
    ++only_p;
    measure(sigma, "h_Q only");
  }
  for (const Simplex& sigma : of_p1) {
    if (of_p.count(sigma)) continue;
    ++only_p1;
    measure(sigma, "h_Q1 only");
  }
  v.measured["sphere_points"] = sim.points.size() - sim.original;
  v.measured["sphere_radius"] = sim.radius;
  v.measured["critical_of_both"] = common;
  v.measured["critical_of_h_Q_only"] = only_p;
  v.measured["critical_of_h_Q1_only"] = only_p1;
  finish_verdict(v, tally, sample);
  return v;
}

Check proposition_6_1() {
  Check c;
  c.id = "prop-6.1";
  c.reference = "Proposition 6.1";
  c.lines = "7170-7179";
  c.statement = "the (surface) critical points of h_Q1 in Σ_ε² are exactly those of h_Q in Σ_ε² (Q1 from P1 = P ∪ P0, "
                "P0 on the sphere of Sec. 6.2)";
  c.measures = "exact critical simplices of h_P and h_P1 (P0 = simulate_infinity's sphere); each critical point of only one "
               "of them must have s(c)/f(ĉ) ≥ ε², certified";
  c.run = [c](SampleContext& s) { return run_proposition_6_1(c, s); };
  return c;
}

}  // namespace flowcert::checks
