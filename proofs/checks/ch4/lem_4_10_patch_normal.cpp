// Lemma 4.10 (thesis.txt lines 4875-4892): "For any 0 < ρ < 1, there exists ε0 such that if P is
// an (ε, δ)-sample of Σ with ε ≤ ε0 and δ = ρε, then for any x ∈ Sm(c), the stable manifold of a
// surface 2-saddle c, the acute angle between n_p, where p is a closest sample point to x, and
// n_t, the normal direction of the patch triangle t ⊂ Sm(c) that contains x and has p as a
// vertex, is at most arcsin(sin(1.23ε) / (2 sin(½ arcsin(ρ/2.46)))) = O(ε/ρ)."
//
// Measured in R³ on Sm(c) (Inflow, algorithms/manifolds/stable_manifold_3.h) of every surface 2-saddle c
// (ground truth class): every patch triangle t (a 2-dimensional piece in a Voronoi cell V_p,
// whose points all have p as a closest sample point) must have p as a vertex, exactly once —
// the structure the statement names (measured.patch_structure; a failure is `violated`) — and
// the certified acute angle ∠(n_t, n_p) (n_t exact from t's vertices, n_p at p̂) is compared with
// the formula at ε = the certified ε of P and ρ = δ/ε with δ the certified lower spacing bound.
// At most 2000 saddles are measured (evenly spread; measured.surface_2_saddles_measured).
// The statement has no numeric hypothesis — it asserts the bound only below an unspecified ε0 —
// so an angle above the formula on one sample is reported (`inconclusive`, with the measured
// angle), never `violated`; within the formula it `holds` for this sample.
#include "flowcert/proofs/checks/chapter4_local.h"
#include "flowcert/proofs/checks/flow_complex_common.h"

namespace flowcert::checks {

/// Sm(c) is computed for at most this many surface 2-saddles (a few seconds on the torus).
constexpr std::size_t kSaddleBudget = 2000;

static Verdict run_lemma_4_10(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (missing_surface(v, sample)) return v;
  const bool spatial = sample.points().dimension() == 3 && !sample.points().weighted();
  v.hypotheses.push_back({"Σ a surface in R³, P unweighted", "patch triangles: index-2 stable manifolds of 3D sites",
                          "R" + std::to_string(sample.points().dimension()), spatial});
  v.hypotheses.push_back(sample.samples_on_surface());
  v.hypotheses.push_back(sample.general_position());
  const Rational eps_q = sample.epsilon_rational();
  const double delta = sample.spacing() ? sample.spacing()->delta_lower : 0;
  v.hypotheses.push_back({"(ε, δ)-sample with 0 < ρ = δ/ε < 1", "certified delta_lower > 0",
                          std::to_string(delta), delta > 0 && Rational(delta) < eps_q});
  if (!spatial || !v.hypotheses_met()) {
    finish_verdict(v, InstanceTally(Bound::AtMost), sample);
    return v;
  }
  const Ival eps(eps_q), rho = Ival(Rational(delta)) / eps;
  const Ival argument = sin(Ival(q(123, 100)) * eps) / (Ival(2) * sin(asin(rho / Ival(q(246, 100))) / Ival(2)));
  v.measured["rho"] = interval_json(rho);
  v.measured["arcsin_argument"] = interval_json(argument);
  const std::optional<bool> finite = compare(argument, Bound::AtMost, Ival(1));
  const Ival bound = finite == std::optional<bool>(true) ? asin(argument) * Ival(180) / pi() : Ival(90);
  if (finite != std::optional<bool>(true)) v.measured["bound_note"] = "arcsin argument not ≤ 1: no bound below 90° at this ε, ρ";
  v.quantity = "max acute ∠(n_t, n_p) over patch triangles of surface 2-saddles, degrees";
  InstanceTally angles(Bound::AtMost), structure(Bound::AtMost);
  const auto& critical = sample.critical_points();
  const auto& truth = sample.critical_truth();
  std::vector<std::size_t> saddles;
  for (std::size_t ci = 0; ci < critical.size(); ++ci) {
    if (critical[ci].index != 2) continue;
    if (truth[ci].kind == CriticalClass::Surface) saddles.push_back(ci);
    if (truth[ci].kind == CriticalClass::Undecided) angles.skip("class undecided");
  }
  // the budget: Inflow for at most kSaddleBudget saddles, spread evenly over their order
  const std::size_t measured = std::min(saddles.size(), kSaddleBudget);
  for (std::size_t j = 0; j < measured; ++j) {
    const std::size_t ci = saddles[j * saddles.size() / measured];
    const StableManifold3& sm = sample.stable_manifold_3(critical[ci].simplex);
    for (std::size_t k = 0; k < sm.pieces.size(); ++k) {
      const StablePiece3& t = sm.pieces[k];
      if (t.dimension != 2) continue;
      const Witness about = [&, ci, k] {
        nlohmann::json w = critical_witness(sample, ci);
        w["piece"] = k;
        w["cell"] = site_list(t.face);
        nlohmann::json vs = nlohmann::json::array();
        for (const ExactPoint& x : t.polygon) vs.push_back(point_json(x));
        w["patch_triangle"] = vs;
        return w;
      };
      std::size_t at_site = t.polygon.size();
      int hits = 0;
      if (t.face.size() == 1) {
        const ExactPoint p = sample.points().exact_point(t.face[0]);
        for (std::size_t j = 0; j < t.polygon.size(); ++j)
          if (t.polygon[j] == p) at_site = j, ++hits;
      }
      structure.record_decided(hits == 1, hits, about);
      if (hits != 1 || t.polygon.size() < 3) continue;
      const std::size_t m = t.polygon.size();
      const ExactPoint& p = t.polygon[at_site];
      const ExactPoint a = minus(t.polygon[(at_site + 1) % m], p), b = minus(t.polygon[(at_site + m - 1) % m], p);
      const ExactPoint normal{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
      if (squared_length(normal) == 0) {
        angles.skip("degenerate patch triangle");
        continue;
      }
      const Ival angle = line_angle_degrees(to_ival(normal), sample.site_truth(t.face[0]).normal);
      angles.record(angle, bound, [&] {
        nlohmann::json w = about();
        w["angle_degrees"] = interval_json(angle);
        w["bound_degrees"] = interval_json(bound);
        return w;
      });
    }
  }
  v.measured["surface_2_saddles"] = saddles.size();
  v.measured["surface_2_saddles_measured"] = measured;
  v.bound = surfaces::upper_double(bound);
  finish_verdict(v, angles, sample);
  if (v.status == Status::Violated) {
    v.status = Status::Inconclusive;
    v.detail = std::to_string(angles.violated()) + " of " + std::to_string(angles.instances()) +
               " patch triangles exceed the formula at ε = " + std::to_string(eps_q.get_d()) +
               "; the statement claims it only for ε ≤ an unspecified ε0, so no sample refutes it";
  } else if (v.status == Status::Holds) {
    v.detail += " (within the formula at this ε; the statement claims it for ε ≤ an unspecified ε0)";
  }
  structure.finish_secondary(v, "patch_structure", "patch triangles in V_p without exactly one vertex p (must be 0)");
  return v;
}

Check lemma_4_10() {
  Check c;
  c.id = "lem-4.10";
  c.reference = "Lemma 4.10";
  c.lines = "4875-4892";
  c.statement = "0 < ρ < 1: ∃ ε0, (ε, ρε)-sample, ε ≤ ε0, c a surface 2-saddle, t ⊂ Sm(c) a patch triangle with vertex p ⇒ "
                "∠(n_t, n_p) ≤ arcsin(sin(1.23ε)/(2 sin(½ arcsin(ρ/2.46))))";
  c.measures = "R³: Inflow's Sm(c) of every surface 2-saddle; patch structure exact, the angle certified against the formula (reported, ∃ ε0)";
  c.run = [c](SampleContext& s) { return run_lemma_4_10(c, s); };
  return c;
}

}  // namespace flowcert::checks
