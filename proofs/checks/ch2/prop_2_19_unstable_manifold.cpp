// Proposition 2.19 (thesis.txt lines 3074-3078): "Let c be a critical point of h_Q for a set of
// weighted points Q. Then Um(c) = φ_Q(V), where V = V_Q(c). Moreover, Um(c) is closed in the
// topology of Rⁿ." With the remark of Sec. 2.4.2 (lines 3198-3204): for unweighted P, Um(c) lies
// on the (n−1)-skeleton of Vor P once the cell V_p of a site is set aside.
//
// Measured for weighted planar sites on the planar Outflow's manifolds (below), for weighted sites
// in R³ on the weighted Outflow's (unstable_weighted_3.h, below), and for unweighted sites in R³ on Outflow's manifolds (SampleContext::unstable_manifold_3,
// tamperable): (a) φ(V(c)) ⊆ Um(c): exact points of V(c), read off the Voronoi diagram (vertices
// and rational convex combinations), are traced exactly and every breakpoint of their flow line
// must lie in the computed Um(c) (exact closed point-in-piece tests); (b) for index ≥ 1 every
// finite vertex of every piece lies on the closed Voronoi face the piece is tagged with
// (equidistant to its sites, no site closer; exact). Closedness holds by construction (finite
// unions of closed convex pieces) and is not measured.
#include "flowcert/proofs/checks/unstable_common.h"
#include "flowcert/proofs/checks/testing/doctors.h"

#include "flowcert/algorithms/delaunay/power_cells_2.h"
#include "flowcert/algorithms/manifolds/unstable_manifold_2.h"
#include "flowcert/algorithms/manifolds/unstable_weighted_3.h"
#include "flowcert/proofs/checks/wrap_common.h"

namespace flowcert::checks {

static bool on_closed_voronoi_face(SampleContext& sample, const Simplex& face, const ExactPoint& x) {
  const GeneralizedGradient g = sample.kernel().generalized_gradient(x);
  for (SiteId s : face)
    if (!std::binary_search(g.closest_sites.begin(), g.closest_sites.end(), s)) return false;
  return true;
}

/// Weighted planar sites: Um(c) by the planar Outflow (algorithms/manifolds/unstable_manifold_2.h), the
/// points of V(c) read off the power diagram (the cell V(p) cut by Outflow's box, with rational
/// convex combinations towards p; points of V(l) between z(l) and its Voronoi vertices; the
/// maximum itself). A breakpoint outside the box needs Um(c) flagged unbounded (the line never
/// comes back). Weighted Um(c) is not on the 1-skeleton, so part (b) does not apply.
namespace {
std::function<void(PlanarUnstableManifold&)>& planar_doctor() {
  static std::function<void(PlanarUnstableManifold&)> d;
  return d;
}
}  // namespace

void testing::tamper_proposition_2_19_planar(std::function<void(PlanarUnstableManifold& manifold)> doctor) {
  planar_doctor() = std::move(doctor);
}

static Verdict run_weighted_planar(Verdict v, SampleContext& sample) {
  v.hypotheses.push_back({"unstable manifolds implemented for Q", "planar sites: Outflow (algorithms/manifolds/unstable_manifold_2.h)",
                          "2D, weighted, " + std::to_string(sample.points().size()) + " sites", true});
  InstanceTally tally(Bound::AtMost);
  const PointSet& sites = sample.points();
  const PlanarOutflow outflow(sample.kernel(), sample.complex());
  const auto &lo = outflow.box_lo(), &hi = outflow.box_hi();
  auto in_box = [&](const ExactPoint& y) { return y[0] >= lo[0] && y[0] <= hi[0] && y[1] >= lo[1] && y[1] <= hi[1]; };
  const std::vector<ExactPoint> box{{lo[0], lo[1]}, {hi[0], lo[1]}, {hi[0], hi[1]}, {lo[0], hi[1]}};
  std::size_t traced = 0, sweeps = 0;
  std::vector<std::string> events;
  for (std::size_t i : examined_critical_points(sample, sample.options().traced_lines)) {
    const CriticalPoint& c = sample.critical_points()[i];
    PlanarUnstableManifold um = outflow.manifold(c.simplex);
    if (planar_doctor()) planar_doctor()(um);
    sweeps += um.transversal_sweeps;
    for (const std::string& d : um.degeneracies)
      if (events.size() < 20) events.push_back(d);
    std::vector<ExactPoint> seeds;
    if (c.index == 0) {
      const ExactPoint p = sites.exact_point(c.simplex[0]);
      const std::vector<ExactPoint> cell = planar::clip_to_cell(sites, sample.complex(), c.simplex[0], box);
      for (std::size_t k = 0; k < cell.size(); ++k) {
        const ExactPoint &a = cell[k], &b = cell[(k + 1) % cell.size()];
        seeds.push_back(a);
        for (const Rational& t : {Rational(1, 3), Rational(2, 3)})
          seeds.push_back({(p[0] + a[0] * t + b[0] * (1 - t)) / 2, (p[1] + a[1] * t + b[1] * (1 - t)) / 2});
      }
    } else if (c.index == 1) {
      const auto link = sample.complex().link(c.simplex.vertices());
      if (link)
        for (SiteId o : *link) {
          const ExactPoint w = sample.kernel().weighted_circumcenter(Simplex{c.simplex[0], c.simplex[1], o});
          seeds.push_back({(c.location[0] + w[0]) / 2, (c.location[1] + w[1]) / 2});
        }
    } else {
      seeds.push_back(c.location);
    }
    for (const ExactPoint& x : seeds) {
      const FlowLine line = trace_flow(sample.kernel(), sample.complex(), x);
      ++traced;
      std::vector<ExactPoint> breakpoints{x};
      for (const FlowPiece& piece : line.pieces)
        if (!piece.end.empty()) breakpoints.push_back(piece.end);
      for (std::size_t k = 0; k < breakpoints.size(); ++k) {
        const bool inside = in_box(breakpoints[k]);
        const bool in = inside ? planar_unstable_contains(um, breakpoints[k]) : um.unbounded;
        tally.record_decided(in, in ? 0 : 1, [&] {
          return nlohmann::json{{"critical_point", critical_witness(sample, i)},
                                {"start", point_json(x)},
                                {"breakpoint", k},
                                {"point", point_json(breakpoints[k])},
                                {inside ? "in_computed_unstable_manifold" : "outside_the_box_but_um_bounded", !inside}};
        });
        if (!inside) break;
      }
      if (line.end == FlowEnd::Infinity) tally.record_decided(um.unbounded, um.unbounded ? 0 : 1, [&] {
        return nlohmann::json{{"critical_point", critical_witness(sample, i)}, {"start", point_json(x)}, {"to_infinity", true},
                              {"um_unbounded", false}};
      });
    }
  }
  v.measured["flow_lines_traced"] = traced;
  v.measured["transversal_sweeps"] = sweeps;
  if (!events.empty()) v.measured["outflow_events"] = events;
  v.bound = 0;
  finish_verdict(v, tally, sample);
  return v;
}

/// Weighted sites in R³: Um(c) by the weighted Outflow (algorithms/manifolds/unstable_weighted_3.h); the
/// points of V(c) are the vertices of its root piece V(c) ∩ box and the midpoints between them and
/// c. A breakpoint is in Um(c) if a piece holds it (exact hull test; the cell V(p) of a site by its
/// powers); outside the box Um(c) must be flagged as leaving it.
namespace {
std::function<void(WeightedUnstableManifold3&)>& spatial_doctor() {
  static std::function<void(WeightedUnstableManifold3&)> d;
  return d;
}
}  // namespace

void testing::tamper_proposition_2_19_weighted_3(std::function<void(WeightedUnstableManifold3& manifold)> doctor) {
  spatial_doctor() = std::move(doctor);
}

static Verdict run_weighted_space(Verdict v, SampleContext& sample) {
  v.hypotheses.push_back({"unstable manifolds implemented for Q", "weighted sites in R³: the exact sweep of unstable_weighted_3.h",
                          "3D, weighted, " + std::to_string(sample.points().size()) + " sites", true});
  InstanceTally tally(Bound::AtMost);
  const Kernel& kernel = sample.kernel();
  WeightedOutflow3 outflow(kernel, sample.complex());
  const auto &lo = outflow.box_lo(), &hi = outflow.box_hi();
  auto in_box = [&](const ExactPoint& y) {
    for (std::size_t a = 0; a < 3; ++a)
      if (y[a] < lo[a] || y[a] > hi[a]) return false;
    return true;
  };
  auto contains = [&](const WeightedUnstableManifold3& um, const ExactPoint& x) {
    for (std::size_t k = 0; k < um.pieces.size(); ++k) {
      if (k == 0 && um.index == 0) {  // V(p) ∩ box: no site of smaller power
        bool in_cell = true;
        for (std::uint32_t s = 0; s < sample.points().size() && in_cell; ++s)
          in_cell = kernel.power(um.critical[0], x) <= kernel.power(SiteId(s), x);
        if (in_cell) return true;
        continue;
      }
      if (weighted_piece_contains(um.pieces[k], x)) return true;
    }
    return false;
  };
  std::size_t traced = 0, skipped = 0, pieces = 0;
  for (std::size_t i : examined_critical_points(sample, sample.options().traced_lines)) {
    const CriticalPoint& c = sample.critical_points()[i];
    WeightedUnstableManifold3 um = outflow.manifold(c.simplex);
    const std::vector<ExactPoint> root = um.pieces.front().points;  // V(c) ∩ box, before any doctoring
    if (spatial_doctor()) spatial_doctor()(um);
    pieces += um.pieces.size();
    if (um.work_limit) {
      tally.skip("Outflow's work limit");
      continue;
    }
    std::vector<ExactPoint> seeds;
    for (const ExactPoint& r : root) {
      if (c.index != 0 && !in_box(r)) continue;
      seeds.push_back({(r[0] + c.location[0]) / 2, (r[1] + c.location[1]) / 2, (r[2] + c.location[2]) / 2});
    }
    if (c.index == 3) seeds = {c.location};
    for (const ExactPoint& x : seeds) {
      bool truncated = false;
      const std::optional<FlowLine> line = trace_flow_within_limits(kernel, sample.complex(), x, 2000, &truncated);
      if (!line) {
        ++skipped;
        continue;
      }
      ++traced;
      std::vector<ExactPoint> breakpoints{x};
      for (const FlowPiece& piece : line->pieces)
        if (!piece.end.empty()) breakpoints.push_back(piece.end);
      for (std::size_t k = 0; k < breakpoints.size(); ++k) {
        const bool inside = in_box(breakpoints[k]);
        const bool in = inside ? contains(um, breakpoints[k]) : um.unbounded;
        tally.record_decided(in, in ? 0 : 1, [&] {
          return nlohmann::json{{"critical_point", critical_witness(sample, i)},
                                {"start", point_json(x)},
                                {"breakpoint", k},
                                {"point", point_json(breakpoints[k])},
                                {inside ? "in_computed_unstable_manifold" : "outside_the_box_but_um_inside", !inside}};
        });
        if (!inside) break;
      }
    }
  }
  v.measured["flow_lines_traced"] = traced;
  v.measured["flow_lines_beyond_the_tracer"] = skipped;
  v.measured["pieces"] = pieces;
  v.bound = 0;
  finish_verdict(v, tally, sample);
  return v;
}

static Verdict run_proposition_2_19(const Check& check, SampleContext& sample) {
  Verdict v = chapter2_verdict(check, sample, true);
  v.quantity = "breakpoints of flow lines from V(c) outside Um(c), and piece vertices off their Voronoi face (must be 0)";
  if (sample.points().dimension() == 2 && sample.points().weighted()) return run_weighted_planar(std::move(v), sample);
  if (sample.points().dimension() == 3 && sample.points().weighted()) return run_weighted_space(std::move(v), sample);
  v.hypotheses.push_back(unstable_manifolds_implemented(sample));
  InstanceTally tally(Bound::AtMost);
  if (!unstable_supported(sample)) {
    finish_verdict(v, tally, sample);
    return v;
  }
  std::optional<VoronoiGeometry3> geometry;
  if (sample.points().dimension() == 3) geometry.emplace(sample.kernel(), sample.complex());
  const auto& critical = sample.critical_points();
  std::size_t traced = 0, vertices = 0, limits = 0;
  std::vector<std::string> events;
  for (std::size_t i : examined_critical_points(sample, sample.options().traced_lines)) {
    const CriticalPoint& c = critical[i];
    const UnstableManifold3& um = sample.unstable_manifold(c.simplex);
    if (um.piece_limit) ++limits;
    for (const Degeneracy& d : um.events)
      if (events.size() < 20) events.push_back("Assumption " + to_string(d.assumption) + ": " + d.detail);
    // (a) flow-closure of V(c)
    const std::vector<ExactPoint> seeds =
        geometry ? points_of_voronoi_face(*geometry, c.simplex, c.location, 2)
                 : points_of_voronoi_face_2(sample.kernel(), sample.complex(), c.simplex, 2);
    for (const ExactPoint& x : seeds) {
      const FlowLine line = trace_flow(sample.kernel(), sample.complex(), x);
      ++traced;
      std::vector<ExactPoint> breakpoints{x};  // native dimension; containment embeds
      for (const FlowPiece& piece : line.pieces)
        if (!piece.end.empty()) breakpoints.push_back(piece.end);
      for (std::size_t k = 0; k < breakpoints.size(); ++k) {
        const bool in = unstable_manifold_contains(sample.kernel(), um, breakpoints[k]);
        tally.record_decided(in, in ? 0 : 1, [&] {
          return nlohmann::json{{"critical_point", critical_witness(sample, i)},
                                {"start", point_json(x)},
                                {"breakpoint", k},
                                {"point", point_json(breakpoints[k])},
                                {"in_computed_unstable_manifold", false}};
        });
      }
    }
    // (b) the (n−1)-skeleton
    if (c.index == 0) continue;
    auto vertex = [&](const Simplex& face, const HomPoint& p, const char* kind) {
      if (!p.finite || face.size() == 0) return;
      ++vertices;
      const bool on = on_closed_voronoi_face(sample, face, p.x);
      tally.record_decided(on, on ? 0 : 1, [&] {
        return nlohmann::json{{"critical_point", critical_witness(sample, i)},
                              {"piece", kind},
                              {"voronoi_face_of", site_list(face)},
                              {"vertex", point_json(p.x)},
                              {"on_the_voronoi_face", false}};
      });
    };
    for (const UnstablePolygon& p : um.polygons)
      for (const HomPoint& q : p.vertices) vertex(p.face, q, "polygon");
    for (const UnstableSegment& s : um.segments) {
      vertex(s.face, s.a, "segment");
      vertex(s.face, s.b, "segment");
    }
    // traced polylines: every breakpoint has |A(x)| ≥ 2 (it is on the (n−1)-skeleton)
    for (const UnstableBranch& b : um.flow_lines)
      for (const ExactPoint& p : b.points) {
        ExactPoint x = p;
        x.resize(static_cast<std::size_t>(sample.points().dimension()));
        ++vertices;
        const bool on = sample.kernel().generalized_gradient(x).closest_sites.size() >= 2;
        tally.record_decided(on, on ? 0 : 1, [&] {
          return nlohmann::json{{"critical_point", critical_witness(sample, i)},
                                {"piece", "flow line"},
                                {"vertex", point_json(x)},
                                {"on_the_skeleton", false}};
        });
      }
  }
  v.measured["flow_lines_traced"] = traced;
  v.measured["piece_vertices_tested"] = vertices;
  v.measured["outflow_work_limits_hit"] = limits;
  if (!events.empty()) v.measured["outflow_events"] = events;
  v.bound = 0;
  finish_verdict(v, tally, sample);
  return v;
}

Check proposition_2_19() {
  Check c;
  c.id = "prop-2.19";
  c.reference = "Proposition 2.19";
  c.lines = "3074-3078";
  c.statement = "Um(c) = φ_Q(V_Q(c)), and Um(c) is closed; unweighted, Um(c) lies on the (n−1)-skeleton of Vor P (index ≥ 1)";
  c.measures = "unweighted 2D and 3D, weighted 2D and 3D: flow lines traced from exact points of V(c) stay in Outflow's Um(c) at every breakpoint; "
               "every piece vertex lies on its closed Voronoi face";
  c.needs_surface = false;
  c.run = [c](SampleContext& s) { return run_proposition_2_19(c, s); };
  return c;
}

}  // namespace flowcert::checks
