// Lemma 4.2 (thesis.txt lines 4590-4599): "For any point p ∈ P, the two cones
// O_p = cone(p, n⁺_p, θ, r) and M_p = cone(p, n⁻_p, θ, r) are sinks for any 0 < θ < π/2 and
// r = f(p) cos θ. Furthermore, the interior of the convex hulls of O_p and M_p do not contain any
// critical points." (cone(p, n, θ, r) = {x : ‖x − p‖ ≤ r, ∠(n, x − p) = θ}, line 4577; a sink: at
// every point of its relative interior the flow is tangential or directed toward the interior of
// its convex hull, lines 4580-4584.)
//
// Over all θ ∈ (0, π/2) the relative interiors of the cones (and the interiors of their hulls)
// sweep exactly the open ball B±_p with diameter [p, p ± f(p)n_p]: y = p + w lies in
// int conv cone(p, n, θ, f cos θ) for some θ iff ‖w‖² < f⟨w, n⟩, and then y is in the relative
// interior of the cone with θ = ∠(n, w). So the lemma says, exactly:
//   (a) no critical point c of h_P lies in B±_p: f(p)⟨c − p, ±n_p⟩ − ‖c − p‖² ≤ 0;
//   (b) at every y ∈ B±_p off the axis, v_P(y) points into the cone's hull or along it:
//       ⟨v_P(y), u⟩ ≥ 0 with u = ‖w‖²n − ⟨n, w⟩w the inward normal of the cone at y.
// (a) at every critical point and every p whose ball it can reach (a grid of the critical points'
// doubles finds them: a padded box around each ball; error-bounded doubles decide most pairs,
// MPFI the rest); (b) at the random probes and at rational points placed in B±_p (angles 60°-88°
// from the axis, where the cone is flattest) for at most 500 sites p spread evenly over P,
// membership certified. The apex is the exact sample point p (P ⊂ Σ up to rounding, a
// hypothesis), n_p and f(p) the certified normal and feature size at p̂. Inside V_p the flow is
// v_P(y) = 2(y − p), along the cone's generator through y: tangential, decided exactly (compared
// as rationals). No ε hypothesis: the statement has none.
#include "flowcert/kernel/error_bounded_double.h"
#include "flowcert/proofs/checks/chapter4_local.h"

#include <cmath>

namespace flowcert::checks {

namespace {

/// f⟨y − a, n⟩ − ‖y − a‖² (> 0 ⟺ y in the open ball with diameter [a, a + f n]).
Ival ball_excess(const std::vector<Ival>& y, const std::vector<Ival>& a, const std::vector<Ival>& n, const Ival& f) {
  const auto w = difference(y, a);
  return f * dot(w, n) - squared_norm(w);
}

/// The apex p, normal n and f of one ball as doubles with rigorous radii, for the first stage:
/// the double estimate of the excess when y is certainly outside the open ball with diameter [p, p + f n], i.e.
/// f⟨w, n⟩ − ‖w‖² < 0 (w = y − p), proved with error-bounded doubles: the midpoints fm, nm are
/// exact doubles, |f⟨w, n⟩ − fm⟨w, nm⟩| ≤ ‖w‖₁(rf(1 + rn) + fm·rn) (rf, rn the enclosures' radii),
/// and the remaining round-off is ErrorBoundedDouble's. Undecided instances go to MPFI.
struct BallFilter {
  std::vector<double> apex, nm;
  double fm = 0, slack = 0;  ///< slack = rf(1 + rn) + fm·rn, rounded up
  BallFilter(const ExactPoint& p, const std::vector<Ival>& n, const Ival& f) {
    double rn = 0;
    for (std::size_t k = 0; k < p.size(); ++k) {
      apex.push_back(p[k].get_d());
      nm.push_back(mid(n[k]));
      rn = std::max(rn, surfaces::upper_double(n[k]) - surfaces::lower_double(n[k]));
    }
    fm = mid(f);
    const double rf = surfaces::upper_double(f) - surfaces::lower_double(f);  // ≥ the radii, doubled
    slack = (rf * (1 + rn) + fm * rn) * (1 + 1e-6);
  }
  std::optional<double> certainly_outside(const std::vector<double>& y) const {
    ErrorBoundedDouble squared(0.0), along(0.0);
    double l1 = 0;
    for (std::size_t k = 0; k < apex.size(); ++k) {
      const ErrorBoundedDouble w = ErrorBoundedDouble(y[k], 1) - ErrorBoundedDouble(apex[k], 1);
      squared += w * w;
      along += w * ErrorBoundedDouble(nm[k]);
      l1 += std::fabs(w.value()) + w.magnitude() * 0x1.0p-50;
    }
    const ErrorBoundedDouble excess = ErrorBoundedDouble(fm) * along - squared + ErrorBoundedDouble(l1 * slack * (1 + 1e-6), 1);
    if (certain_sign(excess) != std::optional<CGAL::Sign>(CGAL::NEGATIVE)) return std::nullopt;
    return (ErrorBoundedDouble(fm) * along - squared).value();
  }
};

std::vector<double> to_doubles(const ExactPoint& y) {
  std::vector<double> out;
  for (const Rational& c : y) out.push_back(c.get_d());
  return out;
}

/// Rational points in the open ball with diameter [a, a + f n] (doubles; membership is certified
/// by the caller).
std::vector<ExactPoint> ball_points(const std::vector<Ival>& a, const std::vector<Ival>& n, const Ival& f) {
  std::vector<ExactPoint> out;
  const int directions = a.size() == 2 ? 2 : 4;
  for (const auto& t : tangent_directions(n, directions))
    for (double degrees : {60.0, 80.0, 85.0, 88.0})
      for (double fraction : {0.5, 0.9}) {
        const double phi = degrees * M_PI / 180, length = fraction * surfaces::lower_double(f) * std::cos(phi);
        ExactPoint y;
        for (std::size_t i = 0; i < a.size(); ++i) {
          y.push_back(Rational(mid(a[i]) + length * (std::cos(phi) * mid(n[i]) + std::sin(phi) * mid(t[i]))));
        }
        out.push_back(std::move(y));
      }
  return out;
}

}  // namespace

static Verdict run_lemma_4_2(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (missing_surface(v, sample)) return v;
  v.hypotheses.push_back(sample.samples_on_surface());
  v.quantity = "max over critical points c and balls B±_p of f(p)⟨c − p, ±n_p⟩ − ‖c − p‖² (≤ 0: c outside)";
  InstanceTally critical(Bound::AtMost), sink(Bound::AtLeast);
  const auto& points = sample.critical_points();
  const std::size_t sites = sample.points().size();
  const int n = sample.points().dimension();
  std::vector<ExactPoint> probes;
  std::vector<std::vector<double>> probe_doubles, critical_doubles;
  for (const Probe& p : sample.probes()) probes.push_back(p.x), probe_doubles.push_back(to_doubles(p.x));
  for (const CriticalPoint& c : points) critical_doubles.push_back(to_doubles(c.location));
  const PointGrid critical_grid(critical_doubles), probe_grid(probe_doubles);
  std::size_t filtered = 0, queried = 0, tangential = 0;
  std::optional<double> off_generator;  // min of the cosine's lower end where v_P is not radial
  // points are placed in the balls of at most 500 sites (evenly spread): each costs a gradient
  const std::size_t placed_stride = (sites + 499) / 500;
  v.measured["sites_with_placed_points"] = (sites + placed_stride - 1) / placed_stride;
  for (std::uint32_t i = 0; i < sites; ++i) {
    const SiteId p(i);
    const SiteTruth& t = sample.site_truth(p);
    const std::vector<Ival> a = to_ival(sample.points().exact_point(p));
    const Ival& f = t.truth.feature_size;
    for (int sign : {+1, -1}) {
      const auto normal = signed_normal(t.normal, sign);
      const BallFilter filter(sample.points().exact_point(p), normal, f);
      const char* cone = sign > 0 ? "O_p (n+)" : "M_p (n-)";
      // B±_p = B(p ± (f/2)n, f/2): a box around its double centre, padded far beyond the doubles'
      // error and the enclosures' radii, holds every point of the ball (the rest is outside)
      std::vector<double> centre;
      double pad = 0, magnitude = 0;
      for (int k = 0; k < n; ++k) {
        centre.push_back(filter.apex[k] + 0.5 * filter.fm * filter.nm[k]);
        pad = std::max(pad, surfaces::upper_double(normal[k]) - surfaces::lower_double(normal[k]));
        magnitude = std::max(magnitude, std::fabs(centre.back()));
      }
      // the centre's rounding error scales with the coordinates, not with f: pad by 2⁻⁴⁰ of them too
      const double radius = surfaces::upper_double(f) * (0.5 * (1 + 1e-6) + pad) +
                            (surfaces::upper_double(f) - surfaces::lower_double(f)) + magnitude * 0x1.0p-40 + 1e-9;
      const std::vector<std::size_t> near = critical_grid.near(centre, radius);
      queried += near.size();
      for (std::size_t ci : near) {
        const CriticalPoint& c = points[ci];
        if (c.index == 0 && c.simplex[0] == p) continue;  // the apex itself
        const Witness witness = [&, ci] {
          nlohmann::json w = critical_witness(sample, ci);
          w["p"] = site_witness(sample, p);
          w["cone"] = cone;
          return w;
        };
        if (const std::optional<double> excess = filter.certainly_outside(critical_doubles[ci])) {
          ++filtered;  // holds, proved by the first stage (the value is its double estimate)
          critical.record_decided(true, *excess, witness);
          continue;
        }
        Ival excess = ball_excess(to_ival(c.location), a, normal, f);
        if (!compare(excess, Bound::AtMost, Ival(0)))  // straddles 0: again with c and p tagged exact, so that
          // c on the ball's sphere (a medial centre of p with µ = f, e.g. on a torus) gives exactly 0
          excess = ball_excess(to_exact_ival(c.location), to_exact_ival(sample.points().exact_point(p)), normal, f);
        critical.record(excess, Ival(0), witness);
      }
      std::vector<ExactPoint> ys;
      if (i % placed_stride == 0) ys = ball_points(a, normal, f);
      for (std::size_t k : probe_grid.near(centre, radius))
        if (!filter.certainly_outside(probe_doubles[k])) ys.push_back(probes[k]);
      for (const ExactPoint& y : ys) {
        const auto yi = to_ival(y);
        if (compare(ball_excess(yi, a, normal, f), Bound::Above, Ival(0)) != std::optional<bool>(true)) continue;
        const GeneralizedGradient g = sample.gradient(y);
        ExactPoint radial = minus(y, sample.points().exact_point(p));
        for (Rational& c : radial) c *= 2;
        if (g.vector == radial) {
          ++tangential;
          sink.record_decided(true, 0, [&] { return nlohmann::json{{"y", point_json(y)}, {"tangential", "v = 2(y - p)"}}; });
          continue;
        }
        const auto w = difference(yi, a);
        std::vector<Ival> inward(n);
        const Ival w2 = squared_norm(w), wn = dot(w, normal);
        for (int k = 0; k < n; ++k) inward[k] = w2 * normal[k] - wn * w[k];
        const Ival speed2 = Ival(squared_length(g.vector));
        if (g.critical()) {
          ++tangential;
          sink.record_decided(true, 0, [&] { return nlohmann::json{{"y", point_json(y)}, {"tangential", "v = 0"}}; });
          continue;
        }
        const Ival cosine = dot(to_ival(g.vector), inward) / sqrt(speed2 * squared_norm(inward));
        const double lower = surfaces::lower_double(cosine);
        if (!off_generator || lower < *off_generator) off_generator = lower;
        sink.record(cosine, Ival(0), [&] {
          return nlohmann::json{{"y", point_json(y)}, {"p", site_witness(sample, p)}, {"cone", cone},
                                {"v_P", point_json(g.vector)}, {"cos_angle_v_inward_normal", interval_json(cosine)},
                                {"cone_angle_degrees", interval_json(angle_degrees(w, normal))}};
        });
      }
    }
  }
  v.bound = 0;
  finish_verdict(v, critical, sample);
  v.measured["pairs_near_a_ball"] = queried;  // the other (critical point, ball) pairs are certainly apart
  v.measured["pairs_outside_by_first_stage"] = filtered;
  sink.finish_secondary(v, "sink", "min cos ∠(v_P(y), inward cone normal) over y ∈ B±_p (≥ 0: a sink)");
  v.measured["sink"]["tangential"] = tangential;  // v_P = 2(y − p) or 0: exactly tangential
  if (off_generator) v.measured["sink"]["min_cos_where_not_tangential"] = *off_generator;
  return v;
}

Check lemma_4_2() {
  Check c;
  c.id = "lem-4.2";
  c.reference = "Lemma 4.2";
  c.lines = "4590-4599";
  c.statement = "p ∈ P, 0 < θ < π/2, r = f(p) cos θ: O_p, M_p are sinks; int conv O_p, int conv M_p hold no critical point";
  c.measures = "the union over θ is the open ball with diameter [p, p ± f n_p]: every critical point outside it (certified), "
               "⟨v_P(y), inward cone normal⟩ ≥ 0 at probes and placed points y in it";
  c.run = [c](SampleContext& s) { return run_lemma_4_2(c, s); };
  return c;
}

}  // namespace flowcert::checks
