// Lemma 3.16 (thesis.txt lines 4282-4321): "Let x be a point on the boundary of S_δ. The angle
// α that v_P(x) makes with x̌ − x is bounded by arccos((2δ(1−ε−δ) − ε²)/(2(1−δ)(δ+ε))),
// provided that the argument of the arccos is between 0 and 1."
//
// Measured at rational probe points x inside S near ∂S_δ for δ ∈ [ε², 10ε²]: x lies on ∂S_{δ_x}
// with δ_x = s(x)/f(x̂) (Lemma 3.14), known as a certified enclosure, and the bound is evaluated
// over that enclosure; v_P(x) is exact.
#include "flowcert/proofs/checks/pole_angles.h"

namespace flowcert::checks {

static Verdict run_lemma_3_16(const Check& check, SampleContext& sample) {
  Verdict v = pole_verdict(check, sample, Rational(1), "1 (an ε-sample)", true);
  if (!sample.surface()) return needs_surface(v);
  v.quantity = "max ∠(v_P(x), x̌ − x) − bound(δ_x, ε), degrees, x ∈ ∂S_δ";
  const Ival eps(sample.epsilon_rational());
  const Ival to_degrees = Ival(180) / certified::pi();
  InstanceTally tally(Bound::AtMost);
  for (std::size_t i = 0; i < sample.boundary_probes().size(); ++i) {
    const BoundaryProbe& b = sample.boundary_probes()[i];
    const Ival& d = b.delta;
    const Ival arg = (Ival(2) * d * (Ival(1) - eps - d) - eps * eps) / (Ival(2) * (Ival(1) - d) * (d + eps));
    const auto lo = compare(arg, Bound::AtLeast, Ival(0)), hi = compare(arg, Bound::AtMost, Ival(1));
    if (!lo || !hi || !*lo || !*hi) {
      tally.skip("arccos argument not certainly in [0, 1]");
      continue;
    }
    if (b.gradient.critical()) {
      tally.skip("v_P(x) = 0");
      continue;
    }
    const auto inward = difference(b.truth.centre, to_ival(b.x));
    const Ival alpha = angle_degrees(to_ival(b.gradient.vector), inward);
    nlohmann::json w{{"probe", i}, {"x", point_json(b.x)}, {"delta_x", interval_json(d)},
                     {"alpha_degrees", interval_json(alpha)}, {"v_P", point_json(b.gradient.vector)}};
    tally.record(alpha - acos(arg) * to_degrees, Ival(0), w);
  }
  v.bound = 0;
  finish_verdict(v, tally, sample);
  return v;
}

Check lemma_3_16() {
  Check c;
  c.id = "lem-3.16";
  c.reference = "Lemma 3.16";
  c.lines = "4282-4321";
  c.statement = "x ∈ ∂S_δ ⇒ ∠(v_P(x), x̌ − x) ≤ arccos((2δ(1−ε−δ) − ε²)/(2(1−δ)(δ+ε))) when the argument is in [0, 1]";
  c.measures = "exact v_P at probe points on ∂S_{δ_x}, δ_x ∈ [ε², 10ε²] certified";
  c.run = [c](SampleContext& s) { return run_lemma_3_16(c, s); };
  return c;
}

}  // namespace flowcert::checks
