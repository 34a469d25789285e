// Proposition 6.2 (thesis.txt lines 7216-7250): "Let P be a set of points in Rⁿ and let x be a
// point in a Delaunay n-simplex τ ∈ Del P. Let B be the ball circumscribing τ and let B′ be an
// arbitrary empty ball. Then π_B(x) ≤ π_B′(x)."
//
// Measured exactly, on any point set (no surface needed): x = exact random rational points of
// random Delaunay cells τ; B′ = the circumballs of the Delaunay cells sharing a vertex with τ and
// the smallest circumballs of its Gabriel edges (both empty: the first by the Delaunay property,
// the second by the Gabriel test; each B′ is verified empty against every site before it counts).
// The instance holds iff π_B(x) − π_B′(x) ≤ 0, an exact rational sign. `tamper_prop_6_2_ball`
// lets tests take B from another simplex than τ (a constructed counterexample: the check must
// then say `violated`, τ's own circumball being among the B′). Cost is bounded: #τ·#B′·|P| ≤ 2·10⁶
// power evaluations for the emptiness verification.
#include "flowcert/proofs/surfaces/random_samples.h"
#include "flowcert/proofs/checks/testing/doctors.h"
#include "flowcert/proofs/checks/wrap_common.h"

#include <algorithm>

namespace flowcert::checks {

namespace {
std::function<Simplex(const Simplex&)>& ball_doctor() {
  static std::function<Simplex(const Simplex&)> d;
  return d;
}
}  // namespace

void testing::tamper_prop_6_2_ball(std::function<Simplex(const Simplex&)> doctor) { ball_doctor() = std::move(doctor); }

static Verdict run_proposition_6_2(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  const PointSet& points = sample.points();
  v.hypotheses = {{"P unweighted", "weights 0", points.weighted() ? "weighted" : "unweighted", !points.weighted()}};
  v.quantity = "sign of π_B(x) − π_B′(x) (≤ 0), exact";
  v.bound = 0;
  InstanceTally tally(Bound::AtMost);
  if (points.weighted()) {
    finish_verdict(v, tally, sample);
    return v;
  }
  const Kernel& kernel = sample.kernel();
  const int n = points.dimension();
  std::vector<Simplex> cells;
  for (const DelaunayComplex::Cell& c : sample.complex().finite_cells()) {
    std::vector<SiteId> s;
    for (int k = 0; k <= n; ++k) s.emplace_back(c[static_cast<std::size_t>(k)]);
    cells.emplace_back(s);
  }
  SampleRandom random(sample.options().seed * 104729 + 3);
  auto empty = [&](const ExactPoint& centre, const Rational& r2) {
    for (std::uint32_t i = 0; i < points.size(); ++i)
      if (kernel.power(SiteId(i), centre) < r2) return false;
    return true;
  };
  const std::size_t max_balls = 12;
  const std::size_t taus = std::max<std::size_t>(
      2, std::min<std::size_t>({cells.size(), 40, 2000000 / (max_balls * std::max<std::size_t>(points.size(), 1))}));
  std::size_t rejected = 0;
  for (std::size_t t = 0; t < taus; ++t) {
    const Simplex& tau = cells[static_cast<std::size_t>(random.next() % cells.size())];
    const Simplex ball_of = ball_doctor() ? ball_doctor()(tau) : tau;
    const ExactPoint z = kernel.weighted_circumcenter(ball_of);
    const Rational r2 = kernel.circumcenter_power(ball_of);
    std::vector<Rational> w;
    Rational total(0);
    for (int k = 0; k <= n; ++k) {
      w.emplace_back(static_cast<long>(1 + random.next() % 1000));
      total += w.back();
    }
    ExactPoint x(static_cast<std::size_t>(n), Rational(0));
    for (int k = 0; k <= n; ++k)
      for (int a = 0; a < n; ++a) x[a] += w[k] / total * points.exact(tau[k], a);
    auto power_of = [&](const ExactPoint& c, const Rational& rr) {
      Rational p = -rr;
      for (int a = 0; a < n; ++a) p += (x[a] - c[a]) * (x[a] - c[a]);
      return p;
    };
    const Rational pi_b = power_of(z, r2);
    // Candidate empty balls: τ's own circumball, circumballs of cells sharing a vertex with τ, and
    // the diametral balls of τ's edges (max_balls in all).
    std::vector<std::pair<ExactPoint, Rational>> balls;
    balls.emplace_back(kernel.weighted_circumcenter(tau), kernel.circumcenter_power(tau));
    for (SiteId v0 : tau)
      for (std::uint32_t ci : sample.complex().star(v0)) {
        if (balls.size() + static_cast<std::size_t>(n * (n + 1) / 2) >= max_balls) break;
        const auto& c = sample.complex().finite_cells()[ci];
        std::vector<SiteId> s;
        for (int k = 0; k <= n; ++k) s.emplace_back(c[static_cast<std::size_t>(k)]);
        balls.emplace_back(kernel.weighted_circumcenter(Simplex(s)), kernel.circumcenter_power(Simplex(s)));
      }
    for (int i = 0; i <= n; ++i)
      for (int j = i + 1; j <= n; ++j) {
        const Simplex e{tau[i], tau[j]};
        balls.emplace_back(kernel.weighted_circumcenter(e), kernel.circumcenter_power(e));
      }
    for (const auto& [c, rr] : balls) {
      if (!empty(c, rr)) {
        ++rejected;
        continue;
      }
      const Rational diff = pi_b - power_of(c, rr);
      tally.record_decided(diff <= 0, diff.get_d(), [&, c = c, rr = rr] {
        return nlohmann::json{{"tau", site_list(tau)}, {"x", point_json(x)}, {"B_centre", point_json(z)},
                              {"B_radius2", to_exact_string(r2)}, {"Bprime_centre", point_json(c)},
                              {"Bprime_radius2", to_exact_string(rr)}, {"difference", to_exact_string(diff)}};
      });
    }
  }
  v.measured["candidate_balls_not_empty"] = rejected;
  finish_verdict(v, tally, sample);
  return v;
}

Check proposition_6_2() {
  Check c;
  c.id = "prop-6.2";
  c.reference = "Proposition 6.2";
  c.lines = "7216-7250";
  c.statement = "x in a Delaunay n-simplex τ with circumball B, B′ any empty ball ⇒ π_B(x) ≤ π_B′(x)";
  c.measures = "exact signs at random points of 40 random Delaunay cells against verified-empty balls (circumballs of "
               "nearby cells, diametral balls of τ's edges)";
  c.needs_surface = false;
  c.run = [c](SampleContext& s) { return run_proposition_6_2(c, s); };
  return c;
}

}  // namespace flowcert::checks
