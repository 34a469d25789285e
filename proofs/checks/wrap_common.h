// Shared by the Chapter 6 checks (Wrap): the flow of h_Q on the sample's Delaunay complex, the
// outer medial-axis critical simplices that Separate would give (here from the certified ground
// truth of the surface: in space the flow-complex poset of Sec. 3.4 is not available yet, so the
// classification is an input; docs/wrap.md), and the modified Wrap's output.
#pragma once

#include "algorithms/random_samples.h"
#include "algorithms/topology/topology_summary.h"
#include "algorithms/wrap.h"
#include "proofs/checks/check.h"

#include <functional>
#include <map>
#include <utility>
#include <memory>
#include <optional>
#include <string>

namespace flowcert {
struct WrapUnstablePiece;  // algorithms/wrap_unstable.h
}

namespace flowcert::checks {

struct WrapRun {
  std::unique_ptr<WrapFlow> flow;
  std::vector<WrapSimplexId> outer;     ///< Δ* ∖ {ω}: critical simplices with class OuterMedial
  std::size_t undecided = 0;            ///< critical points whose class the enclosures leave open
  std::map<std::string, std::size_t> classes;
  WrapResult result;                    ///< modified Wrap
  topology::TopologySummary topology;   ///< of I (closure of the kept simplices)
};

/// Runs modified Wrap on the sample (needs a surface for the classification), then the doctor
/// installed by tamper_wrap, if any.
WrapRun run_modified_wrap(SampleContext& sample);

/// Tests: a doctored Wrap output (e.g. simplices put back into O), so that a check can be shown to
/// say `violated` on a constructed counterexample. Empty function = no tampering.
void tamper_wrap(std::function<void(WrapRun&)> doctor);

/// Outer medial-axis critical simplices of `flow` by ground truth: the centred simplices whose
/// critical point has CriticalClass::OuterMedial. `undecided` counts those left Undecided.
std::vector<WrapSimplexId> outer_by_ground_truth(SampleContext& sample, const WrapFlow& flow, std::size_t& undecided,
                                                 std::map<std::string, std::size_t>* classes = nullptr);
/// The same from Separate on the sample alone (proofs/checks/separate.h: pole classifier + the
/// poset; in R³ the saddle poset), the modified Wrap of Fig. 6.5 as the thesis runs it.
/// `undecided` counts the pole labels and incomplete Outflows that left a class undecided.
std::vector<WrapSimplexId> outer_by_separate(SampleContext& sample, const WrapFlow& flow, std::size_t& undecided);

/// Tests: prop-6.2 takes B as the circumball of doctor(τ) instead of τ's (a constructed
/// counterexample). Empty function = no tampering.
void tamper_prop_6_2_ball(std::function<Simplex(const Simplex&)> doctor);


/// The Chapter 6 checks beyond Chapter 3 (declared here, not in check.h, to keep the shared
/// header stable; registry.cpp includes this file).
Check lemma_6_4();

Check lemma_6_3();
Check lemma_6_7();
Check lemma_6_13();
Check lemma_6_14();
Check proposition_6_1();
Check corollary_6_6();
Check lemma_6_8();
Check lemma_6_9();
Check lemma_6_10();


/// Tests: lem-6.7 measures doctor(τ) in place of each instance τ (a constructed counterexample).
void tamper_lemma_6_7_simplex(std::function<Simplex(const Simplex&)> doctor);

/// Tests: prop-6.1 passes h_Q1's critical simplices through doctor (a constructed counterexample).
void tamper_prop_6_1_critical(std::function<void(std::vector<Simplex>&)> doctor);

/// Tests: lem-6.13 in R³ passes E's pieces from the sweep through doctor before their nerve.
void tamper_lemma_6_13_pieces_3(std::function<void(std::vector<WrapUnstablePiece>& pieces)> doctor);

/// Tests: lem-6.13 passes E's convex pieces through doctor before their nerve (a counterexample).
void tamper_lemma_6_13_pieces(std::function<void(std::vector<std::vector<ExactPoint>>& pieces)> doctor);

/// Tests: cor-6.6 passes each traced flow line through doctor(line, x, x̂) (a counterexample).
void tamper_corollary_6_6_line(std::function<void(FlowLine& line, const ExactPoint& x, const ExactPoint& xhat)> doctor);

/// Tests: lem-6.10 passes the membership of the cells in D (indexed by WrapFlow id; entries of
/// dimension n only) through doctor (a constructed counterexample).
void tamper_lemma_6_10_cells(std::function<void(const WrapFlow& flow, std::vector<std::optional<bool>>& in_d)> doctor);

/// Tests: lem-6.9 uses doctor(x, g) for each end of the bracket of x (g the centroid of τ).
void tamper_lemma_6_9_point(std::function<ExactPoint(const ExactPoint& x, const ExactPoint& centroid)> doctor);

/// y ∈ S*_λ = S* ∖ Σ_λ (outside S ∪ Σ with s(y) ≥ λ f(ŷ); Lemma 6.8's reduced outer shape), decided
/// on the enclosures: nullopt when s(y)/f(ŷ) straddles λ.
std::optional<bool> in_outer_reduced_shape(const GroundTruth& t, const Ival& lambda);

/// A doctored circumcentre (tests): doctor(c, x, x̂) replaces the circumcentre c of x's cell, x̂ the
/// midpoint of the closest point's enclosure (a constructed counterexample).
using CentreDoctor = std::function<ExactPoint(const ExactPoint& c, const ExactPoint& x, const ExactPoint& xhat)>;
/// Installs `doctor` for the check `id` (lem-6.3, lem-6.4, lem-6.8); an empty function removes it.
void tamper_centre(const std::string& id, CentreDoctor doctor);
inline void tamper_lemma_6_3_centre(CentreDoctor d) { tamper_centre("lem-6.3", std::move(d)); }
inline void tamper_lemma_6_4_centre(CentreDoctor d) { tamper_centre("lem-6.4", std::move(d)); }
inline void tamper_lemma_6_8_centre(CentreDoctor d) { tamper_centre("lem-6.8", std::move(d)); }

/// A rational point x near the normal line of Σ at a sample point p: x = p + k·f(p)·n_p with n_p
/// rounded to doubles, so x lies on ∂Σ_{δ_x} for δ_x = s(x)/f(x̂), certified (Lemmas 6.3, 6.4).
struct NormalProbe {
  SiteId site;
  ExactPoint x;
  GroundTruth truth;            ///< of x
  Ival delta;                   ///< δ_x (meaningful when `skip` is empty)
  std::optional<Simplex> cell;  ///< a Delaunay n-simplex holding x (exact signs), if one was found
  bool in_extension = false;    ///< `cell` is a cell of Del P1 (x outside the cells of Del P searched)
  std::string skip;             ///< non-empty: why x is no instance ("x on Σ or on the medial axis")
};
/// Del P1 for P1 = sphere_extension(sample) (Sec. 6.2) with its kernel; P's site ids are P1's.
struct ExtendedComplex {
  explicit ExtendedComplex(SampleContext& sample);
  InfinitySimulation sim;
  Kernel kernel;
  DelaunayComplex complex;
};

/// Up to `sites` random sample points p (seeded), each with the offsets k ∈ `offsets` (signed, in
/// units of f(p)). The cell holding x is searched among the cells of p's star, then (`ring`) of
/// the stars of its vertices; when none holds x and `extended` is given, the same search runs in
/// Del P1 (`in_extension`).
std::vector<NormalProbe> normal_probes(SampleContext& sample, std::uint64_t seed, std::size_t sites,
                                       const std::vector<double>& offsets, bool ring,
                                       const ExtendedComplex* extended = nullptr);
/// The exact circumcentre of probe.cell, passed through the doctor installed for check `id`.
ExactPoint probe_circumcentre(SampleContext& sample, const NormalProbe& probe, const std::string& id,
                              const ExtendedComplex* extended = nullptr);
/// The filters the normal-probe checks share: a probe with `skip` set, with δ_x not certainly in
/// (low, high) (high included if `high_closed`), or (if `need_cell`) without a cell is counted under
/// its reason in `tally` and false returned.
bool probe_applies(const NormalProbe& probe, InstanceTally& tally, const Ival& low, const Ival& high, bool high_closed,
                   const std::string& range_text, bool need_cell, const std::string& no_cell_text);
/// The midpoint of an enclosure, as a rational (tests' doctors only: it decides nothing).
ExactPoint midpoint(const std::vector<Ival>& x);

/// A rational point of σ: the barycentre, or a random interior point (weights 1..97).
ExactPoint point_in_simplex(const PointSet& points, const Simplex& sigma, SampleRandom* random);

/// The simplex of finite cell `cell` of `complex`.
Simplex cell_simplex(const DelaunayComplex& complex, std::uint32_t cell);

/// P1 = P ∪ P0 of Sec. 6.2 for the sample: simulate_infinity's sphere with ⌈2π/ε⌉ points in the
/// plane and ⌈8/ε²⌉ (at most 20000) in space, ε the certified epsilon_upper (about an ε-sample of
/// the sphere, not certified as one).
InfinitySimulation sphere_extension(SampleContext& sample);

/// Q: the circumcentres of the Delaunay cells of `sites` weighted by their squared circumradius
/// (Sec. 6.1), exact rationals, in the order of complex.finite_cells().
PointSet dual_weighted_sites(const PointSet& sites, const DelaunayComplex& complex);

/// trace_flow on weighted sites, kept within the tracer's limit: at a site of P the driver is the
/// closest point of the hull of the cells around it, supported for at most 16 of them, so a line
/// reaching a larger star is traced up to the piece before (the largest piece limit that works;
/// `truncated` says so). nullopt if not even the first piece can be traced.
std::optional<FlowLine> trace_flow_within_limits(const Kernel& kernel, const DelaunayComplex& complex, const ExactPoint& x,
                                                 std::size_t max_pieces, bool* truncated = nullptr);

/// The finite cell across `facet` from finite cell `cell` (nullopt: `facet` is on the hull).
std::optional<std::uint32_t> neighbour_cell(const DelaunayComplex& complex, std::uint32_t cell, const Simplex& facet);

/// The facet of `cell` opposite its k-th vertex.
Simplex facet_opposite(const Simplex& cell, int k);

/// The hypotheses of the R³ Wrap statements (Sec. 6.4-6.5): n = 3, ε ≤ eps (ε < eps if strict),
/// P ⊂ Σ, general position of h_P.
void push_wrap_hypotheses(Verdict& verdict, SampleContext& sample, const Rational& eps, const std::string& eps_text,
                          bool strict = false);
/// The flow of h_Q in general position, and (if `undecided`) every critical class decided.
void push_flow_hypotheses(Verdict& verdict, const WrapFlow& flow, const std::size_t* undecided = nullptr);
/// A costly check below its hypotheses measures samples of at most `max_points` sites only (the
/// verdict is decided already): true when it should stop here.
bool beyond_measuring_budget(const Verdict& verdict, const SampleContext& sample, std::size_t max_points);

/// Hypothesis "n = 3" (the Chapter 6 guarantees are proven in R³ only, Sec. 6.4).
Hypothesis in_space(SampleContext& sample);

/// The squared distance bound ratio: s(y)/f(ŷ) as an enclosure (y ∉ M).
Ival relative_distance(const GroundTruth& t);

}  // namespace flowcert::checks
