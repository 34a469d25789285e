// Theorem 4.6 (thesis.txt lines 4764-4768): "The output of the algorithm Reconstruct lies in Σ^O_M
// and the latter itself is contained in Σ_{3ε²}." (Σ^O_M: the closed volume between the cone
// envelopes Σ_M and Σ_O, lines 4758-4760; the envelopes: lines 4724-4739.)
//
// Hypotheses: the theorem states none; its proof rests on Lemmas 4.2, 4.4 and 4.5, Lemma 4.4 stated
// for ε ≤ 0.05 — so ε ≤ 0.05 (certified ε of P), P ⊂ Σ (start_cone_verdict), general position,
// and the inner medial axis critical points determined (Reconstruct's Σ̃ is built from the
// ground-truth classes, as thm-4.1 and thm-4.23 take it), unweighted P.
//
// Measured (cone_envelope.h: the fibre description of Σ^O_M and the certified first hit):
//  • main tally, "the output lies in Σ^O_M": Σ̃ (R²: the planar Reconstruct's curve,
//    chapter45_common.h; R³: sample_sigma_tilde_3) at its exact vertices, edge midpoints and (R³)
//    triangle centroids x: with x̂, s(x) certified by the ground truth, s(x)/λ*(x̂) ≤ 1 on x's side
//    (λ*_O outside S, λ*_M inside; x on Σ: 0). Finitely many points of Σ̃: a point outside is a
//    counterexample, the others are evidence.
//  • measured.neighbourhood_in_tubular, "Σ^O_M ⊂ Σ_{3ε²}": on the ~3000 certified fibres of
//    lem-4.5 (both sides) λ*/(3ε²f(y)) ≤ 1; a fibre with no envelope point within the reach is a
//    counterexample (Σ^O_M reaches past f(y) there). It can make the verdict `violated`.
// A point whose first hit is undecided is skipped and counted (measured.not_applicable).
#include "flowcert/proofs/checks/chapter45_common.h"
#include "flowcert/proofs/checks/cone_envelope.h"
#include "flowcert/proofs/checks/reconstruction_guarantees.h"

#include <chrono>

namespace flowcert::checks {

static Verdict run_theorem_4_6(const Check& check, SampleContext& sample) {
  Verdict v;
  if (!start_cone_verdict(v, check, sample)) return v;
  v.quantity = "max s(x)/λ*(x̂) over vertices, edge midpoints, centroids x of Reconstruct's Σ̃ (λ*_O outside, λ*_M inside)";
  v.hypotheses.push_back({"P unweighted", "Reconstruct's Σ̃ of unweighted sites", sample.points().weighted() ? "weighted" : "unweighted",
                          !sample.points().weighted()});
  v.hypotheses.push_back(sample.general_position());
  v.hypotheses.push_back(classes_decided(sample));
  InstanceTally inside(Bound::AtMost), tubular(Bound::AtMost);
  if (!v.hypotheses_met()) {
    finish_verdict(v, inside, sample);
    return v;
  }
  const auto start = std::chrono::steady_clock::now();
  const ConeEnvelope& envelope = sample_cone_envelope(sample);
  std::optional<topology::SimplicialComplex> output;
  std::string why_not;
  if (sample.points().dimension() == 2) {
    const std::optional<std::vector<bool>> inner = inner_by_truth(sample);
    if (inner) output = sample_reconstruction(sample, *inner).surface;
    else why_not = "a critical point's class is undecided: Σ̃ not determined";
  } else {
    const SampleSigmaTilde& tilde = sample_sigma_tilde_3(sample);
    if (tilde.surface) output = *tilde.surface;
    else why_not = tilde.why_not;
  }
  if (output) judge_output_in_cone_neighbourhood(*output, envelope, inside);
  v.bound = 1;
  finish_verdict(v, inside, sample);
  if (!output) {
    if (v.status == Status::Holds) v.status = Status::Inconclusive;
    v.detail = why_not;
  } else {
    v.measured["output"] = {{"vertices", output->vertex_count()}, {"f_vector", output->f_vector()}};
  }
  v.measured["output_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const EnvelopeFibres& fibres = sample_envelope_fibres(sample);
  const Ival three_eps2 = Ival(3) * Ival(envelope.eps()) * Ival(envelope.eps());
  for (const EnvelopeFibre& e : fibres.fibres)
    for (int side : {+1, -1}) {
      const FirstHit& h = side > 0 ? e.outer : e.inner;
      const Witness w = [&] {
        nlohmann::json j{{"y", point_json(e.fibre.y)}, {"f_y", interval_json(e.fibre.f)}, {"side", side},
                         {"searched_to", h.searched.get_d()}};
        if (h.kind == FirstHit::Kind::Hit) j["lambda_star"] = interval_json(h.lambda);
        if (h.site) j["cone_site"] = h.site->value();
        return j;
      };
      if (h.kind == FirstHit::Kind::Undecided) {
        tubular.skip("first hit undecided");
        continue;
      }
      if (h.kind == FirstHit::Kind::None) {
        tubular.record_decided(false, 1e9, w);  // no envelope point within the reach (value shown as 1e9)
        continue;
      }
      tubular.record(h.lambda / (three_eps2 * e.fibre.f), Ival(1), w);
    }
  tubular.finish_secondary(v, "neighbourhood_in_tubular", "max λ*/(3ε²f(y)) on certified normal fibres of Σ (Σ^O_M ⊂ Σ_{3ε²})");
  v.measured["fibres"] = fibres.fibres.size();
  v.measured["fibre_seconds"] = fibres.seconds;
  return v;
}

Check theorem_4_6() {
  Check c;
  c.id = "thm-4.6";
  c.reference = "Theorem 4.6";
  c.lines = "4764-4768";
  c.statement = "Reconstruct's output Σ̃ lies in the cone neighbourhood Σ^O_M, and Σ^O_M ⊂ Σ_{3ε²} (proof needs ε ≤ 0.05)";
  c.measures = "Σ̃'s vertices, edge midpoints, centroids: −λ*_M(x̂) ≤ s(x) ≤ λ*_O(x̂); certified normal fibres: λ* ≤ 3ε²f(y)";
  c.run = [c](SampleContext& s) { return run_theorem_4_6(c, s); };
  return c;
}

}  // namespace flowcert::checks
