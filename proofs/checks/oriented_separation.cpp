#include "flowcert/proofs/checks/oriented_separation.h"

#include <mpfi.h>

#include <cmath>
#include <queue>
#include <stdexcept>
#include <tuple>

namespace flowcert::checks {

namespace {

using Vec3 = std::array<double, 3>;

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 unit_approx(const std::vector<Ival>& v) {
  Vec3 a{mpfi_get_d(v[0].get()), mpfi_get_d(v[1].get()), mpfi_get_d(v[2].get())};
  const double n = std::sqrt(dot(a, a));
  return {a[0] / n, a[1] / n, a[2] / n};
}

/// |cos| of the angle between the segment pq and the line of `axis` (a unit vector).
double axial_cosine(const Vec3& p, const Vec3& q, const Vec3& axis) {
  const Vec3 d{q[0] - p[0], q[1] - p[1], q[2] - p[2]};
  return std::abs(dot(d, axis)) / std::sqrt(dot(d, d));
}

/// Nearly tangent at both ends: the edge makes at least 60° with both pole lines.
constexpr double kTangentCosine = 0.5;

}  // namespace

std::vector<bool> OrientedSeparation::inner() const {
  std::vector<bool> out;
  for (MedialSide s : side) out.push_back(s == MedialSide::Inner);
  return out;
}

OrientedNormals orient_pole_normals(SampleContext& sample) {
  const PointSet& points = sample.points();
  if (points.dimension() != 3 || points.weighted())
    throw std::invalid_argument("oriented pole normals: unweighted samples in R³");
  const std::size_t n = points.size();
  const DelaunayComplex& del = sample.complex();
  std::vector<Vec3> axis(n), position(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    axis[i] = unit_approx(sample.poles(SiteId(i)).positive);
    for (int a = 0; a < 3; ++a) position[i][a] = points.approx(SiteId(i), a);
  }
  OrientedNormals out;
  out.outward.resize(n);
  // (|cos| between the pole lines, from, to): the most nearly parallel edge first.
  std::priority_queue<std::tuple<double, std::uint32_t, std::uint32_t>> frontier;
  auto push_edges = [&](std::uint32_t p) {
    for (SiteId q : del.adjacent_sites(SiteId(p))) {
      if (out.outward[q.value()]) continue;
      if (axial_cosine(position[p], position[q.value()], axis[p]) > kTangentCosine ||
          axial_cosine(position[q.value()], position[p], axis[q.value()]) > kTangentCosine)
        continue;
      frontier.emplace(std::abs(dot(axis[p], axis[q.value()])), p, q.value());
    }
  };
  for (std::uint32_t i = 0; i < n; ++i)
    if (!sample.poles(SiteId(i)).bounded) {
      out.outward[i] = axis[i];  // ν⁺ of a hull point: the mean unbounded direction, outward
      ++out.hull_sites;
    }
  for (std::uint32_t i = 0; i < n; ++i)
    if (out.outward[i]) push_edges(i);
  while (!frontier.empty()) {
    const auto [cosine, p, q] = frontier.top();
    frontier.pop();
    if (out.outward[q]) continue;
    const Vec3& np = *out.outward[p];
    const double s = dot(np, axis[q]) >= 0 ? 1.0 : -1.0;
    out.outward[q] = Vec3{s * axis[q][0], s * axis[q][1], s * axis[q][2]};
    push_edges(q);
  }
  for (const auto& o : out.outward) out.unreached += !o;
  return out;
}

OrientedSeparation separate_by_oriented_poles(SampleContext& sample, const Separation& separation) {
  const FlowComplex& fc = separation.poset;
  OrientedSeparation out;
  out.normals = orient_pole_normals(sample);
  out.side.assign(fc.cells.size(), MedialSide::Surface);
  out.undecided.assign(fc.cells.size(), false);
  const PointSet& points = sample.points();
  for (std::size_t i = 0; i < fc.cells.size(); ++i) {
    const FlowCell& cell = fc.cells[i];
    if (cell.at_infinity) {
      out.side[i] = MedialSide::Outer;
      continue;
    }
    if (separation.side[i] == MedialSide::Surface) continue;
    const SiteId p = *cell.simplex.begin();
    const auto& normal = out.normals.outward[p.value()];
    CGAL::Sign sign = CGAL::ZERO;
    if (normal) {  // exact sign of ⟨c − p, n_p⟩ for the double normal n_p
      const ExactPoint pe = points.exact_point(p);
      Rational s = 0;
      for (int a = 0; a < 3; ++a) s += (cell.location[a] - pe[a]) * Rational((*normal)[a]);
      sign = s > 0 ? CGAL::POSITIVE : s < 0 ? CGAL::NEGATIVE : CGAL::ZERO;
    }
    if (sign == CGAL::ZERO) {
      out.undecided[i] = true;
      ++out.undecided_count;
      out.side[i] = separation.side[i];  // keep the poset rule's label
      continue;
    }
    out.side[i] = sign == CGAL::POSITIVE ? MedialSide::Outer : MedialSide::Inner;
  }
  for (const Incidence& inc : fc.incidences) {
    const std::size_t a = inc.face.value(), b = inc.coface.value();
    if (out.side[a] == MedialSide::Surface || out.side[b] == MedialSide::Surface) continue;
    if (out.undecided[a] || out.undecided[b]) continue;
    if (out.side[a] != out.side[b]) out.joins.push_back({a, b});
  }
  return out;
}

}  // namespace flowcert::checks
