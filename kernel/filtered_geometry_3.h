// Filtered exact geometry on rational points of R³: the signs Inflow and the point-in-polytope
// tests decide with (orientation, collinearity, plane sides, planar turns), each evaluated first
// with interval arithmetic on a stored enclosure of the coordinates and, only when the interval
// contains zero, again with exact GMP rationals (DESIGN.md, "Exactness contract").
//
// Why a separate point type: the stable-manifold polytopes carry rational vertices built by
// chains of clippings, whose exact arithmetic is dominated by GMP's gcd normalisation. Keeping an
// interval box beside each exact point (computed once, when the point is constructed) lets every
// sign that is not zero be decided in a few floating-point operations; exact zeros — a vertex on
// the bisector it was clipped by, the vertices of a planar polygon — still go to the rationals.
#pragma once

#include "flowcert/kernel/arithmetic.h"
#include "flowcert/kernel/point_set.h"

#include <array>

namespace flowcert {

/// Outward-rounded enclosure of a rational (mpq_get_d truncates: one ulp either way; below
/// DBL_MIN, where GMP may flush to zero, the enclosure is widened to ±DBL_MIN).
Interval enclose_rational(const Rational& value);

/// An exact rational point of R³ with an interval enclosure of each coordinate.
struct FilteredPoint3 {
  ExactPoint exact;
  std::array<Interval, 3> box;
  FilteredPoint3() : exact(3), box{Interval(0), Interval(0), Interval(0)} {}
  explicit FilteredPoint3(ExactPoint point);
  const Rational& operator[](int axis) const { return exact[static_cast<std::size_t>(axis)]; }
};

/// Exact equality, decided by the boxes when they are disjoint.
bool same_point(const FilteredPoint3& a, const FilteredPoint3& b);
/// Lexicographic order of the exact coordinates (boxes decide when disjoint).
bool lexicographically_less(const FilteredPoint3& a, const FilteredPoint3& b, int first_axis, int second_axis);

/// Sign of det(b − a, c − a, d − a): positive when d lies on the side of the plane abc that
/// (b − a) × (c − a) points to.
CGAL::Sign orientation(const FilteredPoint3& a, const FilteredPoint3& b, const FilteredPoint3& c, const FilteredPoint3& d);
/// Whether (b − a) × (c − a) = 0 exactly.
bool collinear(const FilteredPoint3& a, const FilteredPoint3& b, const FilteredPoint3& c);
/// Sign of the 2×2 determinant of (a − o, b − o) projected to the coordinate axes (ax, ay).
CGAL::Sign planar_turn(const FilteredPoint3& o, const FilteredPoint3& a, const FilteredPoint3& b, int ax, int ay);
/// Sign of ⟨b − a, d − c⟩.
CGAL::Sign sign_of_dot(const FilteredPoint3& a, const FilteredPoint3& b, const FilteredPoint3& c, const FilteredPoint3& d);
/// An axis on which (b − a) × (c − a) is certainly nonzero (a, b, c not collinear), preferring
/// the largest component; −1 if they are collinear.
int dominant_normal_axis(const FilteredPoint3& a, const FilteredPoint3& b, const FilteredPoint3& c);

/// An oriented plane, as the affine function x ↦ ⟨normal, x⟩ + offset (given exactly), or as the
/// plane through three exact points a, b, c with value det(b − a, c − a, x − a) (the exact
/// coefficients are then never formed: the rare exact fallback evaluates the determinant).
class FilteredPlane3 {
 public:
  FilteredPlane3() = default;
  FilteredPlane3(ExactPoint normal, Rational offset);
  /// The plane through a, b, c, positive on the side (b − a) × (c − a) points to.
  static FilteredPlane3 through(const FilteredPoint3& a, const FilteredPoint3& b, const FilteredPoint3& c);
  /// The plane through a and b perpendicular to the plane of p, q, r (not collinear), positive
  /// on the side (b − a) × n points to, n = (q − p) × (r − p): the outward side of the edge ab
  /// of a counter-clockwise polygon pqr… seen from n.
  static FilteredPlane3 edge_plane(const FilteredPoint3& a, const FilteredPoint3& b, const FilteredPoint3& p,
                                   const FilteredPoint3& q, const FilteredPoint3& r);
  /// The same plane with the opposite orientation.
  FilteredPlane3 flipped() const;
  /// The side of the centroid of `points` (intervals first; the exact centroid on failure).
  CGAL::Sign side_of_centroid(const std::vector<FilteredPoint3>& points) const;

  /// Exact value at x.
  Rational value(const ExactPoint& x) const;
  /// The exact point where the segment ab meets the plane (a, b strictly on opposite sides):
  /// a + v(a)/(v(a) − v(b))·(b − a), formed on integers for a plane given by coefficients.
  FilteredPoint3 crossing(const FilteredPoint3& a, const FilteredPoint3& b) const;
  /// Sign of the value, filtered.
  CGAL::Sign side(const FilteredPoint3& x) const;

 private:
  Rational unoriented_value(const ExactPoint& x) const;  ///< the value before `flipped`
  /// Its sign, on integers (filtered_geometry_3.cpp, Homogeneous): no fraction is formed.
  CGAL::Sign exact_unoriented_side(const ExactPoint& x) const;
  Interval approximate_value(const FilteredPoint3& x) const;  ///< its enclosure (rounding set by the caller)
  bool negated_ = false;
  // given by coefficients
  ExactPoint normal_;
  Rational offset_;
  std::array<mpz_class, 3> integer_normal_;  ///< ν·normal_ and ν·offset_ on integers (ν > 0)
  mpz_class integer_offset_;
  // given by points (points_ nonempty): a, b, c with normal (b − a) × (c − a), or a, b, p, q, r
  // with normal (b − a) × ((q − p) × (r − p)); normal_box_ encloses that normal
  std::vector<FilteredPoint3> points_;
  ExactPoint exact_normal() const;
  std::array<Interval, 3> normal_box_{Interval(0), Interval(0), Interval(0)};
  Interval offset_box_{0};
};

/// Counts of the filtered signs above (this thread): evaluations and interval failures (exact
/// fallbacks). For benchmarks and notes; never consulted by a decision.
FilterStats& geometry_3_filter_stats();

}  // namespace flowcert
