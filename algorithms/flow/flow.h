// Exact flow lines of the generalized gradient v_Q (thesis Sec. 2.3, Lemma 2.6, Cor. 2.10).
//
// On a piece the driver d is fixed and the flow moves straight away from it:
// x(t) = d + (x₀ − d)e^{2t} (Lemma 2.6). Writing s = e^{2t} ≥ 1, the power difference of two
// sites along the ray is affine in s, so the breakpoint where the next site becomes equidistant
// is a rational s*, the next point d + s*(x₀ − d) is exact, the piece lasts t = ½ ln s*
// (a certified interval), and h grows by exactly (s*² − 1)‖x₀ − d‖² (Cor. 2.10). The sites
// that stay closest for s slightly above 1 are those of A_Q(x₀) minimising ⟨x₀ − q̃, x₀ − d⟩
// (the flow enters the coface of V_Q(x₀) that v_Q points into, Prop. 2.4); only the link of
// that face can end the piece. At a breakpoint the sites that tie are more than "face ∪ the sites
// that ended the piece" when the Delaunay complex is not simplicial there (Assumption 1.3 fails:
// CGAL triangulates such a cell arbitrarily); the tracer completes A_Q(x) exactly through the
// triangulation's 1-rings and reports it in `degeneracies`.
#pragma once

#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/kernel/power_kernel.h"

#include <string>
#include <vector>

namespace flowcert {

struct FlowPiece {
  FlowPiece() = default;
  FlowPiece(const FlowPiece&) = default;
  FlowPiece& operator=(const FlowPiece&) = default;
  /// gmpxx's move allocates (so is not noexcept) but cannot fail short of memory, which ends
  /// the process anyway: noexcept lets a growing vector of pieces move instead of copy.
  FlowPiece(FlowPiece&&) noexcept = default;
  FlowPiece& operator=(FlowPiece&&) noexcept = default;

  ExactPoint start;
  ExactPoint end;                    ///< empty when the piece goes to infinity
  ExactPoint driver;                 ///< d, constant on the piece
  Simplex driver_face;               ///< face of the Delaunay simplex whose rel int holds d
  std::vector<SiteId> voronoi_face;  ///< the sites equidistant inside the piece (its Voronoi face)
  Rational ratio;                    ///< s* = ψ₁/ψ₀ = e^{2Δt} (0 when the piece is unbounded)
  double time_lower = 0, time_upper = 0;  ///< certified enclosure of Δt = ½ ln s*
  Rational h_start, h_end;           ///< exact h at both ends (h_end unset when unbounded)
};

enum class FlowEnd { CriticalPoint, Infinity, PieceLimit };

struct FlowLine {
  std::vector<FlowPiece> pieces;
  FlowEnd end = FlowEnd::PieceLimit;
  Simplex critical;  ///< the critical simplex reached (FlowEnd::CriticalPoint)
  /// General-position remarks met on the way (e.g. a breakpoint on a lower-dimensional face).
  std::vector<std::string> degeneracies;
  double total_time_lower = 0, total_time_upper = 0;  ///< certified enclosure of the time
};

/// Traces the flow line of v_Q from the exact point x until it reaches a critical point, goes
/// to infinity, or `max_pieces` pieces were traced.
FlowLine trace_flow(const Kernel& kernel, const DelaunayComplex& complex, const ExactPoint& x,
                    std::size_t max_pieces = 100000);

}  // namespace flowcert
