#include "flowcert/algorithms/flow/flow.h"
#include "flowcert/algorithms/flow/flow_end_cache.h"
#include "flowcert/algorithms/flow/flow_from_site.h"
#include "flowcert/kernel/certified/certified_log.h"

#include <CGAL/Interval_nt.h>
#include <CGAL/mpq_class.h>

#include <algorithm>
#include <array>
#include <functional>
#include <limits>
#include <stdexcept>
#include <type_traits>

namespace flowcert {

static_assert(std::is_nothrow_move_constructible_v<FlowPiece>, "a growing vector of pieces must move them");

namespace {

Interval interval_of(const Rational& value) {
  const std::pair<double, double> range = CGAL::to_interval(value);
  return Interval(range.first, range.second);
}

/// An enclosure of π_p(x) from an enclosure of x (rounding set by the caller).
Interval interval_power(const PointSet& sites, SiteId p, const std::array<Interval, kMaxDimension>& x) {
  Interval value = -sites.interval_weight(p);
  for (int a = 0; a < sites.dimension(); ++a) {
    const Interval d = x[a] - sites.interval(p, a);
    value += d * d;
  }
  return value;
}

Rational dot(const ExactPoint& a, const ExactPoint& b) {
  Rational sum(0);
  for (std::size_t i = 0; i < a.size(); ++i) sum += a[i] * b[i];
  return sum;
}

ExactPoint minus(const ExactPoint& a, const ExactPoint& b) {
  ExactPoint r(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) r[i] = a[i] - b[i];
  return r;
}

// Completes `closest`, a subset of A_Q(x) holding a non-hidden site, to all of A_Q(x); `h` is
// h_Q(x). The non-hidden sites of A_Q(x) are the vertices of a face of the Delaunay (regular)
// subdivision; the triangulation refines the subdivision, so it triangulates that face and its
// 1-skeleton there is connected: every missing non-hidden site is reached from `closest` through
// triangulation edges between sites of A_Q(x). Hidden sites are no vertices and are tested one by
// one. This is what makes the tracer exact on degenerate input (cocircular, cospherical or
// coplanar-hull sites): a tie that the local update "staying ∪ entering" misses because the
// triangulation of a non-simplicial cell is arbitrary (fuzz/regressions/flow). In general
// position nothing is added. Cost: the 1-rings of A_Q(x), filtered by intervals.
// `mark` (one entry per site, persistent across calls) remembers the sites already tested at
// this point: mark[p] == stamp. Returns whether sites were added.
bool complete_closest_sites(const Kernel& kernel, const DelaunayComplex& complex, const ExactPoint& x,
                            const Rational& h, std::vector<SiteId>& closest,
                            std::vector<std::uint32_t>& mark, std::uint32_t stamp) {
  const PointSet& sites = kernel.sites();
  const int n = sites.dimension();
  const bool filtered = kernel.evaluation() == Evaluation::Filtered;
  RoundingGuard rounding;
  std::array<Interval, kMaxDimension> x_interval;
  for (int a = 0; a < n; ++a) x_interval[a] = interval_of(x[a]);
  const Interval h_interval = interval_of(h);
  // π_p(x) = h exactly? Intervals first; exact only when they cannot separate.
  const auto ties = [&](SiteId p) {
    if (!filtered) return kernel.power(p, x) == h;
    const Interval value = interval_power(sites, p, x_interval);
    if (value.inf() > h_interval.sup() || value.sup() < h_interval.inf()) return false;
    return kernel.power(p, x) == h;
  };
  const std::size_t given = closest.size();
  const int arity = n + 1;
  for (SiteId v : closest) mark[v.value()] = stamp;
  std::vector<SiteId> frontier = closest;
  while (!frontier.empty()) {
    const SiteId v = frontier.back();
    frontier.pop_back();
    for (std::uint32_t cell : complex.star(v)) {  // the 1-ring of v
      for (int i = 0; i < arity; ++i) {
        const SiteId p(complex.finite_cells()[cell][i]);
        if (mark[p.value()] == stamp) continue;
        mark[p.value()] = stamp;
        if (!ties(p)) continue;
        closest.push_back(p);
        frontier.push_back(p);
      }
    }
  }
  for (SiteId p : complex.hidden_sites())
    if (mark[p.value()] != stamp && ties(p)) closest.push_back(p);
  std::sort(closest.begin(), closest.end());
  return closest.size() > given;
}

// argmin over A_Q(x) of ⟨x − q̃, u⟩ in exact rationals (the eager reference), sorted.
std::vector<SiteId> exact_staying_sites(const PointSet& sites, const std::vector<SiteId>& closest, const ExactPoint& x,
                                        const ExactPoint& u) {
  std::vector<SiteId> staying;
  Rational best;
  for (SiteId q : closest) {
    const Rational rate = dot(minus(x, sites.exact_point(q)), u);
    if (staying.empty() || rate < best) {
      staying.assign(1, q);
      best = rate;
    } else if (rate == best) {
      staying.push_back(q);
    }
  }
  std::sort(staying.begin(), staying.end());
  return staying;
}

// Removes from `candidates` the sites that certainly cannot end the piece first: with x(s) =
// d + s·u and q a staying site, p ends it at s_p = 1 − (π_p(x) − π_q(x)) / 2⟨u, q̃ − p̃⟩ when the
// slope is negative. Intervals: a p whose slope is certainly ≥ 0 never exits; a p whose s_p is
// certainly above the smallest certain upper bound exits later than another. What is left holds
// every exact minimiser (ties overlap), so the exact pass over it gives the eager result.
// Returns whether one site is left and its slope is certainly negative: it alone ends the piece.
bool keep_possible_exits(const PointSet& sites, SiteId q, const ExactPoint& x, const ExactPoint& u,
                         const std::vector<SiteId>& staying, std::vector<SiteId>& candidates) {
  const int n = sites.dimension();
  RoundingGuard rounding;
  std::array<Interval, kMaxDimension> x_interval, u_interval;
  for (int a = 0; a < n; ++a) {
    x_interval[a] = interval_of(x[a]);
    u_interval[a] = interval_of(u[a]);
  }
  const auto power = [&](SiteId p) { return interval_power(sites, p, x_interval); };
  const Interval power_q = power(q);
  struct Exit {
    SiteId site;
    Interval ratio;
    bool certain;  ///< the slope is certainly negative
  };
  std::vector<Exit> exits;
  double smallest_upper = std::numeric_limits<double>::infinity();
  for (SiteId p : candidates) {
    if (std::find(staying.begin(), staying.end(), p) != staying.end()) continue;
    Interval slope(0);
    for (int a = 0; a < n; ++a) slope += u_interval[a] * (sites.interval(q, a) - sites.interval(p, a));
    slope *= 2;
    if (slope.inf() >= 0) continue;  // certainly ≥ 0: p never becomes closer
    if (slope.sup() >= 0) {          // undecided: the exact pass decides
      exits.push_back({p, Interval::largest(), false});
      continue;
    }
    const Interval ratio = 1 - (power(p) - power_q) / slope;
    exits.push_back({p, ratio, true});
    smallest_upper = std::min(smallest_upper, ratio.sup());
  }
  candidates.clear();
  bool all_certain = true;
  for (const Exit& e : exits)
    if (!e.certain || !(e.ratio.inf() > smallest_upper)) {
      candidates.push_back(e.site);
      all_certain = all_certain && e.certain;
    }
  return candidates.size() == 1 && all_certain;
}

}  // namespace

namespace {
/// `stop_at` (optional): called at every breakpoint with A_Q there; true ends the trace (the
/// line then ends with FlowEnd::PieceLimit and its last piece ends at that breakpoint).
using StopAt = std::function<bool(const std::vector<SiteId>& closest)>;
FlowLine trace_flow_body(const Kernel& kernel, const DelaunayComplex& complex, const ExactPoint& x0,
                         std::vector<SiteId> closest, Driver driver, std::vector<std::uint32_t> mark,
                         std::size_t max_pieces, const StopAt& stop_at = {});
}  // namespace

FlowLine trace_flow(const Kernel& kernel, const DelaunayComplex& complex, const ExactPoint& x0,
                    std::size_t max_pieces) {
  const PointSet& sites = kernel.sites();
  if (static_cast<int>(x0.size()) != sites.dimension())
    throw std::invalid_argument("trace_flow: the start point has the wrong dimension");
  // A_Q(x) and the driver at the start, by comparing all sites (filtered, exact on ties).
  const GeneralizedGradient g = kernel.generalized_gradient(x0);
  return trace_flow_body(kernel, complex, x0, g.closest_sites, Driver{g.driver_face, g.driver},
                         std::vector<std::uint32_t>(sites.size(), 0), max_pieces);
}

FlowLine trace_flow_from_site(const Kernel& kernel, const DelaunayComplex& complex, const ExactPoint& x0,
                              SiteId closest_site, std::size_t max_pieces) {
  const PointSet& sites = kernel.sites();
  if (static_cast<int>(x0.size()) != sites.dimension())
    throw std::invalid_argument("trace_flow_from_site: the start point has the wrong dimension");
  if (complex.star(closest_site).begin() == complex.star(closest_site).end())
    return trace_flow(kernel, complex, x0, max_pieces);  // a hidden site: no 1-ring to walk
  // A_Q(x) completed from one of its sites through the 1-rings (as at every breakpoint).
  std::vector<SiteId> closest{closest_site};
  std::vector<std::uint32_t> mark(sites.size(), 0);
  complete_closest_sites(kernel, complex, x0, kernel.power(closest_site, x0), closest, mark,
                         std::numeric_limits<std::uint32_t>::max());
  const Driver driver = kernel.driver_given_closest_sites(closest, x0);
  return trace_flow_body(kernel, complex, x0, closest, driver, std::move(mark), max_pieces);
}

namespace {
FlowLine trace_flow_body(const Kernel& kernel, const DelaunayComplex& complex, const ExactPoint& x0,
                         std::vector<SiteId> closest, Driver driver, std::vector<std::uint32_t> mark,
                         std::size_t max_pieces, const StopAt& stop_at) {
  const PointSet& sites = kernel.sites();
  // Evaluation::ExactOnly keeps the eager-exact reference: every rate and ratio in rationals.
  const bool filtered = kernel.evaluation() == Evaluation::Filtered;
  FlowLine line;
  CGAL::Interval_nt<true> total(0);
  ExactPoint x = x0;

  while (line.pieces.size() < max_pieces) {
    const ExactPoint u = minus(x, driver.point);  // v_Q(x) / 2
    if (std::all_of(u.begin(), u.end(), [](const Rational& c) { return c == 0; })) {
      line.end = FlowEnd::CriticalPoint;
      line.critical = driver.face;
      break;
    }
    // The sites that stay closest just after x: argmin over A_Q(x) of ⟨x − q̃, u⟩ — filtered, the
    // driver face and the sites on its orthogonal sphere (Kernel::sites_staying_on_flow).
    const std::vector<SiteId> staying =
        filtered ? kernel.sites_staying_on_flow(driver.face, closest) : exact_staying_sites(sites, closest, x, u);
    FlowPiece piece;
    piece.start = x;
    piece.driver = driver.point;
    piece.driver_face = driver.face;
    piece.voronoi_face = staying;
    const SiteId q = staying.front();
    // h at a breakpoint is the previous piece's h_end (q ∈ A_Q(x)); the eager path recomputes it
    piece.h_start = filtered && !line.pieces.empty() ? line.pieces.back().h_end : kernel.power(q, x);

    // Candidates that can end the piece: the link of the face (all sites if it is not a
    // simplex of the triangulation — a degenerate configuration).
    std::optional<std::vector<SiteId>> link = complex.link(staying);
    std::vector<SiteId> candidates;
    if (link) {
      candidates = *link;
    } else {
      line.degeneracies.push_back("the sites {" + [&] {
        std::string s;
        for (SiteId v : staying) s += (s.empty() ? "" : ",") + std::to_string(v.value());
        return s;
      }() + "} equidistant on a piece form no simplex of the triangulation; all sites were tested");
      for (std::uint32_t i = 0; i < sites.size(); ++i) candidates.emplace_back(i);
    }
    // Along x(s) = d + s·u: π_p − π_q = value(1) + slope·(s − 1) with slope = 2⟨u, q̃ − p̃⟩.
    // Filtered: intervals discard the candidates whose s is certainly above another's; the
    // rest (one, in general position) are decided exactly.
    const bool sole_exit = filtered && keep_possible_exits(sites, q, x, u, staying, candidates);
    const ExactPoint q_point = sites.exact_point(q);
    std::optional<Rational> exit_ratio;
    std::vector<SiteId> entering;
    if (sole_exit) {
      // The piece ends where candidates[0] becomes equidistant. With the staying sites that makes
      // n + 1 sites of equal power; affinely independent, their one such point is the Voronoi
      // vertex z(τ) — built from the sites (small rationals) instead of from x — and
      // s* = (z − d)_a / u_a on an axis where u_a ≠ 0.
      std::vector<SiteId> vertex = staying;
      vertex.push_back(candidates[0]);
      if (static_cast<int>(vertex.size()) == sites.dimension() + 1 && !kernel.is_flat(Simplex(vertex))) {
        piece.end = kernel.weighted_circumcenter(Simplex(vertex));
        const std::size_t axis = static_cast<std::size_t>(
            std::find_if(u.begin(), u.end(), [](const Rational& c) { return c != 0; }) - u.begin());
        exit_ratio = (piece.end[axis] - driver.point[axis]) / u[axis];
        entering.assign(1, candidates[0]);
        candidates.clear();  // decided
      }
    }
    for (SiteId p : candidates) {
      if (std::find(staying.begin(), staying.end(), p) != staying.end()) continue;
      const Rational slope = 2 * dot(u, minus(q_point, sites.exact_point(p)));
      if (slope >= 0) continue;
      const Rational value = kernel.power(p, x) - piece.h_start;
      const Rational s = 1 - value / slope;
      if (!exit_ratio || s < *exit_ratio) {
        exit_ratio = s;
        entering.assign(1, p);
      } else if (s == *exit_ratio) {
        entering.push_back(p);
      }
    }
    if (!exit_ratio) {
      line.pieces.push_back(std::move(piece));
      line.end = FlowEnd::Infinity;
      break;
    }
    // A_Q(x) is exact at every breakpoint (complete_closest_sites), so a site of the link cannot
    // tie with the face at x already.
    if (*exit_ratio <= 1)
      throw std::logic_error("trace_flow: a site ties with the current Voronoi face at its start (s* <= 1)");
    piece.ratio = *exit_ratio;
    if (piece.end.empty()) {  // not a Voronoi vertex built above: d + s*·u
      piece.end.resize(x.size());
      for (std::size_t i = 0; i < x.size(); ++i) piece.end[i] = driver.point[i] + *exit_ratio * u[i];
    }
    piece.h_end = kernel.power(q, piece.end);
    half_log_enclosure(*exit_ratio, piece.time_lower, piece.time_upper);
    total += CGAL::Interval_nt<true>(piece.time_lower, piece.time_upper);
    if (entering.size() > 1)
      line.degeneracies.push_back("piece " + std::to_string(line.pieces.size()) + " ends where " +
                                  std::to_string(entering.size()) +
                                  " sites become equidistant at once (a lower-dimensional Voronoi face)");
    x = piece.end;
    line.pieces.push_back(std::move(piece));
    closest = staying;
    closest.insert(closest.end(), entering.begin(), entering.end());
    if (complete_closest_sites(kernel, complex, x, line.pieces.back().h_end, closest, mark,
                               static_cast<std::uint32_t>(line.pieces.size())))
      line.degeneracies.push_back("piece " + std::to_string(line.pieces.size() - 1) + " ends where " +
                                  std::to_string(closest.size()) +
                                  " sites are equidistant, more than the triangulation shows (a non-simplicial "
                                  "Delaunay cell, Assumption 1.3)");
    if (stop_at && stop_at(closest)) break;
    driver = kernel.driver_given_closest_sites(closest, x);
  }
  line.total_time_lower = total.inf();
  line.total_time_upper = total.sup();
  return line;
}

}  // namespace

FlowEndCache::FlowEndCache(const Kernel& kernel, const DelaunayComplex& complex, std::size_t max_pieces)
    : kernel_(kernel), complex_(complex), max_pieces_(max_pieces) {}

FlowLineEnd FlowEndCache::end_of(const ExactPoint& x0) {
  const PointSet& sites = kernel_.sites();
  if (static_cast<int>(x0.size()) != sites.dimension()) throw std::invalid_argument("FlowEndCache: the point has the wrong dimension");
  const std::size_t vertex_size = static_cast<std::size_t>(sites.dimension()) + 1;
  // the Voronoi vertices this trace passes, and whether it stopped at a remembered one
  std::vector<std::vector<SiteId>> passed;
  const FlowLineEnd* known = nullptr;
  const StopAt stop_at = [&](const std::vector<SiteId>& closest) {
    if (closest.size() < vertex_size) return false;
    std::vector<SiteId> key = closest;
    std::sort(key.begin(), key.end());
    const auto it = at_vertex_.find(key);
    if (it != at_vertex_.end()) {
      known = &it->second;
      return true;
    }
    passed.push_back(std::move(key));
    return false;
  };
  const GeneralizedGradient g = kernel_.generalized_gradient(x0);
  std::vector<SiteId> start = g.closest_sites;
  std::sort(start.begin(), start.end());
  if (start.size() >= vertex_size) {
    const auto it = at_vertex_.find(start);
    if (it != at_vertex_.end()) return it->second;
    passed.push_back(start);
  }
  const FlowLine line = trace_flow_body(kernel_, complex_, x0, g.closest_sites, Driver{g.driver_face, g.driver},
                                        std::vector<std::uint32_t>(sites.size(), 0), max_pieces_, stop_at);
  pieces_traced_ += line.pieces.size();
  FlowLineEnd result;
  if (known) {
    result = *known;
  } else {
    result.end = line.end;
    result.critical = line.critical;
  }
  result.degeneracies.insert(result.degeneracies.end(), line.degeneracies.begin(), line.degeneracies.end());
  // a piece limit is a property of this trace's length, not of the vertices: remember only ends
  if (result.end != FlowEnd::PieceLimit)
    for (std::vector<SiteId>& key : passed) at_vertex_.emplace(std::move(key), result);
  return result;
}

}  // namespace flowcert
