#include "flowcert/algorithms/wrap/wrap.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flowcert {

std::vector<bool> reachable(const WrapFlow& flow, const std::vector<WrapSimplexId>& sources, bool from_omega,
                            bool edelsbrunner, WrapClosure closure) {
  std::vector<bool> seen(flow.size(), false);
  std::vector<std::uint32_t> stack;
  // Intervals: the simplices sharing each driver face (CSR by driver face).
  std::vector<std::size_t> interval_begin;
  std::vector<std::uint32_t> interval;
  if (closure == WrapClosure::Intervals) {
    interval_begin.assign(flow.size() + 1, 0);
    for (std::uint32_t i = 0; i < flow.size(); ++i) ++interval_begin[flow.driver_face(WrapSimplexId(i)).value() + 1];
    for (std::size_t i = 0; i < flow.size(); ++i) interval_begin[i + 1] += interval_begin[i];
    interval.resize(flow.size());
    std::vector<std::size_t> fill(interval_begin.begin(), interval_begin.end() - 1);
    for (std::uint32_t i = 0; i < flow.size(); ++i) interval[fill[flow.driver_face(WrapSimplexId(i)).value()]++] = i;
  }
  for (WrapSimplexId s : sources)
    if (!seen[s.value()]) {
      seen[s.value()] = true;
      stack.push_back(s.value());
    }
  if (from_omega)
    for (std::uint32_t i = 0; i < flow.size(); ++i)
      if (flow.on_hull(WrapSimplexId(i)) && !seen[i]) {  // ω ≺ τ and ω ◁ τ for every hull τ
        seen[i] = true;
        stack.push_back(i);
      }
  while (!stack.empty()) {
    const WrapSimplexId tau(stack.back());
    stack.pop_back();
    if (closure == WrapClosure::Intervals) {
      const std::uint32_t u = flow.driver_face(tau).value();
      for (std::size_t k = interval_begin[u]; k < interval_begin[u + 1]; ++k)
        if (!seen[interval[k]]) {
          seen[interval[k]] = true;
          stack.push_back(interval[k]);
        }
    }
    const bool tau_tangential = flow.tangential(tau);
    for (std::uint32_t next : flow.successors(tau)) {
      if (seen[next]) continue;
      if (edelsbrunner && tau_tangential && flow.tangential(WrapSimplexId(next))) continue;
      seen[next] = true;
      stack.push_back(next);
    }
  }
  return seen;
}

namespace {

void finish(const WrapFlow& flow, WrapResult& r) {
  const std::size_t n = static_cast<std::size_t>(flow.dimension());
  r.kept_per_dimension.assign(n + 1, 0);
  r.removed_per_dimension.assign(n + 1, 0);
  for (std::uint32_t i = 0; i < flow.size(); ++i) {
    const std::size_t d = static_cast<std::size_t>(flow.simplex(WrapSimplexId(i)).dimension());
    (r.removed[i] ? r.removed_per_dimension : r.kept_per_dimension)[d] += 1;
  }
  // I is a subcomplex iff no kept simplex has a removed face (facets suffice, by induction).
  for (std::uint32_t i = 0; i < flow.size(); ++i) {
    if (r.removed[i]) continue;
    const Simplex& s = flow.simplex(WrapSimplexId(i));
    if (s.dimension() == 0) continue;
    for (int k = 0; k < s.size(); ++k) {
      std::vector<SiteId> v;
      for (int j = 0; j < s.size(); ++j)
        if (j != k) v.push_back(s[j]);
      if (r.removed[flow.find(Simplex(v))->value()]) {
        r.closed = false;
        if (r.open_witnesses.size() < 20) r.open_witnesses.emplace_back(i);
        break;
      }
    }
  }
}

}  // namespace

WrapResult wrap_original(const WrapFlow& flow, WrapClosure closure) {
  WrapResult r;
  r.variant = WrapVariant::Original;
  const std::vector<bool> from_omega = reachable(flow, {}, true, true, closure);
  const std::vector<bool> from_critical = reachable(flow, flow.centred(), false, true, closure);
  r.removed.assign(flow.size(), false);
  for (std::size_t i = 0; i < flow.size(); ++i) r.removed[i] = from_omega[i] && !from_critical[i];
  finish(flow, r);
  return r;
}

WrapResult wrap_modified(const WrapFlow& flow, const std::vector<WrapSimplexId>& outer, WrapClosure closure) {
  WrapResult r;
  r.variant = WrapVariant::Modified;
  std::vector<bool> is_outer(flow.size(), false);
  for (WrapSimplexId s : outer) {
    if (s.value() >= flow.size() || flow.type(s) != WrapFlowType::Centred)
      throw std::invalid_argument("wrap_modified: an outer simplex is not a critical (centred) simplex");
    is_outer[s.value()] = true;
  }
  r.sources = outer;
  std::vector<WrapSimplexId> others;
  for (WrapSimplexId s : flow.centred())
    if (!is_outer[s.value()]) others.push_back(s);
  const std::vector<bool> from_outer = reachable(flow, outer, true, false, closure);
  const std::vector<bool> from_others = reachable(flow, others, false, false, closure);
  r.removed.assign(flow.size(), false);
  for (std::size_t i = 0; i < flow.size(); ++i) r.removed[i] = from_outer[i] && !from_others[i];
  finish(flow, r);
  return r;
}

topology::SimplicialComplex kept_complex(const WrapFlow& flow, const WrapResult& result, std::size_t site_count,
                                         const std::function<bool(SiteId)>& keep) {
  std::vector<std::vector<topology::VertexId>> facets;
  for (std::uint32_t i = 0; i < flow.size(); ++i) {
    if (result.removed[i]) continue;
    const Simplex& s = flow.simplex(WrapSimplexId(i));
    bool ok = true;
    if (keep)
      for (SiteId v : s) ok = ok && keep(v);
    if (!ok) continue;
    std::vector<topology::VertexId> f;
    for (SiteId v : s) f.emplace_back(v.value());
    facets.push_back(std::move(f));
  }
  return topology::SimplicialComplex::from_facets(site_count, facets);
}

std::vector<Simplex> kept_boundary(const WrapFlow& flow, const WrapResult& result) {
  const int n = flow.dimension();
  std::vector<int> kept_cofacets(flow.size(), 0);
  for (std::uint32_t i = flow.first(n); i < flow.first(n + 1); ++i) {
    if (result.removed[i]) continue;
    const Simplex& s = flow.simplex(WrapSimplexId(i));
    for (int k = 0; k < s.size(); ++k) {
      std::vector<SiteId> v;
      for (int j = 0; j < s.size(); ++j)
        if (j != k) v.push_back(s[j]);
      ++kept_cofacets[flow.find(Simplex(v))->value()];
    }
  }
  std::vector<Simplex> out;
  const int face_dim = 2;  // 3D: the boundary (and dangling) triangles; 2D: the kept triangles
  for (std::uint32_t i = flow.first(face_dim); i < flow.first(face_dim + 1); ++i) {
    if (result.removed[i]) continue;
    if (n == 3 && kept_cofacets[i] == 2) continue;
    out.push_back(flow.simplex(WrapSimplexId(i)));
  }
  return out;
}

InfinitySimulation simulate_infinity(const PointSet& sites, const DelaunayComplex& complex, std::size_t count,
                                     double feature_bound) {
  const int n = sites.dimension();
  if (count < static_cast<std::size_t>(n + 1)) throw std::invalid_argument("simulate_infinity: too few sphere points");
  std::vector<double> low(static_cast<std::size_t>(n), INFINITY), high(static_cast<std::size_t>(n), -INFINITY);
  for (std::uint32_t i = 0; i < sites.size(); ++i)
    for (int a = 0; a < n; ++a) {
      low[a] = std::min(low[a], sites.approx(SiteId(i), a));
      high[a] = std::max(high[a], sites.approx(SiteId(i), a));
    }
  std::vector<double> centre(static_cast<std::size_t>(n));
  for (int a = 0; a < n; ++a) centre[a] = 0.5 * (low[a] + high[a]);
  double R = 0;
  for (std::uint32_t i = 0; i < sites.size(); ++i) {
    double s = 0;
    for (int a = 0; a < n; ++a) s += (sites.approx(SiteId(i), a) - centre[a]) * (sites.approx(SiteId(i), a) - centre[a]);
    R = std::max(R, std::sqrt(s));
  }
  const Kernel kernel(sites);
  double RD = 0;
  for (const DelaunayComplex::Cell& c : complex.finite_cells()) {
    std::vector<SiteId> v;
    for (int k = 0; k <= n; ++k) v.emplace_back(c[static_cast<std::size_t>(k)]);
    RD = std::max(RD, std::sqrt(nearest_double(kernel.circumcenter_power(Simplex(v)))));
  }
  // Margins: the doubles above are not decisions, only a radius chosen generously.
  R *= 1.0 + 1e-6;
  RD *= 1.0 + 1e-6;
  const double F = feature_bound > 0 ? feature_bound : 2 * R;
  const double R0 = std::ceil(2 * R + 2 * std::max(RD, F));
  // Sites near the double range (fuzz_wrap: coordinates of 1e300) put the sphere beyond it; its
  // points would be infinite (and GMP cannot read an infinite coordinate).
  bool finite = std::isfinite(R0);
  for (int a = 0; a < n; ++a) finite = finite && std::isfinite(std::fabs(centre[a]) + R0);
  if (!finite)
    throw std::overflow_error("the enclosing sphere of the simulated minimum at infinity (radius 2R + 2max(R_D, F)) "
                              "is beyond the range of doubles: the points are too large to simulate infinity");

  InfinitySimulation out{PointSet(n, false, sites.mode()), sites.size(), R0, RD};
  auto add = [&](const std::vector<double>& x) {
    if (sites.mode() == ArithmeticMode::ExactRational) {
      std::vector<Rational> q;
      for (double c : x) q.emplace_back(c);
      out.points.add_exact(q, Rational(0));
    } else {
      out.points.add_double(x, 0.0);
    }
  };
  for (std::uint32_t i = 0; i < sites.size(); ++i) {
    if (sites.mode() == ArithmeticMode::ExactRational)
      out.points.add_exact(sites.exact_point(SiteId(i)), Rational(0));
    else {
      std::vector<double> x;
      for (int a = 0; a < n; ++a) x.push_back(sites.approx(SiteId(i), a));
      out.points.add_double(x, 0.0);
    }
  }
  const double golden = M_PI * (3.0 - std::sqrt(5.0));
  for (std::size_t i = 0; i < count; ++i) {
    std::vector<double> x(static_cast<std::size_t>(n));
    if (n == 2) {
      const double t = 2 * M_PI * (static_cast<double>(i) + 0.25) / static_cast<double>(count);
      x[0] = centre[0] + R0 * std::cos(t);
      x[1] = centre[1] + R0 * std::sin(t);
    } else {
      const double z = 1 - 2 * (static_cast<double>(i) + 0.5) / static_cast<double>(count);
      const double r = std::sqrt(std::max(0.0, 1 - z * z));
      const double phi = golden * static_cast<double>(i);
      x[0] = centre[0] + R0 * r * std::cos(phi);
      x[1] = centre[1] + R0 * r * std::sin(phi);
      x[2] = centre[2] + R0 * z;
    }
    add(x);
  }
  return out;
}

bool delaunay_is_subcomplex(const DelaunayComplex& inner, const WrapFlow& outer) {
  const int n = inner.dimension();
  for (const DelaunayComplex::Cell& c : inner.finite_cells()) {
    std::vector<SiteId> v;
    for (int k = 0; k <= n; ++k) v.emplace_back(c[static_cast<std::size_t>(k)]);
    if (!outer.find(Simplex(v))) return false;
  }
  return true;
}

}  // namespace flowcert
