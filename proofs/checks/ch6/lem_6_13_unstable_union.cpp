// Lemma 6.13 (thesis.txt lines 8018-8020): "Let E be the union of unstable manifolds of all
// surface and inner medial axis critical points of h_Q. Then S ∪ Σ_δ is homotopy equivalent to E
// for 9ε² < δ < 3/10 − 2ε."
//
// Measured in the plane. Q is Q1 of the lemma's proof (the flow is φ_Q1): the circumcentres of
// Del P1 weighted by their squared circumradius, P1 = P ∪ P0 with the sphere of Sec. 6.2
// (`sphere_extension`). The critical points are P's own, classed by the certified ground truth
// (surface, inner or outer medial axis; P0's are the auxiliary sphere's, not Σ's); E is the union
// of their exact unstable manifolds of h_Q1, by planar Outflow on Q1's regular triangulation
// (algorithms/manifolds/unstable_manifold_2.h): a centred triangle T of P is the Q1-site z(T) inside its power
// cell, a centred edge the Q1-edge between the circumcentres of its two triangles, and a site of
// P is a maximum of h_Q1 (Um = the point). E's Betti numbers β₀, β₁ over Z/2 and Z/3 come from the
// nerve of its closed convex pieces (regions, edge pieces, flow-line segments, points; exact,
// algorithms/topology/convex_nerve_2.h), and are compared with those of S (S ∪ Σ_δ retracts onto
// cl S, Lemma 6.12, whatever δ in the range). Homotopy equivalent sets have equal Betti numbers, so
// unequal ones refute the statement on the sample; equal ones are evidence.
// In R³, E comes from the exact forward sweep of h_Q1 through Del P1 (Vor Q1 = Del P1;
// algorithms/wrap/wrap_unstable.h): a centred simplex σ of P is V_Q1(z(σ)), and the sweep carries it
// through the Delaunay simplices of P1, joining what arrives on each face. β₀, β₁, β₂ of E come
// from the exact nerve of a closed cover by its pieces cut away from the Delaunay vertices and a
// corner at each vertex (`WrapUnstableSweep::union_betti`: its 3-skeleton), compared with S's. A
// sweep or a nerve beyond its budget makes the verdict inconclusive.
#include "flowcert/algorithms/topology/convex_nerve_2.h"
#include "flowcert/proofs/checks/testing/doctors.h"
#include "flowcert/algorithms/manifolds/unstable_manifold_2.h"
#include "flowcert/algorithms/wrap/wrap_unstable.h"
#include "flowcert/proofs/checks/wrap_common.h"

namespace flowcert::checks {

namespace {
std::function<void(std::vector<std::vector<ExactPoint>>&)>& pieces_doctor() {
  static std::function<void(std::vector<std::vector<ExactPoint>>&)> d;
  return d;
}
}  // namespace

void testing::tamper_lemma_6_13_pieces(std::function<void(std::vector<std::vector<ExactPoint>>& pieces)> doctor) {
  pieces_doctor() = std::move(doctor);
}

namespace {
std::function<void(std::vector<WrapUnstablePiece>&)>& space_pieces_doctor() {
  static std::function<void(std::vector<WrapUnstablePiece>&)> d;
  return d;
}
}  // namespace

void testing::tamper_lemma_6_13_pieces_3(std::function<void(std::vector<WrapUnstablePiece>& pieces)> doctor) {
  space_pieces_doctor() = std::move(doctor);
}

/// R³: E by the exact forward sweep of h_Q1 through Del P1 (Vor Q1 = Del P1: a centred simplex σ
/// of P is V_Q1(z(σ)) itself; algorithms/wrap/wrap_unstable.h), β₀, β₁, β₂ by the exact nerve of its
/// pieces (Helly in R³: quadruples).
static Verdict run_lemma_6_13_in_space(Verdict& v, InstanceTally& tally, SampleContext& sample, const InfinitySimulation& sim) {
  const auto& points = sample.critical_points();
  const auto& truth = sample.critical_truth();
  const ExtendedComplex& p1 = extended_complex(sample);
  const DelaunayComplex& complex1 = p1.complex();
  const Kernel& kernel1 = p1.kernel();
  const WrapFlow flow1(kernel1, complex1);
  v.hypotheses.push_back({"Del P1 in general position for the flow of h_Q1 (Assumptions 1.3, 2.2)", "0 degeneracies",
                          std::to_string(flow1.degeneracies().size()) + " degeneracies", flow1.general_position()});
  std::vector<WrapSimplexId> critical;
  std::size_t missing = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (truth[i].kind != CriticalClass::Surface && truth[i].kind != CriticalClass::InnerMedial) continue;
    const std::optional<WrapSimplexId> id = flow1.find(points[i].simplex);
    if (id && flow1.type(*id) == WrapFlowType::Centred) critical.push_back(*id);
    else ++missing;
  }
  v.hypotheses.push_back({"every surface and inner medial-axis critical simplex of P centred in Del P1", "0 missing",
                          std::to_string(missing) + " missing", missing == 0});
  if (!v.hypotheses_met()) {
    finish_verdict(v, tally, sample);
    return v;
  }
  WrapUnstableSweep sweep(kernel1, flow1);
  WrapUnstableOptions options;
  options.max_items = 3000000;  // E of a 1509-point sphere sample within the hypotheses: 32 739
  WrapUnstableResult e = sweep.unstable_union(critical, options);
  v.measured["unstable_manifolds"] = critical.size();
  v.measured["sweep_items"] = e.items;
  v.measured["pieces"] = e.pieces.size();
  v.measured["sweep_degeneracies"] = e.degeneracies.size();
  v.measured["sphere_points"] = sim.points.size() - sim.original;
  if (e.work_limit) {
    finish_verdict(v, tally, sample);
    v.status = Status::Inconclusive;
    v.detail = "the exact sweep of E stopped at its work limit (" + std::to_string(options.max_items) +
               " items): β(E) not computed";
    return v;
  }
  if (space_pieces_doctor()) space_pieces_doctor()(e.pieces);
  const WrapUnionBetti betti = sweep.union_betti(e.pieces, 16000000);  // the torus at ε ≤ 0.1: about 5 million
  v.measured["pieces_kept"] = betti.kept;
  v.measured["nerve"] = {{"corners", betti.corners},
                         {"edges", betti.nerve_simplices[0]},
                         {"triangles", betti.nerve_simplices[1]},
                         {"tetrahedra", betti.nerve_simplices[2]}};
  if (betti.exceeded) {
    finish_verdict(v, tally, sample);
    v.status = Status::Inconclusive;
    v.detail = "the nerve of E's pieces outgrew its budget: β(E) not computed";
    return v;
  }
  const surfaces::Betti s = sample.surface()->betti_inner_shape();
  const std::vector<int> expected{s[0], s[1], s[2]};
  for (const auto& [field, got] : {std::make_pair(std::string("Z/2"), betti.betti_z2), std::make_pair(std::string("Z/3"), betti.betti_z3)}) {
    const bool equal = got == expected;
    tally.record_decided(equal, equal ? 0 : 1, [&, field = field, got = got] {
      return nlohmann::json{{"field", field}, {"betti_E", got}, {"betti_S", expected}, {"pieces", betti.kept}};
    });
  }
  v.measured["betti_E"] = {{"Z/2", betti.betti_z2}, {"Z/3", betti.betti_z3}};
  v.measured["betti_S"] = expected;
  finish_verdict(v, tally, sample);
  return v;
}

static Verdict run_lemma_6_13(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (missing_surface(v, sample)) return v;
  const int n = sample.points().dimension();
  // the proof's Cor. 6.6 needs ε ≤ 1/10, and then 9ε² < 3/10 − 2ε: the range of δ is not empty
  v.hypotheses.push_back(sample.epsilon_at_most(Rational(1, 10), "1/10"));
  v.hypotheses.push_back(sample.samples_on_surface());
  v.hypotheses.push_back(sample.general_position());
  v.quantity = "fields over which β₀ … β_{n−1} of E differ from those of S (must be 0)";
  v.bound = 0;
  InstanceTally tally(Bound::AtMost);
  if (!v.hypotheses_met()) {
    finish_verdict(v, tally, sample);
    return v;
  }
  const auto& points = sample.critical_points();
  const auto& truth = sample.critical_truth();
  std::size_t undecided = 0;
  std::map<std::string, std::size_t> classes;
  for (std::size_t i = 0; i < points.size(); ++i) {
    classes[to_string(truth[i].kind)] += 1;
    if (truth[i].kind == CriticalClass::Undecided) ++undecided;
  }
  v.hypotheses.push_back({"every critical point classed (surface / inner / outer medial axis)", "0 undecided",
                          std::to_string(undecided) + " undecided", undecided == 0});
  const ExtendedComplex& p1 = extended_complex(sample);
  const InfinitySimulation& sim = p1.sim;
  if (n == 3) return run_lemma_6_13_in_space(v, tally, sample, sim);
  const DelaunayComplex& complex1 = p1.complex();
  const PointSet q1 = dual_weighted_sites(sim.points, complex1);
  const DelaunayComplex q_complex(q1);
  const Kernel q_kernel(q1);
  v.hypotheses.push_back({"Vor Q1 = Del P1 (no hidden weighted site)", "0 hidden sites",
                          std::to_string(q_complex.hidden_sites().size()) + " hidden", q_complex.hidden_sites().empty()});
  if (!v.hypotheses_met()) {
    finish_verdict(v, tally, sample);
    return v;
  }
  std::map<Simplex, std::uint32_t> cell_of;  // a triangle of Del P1 → its Q1-site
  for (std::uint32_t c = 0; c < complex1.finite_cells().size(); ++c) cell_of.emplace(cell_simplex(complex1, c), c);
  const PlanarOutflow outflow(q_kernel, q_complex);
  std::vector<std::vector<ExactPoint>> pieces;
  std::size_t manifolds = 0, unbounded = 0, missing = 0, outflow_events = 0;
  std::string first_missing;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (truth[i].kind != CriticalClass::Surface && truth[i].kind != CriticalClass::InnerMedial) continue;
    const Simplex& sigma = points[i].simplex;
    if (sigma.size() == 1) {  // a site: a maximum of h_Q1, Um is the point
      pieces.push_back({sim.points.exact_point(sigma[0])});
      continue;
    }
    std::vector<SiteId> q_sites;
    if (sigma.size() == 3) {
      const auto it = cell_of.find(sigma);
      if (it != cell_of.end()) q_sites.emplace_back(it->second);
    } else {
      const std::optional<std::vector<SiteId>> link = complex1.link(sigma.vertices());
      if (link)
        for (SiteId o : *link) {
          std::vector<SiteId> t = sigma.vertices();
          t.push_back(o);
          const auto it = cell_of.find(Simplex(t));
          if (it != cell_of.end()) q_sites.emplace_back(it->second);
        }
    }
    if (q_sites.size() != static_cast<std::size_t>(4 - sigma.size())) {
      if (missing++ == 0) first_missing = "no dual Q1-simplex for a critical simplex of P in Del P1";
      continue;
    }
    PlanarUnstableManifold um;
    try {
      um = outflow.manifold(Simplex(q_sites));
    } catch (const std::exception& e) {
      if (missing++ == 0) first_missing = e.what();
      continue;
    }
    ++manifolds;
    if (um.unbounded) ++unbounded;
    outflow_events += um.degeneracies.size();
    for (const auto& region : um.regions) pieces.push_back(region);
    for (const auto& segment : um.segments) pieces.push_back({segment[0], segment[1]});
    for (const PlanarFlowPath& line : um.lines) {
      if (line.ray) ++unbounded;
      for (std::size_t k = 0; k + 1 < line.points.size(); ++k) pieces.push_back({line.points[k], line.points[k + 1]});
      if (line.points.size() == 1) pieces.push_back({line.points[0]});
    }
    pieces.push_back({um.location});
  }
  v.hypotheses.push_back({"every unstable manifold of E computed", "0 missing",
                          std::to_string(missing) + " missing" + (missing ? " (" + first_missing + ")" : ""), missing == 0});
  v.hypotheses.push_back({"E bounded (no piece beyond Outflow's box)", "0 unbounded", std::to_string(unbounded) + " unbounded",
                          unbounded == 0});
  if (!v.hypotheses_met()) {
    finish_verdict(v, tally, sample);
    return v;
  }
  if (pieces_doctor()) pieces_doctor()(pieces);
  const topology::ConvexUnionBetti betti = topology::convex_union_betti_2(pieces);
  const surfaces::Betti s = sample.surface()->betti_inner_shape();
  const std::vector<int> expected{s[0], s[1]};
  for (const auto& [field, got] : {std::make_pair(std::string("Z/2"), betti.betti_z2), std::make_pair(std::string("Z/3"), betti.betti_z3)}) {
    const bool equal = got == expected;
    tally.record_decided(equal, equal ? 0 : 1, [&, field = field, got = got] {
      return nlohmann::json{{"field", field}, {"betti_E", got}, {"betti_S", expected}, {"pieces", betti.pieces}};
    });
  }
  v.measured["betti_E"] = {{"Z/2", betti.betti_z2}, {"Z/3", betti.betti_z3}};
  v.measured["betti_S"] = expected;
  v.measured["unstable_manifolds"] = manifolds;
  v.measured["pieces"] = betti.pieces;
  v.measured["nerve_edges"] = betti.meeting_pairs;
  v.measured["nerve_triangles"] = betti.meeting_triples;
  v.measured["outflow_degeneracies"] = outflow_events;
  v.measured["critical_classes"] = classes;
  v.measured["sphere_points"] = sim.points.size() - sim.original;
  finish_verdict(v, tally, sample);
  return v;
}

Check lemma_6_13() {
  Check c;
  c.id = "lem-6.13";
  c.reference = "Lemma 6.13";
  c.lines = "8018-8035";
  c.statement = "E = ∪ Um(c) over the surface and inner medial-axis critical points of h_Q ⇒ S ∪ Σ_δ ≃ E for 9ε² < δ < 3/10 − 2ε";
  c.measures = "E = the exact unstable manifolds of h_Q1 (Q1 from P ∪ sphere, ground-truth classes): planar Outflow on Q1 "
               "in R², the joined forward sweep through Del P1 in R³; β of E (β₀, β₁; in R³ β₂ too) by the exact nerve of its "
               "convex pieces (in R³ cut at the Delaunay vertices, with a corner at each) (Z/2, Z/3) = those of S";
  c.run = [c](SampleContext& s) { return run_lemma_6_13(c, s); };
  return c;
}

}  // namespace flowcert::checks
