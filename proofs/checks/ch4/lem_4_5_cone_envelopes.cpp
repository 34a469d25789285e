// Lemma 4.5 (thesis.txt lines 4740-4744): "The surface Σ is homeomorphic to both Σ_M and Σ_O. Both
// cone envelopes divide R³ into a bounded and an unbounded component. The bounded component of the
// inner cone envelope and the unbounded component of the outer cone envelope are flow-tight under
// the flow φ_P." (Σ_O, Σ_M: lines 4724-4739; cones O_p, M_p with θ = π/2 − 1.1ε, line 4630.)
//
// Hypotheses: the statement has none of its own; its proof rests on Lemma 4.3 (onto) and Lemma 4.4
// (Σ_O ∩ M = ∅), both stated for ε ≤ 0.05 — so ε ≤ 0.05 (certified ε of P) and P ⊂ Σ.
//
// Measured (cone_envelope.h: the fibre description and the certified first hit):
//  • main tally, the homeomorphism on the fibres: on ~3000 certified normal fibres over a parameter
//    grid of Σ, both sides, the first hit λ* of ∇ (∆) must exist within the reach f(y): the value
//    λ*/f(y) < 1; a fibre with no hit within the reach refutes "π₊ onto" (Lemma 4.3 route) and so
//    the homeomorphism π₊: Σ_O → Σ of the proof; injectivity holds by the definition of Σ_O (one
//    first point per fibre), so on the fibres π₊ is a bijection. Finitely many fibres: evidence,
//    not a proof of continuity or of the inverse's continuity.
//  • measured.lemma_4_4_route: λ*/(3ε²f(y)) ≤ 1 on the same fibres (the proof's Σ_O ⊂ Σ_{3ε²}, so
//    Σ_O ∩ M = ∅); reported, a failure alone does not refute Lemma 4.5 (thm-4.6 decides it).
//  • measured.flow_tight_outer / flow_tight_inner, the flow-tightness: rational probes x on the
//    fibres just beyond the envelopes — x ≈ y + (5/4)λ*_O n (certified s(x) > λ*_O(x̂)) and
//    x ≈ y − (5/4)λ*_M n (certified s(x) < −λ*_M(x̂)) — each traced exactly (algorithms/flow/flow.h,
//    at most 400 pieces); every piece's midpoint and end (for a piece to infinity: the points at
//    1/64, 1/4, 1, 4 times the start's offset from the driver beyond the start) must stay in the
//    component: beyond Σ_O (unbounded component), resp. beyond Σ_M (bounded component). A point
//    certainly back between the envelopes, or across Σ, refutes the lemma; an undecided position
//    is an undecided instance. `options().traced_lines` probes per side, spread over the fibres.
//    Points between the examined ones are not covered.
// The two components themselves (Jordan-Brouwer for the closed surface Σ_O ≅ Σ) are not measured
// separately: the fibre description is what the flow-tightness test uses.
//
// Which component is flow-tight for Σ_O: the statement says the unbounded one, the proof's last
// sentence says "the bounded component has to be flow-tight". By Lemma 4.2 the flow on O_p points
// into conv O_p, i.e. away from Σ into the outer medial ball, so flow crosses Σ_O outward: the
// unbounded component is flow-tight, the bounded one is not (a flow line from Σ leaves through
// Σ_O). The statement is encoded as printed (docs/errata.md, lem-4.5-proof-component);
// measured.proof_component traces lines from points between Σ and Σ_O next to surface saddles
// and counts those that leave the bounded component (reported only).
#include "flowcert/proofs/checks/cone_envelope.h"

#include <tuple>

namespace flowcert::checks {

namespace {

const char* kind_name(FirstHit::Kind k) {
  return k == FirstHit::Kind::Hit ? "hit" : k == FirstHit::Kind::None ? "no hit within the reach" : "undecided";
}

nlohmann::json fibre_witness(const EnvelopeFibre& e, int side) {
  const FirstHit& h = side > 0 ? e.outer : e.inner;
  nlohmann::json w{{"y", point_json(e.fibre.y)}, {"normal", point_json(e.fibre.normal)}, {"f_y", interval_json(e.fibre.f)},
                   {"side", side > 0 ? "outer (∇, +n)" : "inner (∆, −n)"}, {"first_hit", kind_name(h.kind)},
                   {"searched_to", h.searched.get_d()}, {"cones_examined", h.candidates}};
  if (h.kind == FirstHit::Kind::Hit) w["lambda_star"] = interval_json(h.lambda);
  if (h.site) w["cone_site"] = h.site->value();
  if (!h.why.empty()) w["why"] = h.why;
  return w;
}

/// Points of a traced piece that are examined: midpoint and end; for a piece to infinity, the
/// points start + k(start − driver), k = 1/64, 1/4, 1, 4.
std::vector<std::pair<ExactPoint, std::string>> examined_points(const FlowPiece& piece) {
  std::vector<std::pair<ExactPoint, std::string>> out;
  const std::size_t n = piece.start.size();
  if (piece.end.empty()) {
    for (const Rational& k : {Rational(1, 64), Rational(1, 4), Rational(1), Rational(4)}) {
      ExactPoint x(n);
      for (std::size_t a = 0; a < n; ++a) x[a] = piece.start[a] + k * (piece.start[a] - piece.driver[a]);
      out.emplace_back(std::move(x), "unbounded piece at k = " + to_exact_string(k));
    }
    return out;
  }
  ExactPoint m(n);
  for (std::size_t a = 0; a < n; ++a) m[a] = (piece.start[a] + piece.end[a]) / 2;
  out.emplace_back(std::move(m), "midpoint");
  out.emplace_back(piece.end, "end");
  return out;
}

/// The proof's last sentence (bounded component of R³∖Σ_O flow-tight), measured, reported only:
/// next to up to 10 surface critical points c of index n − 1 (the unstable direction is along the
/// normal), the rational x ≈ ĉ + ½λ*_O(ĉ)n(ĉ) (certified outside S and strictly inside Σ^O_M, so in
/// the bounded component) is traced; a line reaching a point certainly beyond Σ_O leaves it.
nlohmann::json bounded_component_escapes(SampleContext& sample, const ConeEnvelope& envelope) {
  const auto& critical = sample.critical_points();
  const auto& truth = sample.critical_truth();
  const int n = sample.points().dimension();
  std::size_t traced = 0, escaped = 0;
  nlohmann::json first;
  for (std::size_t i = 0; i < critical.size() && traced < 10; ++i) {
    if (truth[i].kind != CriticalClass::Surface || critical[i].index != n - 1) continue;
    const GroundTruth g = sample.truth_at(critical[i].location);
    const Fibre fibre = envelope.fibre_of(g);
    const FirstHit outer = envelope.first_hit(fibre, +1);
    if (outer.kind != FirstHit::Kind::Hit) continue;
    const ExactPoint x = surfaces::midpoint(along(fibre.y, outer.lambda / Ival(2), fibre.normal));
    const EnvelopePosition at = envelope.locate(x);
    if (at.kind != EnvelopePosition::Kind::Within || at.side <= 0) continue;
    ++traced;
    const FlowLine line = trace_flow(sample.kernel(), sample.complex(), x, 400);
    bool left = false;
    for (std::size_t k = 0; k < line.pieces.size() && !left; ++k)
      for (const auto& [z, where] : examined_points(line.pieces[k]))
        if (envelope.locate(z).kind == EnvelopePosition::Kind::BeyondOuter) {
          left = true;
          if (first.is_null())
            first = {{"critical_point", i}, {"x", point_json(x)}, {"piece", k}, {"at", where}, {"z", point_json(z)}};
          break;
        }
    escaped += left;
  }
  return {{"claim", "proof, lines 4755-4756: the bounded component of R³∖Σ_O is flow-tight (the statement says unbounded)"},
          {"lines_from_bounded_component", traced},
          {"lines_leaving_it", escaped},
          {"first_leaving", first},
          {"note", "reported only: a line leaving refutes the proof's sentence, not the statement (docs/errata.md, lem-4.5-proof-component)"}};
}

}  // namespace

static Verdict run_lemma_4_5(const Check& check, SampleContext& sample) {
  Verdict v;
  if (!start_cone_verdict(v, check, sample)) return v;
  v.quantity = "max λ*/f(y) over certified normal fibres y ± λn(y) of Σ, λ* the first hit of ∇ (∆) (< 1: within the reach)";
  const EnvelopeFibres& fibres = sample_envelope_fibres(sample);
  const ConeEnvelope& envelope = sample_cone_envelope(sample);
  const Ival three_eps2 = Ival(3) * Ival(envelope.eps()) * Ival(envelope.eps());
  InstanceTally onto(Bound::Below), route(Bound::AtMost);
  std::size_t undecided = 0, unordered = 0;
  for (const EnvelopeFibre& e : fibres.fibres)
    for (int side : {+1, -1}) {
      const FirstHit& h = side > 0 ? e.outer : e.inner;
      unordered += h.kind == FirstHit::Kind::Hit && !h.site;
      const Witness w = [&] { return fibre_witness(e, side); };
      if (h.kind == FirstHit::Kind::None) {
        onto.record_decided(false, 1, w);  // no point of the envelope over y: π₊ not onto
        continue;
      }
      if (h.kind == FirstHit::Kind::Undecided) {
        ++undecided;
        onto.skip("first hit undecided");
        continue;
      }
      onto.record(h.lambda / e.fibre.f, Ival(1), w);
      route.record(h.lambda / (three_eps2 * e.fibre.f), Ival(1), w);
    }
  v.bound = 1;
  finish_verdict(v, onto, sample);
  v.measured["fibres"] = fibres.fibres.size();
  v.measured["fibre_seconds"] = fibres.seconds;
  v.measured["injective"] = "by the definition of Σ_O, Σ_M: one first point per fibre";
  // two cones' hits whose enclosures overlap: λ* is still enclosed (the minimum of enclosures),
  // only the cone that realises it is not named
  v.measured["hits_with_unordered_cones"] = unordered;
  {  // reported only: the route's status does not touch the verdict (a failure is Lemma 4.4's / Thm 4.6's)
    const Status main = v.status;
    const std::string detail = v.detail;
    route.finish_secondary(v, "lemma_4_4_route", "max λ*/(3ε²f(y)) on the fibres (the proof's Σ_O ⊂ Σ_{3ε²}; reported only)");
    v.status = main;
    v.detail = detail;
  }

  // flow-tightness of the unbounded component of R³∖Σ_O and the bounded component of R³∖Σ_M
  const std::size_t per_side = std::max<std::size_t>(1, sample.options().traced_lines);
  std::size_t traced = 0, pieces = 0;
  for (int side : {+1, -1}) {
    InstanceTally tight(Bound::AtMost);
    const auto wanted = side > 0 ? EnvelopePosition::Kind::BeyondOuter : EnvelopePosition::Kind::BeyondInner;
    const std::size_t stride = std::max<std::size_t>(1, fibres.fibres.size() / per_side);
    std::size_t lines = 0;
    for (std::size_t i = 0; i < fibres.fibres.size() && lines < per_side; i += stride) {
      const EnvelopeFibre& e = fibres.fibres[i];
      const FirstHit& h = side > 0 ? e.outer : e.inner;
      if (h.kind != FirstHit::Kind::Hit) {
        tight.skip("no certain first hit on the probe's fibre");
        continue;
      }
      const Ival t = Ival(side) * Ival(Rational(5, 4)) * h.lambda;
      const ExactPoint x = surfaces::midpoint(along(e.fibre.y, t, e.fibre.normal));
      const EnvelopePosition start = envelope.locate(x);
      if (start.kind != wanted) {
        tight.skip("probe not certainly beyond the envelope");
        continue;
      }
      ++lines;
      FlowLine line = trace_flow(sample.kernel(), sample.complex(), x, 400);
      apply_lemma_4_5_doctor(line, x);
      for (std::size_t k = 0; k < line.pieces.size(); ++k) {
        ++pieces;
        for (const auto& examined : examined_points(line.pieces[k])) {
          // not a structured binding: the witness lambda captures them (C++17 forbids that)
          const auto& z = std::get<0>(examined);
          const auto& where = std::get<1>(examined);
          const EnvelopePosition at = envelope.locate(z);
          const Witness w = [&, k] {
            nlohmann::json j{{"probe", point_json(x)}, {"piece", k}, {"at", where}, {"z", point_json(z)},
                             {"side_of_z", at.side}, {"s", interval_json(at.truth.distance)}};
            if (at.hit.kind == FirstHit::Kind::Hit) j["lambda_star"] = interval_json(at.hit.lambda);
            if (!at.why.empty()) j["why"] = at.why;
            return j;
          };
          if (at.kind == wanted) {
            tight.record_decided(true, 0, w);
          } else if (at.kind == EnvelopePosition::Kind::Undecided) {
            tight.record(Ival(Rational(0), Rational(1)), Ival(Rational(1, 2)), w);  // undecided instance
          } else {
            tight.record_decided(false, 1, w);  // back between the envelopes, or across Σ
          }
        }
      }
    }
    traced += lines;
    tight.finish_secondary(v, side > 0 ? "flow_tight_outer" : "flow_tight_inner",
                           side > 0 ? "flow-line points from beyond Σ_O that are back in the bounded component (0 = stays)"
                                    : "flow-line points from beyond Σ_M that are back in the unbounded component (0 = stays)");
  }
  v.measured["proof_component"] = bounded_component_escapes(sample, envelope);
  v.measured["traced_lines"] = traced;
  v.measured["pieces"] = pieces;
  if (undecided > 0 && v.status == Status::Holds) {
    v.status = Status::Inconclusive;
    v.detail = std::to_string(undecided) + " fibres' first hit undecided";
  }
  return v;
}

Check lemma_4_5() {
  Check c;
  c.id = "lem-4.5";
  c.reference = "Lemma 4.5";
  c.lines = "4740-4744";
  c.statement = "Σ ≅ Σ_M ≅ Σ_O; both envelopes divide R³ into a bounded and an unbounded component; the bounded "
                "component of Σ_M and the unbounded component of Σ_O are flow-tight under φ_P (proof needs ε ≤ 0.05)";
  c.measures = "certified normal fibres: the first hit of ∇, ∆ within the reach (onto); λ*/(3ε²f) reported; exact flow "
               "lines from probes beyond the envelopes stay beyond them";
  c.run = [c](SampleContext& s) { return run_lemma_4_5(c, s); };
  return c;
}

}  // namespace flowcert::checks
