#include "flowcert/proofs/surfaces/segment_offset.h"

namespace flowcert::surfaces {

SegmentOffset::SegmentOffset(int n, const Rational& a, const Rational& r) : n_(n), a_(a), r_(r) {}

std::string SegmentOffset::spec() const {
  return name() + ":a=" + to_exact_string(a_) + ",r=" + to_exact_string(r_);
}

std::vector<ParamBox> SegmentOffset::parameter_domain() const {
  if (n_ == 2) {
    std::vector<ParamBox> d;
    for (int patch = 0; patch < 4; ++patch) d.push_back(ParamBox{patch, {-1.0, 0.0}, {1.0, 0.0}});
    return d;
  }
  return {ParamBox{0, {0.0, -1.0}, {kTwoPiUpper, 1.0}}, ParamBox{1, {0.0, 0.0}, {kTwoPiUpper, 1.0}},
          ParamBox{2, {0.0, 0.0}, {kTwoPiUpper, 1.0}}};
}

std::vector<Rational> SegmentOffset::nearest_core_point(const std::vector<Rational>& x) const {
  std::vector<Rational> k(static_cast<std::size_t>(n_), Rational(0));
  k[0] = x[0] > a_ ? a_ : (x[0] < -a_ ? Rational(-a_) : x[0]);
  return k;
}

Rational SegmentOffset::implicit_exact(const std::vector<Rational>& x) const {
  const std::vector<Rational> k = nearest_core_point(x);
  Rational s = -r_ * r_;
  for (int i = 0; i < n_; ++i) s += (x[i] - k[i]) * (x[i] - k[i]);
  return s;
}

Ival SegmentOffset::medial_distance(const std::vector<Rational>& z) const {
  return sqrt(Ival(implicit_exact(z) + r_ * r_));
}

GroundTruth SegmentOffset::ground_truth(const std::vector<Rational>& x) const {
  GroundTruth g;
  g.x = x;
  g.side = side(x);
  g.feature_size = Ival(r_);  // f ≡ r
  const std::vector<Rational> k = nearest_core_point(x);
  const Rational d2 = implicit_exact(x) + r_ * r_;
  if (sgn(d2) == 0) {
    // x ∈ K = M(S): x ± r·e₁ are two of its closest points (one shown); x̌ = x.
    g.closest_status = GroundTruth::Closest::OnMedialAxis;
    for (int i = 0; i < n_; ++i) g.closest.emplace_back(i == 1 ? x[i] + r_ : x[i]);
    g.distance = Ival(r_);
    for (const Rational& c : x) g.centre.emplace_back(c);
    g.mu = Ival(r_);
    g.m = Ival(0);
    return g;
  }
  const Ival d = sqrt(Ival(d2)), r(r_);
  if (g.side == CGAL::ON_ORIENTED_BOUNDARY) {
    for (const Rational& c : x) g.closest.emplace_back(c);
    g.distance = Ival(0);
    return g;
  }
  for (int i = 0; i < n_; ++i) g.closest.push_back(Ival(k[i]) + r * Ival(x[i] - k[i]) / d);
  if (g.side == CGAL::ON_NEGATIVE_SIDE) {
    g.distance = r - d;
    for (const Rational& c : k) g.centre.emplace_back(c);
    g.mu = r;
    g.m = d;
  } else {
    g.distance = d - r;
    g.centre_at_infinity = true;  // S is convex: the tangent plane at x̂ separates x from Σ
  }
  return g;
}

}  // namespace flowcert::surfaces
