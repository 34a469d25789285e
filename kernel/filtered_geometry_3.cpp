#include "flowcert/kernel/filtered_geometry_3.h"

#include <cfloat>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace flowcert {

namespace {

/// The sign an enclosure certifies ([0, 0] encloses only zero), or nullopt.
std::optional<CGAL::Sign> certified(const Interval& value) {
  if (value.inf() > 0) return CGAL::POSITIVE;
  if (value.sup() < 0) return CGAL::NEGATIVE;
  if (value.inf() == 0 && value.sup() == 0) return CGAL::ZERO;
  return std::nullopt;
}

/// An exact stage that returns the sign itself (the integer determinants below).
CGAL::Sign exact_stage_sign(CGAL::Sign s) { return s; }
CGAL::Sign exact_stage_sign(const Rational& value) { return sign_of(value); }

/// Decides a sign: `approximate` on the intervals (under upward rounding), `exact` on failure
/// (a Rational, or the sign itself).
template <class Approximate, class Exact>
CGAL::Sign filtered_sign(Approximate&& approximate, Exact&& exact) {
  FilterStats& stats = geometry_3_filter_stats();
  ++stats.evaluations;
  ++stats.semi_static_misses;  // no error-bounded-double stage here: intervals first
  {
    RoundingGuard rounding;
    if (const std::optional<CGAL::Sign> s = certified(approximate())) return *s;
  }
  ++stats.failures;
  return exact_stage_sign(exact());
}

Interval ival_cross_component(const FilteredPoint3& a, const FilteredPoint3& b, const FilteredPoint3& c, int axis) {
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  return (b.box[i] - a.box[i]) * (c.box[j] - a.box[j]) - (b.box[j] - a.box[j]) * (c.box[i] - a.box[i]);
}
Rational exact_cross_component(const FilteredPoint3& a, const FilteredPoint3& b, const FilteredPoint3& c, int axis) {
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;
  return (b[i] - a[i]) * (c[j] - a[j]) - (b[j] - a[j]) * (c[i] - a[i]);
}

/// An exact point as integers (X, Y, Z, W), W > 0 the lcm of its coordinates' denominators:
/// the point is (X, Y, Z) / W. The exact stages below work on these, so GMP multiplies integers
/// and never normalises a fraction (mpq arithmetic spends most of its time in gcds).
struct Homogeneous {
  std::array<mpz_class, 3> x;
  mpz_class w;
  explicit Homogeneous(const ExactPoint& p) : w(1) {
    if (p[0].get_den() == p[1].get_den() && p[0].get_den() == p[2].get_den()) {  // common: no lcm to form
      w = p[0].get_den();
      for (std::size_t axis = 0; axis < 3; ++axis) x[axis] = p[axis].get_num();
      return;
    }
    for (std::size_t axis = 0; axis < 3; ++axis) mpz_lcm(w.get_mpz_t(), w.get_mpz_t(), p[axis].get_den_mpz_t());
    for (std::size_t axis = 0; axis < 3; ++axis) {
      mpz_divexact(x[axis].get_mpz_t(), w.get_mpz_t(), p[axis].get_den_mpz_t());
      x[axis] *= p[axis].get_num();
    }
  }
};

/// (q − p) scaled by W_p W_q > 0, as integers.
std::array<mpz_class, 3> scaled_difference(const Homogeneous& p, const Homogeneous& q) {
  std::array<mpz_class, 3> d;
  for (std::size_t axis = 0; axis < 3; ++axis) d[axis] = q.x[axis] * p.w - p.x[axis] * q.w;
  return d;
}

std::array<mpz_class, 3> cross(const std::array<mpz_class, 3>& u, const std::array<mpz_class, 3>& v) {
  return {mpz_class(u[1] * v[2] - u[2] * v[1]), mpz_class(u[2] * v[0] - u[0] * v[2]), mpz_class(u[0] * v[1] - u[1] * v[0])};
}

CGAL::Sign sign_of_determinant(const std::array<mpz_class, 3>& u, const std::array<mpz_class, 3>& v,
                               const std::array<mpz_class, 3>& w) {
  const std::array<mpz_class, 3> n = cross(u, v);
  const mpz_class d = n[0] * w[0] + n[1] * w[1] + n[2] * w[2];
  return CGAL::Sign(sgn(d));
}

/// sign det(b − a, c − a, d − a), exactly: the differences scaled by positive integers (W_a W_b,
/// W_a W_c, W_a W_d) keep the sign.
CGAL::Sign exact_orientation(const ExactPoint& a, const ExactPoint& b, const ExactPoint& c, const ExactPoint& d) {
  const Homogeneous ha(a), hb(b), hc(c), hd(d);
  return sign_of_determinant(scaled_difference(ha, hb), scaled_difference(ha, hc), scaled_difference(ha, hd));
}

}  // namespace

FilterStats& geometry_3_filter_stats() {
  thread_local FilterStats stats;
  return stats;
}

Interval enclose_rational(const Rational& value) {
  const double d = value.get_d();  // truncated towards zero: |value − d| < ulp(d)
  if (std::isinf(d)) return d > 0 ? Interval(DBL_MAX, HUGE_VAL) : Interval(-HUGE_VAL, -DBL_MAX);
  if (sgn(value) == 0) return Interval(0);
  if (std::fabs(d) < DBL_MIN) return Interval(d - DBL_MIN, d + DBL_MIN);
  return Interval(std::nextafter(d, -HUGE_VAL), std::nextafter(d, HUGE_VAL));
}

FilteredPoint3::FilteredPoint3(ExactPoint point) : exact(std::move(point)) {
  if (exact.size() != 3) throw std::invalid_argument("FilteredPoint3: a point of R³ needs 3 coordinates");
  for (int a = 0; a < 3; ++a) box[static_cast<std::size_t>(a)] = enclose_rational(exact[static_cast<std::size_t>(a)]);
}

bool same_point(const FilteredPoint3& a, const FilteredPoint3& b) {
  for (int i = 0; i < 3; ++i)
    if (a.box[i].sup() < b.box[i].inf() || b.box[i].sup() < a.box[i].inf()) return false;
  return a.exact == b.exact;
}

bool lexicographically_less(const FilteredPoint3& a, const FilteredPoint3& b, int first_axis, int second_axis) {
  for (int axis : {first_axis, second_axis}) {
    if (a.box[axis].sup() < b.box[axis].inf()) return true;
    if (b.box[axis].sup() < a.box[axis].inf()) return false;
    const int c = cmp(a[axis], b[axis]);
    if (c != 0) return c < 0;
  }
  return false;
}

CGAL::Sign orientation(const FilteredPoint3& a, const FilteredPoint3& b, const FilteredPoint3& c, const FilteredPoint3& d) {
  return filtered_sign(
      [&] {
        Interval s(0);
        for (int axis = 0; axis < 3; ++axis) s += ival_cross_component(a, b, c, axis) * (d.box[axis] - a.box[axis]);
        return s;
      },
      [&] { return exact_orientation(a.exact, b.exact, c.exact, d.exact); });
}

bool collinear(const FilteredPoint3& a, const FilteredPoint3& b, const FilteredPoint3& c) {
  for (int axis = 0; axis < 3; ++axis) {
    const CGAL::Sign s = filtered_sign([&] { return ival_cross_component(a, b, c, axis); },
                                       [&] { return exact_cross_component(a, b, c, axis); });
    if (s != CGAL::ZERO) return false;
  }
  return true;
}

CGAL::Sign planar_turn(const FilteredPoint3& o, const FilteredPoint3& a, const FilteredPoint3& b, int ax, int ay) {
  return filtered_sign(
      [&] { return (a.box[ax] - o.box[ax]) * (b.box[ay] - o.box[ay]) - (a.box[ay] - o.box[ay]) * (b.box[ax] - o.box[ax]); },
      [&] { return Rational((a[ax] - o[ax]) * (b[ay] - o[ay]) - (a[ay] - o[ay]) * (b[ax] - o[ax])); });
}

CGAL::Sign sign_of_dot(const FilteredPoint3& a, const FilteredPoint3& b, const FilteredPoint3& c, const FilteredPoint3& d) {
  return filtered_sign(
      [&] {
        Interval s(0);
        for (int axis = 0; axis < 3; ++axis) s += (b.box[axis] - a.box[axis]) * (d.box[axis] - c.box[axis]);
        return s;
      },
      [&] {
        Rational s = 0;
        for (int axis = 0; axis < 3; ++axis) s += (b[axis] - a[axis]) * (d[axis] - c[axis]);
        return s;
      });
}

int dominant_normal_axis(const FilteredPoint3& a, const FilteredPoint3& b, const FilteredPoint3& c) {
  int best = -1;
  double best_magnitude = -1;
  {
    RoundingGuard rounding;
    for (int axis = 0; axis < 3; ++axis) {
      const Interval n = ival_cross_component(a, b, c, axis);
      if (!certified(n) || *certified(n) == CGAL::ZERO) continue;
      const double magnitude = std::min(std::fabs(n.inf()), std::fabs(n.sup()));
      if (magnitude > best_magnitude) best = axis, best_magnitude = magnitude;
    }
  }
  if (best >= 0) return best;
  Rational best_exact = -1;
  for (int axis = 0; axis < 3; ++axis) {
    const Rational n = abs(exact_cross_component(a, b, c, axis));
    if (sgn(n) != 0 && n > best_exact) best = axis, best_exact = n;
  }
  return best;
}

FilteredPlane3::FilteredPlane3(ExactPoint normal, Rational offset) : normal_(std::move(normal)), offset_(std::move(offset)) {
  if (normal_.size() != 3) throw std::invalid_argument("FilteredPlane3: a normal of R³ needs 3 coordinates");
  for (int a = 0; a < 3; ++a) normal_box_[static_cast<std::size_t>(a)] = enclose_rational(normal_[static_cast<std::size_t>(a)]);
  offset_box_ = enclose_rational(offset_);
  // (N, O) = ν·(normal, offset) with ν the lcm of their denominators, for crossing()
  const Homogeneous scaled_normal(normal_);
  mpz_class scale = scaled_normal.w;
  mpz_lcm(scale.get_mpz_t(), scale.get_mpz_t(), offset_.get_den_mpz_t());
  for (std::size_t axis = 0; axis < 3; ++axis) integer_normal_[axis] = scaled_normal.x[axis] * (scale / scaled_normal.w);
  integer_offset_ = offset_.get_num() * (scale / offset_.get_den());
}

FilteredPlane3 FilteredPlane3::through(const FilteredPoint3& a, const FilteredPoint3& b, const FilteredPoint3& c) {
  FilteredPlane3 plane;
  plane.points_ = {a, b, c};
  RoundingGuard rounding;
  for (int axis = 0; axis < 3; ++axis) plane.normal_box_[static_cast<std::size_t>(axis)] = ival_cross_component(a, b, c, axis);
  return plane;
}

FilteredPlane3 FilteredPlane3::edge_plane(const FilteredPoint3& a, const FilteredPoint3& b, const FilteredPoint3& p,
                                          const FilteredPoint3& q, const FilteredPoint3& r) {
  FilteredPlane3 plane;
  plane.points_ = {a, b, p, q, r};
  RoundingGuard rounding;
  std::array<Interval, 3> n, e;
  for (int axis = 0; axis < 3; ++axis) {
    n[static_cast<std::size_t>(axis)] = ival_cross_component(p, q, r, axis);
    e[static_cast<std::size_t>(axis)] = b.box[axis] - a.box[axis];
  }
  for (int axis = 0; axis < 3; ++axis) {
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    plane.normal_box_[static_cast<std::size_t>(axis)] = e[i] * n[j] - e[j] * n[i];
  }
  return plane;
}

ExactPoint FilteredPlane3::exact_normal() const {
  ExactPoint normal(3);
  const FilteredPoint3& a = points_[0];
  const FilteredPoint3& b = points_[1];
  if (points_.size() == 3) {
    for (int axis = 0; axis < 3; ++axis) normal[static_cast<std::size_t>(axis)] = exact_cross_component(a, b, points_[2], axis);
    return normal;
  }
  Rational n[3], e[3];
  for (int axis = 0; axis < 3; ++axis) {
    n[axis] = exact_cross_component(points_[2], points_[3], points_[4], axis);
    e[axis] = b[axis] - a[axis];
  }
  for (int axis = 0; axis < 3; ++axis) {
    const int i = (axis + 1) % 3, j = (axis + 2) % 3;
    normal[static_cast<std::size_t>(axis)] = e[i] * n[j] - e[j] * n[i];
  }
  return normal;
}

CGAL::Sign FilteredPlane3::side_of_centroid(const std::vector<FilteredPoint3>& points) const {
  if (points.empty()) throw std::invalid_argument("FilteredPlane3::side_of_centroid: no points");
  {
    RoundingGuard rounding;
    FilteredPoint3 g;
    for (int axis = 0; axis < 3; ++axis) {
      Interval sum(0);
      for (const FilteredPoint3& p : points) sum += p.box[axis];
      g.box[static_cast<std::size_t>(axis)] = sum / Interval(static_cast<double>(points.size()));
    }
    const Interval v = approximate_value(g);
    if (v.inf() > 0) return negated_ ? CGAL::NEGATIVE : CGAL::POSITIVE;
    if (v.sup() < 0) return negated_ ? CGAL::POSITIVE : CGAL::NEGATIVE;
  }
  ExactPoint g{0, 0, 0};
  for (const FilteredPoint3& p : points)
    for (std::size_t axis = 0; axis < 3; ++axis) g[axis] += p.exact[axis];
  for (Rational& x : g) x /= static_cast<long>(points.size());
  return side(FilteredPoint3(std::move(g)));
}

FilteredPlane3 FilteredPlane3::flipped() const {
  FilteredPlane3 plane = *this;
  plane.negated_ = !negated_;
  return plane;
}

Rational FilteredPlane3::value(const ExactPoint& x) const {
  const Rational v = unoriented_value(x);
  return negated_ ? Rational(-v) : v;
}

Rational FilteredPlane3::unoriented_value(const ExactPoint& x) const {
  Rational v = 0;
  if (points_.empty()) {
    v = normal_[0] * x[0] + normal_[1] * x[1] + normal_[2] * x[2] + offset_;
  } else {
    const FilteredPoint3& a = points_[0];
    const ExactPoint normal = exact_normal();
    for (int axis = 0; axis < 3; ++axis) v += normal[static_cast<std::size_t>(axis)] * (x[static_cast<std::size_t>(axis)] - a[axis]);
  }
  return v;
}

FilteredPoint3 FilteredPlane3::crossing(const FilteredPoint3& a, const FilteredPoint3& b) const {
  if (!points_.empty()) {  // planes through points: the rational form
    const Rational va = unoriented_value(a.exact), vb = unoriented_value(b.exact);
    const Rational t = va / (va - vb);
    return FilteredPoint3({a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])});
  }
  // a = A/α, b = B/β, (N, O) = ν(normal, offset) on integers: with V_a = ⟨N, A⟩ + Oα and V_b
  // likewise, v(a) = V_a/να, v(b) = V_b/νβ and the crossing a + v(a)/(v(a) − v(b))·(b − a) is
  // (V_a B − V_b A) / (V_a β − V_b α): integers, one canonicalisation per coordinate.
  const Homogeneous ha(a.exact), hb(b.exact);
  const auto value = [&](const Homogeneous& h) -> mpz_class {
    return integer_normal_[0] * h.x[0] + integer_normal_[1] * h.x[1] + integer_normal_[2] * h.x[2] +
           integer_offset_ * h.w;
  };
  const mpz_class va = value(ha), vb = value(hb);
  const mpz_class denominator = va * hb.w - vb * ha.w;
  if (sgn(denominator) == 0) throw std::logic_error("FilteredPlane3::crossing: the segment is parallel to the plane");
  ExactPoint p(3);
  for (std::size_t axis = 0; axis < 3; ++axis) {
    p[axis] = Rational(va * hb.x[axis] - vb * ha.x[axis], denominator);
    p[axis].canonicalize();
  }
  return FilteredPoint3(std::move(p));
}

Interval FilteredPlane3::approximate_value(const FilteredPoint3& x) const {
  if (points_.empty()) return normal_box_[0] * x.box[0] + normal_box_[1] * x.box[1] + normal_box_[2] * x.box[2] + offset_box_;
  const FilteredPoint3& a = points_[0];
  return normal_box_[0] * (x.box[0] - a.box[0]) + normal_box_[1] * (x.box[1] - a.box[1]) + normal_box_[2] * (x.box[2] - a.box[2]);
}

CGAL::Sign FilteredPlane3::exact_unoriented_side(const ExactPoint& x) const {
  if (points_.empty()) {  // sign(⟨N, X⟩ + O·w) on integers: the scales ν, w are positive
    const Homogeneous h(x);
    const mpz_class v = integer_normal_[0] * h.x[0] + integer_normal_[1] * h.x[1] + integer_normal_[2] * h.x[2] +
                        integer_offset_ * h.w;
    return CGAL::Sign(sgn(v));
  }
  const Homogeneous a(points_[0].exact);
  const std::array<mpz_class, 3> ax = scaled_difference(a, Homogeneous(x));
  if (points_.size() == 3)  // det(b − a, c − a, x − a)
    return sign_of_determinant(scaled_difference(a, Homogeneous(points_[1].exact)),
                               scaled_difference(a, Homogeneous(points_[2].exact)), ax);
  // ⟨(b − a) × n, x − a⟩ = det(b − a, n, x − a), n = (q − p) × (r − p) scaled by W_p² W_q W_r
  const Homogeneous p(points_[2].exact);
  const std::array<mpz_class, 3> n =
      cross(scaled_difference(p, Homogeneous(points_[3].exact)), scaled_difference(p, Homogeneous(points_[4].exact)));
  return sign_of_determinant(scaled_difference(a, Homogeneous(points_[1].exact)), n, ax);
}

CGAL::Sign FilteredPlane3::side(const FilteredPoint3& x) const {
  const CGAL::Sign s = filtered_sign([&] { return approximate_value(x); }, [&] { return exact_unoriented_side(x.exact); });
  return negated_ ? CGAL::Sign(-static_cast<int>(s)) : s;
}

}  // namespace flowcert
