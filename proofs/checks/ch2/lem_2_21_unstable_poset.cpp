// Lemma 2.21 (thesis.txt lines 3147-3152): "Let c and c′ be two critical points of the distance
// function h_Q induced by a weighted set of points Q. Then in Sfc_Q, Sm(c) < Sm(c′) if and only
// if c′ ∈ Um(c)."
//
// Measured for unweighted sites in the plane, both sides computed independently and exactly:
// the left from Inflow's stable manifolds (c ∈ cl Sm(c′), the uncovered rim for ∞), the right
// from the exact tracer alone (Um(saddle) = its two flow lines along V(l); Um(site p) = φ(V_p):
// the saddles in V_p, where V_p's Voronoi vertices flow to, ∞ if V_p is unbounded; Um(maximum) =
// {c}). Every pair in either relation is an instance; it holds iff it is in both. Weighted planar
// sites: the right side from Outflow (algorithms/manifolds/unstable_manifold_2.h: V_p swept across
// transversal power edges), an algorithm independent of Inflow.
//
// In R³ (unweighted) the stable side is measured without stable manifolds, through the radial
// flow on V(c) (Lemma 2.6: rel int V(c) flows straight away from c, so a point x ∈ rel int V(c)
// whose flow line ends at c′ puts c + λ(x − c), λ ∈ (0, 1], in Sm(c′): c ∈ cl Sm(c′), i.e.
// Sm(c) < Sm(c′)). Both directions, per examined c: (⇒) exact points of V(c) are traced; each end
// c′ must be in Outflow's Um(c); (⇐) for each c′ ∈ Um(c), Outflow's lineage gives a point of
// rel int V(c) (unstable_witness) whose traced line must end at c′. A pair holds iff both agree.
#include "flowcert/proofs/checks/flow_complex_common.h"
#include "flowcert/proofs/checks/unstable_common.h"

#include <map>
#include <set>

namespace flowcert::checks {

static Verdict run_lemma_2_21_3d(Verdict v, SampleContext& sample) {
  v.hypotheses.push_back(unstable_manifolds_implemented(sample));
  v.quantity = "pairs (c, c′) in exactly one of Sm(c) < Sm(c′) (radial witnesses) and c′ ∈ Um(c) (Outflow) (must be 0)";
  InstanceTally tally(Bound::AtMost);
  if (!unstable_supported(sample)) {  // beyond the 3D budget: hypothesis-unmet, said so
    finish_verdict(v, tally, sample);
    return v;
  }
  VoronoiGeometry3 geometry(sample.kernel(), sample.complex());
  const auto& critical = sample.critical_points();
  std::size_t forward = 0, backward = 0, no_witness = 0;
  auto name = [](const Simplex& s) { return s.size() == 0 ? nlohmann::json("infinity") : site_list(s); };
  for (std::size_t i : examined_critical_points(sample, sample.options().traced_lines)) {
    const CriticalPoint& c = critical[i];
    if (c.index == 3) continue;  // Um = {c}: nothing above it is traced
    const UnstableManifold3& um = sample.unstable_manifold(c.simplex);
    std::set<Simplex> in_um(um.contains.begin(), um.contains.end());
    in_um.erase(c.simplex);
    if (um.contains_infinity) in_um.insert(Simplex());
    auto end_of = [&](const ExactPoint& x) -> std::optional<Simplex> {
      const FlowLine line = trace_flow(sample.kernel(), sample.complex(), x);
      if (line.end == FlowEnd::Infinity) return Simplex();
      if (line.end == FlowEnd::CriticalPoint) return line.critical;
      return std::nullopt;
    };
    // (⇒) Sm(c) < Sm(end) for every traced end of a point of V(c)
    for (const ExactPoint& x : points_of_voronoi_face(geometry, c.simplex, c.location, 2)) {
      const std::optional<Simplex> end = end_of(x);
      if (!end || *end == c.simplex) continue;
      ++forward;
      const bool agree = in_um.count(*end) > 0;
      tally.record_decided(agree, agree ? 0 : 1, [&] {
        return nlohmann::json{{"c", critical_witness(sample, i)}, {"c_prime", name(*end)},
                              {"stable_side_witness", point_json(x)}, {"in_unstable_manifold", false}};
      });
    }
    // (⇐) every c′ ∈ Um(c) has a radial witness
    for (const Simplex& target : in_um) {
      const std::optional<ExactPoint> x = unstable_witness(sample.kernel(), um, target);
      if (!x) {
        ++no_witness;
        tally.skip("c′ ∈ Um(c) without a lineage witness (unbounded pieces)");
        continue;
      }
      ++backward;
      const std::optional<Simplex> end = end_of(*x);
      const bool agree = end && *end == target;
      tally.record_decided(agree, agree ? 0 : 1, [&] {
        return nlohmann::json{{"c", critical_witness(sample, i)}, {"c_prime", name(target)},
                              {"witness", point_json(*x)}, {"witness_flows_to", end ? name(*end) : nlohmann::json("piece limit")}};
      });
    }
  }
  v.measured["stable_side_pairs"] = forward;
  v.measured["unstable_side_pairs"] = backward;
  v.measured["unstable_side_without_witness"] = no_witness;
  v.bound = 0;
  finish_verdict(v, tally, sample);
  return v;
}

static Verdict run_lemma_2_21(const Check& check, SampleContext& sample) {
  Verdict v = chapter2_verdict(check, sample, true);
  if (sample.points().dimension() == 3 && !sample.points().weighted()) return run_lemma_2_21_3d(std::move(v), sample);
  v.hypotheses.push_back(flow_complex_implemented(sample));
  v.quantity = "pairs (c, c′) in exactly one of Sm(c) < Sm(c′) and c′ ∈ Um(c) (must be 0)";
  InstanceTally tally(Bound::AtMost);
  if (sample.points().dimension() != 2) {
    finish_verdict(v, tally, sample);
    return v;
  }
  const FlowComplex2& fc = sample_flow_complex(sample);
  std::vector<std::string> degeneracies;
  const std::vector<Incidence> traced = traced_incidences_2(sample.kernel(), sample.complex(), fc.cells, degeneracies);
  std::set<Incidence> all(fc.incidences.begin(), fc.incidences.end());
  all.insert(traced.begin(), traced.end());
  for (const Incidence& i : all) {
    const bool stable = fc.less(i.face, i.coface);
    const bool unstable = std::binary_search(traced.begin(), traced.end(), i);
    tally.record_decided(stable == unstable, stable == unstable ? 0 : 1, [&] {
      return nlohmann::json{{"c", cell_json(fc, i.face)},
                            {"c_prime", cell_json(fc, i.coface)},
                            {"stable_manifold_incidence", stable},
                            {"in_traced_unstable_manifold", unstable}};
    });
  }
  v.measured["cells"] = fc.cells.size();
  v.measured["incidences_from_stable_manifolds"] = fc.incidences.size();
  v.measured["incidences_from_traced_unstable_manifolds"] = traced.size();
  if (!degeneracies.empty()) v.measured["tracer_degeneracies"] = degeneracies;
  if (!fc.degeneracies.empty()) v.measured["inflow_degeneracies"] = fc.degeneracies;
  v.bound = 0;
  finish_verdict(v, tally, sample);
  return v;
}

Check lemma_2_21() {
  Check c;
  c.id = "lem-2.21";
  c.reference = "Lemma 2.21";
  c.lines = "3147-3152";
  c.statement = "Sm(c) < Sm(c′) in Sfc_Q if and only if c′ ∈ Um(c)";
  c.measures = "planar: the poset from Inflow's stable manifolds equals the one from traced unstable flow lines (weighted: "
               "from Outflow's Um(c), algorithms/manifolds/unstable_manifold_2.h); "
               "3D unweighted: Outflow's Um(c) against radial witnesses in V(c), both directions";
  c.needs_surface = false;
  c.run = [c](SampleContext& s) { return run_lemma_2_21(c, s); };
  return c;
}

}  // namespace flowcert::checks
