// What a theorem check runs on: one point sample (of a known surface, or a point file), with
// everything the Chapter 3 statements quantify over computed once and shared between checks:
// the certified ε of the sample, the exact critical points of h_P with their certified ground
// truth, the Voronoi poles of every sample point, random probe points with v_P exact, and probe
// points on ∂S_δ (thesis Sec. 3.3).
#pragma once

#include "flowcert/algorithms/analysis/site_analysis.h"
#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/algorithms/flow/flow.h"
#include "flowcert/algorithms/complex/flow_complex_2.h"
#include "flowcert/algorithms/complex/flow_complex_3.h"
#include "flowcert/algorithms/manifolds/stable_manifold_2.h"
#include "flowcert/algorithms/manifolds/stable_manifold_3.h"
#include "flowcert/algorithms/manifolds/unstable_manifold_3.h"
#include "flowcert/kernel/power_kernel.h"
#include "flowcert/proofs/checks/verdict.h"
#include "flowcert/proofs/surfaces/epsilon_certificate.h"
#include "flowcert/proofs/surfaces/surface.h"

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace flowcert::checks {

namespace testing {
struct SampleDoctor;
}

using surfaces::GroundTruth;
using surfaces::Surface;

/// A critical point c = z(σ) of h_P, σ a centred Delaunay simplex, A_P(c) = vertices of σ.
struct CriticalPoint {
  Simplex simplex;
  ExactPoint location;
  int index = 0;
};

/// Where the separation theorem puts a critical point (thesis Cor. 3.4 and the definition after
/// it), decided on certified enclosures of s(c), m(c), f(ĉ) with ε = the certified epsilon_upper.
enum class CriticalClass {
  Surface,      ///< s(c) ≤ ε² f(ĉ)
  InnerMedial,  ///< m(c) ≤ 2ε² f(ĉ), c ∈ S
  OuterMedial,  ///< m(c) ≤ 2ε² f(ĉ), c ∈ S*
  Neither,      ///< certainly neither (a counterexample to Cor. 3.4)
  Undecided     ///< the enclosures straddle a bound
};
std::string to_string(CriticalClass c);
bool is_medial(CriticalClass c);

struct CriticalTruth {
  GroundTruth truth;
  CriticalClass kind = CriticalClass::Undecided;
  Ival surface_ratio;  ///< s(c) / (ε² f(ĉ))
  Ival medial_ratio;   ///< m(c) / (2ε² f(ĉ)); unset when µ(c) = ∞
};

/// Poles of a sample point p (thesis Sec. 3.2, "Poles"): p⁺ the farthest Voronoi vertex of V_p
/// (or, for unbounded V_p, the average of the unit directions of its unbounded edges), p⁻ the
/// farthest Voronoi vertex v with ⟨v − p, ν⁺⟩ < 0.
struct Poles {
  bool bounded = true;
  std::optional<ExactPoint> positive_pole;  ///< p⁺ (bounded cells)
  std::vector<Ival> positive;               ///< ν⁺
  std::optional<ExactPoint> negative_pole;  ///< p⁻ (absent: no vertex on the negative side)
  std::vector<Ival> negative;               ///< ν⁻ = p⁻ − p
  bool sign_undecided = false;  ///< some ⟨v − p, ν⁺⟩ was not decided (unbounded cells only)
};

/// Ground truth at a sample point p: p̂, f(p̂) (the thesis's f(p), P ⊂ Σ) and the outward unit
/// normal n_p of Σ at p̂.
struct SiteTruth {
  GroundTruth truth;
  std::vector<Ival> normal;
};

/// A random rational point x with its exact generalized gradient and certified ground truth.
struct Probe {
  ExactPoint x;
  GeneralizedGradient gradient;
  GroundTruth truth;  ///< default-constructed without a surface
};

/// A rational point x near ∂S_δ: x lies on ∂S_{δ_x} for δ_x = s(x)/f(x̂) (thesis Lemma 3.14).
struct BoundaryProbe {
  ExactPoint x;
  GeneralizedGradient gradient;
  GroundTruth truth;
  Ival delta;  ///< δ_x, certified
};

struct SampleOptions {
  std::size_t probes = 1500;           ///< random points in the enlarged bounding box
  std::size_t boundary_probes = 400;   ///< points near ∂S_δ, δ ∈ [ε², 10ε²]
  std::size_t traced_lines = 60;       ///< flow lines traced from boundary probes
  std::uint64_t seed = 1;
  /// Sites in R³ up to which prop-2.14 and prop-2.20 visit every stable manifold (streamed past
  /// the in-memory budget of flow_complex_common.h; --inflow-budget). Cost ≈ N^1.65, docs/flow.md.
  std::size_t inflow_budget = 400;
  unsigned threads = 0;        ///< workers of the streamed Inflow sweep (0: the hardware's count)
  bool stream_inflow = false;  ///< stream even within the in-memory budget (tests compare both)
  /// Optional: told the stage of a long computation shared by checks (the Inflow sweep's count of
  /// manifolds), for the CLI's progress line; called from one thread at a time.
  std::function<void(const std::string& stage)> activity;
};


class SampleContext {
 public:
  /// A sample of `surface` by the adapted ε-sampler (certified ε ≤ eps), δ/ε ≥ delta_ratio if > 0;
  /// `exact`: every point a rational exactly on Σ (surfaces::sample_epsilon_exact), so that P ⊂ Σ
  /// holds exactly.
  static std::unique_ptr<SampleContext> sample_surface(std::shared_ptr<const Surface> surface,
                                                       double eps, double delta_ratio,
                                                       const SampleOptions& options, bool exact = false);
  /// An existing point set; with a surface the ε certificate is computed (for exact-rational
  /// points through the nearest doubles, surfaces::exact_sample_bounds).
  static std::unique_ptr<SampleContext> from_points(std::string label, PointSet points,
                                                    std::shared_ptr<const Surface> surface,
                                                    const SampleOptions& options);

  const std::string& label() const { return label_; }
  const PointSet& points() const { return pipeline_.sites(); }
  const Surface* surface() const { return surface_.get(); }
  const SampleOptions& options() const { return options_; }
  /// Certified bounds (only with a surface).
  const std::optional<surfaces::EpsilonBounds>& epsilon() const { return epsilon_; }
  const std::optional<surfaces::SampleBounds>& spacing() const { return spacing_; }
  /// ε used by the checks: the certified epsilon_upper (P is an ε-sample for every ε ≥ ε(P)).
  Rational epsilon_rational() const;
  double target_epsilon = 0;  ///< what the sampler was asked for (0 for point files)

  const Kernel& kernel();
  const DelaunayComplex& complex();
  const CriticalAnalysis& analysis();
  const std::vector<CriticalPoint>& critical_points();
  const std::vector<CriticalTruth>& critical_truth();  ///< needs a surface
  const Poles& poles(SiteId p);
  const SiteTruth& site_truth(SiteId p);               ///< needs a surface
  const std::vector<Probe>& probes();  ///< ground truth only with a surface
  const std::vector<BoundaryProbe>& boundary_probes();  ///< needs a surface
  /// Exact flow lines traced from the first options().traced_lines probes (shared by checks).
  const std::vector<FlowLine>& probe_lines();
  /// v_Q(x) with A_Q(x), d_Q(x), h_Q(x), exact (the kernel's, unless tampered with below).
  GeneralizedGradient gradient(const ExactPoint& x);
  /// Planar stable manifold of a critical simplex by Inflow (cached; unweighted R² only).
  const StableManifold2& stable_manifold(const Simplex& critical);
  /// Stable manifold of a critical simplex of 3D sites by Inflow (cached; weighted or not).
  const StableManifold3& stable_manifold_3(const Simplex& critical);
  /// The stable flow complex with its incidence poset, from stable_manifold() (planar
  /// unweighted) or stable_manifold_3() (3D), cached, rebuilt after tampering.
  const FlowComplex& flow_complex();
  /// A result derived from the sample that several checks share (the Inflow sweep, a saddle
  /// poset, Σ̃, ...): computed once by `make` under `key`, dropped after any tampering.
  /// Typed: a key asked for as another type than it was made with is a std::logic_error.
  template <class T>
  const T& shared_result(const std::string& key, const std::function<T()>& make) {
    return pipeline_.derived<T>(key, make);
  }
  /// The sample's analysis pipeline (sites -> kernel -> triangulation -> critical points).
  SiteAnalysis& pipeline() { return pipeline_; }
  /// Um(c) of unweighted sites (cached): in R³ by Outflow (algorithms/manifolds/unstable_manifold_3.h), in
  /// the plane the traced manifolds of flow_complex_2.h embedded at z = 0.
  const UnstableManifold3& unstable_manifold(const Simplex& critical);

  // Standard hypotheses, measured on this sample.
  Hypothesis epsilon_at_most(const Rational& bound, const std::string& bound_text, bool strict = false) const;
  Hypothesis has_surface() const;
  /// The thesis takes P ⊂ Σ; double samples are off Σ by rounding (see docs/checks.md).
  Hypothesis samples_on_surface() const;
  Hypothesis general_position();
  std::vector<Hypothesis> surface_sample_hypotheses(const Rational& eps_bound, const std::string& bound_text,
                                                    bool strict = false);


  /// Ground truth of an arbitrary rational point (needs a surface).
  GroundTruth truth_at(const ExactPoint& x) const { return surface_->ground_truth(x); }

 private:
  // The test seams (testing/doctors.h: SampleDoctor), so that a test can make a check say
  // `violated` on a constructed counterexample.
  friend struct testing::SampleDoctor;
  /// Replaces the critical points by a tampered list; ground truth is recomputed for the new list.
  void tamper_critical_points(std::vector<CriticalPoint> tampered);
  /// Replaces the generalized gradient every check evaluates by a doctored field (tests).
  void tamper_gradient(std::function<GeneralizedGradient(const ExactPoint&)> doctored);
  /// Replaces the stable manifold Inflow returned for `critical` (tests).
  void tamper_stable_manifold(const Simplex& critical, StableManifold2 doctored);
  /// Replaces the 3D stable manifold Inflow returned for `critical` (tests).
  void tamper_stable_manifold(const Simplex& critical, StableManifold3 doctored);
  /// Replaces the unstable manifold unstable_manifold() returns for `critical` (tests).
  void tamper_unstable_manifold(const Simplex& critical, UnstableManifold3 doctored);

  SampleContext(std::string label, PointSet points, std::shared_ptr<const Surface> surface,
                const SampleOptions& options);
  void compute_poles();

  std::string label_;
  SiteAnalysis pipeline_;
  std::shared_ptr<const Surface> surface_;
  SampleOptions options_;
  std::optional<surfaces::EpsilonBounds> epsilon_;
  std::optional<surfaces::SampleBounds> spacing_;
  bool exactly_on_surface_ = false;  ///< exact rationals, F(p) = 0 decided for every p
  void adopt(const surfaces::ExactSampleBounds& bounds);
  std::optional<std::vector<CriticalPoint>> critical_;
  std::optional<std::vector<CriticalTruth>> truth_;
  std::optional<std::vector<Poles>> poles_;
  std::optional<std::vector<SiteTruth>> site_truth_;
  std::optional<std::vector<Probe>> probes_;
  std::optional<std::vector<BoundaryProbe>> boundary_probes_;
  std::optional<std::vector<FlowLine>> probe_lines_;
  std::function<GeneralizedGradient(const ExactPoint&)> doctored_gradient_;
  std::map<Simplex, StableManifold2> stable_manifolds_;
  std::map<Simplex, StableManifold3> stable_manifolds_3_;
  std::optional<FlowComplex> flow_complex_;
  std::unique_ptr<VoronoiGeometry3> voronoi3_;
  std::map<Simplex, UnstableManifold3> unstable_manifolds_3_;
};

// ---- measuring helpers (enclosures of exact or certified vectors) -----------------------------
std::vector<Ival> to_ival(const ExactPoint& x);
/// The same with every coordinate tagged exact (slower): expressions of exact operands stay exact.
std::vector<Ival> to_exact_ival(const ExactPoint& x);
/// Enclosures without their exact tags (same MPFI intervals): the fast first pass of a check whose
/// operands may be exact (exact samples), before an exact pass on what it leaves undecided.
Ival untagged(const Ival& x);
std::vector<Ival> untagged(const std::vector<Ival>& x);
std::vector<Ival> difference(const std::vector<Ival>& a, const std::vector<Ival>& b);
Ival dot(const std::vector<Ival>& a, const std::vector<Ival>& b);
Ival squared_norm(const std::vector<Ival>& a);
/// ∠(u, v) in degrees, in [0, 180]; all of [0, 180] when the enclosure of ‖u‖‖v‖ reaches 0.
Ival angle_degrees(const std::vector<Ival>& u, const std::vector<Ival>& v);
/// The acute angle between the lines through u and v, in degrees, in [0, 90].
Ival line_angle_degrees(const std::vector<Ival>& u, const std::vector<Ival>& v);
/// Outward unit normal of Σ at the points of an enclosure y ⊂ Σ (∇F/‖∇F‖).
std::vector<Ival> surface_normal(const Surface& surface, const std::vector<Ival>& y);
nlohmann::json point_json(const ExactPoint& x);
nlohmann::json point_json(const std::vector<Ival>& x);
nlohmann::json interval_json(const Ival& x);
/// Outward enclosure of q (untagged: arithmetic stays in MPFI).
Ival rational_ival(const Rational& q);
/// Sign of ⟨a − b, c − d⟩ for exact points: interval filter, exact fallback.
CGAL::Sign inner_product_sign(const ExactPoint& a, const ExactPoint& b, const ExactPoint& c, const ExactPoint& d);
/// Sign of ‖v − p‖² − ‖w − p‖²: interval filter, exact fallback.
CGAL::Sign distance_order(const ExactPoint& v, const ExactPoint& w, const ExactPoint& p);

}  // namespace flowcert::checks
