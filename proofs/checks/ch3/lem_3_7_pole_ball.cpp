// Lemma 3.7 (thesis.txt lines 3855-3869): "For any sample point p ∈ P the ball with diameter
// pp⁺ does not contain any critical point c with p ∈ A_P(c). The analogous statement holds for
// the negative pole p⁻." (Open ball; for p⁺ at infinity the open half-space {⟨y − p, ν⁺⟩ > 0}.)
//
// Measured exactly at every critical point c of index ≥ 1 and p ∈ A_P(c): c is outside the open
// ball iff ⟨c − p, c − p±⟩ ≥ 0 (exact rationals); the reported value is ‖c − m‖/ρ (m, ρ the
// ball's centre and radius), which must be ≥ 1.
#include "flowcert/proofs/checks/pole_angles.h"

namespace flowcert::checks {

static Verdict run_lemma_3_7(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  v.hypotheses = {{"P unweighted", "Chapter 3 treats P as unweighted points",
                   sample.points().weighted() ? "weighted" : "unweighted", !sample.points().weighted()},
                  sample.general_position()};
  v.quantity = "min ‖c − m‖/ρ over the balls with diameter pp± (≥ 1: c outside)";
  InstanceTally tally(Bound::AtLeast), half_space(Bound::AtMost);
  const auto& critical = sample.critical_points();
  const int n = sample.points().dimension();
  for (std::size_t ci = 0; ci < critical.size(); ++ci) {
    const CriticalPoint& c = critical[ci];
    if (c.index == 0) continue;  // c = p: nothing to prove
    for (SiteId p : c.simplex) {
      const Poles& poles = sample.poles(p);
      const ExactPoint pp = sample.points().exact_point(p);
      auto ball = [&](const ExactPoint& pole, const char* which) {
        // outside the open ball ⟺ ⟨c − p, c − pole⟩ ≥ 0 (exact sign); ‖c − m‖/ρ only reported
        const bool outside = inner_product_sign(c.location, pp, c.location, pole) != CGAL::NEGATIVE;
        double centre2 = 0, radius2 = 0;
        for (int a = 0; a < n; ++a) {
          const double m = 0.5 * (pp[a].get_d() + pole[a].get_d()), d = c.location[a].get_d() - m;
          const double r = 0.5 * (pp[a].get_d() - pole[a].get_d());
          centre2 += d * d, radius2 += r * r;
        }
        // the double ratio is only displayed; keep it on the side the exact sign decided
        const double ratio = std::sqrt(centre2 / radius2);
        tally.record_decided(outside, outside ? std::max(ratio, 1.0) : std::min(ratio, 1.0), [&] {
          nlohmann::json w = pole_witness(sample, ci, p);
          w["ball"] = which;
          return w;
        });
      };
      if (poles.positive_pole) {
        ball(*poles.positive_pole, "diameter p p+");
      } else {
        const auto u = difference(to_ival(c.location), to_ival(pp));
        half_space.record(dot(u, poles.positive) / sqrt(squared_norm(u)), Ival(0), [&] {
          nlohmann::json w = pole_witness(sample, ci, p);
          w["ball"] = "half-space <y - p, nu+> > 0";
          return w;
        });
      }
      if (poles.negative_pole) ball(*poles.negative_pole, "diameter p p-");
      else tally.skip("no negative pole");
    }
  }
  v.bound = 1;
  finish_verdict(v, tally, sample);
  half_space.finish_secondary(v, "unbounded_cells", "max cos ∠(c − p, ν⁺) for unbounded V_p (≤ 0: outside the half-space)");
  return v;
}

Check lemma_3_7() {
  Check c;
  c.id = "lem-3.7";
  c.reference = "Lemma 3.7";
  c.lines = "3855-3869";
  c.statement = "the open ball with diameter pp⁺ (and pp⁻) contains no critical point c with p ∈ A_P(c)";
  c.measures = "exact sign of ⟨c − p, c − p±⟩ at every critical point of index ≥ 1 and p ∈ A_P(c)";
  c.needs_surface = false;
  c.run = [c](SampleContext& s) { return run_lemma_3_7(c, s); };
  return c;
}

}  // namespace flowcert::checks
