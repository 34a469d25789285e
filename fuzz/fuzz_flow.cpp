// Exact flow lines of v_Q (trace_flow) from arbitrary exact start points on small degenerate
// site sets, 2D or 3D, weighted or not. Aborts unless:
//  - filtered and exact-only kernels trace identical lines; only documented exceptions escape;
//  - the pieces are contiguous from the start point; on each bounded piece h_start = h_Q(start),
//    h_end = h_Q(end) (exact minima over all sites), h strictly increases by exactly
//    (s*² − 1)‖start − d‖² (Cor. 2.10) and end − d = s*·(start − d) (Lemma 2.6);
//  - inside each piece (s = (1 + s*)/2, or s = 2 when unbounded) A_Q is the piece's Voronoi face
//    and d_Q is the piece's driver (checked against all sites, not the tracer's link);
//  - a line ending at a critical point ends where v_Q = 0; PieceLimit only at the limit.
#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/algorithms/flow/flow.h"
#include "fuzz/degenerate_sites.h"
#include "fuzz/fuzz_check.h"
#include "flowcert/io/point_io.h"

#include <cmath>
#include <iostream>
#include <stdexcept>

using namespace flowcert;

namespace {

constexpr std::size_t kMaxPieces = 64;

Rational least_power(const Kernel& kernel, const ExactPoint& x) {
  Rational h = kernel.power(SiteId(0), x);
  for (std::uint32_t i = 1; i < kernel.sites().size(); ++i) h = std::min(h, kernel.power(SiteId(i), x));
  return h;
}

bool same_lines(const FlowLine& a, const FlowLine& b) {
  if (a.end != b.end || !(a.critical == b.critical) || a.pieces.size() != b.pieces.size()) return false;
  for (std::size_t i = 0; i < a.pieces.size(); ++i) {
    const FlowPiece &p = a.pieces[i], &q = b.pieces[i];
    if (p.start != q.start || p.end != q.end || p.driver != q.driver || !(p.driver_face == q.driver_face) ||
        p.voronoi_face != q.voronoi_face || p.ratio != q.ratio || p.h_start != q.h_start || p.h_end != q.h_end)
      return false;
  }
  return true;
}

void check_line(const Kernel& kernel, const ExactPoint& x0, const FlowLine& line) {
  const std::size_t n = x0.size();
  ExactPoint at = x0;
  for (std::size_t i = 0; i < line.pieces.size(); ++i) {
    const FlowPiece& piece = line.pieces[i];
    FUZZ_CHECK(piece.start == at, "pieces are contiguous from the start point");
    FUZZ_CHECK(piece.h_start == least_power(kernel, piece.start), "h_start = h_Q(start)");
    ExactPoint u(n);
    for (std::size_t a = 0; a < n; ++a) u[a] = piece.start[a] - piece.driver[a];
    Rational length2 = 0;
    for (const Rational& c : u) length2 += c * c;
    FUZZ_CHECK(length2 > 0, "a piece starts away from its driver");
    const bool bounded = !piece.end.empty();
    FUZZ_CHECK(bounded || i + 1 == line.pieces.size(), "only the last piece is unbounded");
    if (bounded) {
      FUZZ_CHECK(piece.ratio > 1, "s* > 1");
      for (std::size_t a = 0; a < n; ++a)
        FUZZ_CHECK(piece.end[a] - piece.driver[a] == piece.ratio * u[a], "end − d = s*(start − d) (Lemma 2.6)");
      FUZZ_CHECK(piece.h_end == least_power(kernel, piece.end), "h_end = h_Q(end)");
      FUZZ_CHECK(piece.h_end > piece.h_start, "h strictly increases along the flow");
      FUZZ_CHECK(piece.h_end - piece.h_start == (piece.ratio * piece.ratio - 1) * length2,
                 "h grows by (s*² − 1)‖start − d‖² (Cor. 2.10)");
      FUZZ_CHECK(piece.time_lower <= piece.time_upper && piece.time_lower >= 0, "a certified time enclosure");
    }
    const Rational s = bounded ? (1 + piece.ratio) / 2 : Rational(2);
    ExactPoint inside(n);
    for (std::size_t a = 0; a < n; ++a) inside[a] = piece.driver[a] + s * u[a];
    const GeneralizedGradient g = kernel.generalized_gradient(inside);
    if (g.closest_sites != piece.voronoi_face || g.driver != piece.driver)
      std::cerr << "fuzz_flow: piece " << i << " of " << line.pieces.size() << "\n" << fuzz::describe(kernel.sites());
    FUZZ_CHECK(g.closest_sites == piece.voronoi_face, "inside a piece A_Q is the piece's Voronoi face");
    FUZZ_CHECK(g.driver == piece.driver, "inside a piece d_Q is the piece's driver");
    if (bounded) at = piece.end;
  }
  if (line.end == FlowEnd::CriticalPoint)
    FUZZ_CHECK(kernel.generalized_gradient(at).critical(), "a line ends at a critical point where v_Q = 0");
  if (line.end == FlowEnd::Infinity)
    FUZZ_CHECK(!line.pieces.empty() && line.pieces.back().end.empty(), "a line to infinity ends unbounded");
  if (line.end == FlowEnd::PieceLimit) FUZZ_CHECK(line.pieces.size() == kMaxPieces, "PieceLimit only at the limit");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::ByteReader in(data, size);
  const int n = 2 + (in.byte() & 1);
  const PointSet sites = fuzz::decode_sites(in, n, 8);
  if (sites.size() < static_cast<std::size_t>(n + 1) || affine_rank(sites) < n) return 0;
  std::optional<DelaunayComplex> complex;
  try {
    complex.emplace(sites);
  } catch (const std::invalid_argument& error) {  // documented: weighted, non-hidden sites flat
    FUZZ_CHECK(sites.weighted() && std::string(error.what()).find("non-hidden") != std::string::npos,
               "DelaunayComplex rejects only weighted sets whose non-hidden sites are flat");
    return 0;
  }
  const Kernel filtered(sites, Evaluation::Filtered), exact(sites, Evaluation::ExactOnly);
  const std::uint32_t m = static_cast<std::uint32_t>(sites.size());
  for (int round = 0; round < 3 && !in.exhausted(); ++round) {
    const SiteId a(in.byte() % m), b(in.byte() % m), c(in.byte() % m);
    ExactPoint x(static_cast<std::size_t>(n));
    switch (in.byte() % 5) {
      case 0: x = sites.exact_point(a); break;
      case 1:
        for (int i = 0; i < n; ++i) x[i] = (sites.exact(a, i) + sites.exact(b, i)) / 2;
        break;
      case 2:
        for (int i = 0; i < n; ++i) x[i] = (sites.exact(a, i) + sites.exact(b, i) + sites.exact(c, i)) / 3;
        break;
      case 3:
        for (int i = 0; i < n; ++i) x[i] = sites.exact(a, i) + fuzz::read_fraction(in, -6, 6, 4) * sites.exact(b, 0);
        break;
      case 4:  // a few ulps from a site
        for (int i = 0; i < n; ++i) {
          const double d = fuzz::nearest_double(sites.exact(a, i));
          const double next = std::nextafter(d, (in.byte() & 1) ? HUGE_VAL : -HUGE_VAL);
          x[i] = std::isfinite(next) ? Rational(next) : sites.exact(a, i);
        }
        break;
    }
    FlowLine line;
    try {
      line = trace_flow(filtered, *complex, x, kMaxPieces);
    } catch (const std::exception& error) {
      std::cerr << "fuzz_flow: trace_flow threw '" << error.what() << "' from x =";
      for (const Rational& c : x) std::cerr << " " << to_exact_string(c);
      std::cerr << "\n" << fuzz::describe(sites);
      FUZZ_CHECK(false, "trace_flow does not throw on a valid start point");
    }
    FUZZ_CHECK(same_lines(line, trace_flow(exact, *complex, x, kMaxPieces)), "trace_flow: filtered == exact-only");
    check_line(exact, x, line);
  }
  return 0;
}
