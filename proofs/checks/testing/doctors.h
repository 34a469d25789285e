// Test seams: doctored inputs that make a check say `violated` on a constructed counterexample
// (the standard: a theorem check must be able to fail, and its tests show it). Only tests include
// this header; it is not installed. Each doctor is global to the process until reset with {}.
#pragma once

#include "flowcert/algorithms/complex/unstable_flow_complex.h"
#include "flowcert/algorithms/manifolds/unstable_manifold_2.h"
#include "flowcert/algorithms/manifolds/unstable_weighted_3.h"
#include "flowcert/algorithms/wrap/wrap_unstable.h"
#include "flowcert/proofs/checks/sample_context.h"
#include "flowcert/proofs/checks/wrap_common.h"

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace flowcert::checks::testing {

/// The SampleContext's own seams: what every check reads from the sample, replaced.
struct SampleDoctor {
  /// Replaces the critical points (their ground truth is recomputed for the new list).
  static void tamper_critical_points(SampleContext& s, std::vector<CriticalPoint> tampered) {
    s.tamper_critical_points(std::move(tampered));
  }
  /// Replaces the generalized gradient every check evaluates.
  static void tamper_gradient(SampleContext& s, std::function<GeneralizedGradient(const ExactPoint&)> doctored) {
    s.tamper_gradient(std::move(doctored));
  }
  /// Replaces the planar stable manifold Inflow returned for `critical`.
  static void tamper_stable_manifold(SampleContext& s, const Simplex& critical, StableManifold2 doctored) {
    s.tamper_stable_manifold(critical, std::move(doctored));
  }
  /// Replaces the 3D stable manifold Inflow returned for `critical`.
  static void tamper_stable_manifold(SampleContext& s, const Simplex& critical, StableManifold3 doctored) {
    s.tamper_stable_manifold(critical, std::move(doctored));
  }
  /// Replaces the unstable manifold unstable_manifold() returns for `critical`.
  static void tamper_unstable_manifold(SampleContext& s, const Simplex& critical, UnstableManifold3 doctored) {
    s.tamper_unstable_manifold(critical, std::move(doctored));
  }
};

// ---- Chapter 2 ----
/// prop-2.19: doctors every planar Outflow manifold it computes on weighted planar sites.
void tamper_proposition_2_19_planar(std::function<void(PlanarUnstableManifold& manifold)> doctor);
/// prop-2.19: the same for the weighted Outflow in R³ (unstable_weighted_3.h).
void tamper_proposition_2_19_weighted_3(std::function<void(WeightedUnstableManifold3& manifold)> doctor);

// ---- Chapter 2 ----
/// thm-2.11 and thm-2.11-corrected: doctors the flow line traced from the second point y of each
/// close pair (e.g. pushed off faster than e^{2t}).
void tamper_theorem_2_11_line(std::function<void(FlowLine& line)> doctor);

// ---- Chapter 4 ----
/// lem-4.5: doctors each flow line traced from a probe x (a counterexample to flow-tightness).
void tamper_lemma_4_5_line(std::function<void(FlowLine& line, const ExactPoint& x)> doctor);

// ---- Chapter 6 ----
/// A doctored Wrap output (e.g. simplices put back into O).
void tamper_wrap(std::function<void(WrapRun&)> doctor);
/// prop-6.1 passes h_Q1's critical simplices through doctor.
void tamper_prop_6_1_critical(std::function<void(std::vector<Simplex>&)> doctor);
/// prop-6.2 takes B as the circumball of doctor(τ) instead of τ's.
void tamper_prop_6_2_ball(std::function<Simplex(const Simplex&)> doctor);
/// doctor(c, x, x̂) replaces the circumcentre c of x's cell for the check `id` (lem-6.3, lem-6.4,
/// lem-6.8); x̂ is the midpoint of the closest point's enclosure.
void tamper_centre(const std::string& id, CentreDoctor doctor);
inline void tamper_lemma_6_3_centre(CentreDoctor d) { tamper_centre("lem-6.3", std::move(d)); }
inline void tamper_lemma_6_4_centre(CentreDoctor d) { tamper_centre("lem-6.4", std::move(d)); }
inline void tamper_lemma_6_8_centre(CentreDoctor d) { tamper_centre("lem-6.8", std::move(d)); }
/// cor-6.6 passes each traced flow line through doctor(line, x, x̂).
void tamper_corollary_6_6_line(std::function<void(FlowLine& line, const ExactPoint& x, const ExactPoint& xhat)> doctor);
/// lem-6.7 measures doctor(τ) in place of each instance τ.
void tamper_lemma_6_7_simplex(std::function<Simplex(const Simplex&)> doctor);
/// lem-6.9 uses doctor(x, g) for each end of the bracket of x (g the centroid of τ).
void tamper_lemma_6_9_point(std::function<ExactPoint(const ExactPoint& x, const ExactPoint& centroid)> doctor);
/// lem-6.10 passes the membership of the cells in D (indexed by WrapFlow id; entries of dimension n
/// only) through doctor.
void tamper_lemma_6_10_cells(std::function<void(const WrapFlow& flow, std::vector<std::optional<bool>>& in_d)> doctor);
/// lem-6.13 passes E's convex pieces through doctor before their nerve.
void tamper_lemma_6_13_pieces(std::function<void(std::vector<std::vector<ExactPoint>>& pieces)> doctor);
/// lem-6.13 in R³ passes E's pieces from the sweep through doctor before their nerve.
void tamper_lemma_6_13_pieces_3(std::function<void(std::vector<WrapUnstablePiece>& pieces)> doctor);

}  // namespace flowcert::checks::testing
