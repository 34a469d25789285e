// See wrap_flow_trace.h.
#include "flowcert/algorithms/wrap/wrap_flow_trace.h"

#include "flowcert/kernel/certified/certified_log.h"

#include <CGAL/Interval_nt.h>

#include <limits>
#include <stdexcept>
#include <string>

namespace flowcert {

namespace {

std::string simplex_text(const Simplex& s) {
  std::string t = "{";
  for (int i = 0; i < s.size(); ++i) t += (i ? "," : "") + std::to_string(s[i].value());
  return t + "}";
}

}  // namespace

/// The Gram system of the edge vectors from the first vertex, solved by Gaussian elimination over
/// the rationals.
std::vector<Rational> barycentric_coordinates(const PointSet& sites, const Simplex& s, const ExactPoint& x) {
  const int k = s.dimension();
  std::vector<Rational> out(static_cast<std::size_t>(k + 1), Rational(0));
  if (k == 0) {
    out[0] = 1;
    return out;
  }
  const ExactPoint p0 = sites.exact_point(s[0]);
  std::vector<ExactPoint> e;
  for (int i = 1; i <= k; ++i) {
    ExactPoint v = sites.exact_point(s[i]);
    for (std::size_t a = 0; a < v.size(); ++a) v[a] -= p0[a];
    e.push_back(std::move(v));
  }
  ExactPoint rhs = x;
  for (std::size_t a = 0; a < rhs.size(); ++a) rhs[a] -= p0[a];
  const std::size_t m = static_cast<std::size_t>(k);
  std::vector<std::vector<Rational>> g(m, std::vector<Rational>(m + 1));
  for (std::size_t i = 0; i < m; ++i) {
    for (std::size_t j = 0; j < m; ++j)
      for (std::size_t a = 0; a < rhs.size(); ++a) g[i][j] += e[i][a] * e[j][a];
    for (std::size_t a = 0; a < rhs.size(); ++a) g[i][m] += e[i][a] * rhs[a];
  }
  for (std::size_t c = 0; c < m; ++c) {
    std::size_t pivot = c;
    while (pivot < m && sgn(g[pivot][c]) == 0) ++pivot;
    if (pivot == m) throw std::invalid_argument("barycentric: a flat simplex " + simplex_text(s));
    std::swap(g[c], g[pivot]);
    for (std::size_t r = 0; r < m; ++r) {
      if (r == c || sgn(g[r][c]) == 0) continue;
      const Rational f = g[r][c] / g[c][c];
      for (std::size_t j = c; j <= m; ++j) g[r][j] -= f * g[c][j];
    }
  }
  Rational rest = 1;
  for (std::size_t i = 0; i < m; ++i) {
    out[i + 1] = g[i][m] / g[i][i];
    rest -= out[i + 1];
  }
  out[0] = rest;
  return out;
}

namespace {

double squared_distance_approx(const PointSet& sites, SiteId s, const ExactPoint& x) {
  double d = 0;
  for (int a = 0; a < sites.dimension(); ++a) {
    const double u = sites.approx(s, a) - x[static_cast<std::size_t>(a)].get_d();
    d += u * u;
  }
  return d;
}

Simplex cell_simplex(const DelaunayComplex& complex, std::uint32_t cell) {
  std::vector<SiteId> v;
  for (int i = 0; i <= complex.dimension(); ++i) v.emplace_back(complex.finite_cells()[cell][static_cast<std::size_t>(i)]);
  return Simplex(v);
}

}  // namespace

std::optional<WrapSimplexId> locate_in_delaunay(const Kernel& kernel, const DelaunayComplex& complex, const WrapFlow& flow,
                                                const ExactPoint& x) {
  const PointSet& sites = kernel.sites();
  if (x.size() != static_cast<std::size_t>(sites.dimension()))
    throw std::invalid_argument("locate_in_delaunay: the point has the wrong dimension");
  if (complex.finite_cells().empty()) return std::nullopt;
  // Start in a cell of the (approximately) nearest site: only a starting guess, the walk is exact.
  SiteId start(0);
  double best = std::numeric_limits<double>::infinity();
  for (std::uint32_t i = 0; i < sites.size(); ++i) {
    const double d = squared_distance_approx(sites, SiteId(i), x);
    if (d < best && complex.star(SiteId(i)).begin() != complex.star(SiteId(i)).end()) {
      best = d;
      start = SiteId(i);
    }
  }
  Simplex cell = cell_simplex(complex, *complex.star(start).begin());
  // Visibility walk (terminates on a Delaunay triangulation); bounded for safety.
  for (std::size_t step = 0; step <= 4 * complex.finite_cells().size() + 16; ++step) {
    const std::vector<Rational> beta = barycentric_coordinates(sites, cell, x);
    int leave = -1;
    for (int j = 0; j < cell.size(); ++j)
      if (sgn(beta[static_cast<std::size_t>(j)]) < 0) {
        leave = j;
        break;
      }
    if (leave < 0) {
      std::vector<SiteId> face;
      for (int j = 0; j < cell.size(); ++j)
        if (sgn(beta[static_cast<std::size_t>(j)]) > 0) face.push_back(cell[j]);
      return flow.find(Simplex(face));
    }
    std::vector<SiteId> facet;
    for (int j = 0; j < cell.size(); ++j)
      if (j != leave) facet.push_back(cell[j]);
    const std::optional<std::vector<SiteId>> opposite = complex.link(facet);
    std::optional<SiteId> other;
    if (opposite)
      for (SiteId s : *opposite)
        if (s != cell[leave]) other = s;
    if (!other) return std::nullopt;  // a hull facet separates x from P: x ∉ conv P
    facet.push_back(*other);
    cell = Simplex(facet);
  }
  throw std::logic_error("locate_in_delaunay: the visibility walk did not terminate");
}

FlowLine trace_wrap_flow(const Kernel& kernel, const DelaunayComplex& complex, const WrapFlow& flow, const ExactPoint& x0,
                         std::size_t max_pieces) {
  const PointSet& sites = kernel.sites();
  const std::optional<WrapSimplexId> start = locate_in_delaunay(kernel, complex, flow, x0);
  if (!start) throw std::invalid_argument("trace_wrap_flow: the point lies outside conv P (the flow of Q's point at infinity)");
  FlowLine line;
  WrapSimplexId current = *start;
  ExactPoint x = x0;
  CGAL::Interval_nt<true> total(0);
  while (true) {
    const Simplex& tau = flow.simplex(current);
    if (tau.size() == 1) {  // a site: a maximum of h_Q
      line.end = FlowEnd::CriticalPoint;
      line.critical = tau;
      break;
    }
    const WrapSimplexId driver_face = flow.driver_face(current);
    const Simplex& sigma = flow.simplex(driver_face);
    const ExactPoint d = flow.driver_point(current);  // z(τ*)
    if (x == d) {  // v_Q(x) = 0
      line.end = FlowEnd::CriticalPoint;
      line.critical = sigma;
      if (flow.type(driver_face) != WrapFlowType::Centred)
        line.degeneracies.push_back("the line stops at z" + simplex_text(sigma) + ", which is not a centred simplex");
      break;
    }
    if (line.pieces.size() >= max_pieces) {
      line.end = FlowEnd::PieceLimit;
      break;
    }
    const std::vector<Rational> bx = barycentric_coordinates(sites, sigma, x), bd = barycentric_coordinates(sites, sigma, d);
    // the ray d + s(x − d), s ≥ 1: its barycentric coordinates are bd + s(bx − bd)
    std::optional<Rational> exit;
    std::vector<SiteId> holder;
    for (int j = 0; j < sigma.size(); ++j) {
      const std::size_t i = static_cast<std::size_t>(j);
      const Rational delta = bx[i] - bd[i];
      if (sgn(bx[i]) == 0 && sgn(delta) < 0)
        throw std::logic_error("trace_wrap_flow: the flow from " + simplex_text(tau) + " does not enter its driver face " +
                               simplex_text(sigma));
      if (sgn(bx[i]) > 0 || sgn(delta) > 0) holder.push_back(sigma[j]);
      if (sgn(delta) < 0) {
        const Rational s = -bd[i] / delta;
        if (!exit || s < *exit) exit = s;
      }
    }
    if (!exit) throw std::logic_error("trace_wrap_flow: a ray that never leaves the bounded simplex " + simplex_text(sigma));
    if (!(Simplex(holder) == sigma))
      line.degeneracies.push_back("the flow of " + simplex_text(sigma) + " runs on its face " + simplex_text(Simplex(holder)) +
                                  " (a zero barycentric coordinate of its driver)");
    FlowPiece piece;
    piece.start = x;
    piece.driver = d;
    piece.driver_face = sigma;
    piece.voronoi_face = holder;
    piece.end = ExactPoint(x.size());
    for (std::size_t a = 0; a < x.size(); ++a) piece.end[a] = d[a] + *exit * (x[a] - d[a]);
    piece.ratio = *exit;
    half_log_enclosure(*exit, piece.time_lower, piece.time_upper);
    total += CGAL::Interval_nt<true>(piece.time_lower, piece.time_upper);
    const Rational r2 = kernel.circumcenter_power(sigma);
    auto h = [&](const ExactPoint& y) {
      Rational s = -r2;
      for (std::size_t a = 0; a < y.size(); ++a) s += (y[a] - d[a]) * (y[a] - d[a]);
      return s;
    };
    piece.h_start = h(piece.start);
    piece.h_end = h(piece.end);
    std::vector<SiteId> exit_face;
    int zeros = 0;
    for (int j = 0; j < sigma.size(); ++j) {
      const std::size_t i = static_cast<std::size_t>(j);
      const Rational coordinate = bd[i] + *exit * (bx[i] - bd[i]);
      if (sgn(coordinate) > 0) exit_face.push_back(sigma[j]);
      else if (sgn(bx[i]) > 0 || sgn(bx[i] - bd[i]) > 0) ++zeros;
    }
    if (zeros > 1)
      line.degeneracies.push_back("a breakpoint on the face " + simplex_text(Simplex(exit_face)) + " of " + simplex_text(sigma) +
                                  " of codimension " + std::to_string(zeros) + " (Assumption 2.17)");
    const std::optional<WrapSimplexId> next = flow.find(Simplex(exit_face));
    if (!next) throw std::logic_error("trace_wrap_flow: the exit face " + simplex_text(Simplex(exit_face)) + " is no simplex");
    x = piece.end;
    line.pieces.push_back(std::move(piece));
    current = *next;
  }
  line.total_time_lower = total.inf();
  line.total_time_upper = total.sup();
  return line;
}

}  // namespace flowcert
