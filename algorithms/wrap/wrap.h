// Wrap (thesis Ch. 6): original (Fig. 6.2) and modified (Fig. 6.5), returning I = D ∖ O as a
// Delaunay subcomplex, with the minimum-at-infinity simulation of Sec. 6.2 as an option.
//
//   original:  O = {τ ∈ D : ω ⊴ τ and σ ⋬ τ for every critical σ ∈ Δ}     (⊴: closure of ◁)
//   modified:  O = {τ ∈ D : σ ≼ τ for some σ ∈ Δ* and σ ⋠ τ for every σ ∈ Δ ∖ Δ*}
//                                          (≼: closure of ≺; Δ* = outer medial-axis critical
//                                           simplices plus ω)
// Both closures are reflexive, so a critical simplex is never in O unless it is in Δ*. Which
// critical simplices are outer medial-axis ones is Separate's answer (Sec. 3.4) and is an input
// here: the caller passes it (in the plane the flow-complex poset can give it, in space the
// ground truth of a known surface; see docs/wrap.md). The algorithm is purely combinatorial on
// WrapFlow; Edelsbrunner's theorem (original Wrap bounds a contractible volume) and Thm 6.15 are
// checked on its output, not assumed: `closed` says whether I is a subcomplex at all.
#pragma once

#include "flowcert/algorithms/topology/simplicial_complex.h"
#include "flowcert/algorithms/wrap/wrap_flow.h"

#include <functional>
#include <memory>
#include <vector>

namespace flowcert {

enum class WrapVariant { Original, Modified };

struct WrapResult {
  WrapVariant variant = WrapVariant::Modified;
  std::vector<bool> removed;              ///< O, per simplex of the WrapFlow
  std::vector<WrapSimplexId> sources;     ///< Δ* (modified) without ω; empty for original
  std::vector<std::size_t> kept_per_dimension;     ///< |I| per dimension
  std::vector<std::size_t> removed_per_dimension;  ///< |O| per dimension
  /// I is closed under faces; otherwise `open_witnesses` lists simplices of I with a face in O.
  bool closed = true;
  std::vector<WrapSimplexId> open_witnesses;  ///< at most 20
};

/// How reachability is closed. `Literal`: the relations as the thesis defines them, simplex by
/// simplex. `Intervals`: reaching a simplex reaches its whole interval — every simplex with the
/// same driver face τ* (they share the driver z(τ*); Edelsbrunner's flow works on these intervals
/// of the face lattice). The literal reading can leave I not closed under faces (a kept triangle
/// whose edge is removed, both crossed into the same tetrahedron); see docs/wrap.md.
enum class WrapClosure { Literal, Intervals };

/// The original Wrap of Fig. 6.2.
WrapResult wrap_original(const WrapFlow& flow, WrapClosure closure = WrapClosure::Literal);
/// The modified Wrap of Fig. 6.5; `outer` = the critical simplices Separate labels outer
/// medial-axis (centred simplices of `flow`; std::invalid_argument otherwise).
WrapResult wrap_modified(const WrapFlow& flow, const std::vector<WrapSimplexId>& outer,
                         WrapClosure closure = WrapClosure::Literal);

/// Simplices reachable from `sources` (reflexively) by ≺ (or ◁ if `edelsbrunner`), plus, if
/// `from_omega`, those reachable from the hull simplices (ω ≺ τ for every hull τ).
std::vector<bool> reachable(const WrapFlow& flow, const std::vector<WrapSimplexId>& sources, bool from_omega,
                            bool edelsbrunner, WrapClosure closure = WrapClosure::Literal);

/// I = D ∖ O as a simplicial complex on the site ids of `flow` (closure of the kept simplices;
/// equals I when result.closed). `keep(site)` may restrict it to the simplices all of whose
/// vertices pass (simulation of the minimum at infinity: the simplices of Del P).
topology::SimplicialComplex kept_complex(const WrapFlow& flow, const WrapResult& result, std::size_t site_count,
                                         const std::function<bool(SiteId)>& keep = {});

/// The kept simplices of top dimension n (the volume of I) and the kept (n−1)-simplices that
/// bound it (exactly one of their cofacets kept, or on the hull with their cofacet kept): the
/// boundary of I, for OFF/PLY output.
std::vector<Simplex> kept_boundary(const WrapFlow& flow, const WrapResult& result);

/// The simulation of the minimum at infinity (Sec. 6.2): P1 = P ∪ P0, P0 `count` points of the
/// sphere ∂B(c, R0), c the centre of P's bounding box, R the radius of the ball about c through
/// P's farthest point, R_D the largest Delaunay circumradius, and R0 = 2R + 2 max{R_D, F} with
/// F ≤ 2R (for a closed surface inside B(c, R), sup f ≤ 2R) unless `feature_bound` > 0 is given.
/// The sphere points are Fibonacci points rounded to doubles (exact rationals in exact mode).
/// The sites of P keep their ids; P0 follows. R0 is rounded up to a rational.
struct InfinitySimulation {
  PointSet points;   ///< P1
  std::size_t original = 0;  ///< |P|: ids below are P's
  double radius = 0;         ///< R0 (rounded up)
  double delaunay_radius = 0;  ///< R_D (upper bound)
};
/// Throws std::overflow_error when the sphere's points would not be finite doubles.
InfinitySimulation simulate_infinity(const PointSet& sites, const DelaunayComplex& complex, std::size_t count,
                                     double feature_bound = 0);

/// Del P ⊂ Del P1 (Sec. 6.2): every cell of `inner` (sites 0..|P|−1) is a cell of `outer`.
bool delaunay_is_subcomplex(const DelaunayComplex& inner, const WrapFlow& outer);

}  // namespace flowcert
