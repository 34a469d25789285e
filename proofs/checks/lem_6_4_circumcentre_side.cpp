// Lemma 6.4 (thesis.txt lines 7330-7363): "Let P1 be an ε-sample of the surface Σ1 with ε < 1/3.
// Let x be a point on the boundary of Σ_δ for δ > 9ε². Finally, let τ be a Delaunay n-simplex in
// Del P1 containing x and let B = B(c, R) be the ball enclosed by the circumsphere of τ. Then c and
// x are on the same side of Σ."
//
// Measured on the sample itself (no sphere added: the statement is about any ε-sample): for up to
// 200 random sample points p, the rational points x = p ± k·ε²f(p)·n_p (k = 12, 20; n_p the
// normal rounded to doubles) lie on ∂Σ_{δ_x} with δ_x = s(x)/f(x̂) certified; instances need
// 9ε² < δ_x < 1 certainly. τ is a Delaunay cell of the star of p containing x (exact barycentric
// signs; x in no such cell is skipped), c its exact circumcentre; the instance holds iff the
// ground-truth sides of c and x agree (c on Σ counts as a violation). `tamper_lemma_6_4_centre`
// lets tests replace c (a constructed counterexample).
#include "algorithms/random_samples.h"
#include "proofs/checks/wrap_common.h"

namespace flowcert::checks {

namespace {
std::function<ExactPoint(const ExactPoint& c, const ExactPoint& x, const ExactPoint& xhat)>& centre_doctor() {
  static std::function<ExactPoint(const ExactPoint&, const ExactPoint&, const ExactPoint&)> d;
  return d;
}
}  // namespace

void tamper_lemma_6_4_centre(std::function<ExactPoint(const ExactPoint& c, const ExactPoint& x, const ExactPoint& xhat)> doctor) {
  centre_doctor() = std::move(doctor);
}

static Verdict run_lemma_6_4(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (missing_surface(v, sample)) return v;
  Hypothesis eps = sample.epsilon_at_most(Rational(1, 3), "1/3", true);
  v.hypotheses.push_back(eps);
  v.hypotheses.push_back(sample.samples_on_surface());
  v.hypotheses.push_back(sample.general_position());
  v.quantity = "probes x on ∂Σ_δ (9ε² < δ < 1) whose Delaunay cell's circumcentre is on the other side of Σ (must be 0)";
  v.bound = 0;
  InstanceTally tally(Bound::AtMost);
  const PointSet& points = sample.points();
  const int n = points.dimension();
  const Kernel& kernel = sample.kernel();
  const DelaunayComplex& complex = sample.complex();
  const Rational e = sample.epsilon_rational();
  const Ival nine_eps2 = Ival(9) * Ival(e) * Ival(e);
  SampleRandom random(sample.options().seed * 6151 + 5);
  const std::size_t sites = std::min<std::size_t>(points.size(), 200);
  for (std::size_t k = 0; k < sites; ++k) {
    const SiteId p(static_cast<std::uint32_t>(random.next() % points.size()));
    const GroundTruth tp = sample.truth_at(points.exact_point(p));
    const std::vector<Ival> normal = surface_normal(*sample.surface(), tp.closest);
    const double f = surfaces::lower_double(tp.feature_size), eps2 = e.get_d() * e.get_d();
    for (double scale : {12.0, -12.0, 20.0, -20.0}) {
      ExactPoint x = points.exact_point(p);
      for (int a = 0; a < n; ++a) {
        const double na = 0.5 * (surfaces::lower_double(normal[a]) + surfaces::upper_double(normal[a]));
        x[a] += Rational(scale * eps2 * f * na);  // a rational point near the normal line; δ_x is certified below
      }
      const GroundTruth tx = sample.truth_at(x);
      if (tx.closest_status != GroundTruth::Closest::Unique || tx.side == CGAL::ON_ORIENTED_BOUNDARY) {
        tally.skip("x on Σ or on the medial axis");
        continue;
      }
      const Ival delta = tx.distance / tx.feature_size;
      const auto above = compare(delta, Bound::Above, nine_eps2), below = compare(delta, Bound::Below, Ival(1));
      if (!above || !below || !*above || !*below) {
        tally.skip("δ_x not certainly in (9ε², 1)");
        continue;
      }
      std::optional<Simplex> tau;
      for (std::uint32_t ci : complex.star(p)) {
        std::vector<SiteId> s;
        for (int j = 0; j <= n; ++j) s.emplace_back(complex.finite_cells()[ci][static_cast<std::size_t>(j)]);
        const BarycentricSigns b = kernel.barycentric_signs(Simplex(s), x);
        if (!b.any_negative()) {
          tau = Simplex(s);
          break;
        }
      }
      if (!tau) {
        tally.skip("x in no cell of the star of p");
        continue;
      }
      ExactPoint c = kernel.weighted_circumcenter(*tau);
      if (centre_doctor()) {
        ExactPoint xhat(static_cast<std::size_t>(n));
        for (int a = 0; a < n; ++a)
          xhat[a] = Rational(0.5 * (surfaces::lower_double(tx.closest[a]) + surfaces::upper_double(tx.closest[a])));
        c = centre_doctor()(c, x, xhat);
      }
      const GroundTruth tc = sample.truth_at(c);
      const bool same = tc.side == tx.side;
      tally.record_decided(same, same ? 0 : 1, [&, c, x] {
        return nlohmann::json{{"site", p.value()}, {"x", point_json(x)}, {"delta_x", interval_json(delta)},
                              {"tau", site_list(*tau)}, {"circumcentre", point_json(c)},
                              {"side_x", tx.side == CGAL::ON_NEGATIVE_SIDE ? "inside" : "outside"},
                              {"side_c", tc.side == CGAL::ON_NEGATIVE_SIDE ? "inside"
                                                                          : (tc.side == CGAL::ON_POSITIVE_SIDE ? "outside" : "on Σ")}};
      });
    }
  }
  finish_verdict(v, tally, sample);
  return v;
}

Check lemma_6_4() {
  Check c;
  c.id = "lem-6.4";
  c.reference = "Lemma 6.4";
  c.lines = "7330-7363";
  c.statement = "ε < 1/3, x ∈ ∂Σ_δ with δ > 9ε², τ a Delaunay n-simplex containing x, c its circumcentre ⇒ c and x "
                "on the same side of Σ";
  c.measures = "points x = p ± kε²f(p)n_p (k = 12, 20) with δ_x certified in (9ε², 1); the Delaunay cell of p's star "
               "holding x (exact); ground-truth sides of its circumcentre and of x";
  c.run = [c](SampleContext& s) { return run_lemma_6_4(c, s); };
  return c;
}

}  // namespace flowcert::checks
