// Proposition 2.20 (2) (thesis.txt lines 3137-3145): "If Sm(c) < Sm(c′) where “<” denotes the
// face/coface relation in Sfc_Q, then ind c < ind c′. In other words, the boundary of stable
// manifold of a critical point of index i is made of stable manifolds of critical points of
// index less than i."
//
// Measured for any sites in the plane (weighted or not) and in R³ on the incidence poset computed
// from Inflow's stable manifolds (algorithms/complex/flow_complex_2.h, flow_complex_3.h): Sm(c) < Sm(c′)
// iff c ≠ c′ and c ∈ cl Sm(c′), an exact point-in-polytope test over all pairs, the maximum at
// infinity included; every pair must have ind c < ind c′ (in R³ from the Inflow sweep,
// proofs/checks/inflow_sweep.h: every manifold visited once, streamed on worker threads past the
// in-memory budget, up to --inflow-budget sites). Also the tiling (in R² and R³): Sfc_Q is a
// partition of space: every random probe lies in the closure of exactly one finite maximum's
// Sm, the one it flows to, or in none when it flows to infinity (probes on lower-dimensional
// manifolds, a null set, are skipped).
#include "flowcert/proofs/checks/flow_complex_common.h"
#include "flowcert/proofs/checks/inflow_sweep.h"

#include <map>
#include <set>

namespace flowcert::checks {

/// R³: each probe lies in the closure of exactly the maximum it flows to (none for ∞), from the
/// Inflow sweep's point location (inflow_sweep.h).
static void tiling_3(Verdict& v, SampleContext& sample, const InflowSweep3& sweep) {
  InstanceTally tiles(Bound::AtMost);
  const FlowComplex& fc = sweep.complex;
  const auto& probes = sample.probes();
  for (std::size_t p = 0; p < probes.size(); ++p) {
    const std::optional<std::size_t> cell = sweep.probe_cell[p];
    if (!cell) {
      tiles.skip(sweep.probe_ends[p].end == FlowEnd::PieceLimit ? "trace reached the piece limit"
                                                                : "trace ended at a critical point not in the list");
      continue;
    }
    const bool to_infinity = fc.cells[*cell].at_infinity;
    if (!to_infinity && fc.cells[*cell].index != 3) {
      tiles.skip("probe on a lower-dimensional stable manifold");
      continue;
    }
    std::vector<std::size_t> holders;
    for (std::size_t m : sweep.holders[p])
      if (fc.cells[m].index == 3) holders.push_back(m);
    const bool ok = to_infinity ? holders.empty() : holders.size() == 1 && holders[0] == *cell;
    tiles.record_decided(ok, ok ? 0 : 1, [&] {
      nlohmann::json h = nlohmann::json::array();
      for (std::size_t m : holders) h.push_back(cell_json(fc, CriticalId(static_cast<std::uint32_t>(m))));
      return nlohmann::json{{"probe", p}, {"x", point_json(probes[p].x)},
                            {"flows_to", cell_json(fc, CriticalId(static_cast<std::uint32_t>(*cell)))}, {"closures_holding_it", h}};
    });
  }
  tiles.finish_secondary(v, "tiling_probes", "probes not in exactly the closure of the maximum they flow to (must be 0)");
}

/// The plane: each probe lies in exactly the closure of the maximum it flows to (none for ∞),
/// candidates by exact bounding boxes.
static void tiling_2(Verdict& v, SampleContext& sample, const FlowComplex& fc) {
  InstanceTally tiles(Bound::AtMost);
  struct Candidate {
    std::size_t id;
    Rational lo[2], hi[2];
  };
  std::vector<Candidate> maxima;
  std::map<Simplex, std::size_t> id;
  for (std::size_t i = 0; i + 1 < fc.cells.size(); ++i) {
    id.emplace(fc.cells[i].simplex, i);
    if (fc.cells[i].index != 2) continue;
    const StableManifold2& sm = sample.stable_manifold(fc.cells[i].simplex);
    Candidate c{i, {}, {}};
    bool first = true;
    for (const auto& t : sm.triangles)
      for (const ExactPoint& p : t)
        for (int a = 0; a < 2; ++a) {
          if (first || p[a] < c.lo[a]) c.lo[a] = p[a];
          if (first || p[a] > c.hi[a]) c.hi[a] = p[a];
          if (a == 1) first = false;
        }
    if (!first) maxima.push_back(std::move(c));
  }
  const auto& probes = sample.probes();
  for (std::size_t p = 0; p < probes.size(); ++p) {
    const ExactPoint& x = probes[p].x;
    const FlowLine line = trace_flow(sample.kernel(), sample.complex(), x);
    std::optional<std::size_t> end;
    if (line.end == FlowEnd::CriticalPoint) {
      if (line.critical.dimension() != 2) {
        tiles.skip("probe on a lower-dimensional stable manifold");
        continue;
      }
      end = id.at(line.critical);
    } else if (line.end != FlowEnd::Infinity) {
      tiles.skip("trace reached the piece limit");
      continue;
    }
    std::vector<std::size_t> holders;
    for (const Candidate& c : maxima)
      if (x[0] >= c.lo[0] && x[0] <= c.hi[0] && x[1] >= c.lo[1] && x[1] <= c.hi[1] &&
          stable_manifold_contains(sample.stable_manifold(fc.cells[c.id].simplex), x))
        holders.push_back(c.id);
    const bool ok = end ? holders.size() == 1 && holders[0] == *end : holders.empty();
    tiles.record_decided(ok, ok ? 0 : 1, [&] {
      nlohmann::json h = nlohmann::json::array();
      for (std::size_t m : holders) h.push_back(cell_json(fc, CriticalId(static_cast<std::uint32_t>(m))));
      return nlohmann::json{{"probe", p}, {"x", point_json(x)},
                            {"flows_to", end ? cell_json(fc, CriticalId(static_cast<std::uint32_t>(*end))) : nlohmann::json("infinity")},
                            {"closures_holding_it", h}};
    });
  }
  tiles.finish_secondary(v, "tiling_probes", "probes not in exactly the closure of the maximum they flow to (must be 0)");
}

static Verdict run_proposition_2_20(const Check& check, SampleContext& sample) {
  Verdict v = chapter2_verdict(check, sample, true);
  const bool spatial = sample.points().dimension() == 3;
  v.hypotheses.push_back(spatial ? inflow_sweep_implemented(sample) : stable_complex_implemented(sample));
  v.quantity = "incidences Sm(c) < Sm(c′) with ind c ≥ ind c′ (must be 0)";
  InstanceTally tally(Bound::AtMost);
  if (spatial ? !inflow_sweep_available(sample) : !stable_complex_available(sample)) {
    finish_verdict(v, tally, sample);
    return v;
  }
  const InflowSweep3* sweep = spatial ? &inflow_sweep_3(sample) : nullptr;
  const FlowComplex& fc = spatial ? sweep->complex : sample_flow_complex(sample);
  for (const Incidence& i : fc.incidences) {
    const int lo = fc.cells[i.face.value()].index, hi = fc.cells[i.coface.value()].index;
    tally.record_decided(lo < hi, lo < hi ? 0 : 1, [&] {
      return nlohmann::json{{"face", cell_json(fc, i.face)}, {"coface", cell_json(fc, i.coface)}};
    });
  }
  v.measured["cells"] = fc.cells.size();
  v.measured["incidences"] = fc.incidences.size();
  if (!fc.degeneracies.empty()) v.measured["inflow_degeneracies"] = fc.degeneracies;
  if (spatial) {
    v.measured["inflow_streamed"] = sweep->streamed;
    if (sweep->streamed) v.measured["inflow_threads"] = sweep->threads;
    v.measured["stable_manifold_pieces"] = sweep->pieces;
    v.measured["inflow_sweep_seconds"] = sweep->seconds;
  }
  v.bound = 0;
  finish_verdict(v, tally, sample);
  if (spatial) tiling_3(v, sample, *sweep);
  else tiling_2(v, sample, fc);
  return v;
}

Check proposition_2_20() {
  Check c;
  c.id = "prop-2.20";
  c.reference = "Proposition 2.20 (2)";
  c.lines = "3137-3145";
  c.statement = "if Sm(c) < Sm(c′) in the stable flow complex then ind c < ind c′";
  c.measures = "planar (weighted or not) and 3D: the tiling by probes, and the poset from Inflow's cl Sm(c′) ∋ c (exact, ∞ included) has ind c < ind c′";
  c.needs_surface = false;
  c.run = [c](SampleContext& s) { return run_proposition_2_20(c, s); };
  return c;
}

}  // namespace flowcert::checks
