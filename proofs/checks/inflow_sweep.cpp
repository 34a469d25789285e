// See inflow_sweep.h.
#include "flowcert/proofs/checks/inflow_sweep.h"

#include "flowcert/algorithms/manifolds/stable_manifold_stream_3.h"
#include "flowcert/proofs/checks/flow_complex_common.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <thread>

namespace flowcert::checks {

bool inflow_sweep_available(SampleContext& sample) {
  return sample.points().dimension() == 3 && sample.points().size() <= sample.options().inflow_budget;
}

Hypothesis inflow_sweep_implemented(SampleContext& sample) {
  return {"every 3D stable manifold computed (Inflow sweep)",
          "sites in R³, at most --inflow-budget " + std::to_string(sample.options().inflow_budget) +
              " (streamed past " + std::to_string(kSpatialFlowComplexBudget) + "; cost ≈ N^1.65, docs/flow.md)",
          std::to_string(sample.points().dimension()) + "D, " + std::to_string(sample.points().size()) + " sites",
          inflow_sweep_available(sample)};
}

namespace {

InflowSweep3 sweep(SampleContext& sample) {
  const auto start = std::chrono::steady_clock::now();
  InflowSweep3 out;
  const Kernel& kernel = sample.kernel();
  const DelaunayComplex& del = sample.complex();
  std::vector<Simplex> critical;
  for (const CriticalPoint& c : sample.critical_points()) critical.push_back(c.simplex);
  std::map<Simplex, std::size_t> id;
  for (std::size_t i = 0; i < critical.size(); ++i) id.emplace(critical[i], i);

  // the probes' ends, and the probes by Voronoi cell (a piece holding x lies in a cell of A(x))
  const std::vector<Probe>& probes = sample.probes();
  FlowEndCache ends(kernel, del);
  std::map<SiteId, std::vector<std::size_t>> probes_in_cell;
  out.probe_cell.resize(probes.size());
  out.holders.resize(probes.size());
  const auto& activity = sample.options().activity;
  for (std::size_t i = 0; i < probes.size(); ++i) {
    if (activity && i % 100 == 0)
      activity("Inflow sweep: flow line " + std::to_string(i) + "/" + std::to_string(probes.size()) + " of the probes");
    out.probe_ends.push_back(ends.end_of(probes[i].x));
    const FlowLineEnd& e = out.probe_ends.back();
    if (e.end == FlowEnd::Infinity) out.probe_cell[i] = critical.size();
    if (e.end == FlowEnd::CriticalPoint) {
      const auto it = id.find(e.critical);
      if (it != id.end()) out.probe_cell[i] = it->second;
    }
    for (SiteId s : probes[i].gradient.closest_sites) probes_in_cell[s].push_back(i);
  }

  std::vector<bool> centroids_wanted(critical.size(), false);
  std::map<int, int> chosen;
  for (std::size_t j = 0; j < critical.size(); ++j)
    if (critical[j].dimension() > 0 && chosen[critical[j].dimension()]++ < 6) centroids_wanted[j] = true;

  // the probes in cl Sm (read-only: safe on every worker at once)
  auto probes_held = [&](const StableManifold3& sm) {
    std::vector<std::size_t> held;
    std::optional<SiteId> last;
    for (const auto& [site, piece] : sm.by_cell) {
      if (last && *last == site) continue;
      last = site;
      const auto it = probes_in_cell.find(site);
      if (it == probes_in_cell.end()) continue;
      for (std::size_t i : it->second) {
        if (std::find(held.begin(), held.end(), i) != held.end()) continue;
        if (stable_manifold_contains(sm, probes[i].x, probes[i].gradient.closest_sites)) held.push_back(i);
      }
    }
    return held;
  };
  auto visit = [&](std::size_t j, const StableManifold3& sm, const std::vector<std::size_t>& held) {
    ++out.manifolds;
    out.pieces += sm.pieces.size();
    for (std::size_t i : held) out.holders[i].push_back(j);
    if (!centroids_wanted[j]) return;
    if (!sm.degeneracies.empty()) {
      out.degenerate_centroid_manifolds.push_back(j);
      return;
    }
    for (std::size_t p = 0; p < sm.pieces.size() && p < 60; ++p) out.centroids.push_back({j, piece_centroid(sm.pieces[p])});
  };

  out.streamed = sample.options().stream_inflow || sample.points().size() > kSpatialFlowComplexBudget;
  if (!out.streamed) {
    for (std::size_t j = 0; j < critical.size(); ++j)
      if (critical[j].dimension() > 0) {
        const StableManifold3& sm = sample.stable_manifold_3(critical[j]);
        visit(j, sm, probes_held(sm));
      }
    out.complex = sample.flow_complex();
  } else {
    std::vector<Simplex> positive;
    std::vector<std::size_t> position;
    for (std::size_t j = 0; j < critical.size(); ++j)
      if (critical[j].dimension() > 0) {
        positive.push_back(critical[j]);
        position.push_back(j);
      }
    StableComplexBuilder3 builder(kernel, critical);
    out.threads = sample.options().threads;
    // point location on the workers, outside the lock; slot k is written by k's worker only
    std::vector<std::vector<std::size_t>> held_by(positive.size());
    std::vector<StableComplexBuilder3::Located> located(positive.size());
    for_each_stable_manifold_3(
        sample.points(), del, positive, out.threads,
        [&](std::size_t k, const StableManifold3& sm) {
          builder.add(position[k], sm, located[k]);
          visit(position[k], sm, held_by[k]);
          std::vector<std::size_t>().swap(held_by[k]);
          located[k] = {};
        },
        [&](std::size_t done) {
          if (activity)
            activity("Inflow sweep: " + std::to_string(done) + "/" + std::to_string(positive.size()) + " stable manifolds");
        },
        [&](std::size_t k, const StableManifold3& sm) {
          held_by[k] = probes_held(sm);
          located[k] = builder.locate(position[k], sm);
        });
    if (out.threads == 0) out.threads = std::max(1u, std::thread::hardware_concurrency());
    out.complex = builder.finish();
  }
  // the same result whatever the order of the visits
  for (std::vector<std::size_t>& held : out.holders) std::sort(held.begin(), held.end());
  std::stable_sort(out.centroids.begin(), out.centroids.end(),
                   [](const SweepCentroid& a, const SweepCentroid& b) { return a.cell < b.cell; });
  std::sort(out.degenerate_centroid_manifolds.begin(), out.degenerate_centroid_manifolds.end());
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace

const InflowSweep3& inflow_sweep_3(SampleContext& sample) {
  return sample.shared_result<InflowSweep3>("inflow sweep 3D", [&] { return sweep(sample); });
}

}  // namespace flowcert::checks
