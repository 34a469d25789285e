// Theorem 3.12 (thesis.txt lines 4061-4068): "Let P be an ε-sample of a surface Σ for ε ≤ 1/5.
// Let c be a critical point of h_P and let p be any point in A_P(c). Then c is a medial axis
// critical point if and only if both of the angles ∠(c − p, ν⁺_p) and ∠(c − p, ν⁻_p) are
// greater than 70 degrees."
//
// Encoded as stated. Corollaries 3.9 and 3.11, from which the text derives it, give the
// opposite pairing (surface critical points have both angles ≥ 70°, medial-axis ones one angle
// < 60°); that reading is measured too (measured.surface_reading) and is what `flowcert
// classify` implements. docs/errata.md records the statement as refuted.
#include "flowcert/proofs/checks/pole_angles.h"

namespace flowcert::checks {

/// Both readings over the same pairs (c, p), measured once per sample: the printed one
/// (c medial ⇔ both angles > 70°) and the corrected one (c *surface* ⇔ both angles > 70°, the
/// pairing Corollaries 3.9 and 3.11 give).
struct ClassificationReadings {
  InstanceTally printed{Bound::AtMost}, surface{Bound::AtMost};
  std::size_t undecided = 0;
  nlohmann::json first_surface_violation;
};

static ClassificationReadings measure_readings(SampleContext& sample) {
  ClassificationReadings m;
  auto skip = [&m](const std::string& why) {
    m.printed.skip(why);
    m.surface.skip(why);
  };
  const auto& critical = sample.critical_points();
  const auto& truth = sample.critical_truth();
  for (std::size_t ci = 0; ci < critical.size(); ++ci) {
    if (critical[ci].index == 0) {
      skip("minimum: c = p, no angle");
      continue;
    }
    const CriticalClass kind = truth[ci].kind;
    if (kind != CriticalClass::Surface && !is_medial(kind)) {
      skip("class " + to_string(kind));
      continue;
    }
    for (SiteId p : critical[ci].simplex) {
      const PoleAngles a = pole_angles(sample, critical[ci], p);
      if (!a.negative) {
        skip("no negative pole");
        continue;
      }
      const auto pos = compare(a.positive, Bound::Above, Ival(70));
      const auto neg = compare(*a.negative, Bound::Above, Ival(70));
      const Witness w = [&] {
        nlohmann::json j = pole_witness(sample, ci, p);
        j["angle_positive"] = interval_json(a.positive);
        j["angle_negative"] = interval_json(*a.negative);
        return j;
      };
      // both > 70 is decided false as soon as one is certainly ≤ 70
      std::optional<bool> both;
      if (pos && neg) both = *pos && *neg;
      else if ((pos && !*pos) || (neg && !*neg)) both = false;
      if (!both) {
        ++m.undecided;
        skip("an angle not separated from 70°");
        continue;
      }
      const bool printed_holds = is_medial(kind) == *both;
      const bool surface_holds = (kind == CriticalClass::Surface) == *both;
      m.printed.record_decided(printed_holds, printed_holds ? 0 : 1, w);
      m.surface.record_decided(surface_holds, surface_holds ? 0 : 1, w);
      if (!surface_holds && m.first_surface_violation.is_null()) m.first_surface_violation = w();
    }
  }
  return m;
}

/// `surface_reading`: the verdict of the corrected statement instead of the printed one.
static Verdict run_theorem_3_12(const Check& check, SampleContext& sample, bool surface_reading) {
  Verdict v = pole_verdict(check, sample, Rational(1, 5), "1/5");
  if (!sample.surface()) return needs_surface(v);
  v.quantity = surface_reading ? "instances (c, p) where [c surface] ≠ [both angles > 70°]"
                               : "instances (c, p) where [c medial] ≠ [both angles > 70°]";
  const ClassificationReadings& m =
      sample.shared_result<ClassificationReadings>("thm-3.12.readings", [&] { return measure_readings(sample); });
  v.bound = 0;
  finish_verdict(v, surface_reading ? m.surface : m.printed, sample);
  if (!surface_reading)
    v.measured["surface_reading"] = {{"statement", "c is a surface critical point iff both angles > 70°"},
                                     {"instances", m.surface.instances()},
                                     {"violations", m.surface.violated()},
                                     {"first_violation", m.first_surface_violation},
                                     {"check", "thm-3.12-corrected"}};
  v.measured["angles_not_separated_from_70"] = m.undecided;
  return v;
}

Check theorem_3_12() {
  Check c;
  c.id = "thm-3.12";
  c.reference = "Theorem 3.12";
  c.lines = "4061-4068";
  c.statement = "ε ≤ 1/5, p ∈ A_P(c) ⇒ (c is a medial axis critical point ⇔ ∠(c − p, ν⁺_p) > 70° and ∠(c − p, ν⁻_p) > 70°)";
  c.measures = "the equivalence at every critical point of index ≥ 1 and p ∈ A_P(c), ground-truth class";
  c.run = [c](SampleContext& s) { return run_theorem_3_12(c, s, false); };
  return c;
}

// The classes swapped (docs/errata.md, thm-3.12): what Corollaries 3.9 and 3.11 imply.
Check theorem_3_12_corrected() {
  return corrected_check(theorem_3_12(), "Theorem 3.12 (classes swapped, from Corollaries 3.9 and 3.11)",
                         "ε ≤ 1/5, p ∈ A_P(c) ⇒ (c is a surface critical point ⇔ ∠(c − p, ν⁺_p) > 70° and "
                         "∠(c − p, ν⁻_p) > 70°)",
                         [](const Check& c, SampleContext& s) { return run_theorem_3_12(c, s, true); });
}

}  // namespace flowcert::checks
