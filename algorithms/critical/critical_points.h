// Critical points of h_P (Delaunay) and h_Q (weighted: regular triangulation), 2D and 3D.
//
// DESIGN.md, "Critical simplex": a Delaunay simplex σ carries a critical point iff
// z(σ) ∈ σ ∩ V(σ); it is z(σ), of index dim σ. General position (Assumption 2.2) asks
// z(σ) ∈ rel int σ and rel int V(σ); a critical point on either relative boundary is reported
// as a degeneracy, never counted. Assumption 1.3 violations (n+2 cospherical sites around a
// Delaunay cell — their analogue for weighted sites — and n+1 hull sites on a common
// hyperplane, a sphere through infinity) are reported with the sites involved.
#pragma once

#include "flowcert/kernel/arithmetic.h"
#include "flowcert/kernel/general_position.h"
#include "flowcert/kernel/point_set.h"
#include "flowcert/kernel/simplex.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace flowcert {

class DelaunayComplex;

struct Degeneracy {
  Assumption assumption = Assumption::VoronoiGeneralPosition;  ///< 1.3 (the sites) or 2.2 (a critical point)
  std::vector<SiteId> simplex;    ///< the offending sites (a simplex or a cospherical group)
  std::string detail;
  std::optional<SiteId> witness;  ///< 2.2: a site on the smallest orthogonal sphere of the simplex
};

struct CriticalOptions {
  Evaluation evaluation = Evaluation::Filtered;
  /// Workers for the classification passes in R³ (0: one per core). Each pass is cut into
  /// contiguous ranges whose results are merged in range order, so the analysis is the same —
  /// simplices, degeneracies, their order — for every count; only the phase times change
  /// (wall-clock when threads ≠ 1, this thread's CPU time otherwise).
  unsigned threads = 1;
};

struct CriticalAnalysis {
  int dimension = 0;
  std::size_t points = 0;
  bool weighted = false;
  ArithmeticMode arithmetic = ArithmeticMode::DoubleInput;
  std::vector<std::uint64_t> critical_counts;  ///< c_k, k = 0..n (finite critical points)
  std::vector<Simplex> critical;               ///< critical simplices in general position
  std::vector<Degeneracy> degeneracies;
  std::vector<SiteId> hidden_sites;  ///< weighted sites whose power cell is empty
  std::vector<std::uint64_t> delaunay_simplices;  ///< finite Delaunay k-simplices examined
  FilterStats filter;  ///< FlowCert's own filtered predicates (CGAL's are not counted)
  /// CPU seconds per phase ("triangulation", "index 0", ..., "assumption 1.3").
  std::vector<std::pair<std::string, double>> phase_seconds;

  /// Σ_k (−1)^k c_k; 1 in general position (the Morse relation).
  long long euler_sum() const;
  bool general_position() const { return degeneracies.empty(); }
};

/// Finds every critical point of h over `sites` (weighted iff sites.weighted()) on their
/// triangulation `complex` (DelaunayComplex(sites): the one the flows and manifolds use too;
/// algorithms/analysis/site_analysis.h builds both once).
CriticalAnalysis find_critical_points(const PointSet& sites, const DelaunayComplex& complex,
                                      const CriticalOptions& options = {});
/// The same on a triangulation of its own. `sites` must have no duplicates and span R^n (throws
/// std::invalid_argument otherwise).
CriticalAnalysis find_critical_points(const PointSet& sites, const CriticalOptions& options = {});

}  // namespace flowcert
