// Shared by the Chapter 6 checks (Wrap): the flow of h_Q on the sample's Delaunay complex, the
// outer medial-axis critical simplices that Separate would give (here from the certified ground
// truth of the surface: in space the flow-complex poset of Sec. 3.4 is not available yet, so the
// classification is an input; docs/wrap.md), and the modified Wrap's output.
#pragma once

#include "flowcert/proofs/surfaces/random_samples.h"
#include "flowcert/algorithms/topology/topology_summary.h"
#include "flowcert/algorithms/wrap/wrap.h"
#include "flowcert/proofs/checks/check.h"

#include <functional>
#include <map>
#include <utility>
#include <memory>
#include <optional>
#include <string>

namespace flowcert {
struct WrapUnstablePiece;  // algorithms/wrap/wrap_unstable.h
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


/// Outer medial-axis critical simplices of `flow` by ground truth: the centred simplices whose
/// critical point has CriticalClass::OuterMedial. `undecided` counts those left Undecided.
std::vector<WrapSimplexId> outer_by_ground_truth(SampleContext& sample, const WrapFlow& flow, std::size_t& undecided,
                                                 std::map<std::string, std::size_t>* classes = nullptr);
/// The same from Separate on the sample alone (proofs/checks/separate.h: pole classifier + the
/// poset; in R³ the saddle poset), the modified Wrap of Fig. 6.5 as the thesis runs it.
/// `undecided` counts the pole labels and incomplete Outflows that left a class undecided.
std::vector<WrapSimplexId> outer_by_separate(SampleContext& sample, const WrapFlow& flow, std::size_t& undecided);


/// y ∈ S*_λ = S* ∖ Σ_λ (outside S ∪ Σ with s(y) ≥ λ f(ŷ); Lemma 6.8's reduced outer shape), decided
/// on the enclosures: nullopt when s(y)/f(ŷ) straddles λ.
std::optional<bool> in_outer_reduced_shape(const GroundTruth& t, const Ival& lambda);

/// A doctored circumcentre (tests): doctor(c, x, x̂) replaces the circumcentre c of x's cell, x̂ the
/// midpoint of the closest point's enclosure (a constructed counterexample).
using CentreDoctor = std::function<ExactPoint(const ExactPoint& c, const ExactPoint& x, const ExactPoint& xhat)>;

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
/// P1 = sphere_extension(sample) (Sec. 6.2) with its one analysis pipeline (Del P1, its kernel,
/// the critical points of h_P1); P's site ids are P1's. Built once per sample and shared by the
/// Chapter 6 checks (extended_complex).
struct ExtendedComplex {
  InfinitySimulation sim;
  std::shared_ptr<SiteAnalysis> pipeline;  ///< of sim.points
  const Kernel& kernel() const { return pipeline->kernel(); }
  const DelaunayComplex& complex() const { return pipeline->complex(); }
};
/// The sample's P1 and its pipeline (cached in the sample).
const ExtendedComplex& extended_complex(SampleContext& sample);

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
