#include "flowcert/proofs/checks/pole_classifier.h"

namespace flowcert::checks {

std::string to_string(PoleLabel label) {
  switch (label) {
    case PoleLabel::Surface: return "surface";
    case PoleLabel::Medial: return "medial-axis";
    case PoleLabel::Undecided: return "undecided";
  }
  return "?";
}

PoleClassification classify_by_poles(SampleContext& sample) {
  PoleClassification out;
  const auto& critical = sample.critical_points();
  out.labels.resize(critical.size(), PoleLabel::Surface);
  out.angle_positive.resize(critical.size());
  out.angle_negative.resize(critical.size());
  for (std::size_t i = 0; i < critical.size(); ++i) {
    const CriticalPoint& c = critical[i];
    if (c.index == 0) continue;
    const SiteId p = c.simplex[0];
    const Poles& poles = sample.poles(p);
    const auto u = difference(to_ival(c.location), to_ival(sample.points().exact_point(p)));
    const Ival a = angle_degrees(u, poles.positive);  // [0°, 180°] for a degenerate pole vector
    out.angle_positive[i] = a;
    std::optional<bool> above_pos = compare(a, Bound::Above, Ival(70)), above_neg = true;
    if (poles.negative_pole) {
      const Ival b = angle_degrees(u, poles.negative);
      out.angle_negative[i] = b;
      above_neg = compare(b, Bound::Above, Ival(70));
    }
    if ((above_pos && !*above_pos) || (above_neg && !*above_neg))
      out.labels[i] = PoleLabel::Medial;
    else if (above_pos && above_neg)
      out.labels[i] = PoleLabel::Surface;
    else
      out.labels[i] = PoleLabel::Undecided;
  }
  return out;
}

}  // namespace flowcert::checks
