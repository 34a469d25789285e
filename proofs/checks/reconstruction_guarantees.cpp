#include "flowcert/proofs/checks/reconstruction_guarantees.h"

#include "flowcert/algorithms/complex/saddle_poset_3.h"
#include "flowcert/kernel/filtered_geometry_3.h"
#include "flowcert/proofs/checks/chapter45_common.h"
#include "flowcert/proofs/surfaces/rational_fibres.h"

#include <map>

namespace flowcert::checks {

namespace {

using certified::pi;
using topology::SimplicialComplex;

FinishVerdict or_default(const FinishVerdict& finish) {
  if (finish) return finish;
  return [](Verdict& v, const InstanceTally& t) { t.finish(v); };
}

std::vector<FilteredPoint3> filtered_positions(const SimplicialComplex& complex) {
  std::vector<FilteredPoint3> out;
  for (std::uint32_t i = 0; i < complex.vertex_count(); ++i) out.emplace_back(complex.position(topology::VertexId(i)));
  return out;
}

/// A triangle of Σ̃ as its three vertex ids and the box of its vertices' enclosures.
struct BoxedTriangle {
  std::array<std::uint32_t, 3> v{};
  std::array<double, 3> lo{}, hi{};
};

std::vector<BoxedTriangle> boxed_triangles(const SimplicialComplex& complex, const std::vector<FilteredPoint3>& at) {
  std::vector<BoxedTriangle> out;
  for (std::size_t t = 0; t < complex.count(2); ++t) {
    const auto s = complex.simplex(2, t);
    BoxedTriangle b;
    for (int k = 0; k < 3; ++k) b.v[k] = s[k].value();
    for (int a = 0; a < 3; ++a) {
      b.lo[a] = at[b.v[0]].box[a].inf(), b.hi[a] = at[b.v[0]].box[a].sup();
      for (int k = 1; k < 3; ++k) {
        b.lo[a] = std::min(b.lo[a], at[b.v[k]].box[a].inf());
        b.hi[a] = std::max(b.hi[a], at[b.v[k]].box[a].sup());
      }
    }
    out.push_back(b);
  }
  return out;
}

enum class Crossing { None, Interior, Degenerate };

/// Whether the segment ab crosses the open triangle pqr, exactly: a and b strictly on opposite
/// sides of its plane and the line ab strictly inside its three edges (the signed volumes
/// det(b − a, q − a, p − a) etc. agree). An end on the plane, or a zero volume with the others
/// agreeing (the line through an edge or a vertex), is degenerate.
Crossing segment_crosses(const FilteredPoint3& a, const FilteredPoint3& b, const FilteredPoint3& p,
                         const FilteredPoint3& q, const FilteredPoint3& r) {
  const CGAL::Sign sa = orientation(p, q, r, a), sb = orientation(p, q, r, b);
  if (sa == CGAL::ZERO || sb == CGAL::ZERO) return Crossing::Degenerate;
  if (sa == sb) return Crossing::None;
  const CGAL::Sign e[3] = {orientation(a, b, p, q), orientation(a, b, q, r), orientation(a, b, r, p)};
  bool positive = false, negative = false, zero = false;
  for (CGAL::Sign s : e) positive |= s == CGAL::POSITIVE, negative |= s == CGAL::NEGATIVE, zero |= s == CGAL::ZERO;
  if (positive && negative) return Crossing::None;
  return zero ? Crossing::Degenerate : Crossing::Interior;
}

nlohmann::json triangle_json(const SimplicialComplex& complex, const BoxedTriangle& t) {
  nlohmann::json j = nlohmann::json::array();
  for (std::uint32_t v : t.v) j.push_back(point_json(complex.position(topology::VertexId(v))));
  return j;
}

/// A rational N ≥ √x (x ≥ 0 rational), from the certified enclosure's upper end.
Rational rational_sqrt_upper(const Rational& x) {
  Rational n(surfaces::upper_double(sqrt(Ival(x))));
  while (n * n < x) n *= Rational(1025, 1024);  // not reached for outward-rounded enclosures
  return n;
}

ExactPoint midpoint_of(const std::vector<const ExactPoint*>& points) {
  ExactPoint m(3, Rational(0));
  for (const ExactPoint* p : points)
    for (int a = 0; a < 3; ++a) m[a] += (*p)[a];
  for (Rational& c : m) c /= static_cast<long>(points.size());
  return m;
}

}  // namespace

// ---- topology ------------------------------------------------------------------------------

void judge_surface_topology(const SimplicialComplex& surface, const surfaces::Betti& betti_of_sigma, InstanceTally& tally,
                            nlohmann::json& measured) {
  const topology::TopologySummary t = topology::summarize(surface);
  measured = betti_measured(t);
  measured["components"] = t.components;
  measured["betti_of_Sigma"] = betti_of_sigma;
  auto about = [&](const std::string& property) {
    return [&, property] {
      nlohmann::json w{{"property", property}, {"f_vector", t.f_vector}, {"euler_characteristic", t.euler_characteristic}};
      if (t.surface) {
        w["boundary_edges"] = t.surface->boundary_edges;
        if (t.surface->witness) w["non_manifold"] = t.surface->witness->reason;
      }
      return w;
    };
  };
  if (!t.surface) {  // not a 2-complex: nothing of a closed surface
    tally.record_decided(false, 1, about("Σ̃ a 2-complex"));
    measured["two_complex"] = false;
    return;
  }
  const topology::SurfaceTopology& st = *t.surface;
  measured["manifold"] = st.is_manifold;
  measured["closed"] = st.is_closed;
  measured["boundary_edges"] = st.boundary_edges;
  if (st.witness) measured["non_manifold_witness"] = st.witness->reason;
  tally.record_decided(st.is_manifold && st.is_closed, st.is_manifold && st.is_closed ? 0 : 1,
                       about("a 2-manifold without boundary (every edge in two triangles, every vertex link a cycle)"));
  if (st.is_manifold) {
    const bool orientable = st.orientable.value_or(false);
    measured["orientable"] = orientable;
    tally.record_decided(orientable, orientable ? 0 : 1, about("orientable (Σ bounds a shape in R³)"));
    nlohmann::json genera = nlohmann::json::array();
    for (const topology::SurfaceComponent& c : st.components)
      genera.push_back({{"triangles", c.triangles}, {"orientable", c.orientable}, {"genus", c.genus},
                        {"boundary_components", c.boundary_components}});
    measured["component_genera"] = genera;
  }
  tally_betti(tally, t, betti_of_sigma, "Σ̃");
  if (betti_of_sigma[0] == 1) {  // connected Σ: the genus decides the homeomorphism type
    const long long expected = betti_of_sigma[1] / 2;
    measured["genus_of_Sigma"] = expected;
    if (st.genus) measured["genus"] = *st.genus;
    const bool same = st.is_closed && st.orientable.value_or(false) && st.genus && *st.genus == expected;
    tally.record_decided(same, same ? 0 : 1, [&, expected] {
      nlohmann::json w = about("genus of Σ̃ = genus of Σ")();
      w["genus_of_Sigma"] = expected;
      w["genus"] = st.genus ? nlohmann::json(*st.genus) : nlohmann::json("undefined (not a connected orientable manifold)");
      return w;
    });
  }
}

// ---- the closest-point map ζ on exact fibres ----------------------------------------------------

bool judge_closest_point_fibres(const SimplicialComplex& surface, const surfaces::Surface& truth, const Rational& eps,
                                std::size_t count, InstanceTally& tally, nlohmann::json& measured) {
  const std::vector<surfaces::ExactFibre> fibres = surfaces::rational_normal_fibres(truth, count);
  if (fibres.empty()) {
    measured = {{"measured", false},
                {"reason", "no exact rational-normal fibres for " + truth.spec() + " (proofs/surfaces/rational_fibres.h)"}};
    return false;
  }
  const std::vector<FilteredPoint3> at = filtered_positions(surface);
  const std::vector<BoxedTriangle> triangles = boxed_triangles(surface, at);
  const Ival three_eps2 = Ival(3 * eps * eps);
  std::map<std::size_t, std::size_t> histogram;
  std::size_t degenerate = 0;
  for (const surfaces::ExactFibre& fibre : fibres) {
    const Ival f = truth.medial_distance(fibre.y);  // f(y) = dist(y, M), y ∈ Σ
    const Rational reach = Rational(surfaces::lower_double(f)) * Rational(255, 256);  // < f(y)
    if (reach <= 0) {
      tally.skip("f(y) not certified positive");
      continue;
    }
    Rational n2 = 0;
    for (const Rational& c : fibre.normal) n2 += c * c;
    const Rational lambda = reach / rational_sqrt_upper(n2);  // the half-length λ‖n‖ ≤ reach < f(y)
    ExactPoint a(3), b(3);
    for (int k = 0; k < 3; ++k) a[k] = fibre.y[k] - lambda * fibre.normal[k], b[k] = fibre.y[k] + lambda * fibre.normal[k];
    const FilteredPoint3 fa(a), fb(b);
    std::array<double, 3> lo{}, hi{};
    for (int k = 0; k < 3; ++k) {
      lo[k] = std::min(fa.box[k].inf(), fb.box[k].inf());
      hi[k] = std::max(fa.box[k].sup(), fb.box[k].sup());
    }
    std::vector<const BoxedTriangle*> crossed;
    bool skip = false;
    for (const BoxedTriangle& t : triangles) {
      bool apart = false;
      for (int k = 0; k < 3; ++k) apart |= t.hi[k] < lo[k] || hi[k] < t.lo[k];
      if (apart) continue;
      const Crossing c = segment_crosses(fa, fb, at[t.v[0]], at[t.v[1]], at[t.v[2]]);
      if (c == Crossing::Degenerate) {
        skip = true;
        break;
      }
      if (c == Crossing::Interior) crossed.push_back(&t);
    }
    if (skip) {
      ++degenerate;
      tally.skip("degenerate fibre: through an edge or vertex of Σ̃, or an end on a nearby triangle's plane");
      continue;
    }
    const std::size_t hits = crossed.size();
    histogram[hits] += 1;
    auto witness = [&] {
      nlohmann::json tris = nlohmann::json::array();
      for (std::size_t i = 0; i < crossed.size() && i < 4; ++i) tris.push_back(triangle_json(surface, *crossed[i]));
      return nlohmann::json{{"y", point_json(fibre.y)}, {"normal_direction", point_json(fibre.normal)},
                            {"segment", nlohmann::json::array({point_json(a), point_json(b)})},
                            {"f_y", interval_json(f)}, {"crossings", hits}, {"crossed_triangles", tris}};
    };
    if (hits == 0) {
      // onto fails only if no point of Σ̃ over y lies beyond the segment: by (1), s ≤ 3ε² f(y)
      const Ival half_length2 = Ival(lambda * lambda * n2);
      if (compare(half_length2, Bound::Above, certified::sqr(three_eps2 * f)) != std::optional<bool>(true)) {
        tally.skip("no crossing, but the segment is not certified longer than 3ε² f(y)");
        continue;
      }
    }
    tally.record_decided(hits == 1, hits > 1 ? static_cast<double>(hits - 1) : 1.0 - static_cast<double>(hits), witness);
  }
  nlohmann::json counts = nlohmann::json::object();
  for (const auto& [hits, n] : histogram) counts[std::to_string(hits)] = n;
  measured = {{"measured", true}, {"fibres", fibres.size()}, {"degenerate", degenerate}, {"crossing_counts", counts}};
  return true;
}

// ---- Thm 4.1 (1) and (2) --------------------------------------------------------------------

void judge_tubular_neighbourhood(const SimplicialComplex& surface, const surfaces::Surface& truth, const Rational& eps,
                                 InstanceTally& tally) {
  const Ival eps2 = Ival(eps * eps);
  auto measure = [&](const ExactPoint& x, const char* where) {
    const GroundTruth g = truth.ground_truth(x);
    const Ival ratio = g.distance / (eps2 * g.feature_size);
    tally.record(ratio, Ival(3), [&] {
      return nlohmann::json{{"x", point_json(x)}, {"where", where}, {"s", interval_json(g.distance)},
                            {"f_hat", interval_json(g.feature_size)}, {"s_over_eps2_f", interval_json(ratio)}};
    });
  };
  for (std::uint32_t i = 0; i < surface.vertex_count(); ++i) measure(surface.position(topology::VertexId(i)), "vertex");
  for (int d = 1; d <= 2; ++d) {
    for (std::size_t k = 0; k < surface.count(d); ++k) {
      const auto s = surface.simplex(d, k);
      std::vector<const ExactPoint*> corners;
      for (std::size_t j = 0; j < s.size(); ++j) corners.push_back(&surface.position(s[j]));
      measure(midpoint_of(corners), d == 1 ? "edge midpoint" : "centroid");
    }
  }
}

nlohmann::json measure_triangle_normals(const SimplicialComplex& surface, const std::vector<SiteNormal>& sites,
                                        const Rational& eps) {
  std::map<ExactPoint, std::size_t> site_at;
  for (std::size_t i = 0; i < sites.size(); ++i) site_at.emplace(sites[i].position, i);
  std::size_t measured = 0, flat = 0;
  std::optional<Ival> worst;
  nlohmann::json worst_instance;
  for (std::size_t k = 0; k < surface.count(2); ++k) {
    const auto s = surface.simplex(2, k);
    const ExactPoint &p = surface.position(s[0]), &q = surface.position(s[1]), &r = surface.position(s[2]);
    const ExactPoint u = minus(q, p), w = minus(r, p);
    const ExactPoint n{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    bool any_site = false;
    for (std::size_t j = 0; j < 3; ++j) {
      const auto it = site_at.find(surface.position(s[j]));
      if (it == site_at.end()) continue;
      any_site = true;
      if (squared_length(n) == 0) break;
      const Ival angle = line_angle_degrees(to_ival(n), sites[it->second].normal);
      if (!worst || surfaces::upper_double(angle) > surfaces::upper_double(*worst)) {
        worst = angle;
        worst_instance = {{"triangle", nlohmann::json::array({point_json(p), point_json(q), point_json(r)})},
                          {"site", point_json(sites[it->second].position)},
                          {"angle_degrees", interval_json(angle)}};
      }
    }
    if (!any_site) continue;
    if (squared_length(n) == 0) ++flat;
    else ++measured;
  }
  nlohmann::json j{{"decided", false},
                   {"note", "O(ε) names no constant: measured, not decided (lem-4.10 decides the explicit bound)"},
                   {"triangles_with_a_site", measured}, {"flat_triangles", flat}};
  if (worst) {
    j["max_angle_degrees"] = surfaces::upper_double(*worst);
    j["max_angle_over_eps"] = surfaces::upper_double(*worst * pi() / Ival(180) / Ival(eps));
    j["worst_instance"] = worst_instance;
  }
  return j;
}

// ---- the judgements --------------------------------------------------------------------------

Verdict judge_theorem_4_19(Verdict v, const ReconstructionEvidence& e, const FinishVerdict& finish) {
  v.quantity = "failed conditions of a closed orientable 2-manifold with Σ's Betti numbers and genus (must be 0)";
  InstanceTally topology(Bound::AtMost), fibres(Bound::AtMost);
  nlohmann::json top, zeta;
  judge_surface_topology(*e.surface, e.truth->betti_surface(), topology, top);
  const bool fibred = judge_closest_point_fibres(*e.surface, *e.truth, e.eps, e.fibres, fibres, zeta);
  v.measured["Sigma_tilde"] = top;
  v.bound = 0;
  or_default(finish)(v, topology);
  if (fibred) {
    fibres.finish_secondary(v, "zeta_fibres", "|crossings − 1| of Σ̃ with exact normal segments y ± λn, ‖λn‖ < f(y) (must be 0)");
    for (const auto& [key, value] : zeta.items()) v.measured["zeta_fibres"][key] = value;
  } else {
    v.measured["zeta_fibres"] = zeta;
    if (v.status == Status::Holds) v.detail += "; ζ's fibres not measured on this surface";
  }
  return v;
}

Verdict judge_theorem_4_1(Verdict v, const ReconstructionEvidence& e, const FinishVerdict& finish) {
  v.quantity = "max s(x)/(ε² f(x̂)) at the vertices, edge midpoints and centroids of Σ̃'s triangles (part (1))";
  InstanceTally tube(Bound::AtMost), topology(Bound::AtMost), fibres(Bound::AtMost);
  judge_tubular_neighbourhood(*e.surface, *e.truth, e.eps, tube);
  nlohmann::json top, zeta;
  judge_surface_topology(*e.surface, e.truth->betti_surface(), topology, top);
  const bool fibred = judge_closest_point_fibres(*e.surface, *e.truth, e.eps, e.fibres, fibres, zeta);
  v.bound = 3;
  or_default(finish)(v, tube);
  topology.finish_secondary(v, "part3_topology", "failed conditions of Σ̃ ≅ Σ: closed orientable 2-manifold, Betti numbers, genus (must be 0)");
  for (const auto& [key, value] : top.items()) v.measured["part3_topology"][key] = value;
  if (fibred) {
    fibres.finish_secondary(v, "part3_zeta_fibres", "|crossings − 1| of Σ̃ with exact normal segments y ± λn, ‖λn‖ < f(y) (must be 0)");
    for (const auto& [key, value] : zeta.items()) v.measured["part3_zeta_fibres"][key] = value;
  } else {
    v.measured["part3_zeta_fibres"] = zeta;
  }
  v.measured["part2_normals"] = measure_triangle_normals(*e.surface, e.sites, e.eps);
  if (v.status == Status::Holds || v.status == Status::Inconclusive)
    v.detail += "; part (2), an angle O(ε), is measured (part2_normals), not decided";
  return v;
}

// ---- on a sample -------------------------------------------------------------------------------

const SaddlePoset3& sample_saddle_poset_3(SampleContext& sample) {
  return sample.shared_result<SaddlePoset3>("saddle poset 3D (non-surface 1-saddles by truth)", [&] {
    const auto& truth = sample.critical_truth();
    std::vector<Simplex> critical;
    std::vector<bool> cofaces;  // the non-surface 1-saddles' cofaces decide inner versus outer
    for (std::size_t i = 0; i < truth.size(); ++i) {
      critical.push_back(sample.critical_points()[i].simplex);
      cofaces.push_back(truth[i].kind != CriticalClass::Surface);
    }
    return saddle_poset_3(sample.kernel(), sample.complex(), critical, cofaces,
                          [&](const Simplex& c) -> const UnstableManifold3& { return sample.unstable_manifold(c); });
  });
}

const SampleSigmaTilde& sample_sigma_tilde_3(SampleContext& sample) {
  return sample.shared_result<SampleSigmaTilde>("sigma tilde 3D (inner by truth)", [&] {
    SampleSigmaTilde out;
    const std::optional<std::vector<bool>> inner = inner_by_truth(sample);
    if (!inner) {
      out.why_not = "a critical point's class is undecided: Σ̃ not determined";
      return out;
    }
    for (std::size_t i = 0; i + 1 < inner->size(); ++i) out.inner_critical_points += (*inner)[i];
    const SaddlePoset3& poset = sample_saddle_poset_3(sample);
    if (!poset.incomplete.empty()) {
      out.why_not = "Outflow stopped at its work limit on " + std::to_string(poset.incomplete.size()) +
                    " medial 1-saddles: Σ̃ not determined";
      return out;
    }
    Reconstruction r = reconstruct_3(poset.complex, *inner,
                                     [&](const Simplex& s) -> const StableManifold3& { return sample.stable_manifold_3(s); },
                                     false);  // the saddle poset: no cells below the 2-saddles
    out.inconsistencies = std::move(r.inconsistencies);
    out.surface = std::move(r.surface);
    return out;
  });
}

void theorem_4_1_hypotheses(Verdict& v, SampleContext& sample) {
  v.hypotheses = {sample.has_surface()};
  v.hypotheses.push_back({"Σ a surface in R³, P unweighted", "Reconstruct in R³: unweighted 3D sites",
                          std::to_string(sample.points().dimension()) + "D" + (sample.points().weighted() ? ", weighted" : ""),
                          sample.points().dimension() == 3 && !sample.points().weighted()});
  if (!sample.surface()) return;
  v.hypotheses.push_back(sample.epsilon_at_most(Rational(1, 100), "ε0 = 0.01", true));
  const double delta = sample.spacing() ? sample.spacing()->delta_lower : 0;
  const Rational ratio = Rational(delta) / sample.epsilon_rational();
  v.hypotheses.push_back({"(ε, δ)-sample with δ/ε ≥ ρ = 1/3", "certified delta_lower / epsilon_upper >= 1/3",
                          std::to_string(ratio.get_d()), ratio >= Rational(1, 3)});
  v.hypotheses.push_back(sample.samples_on_surface());
  v.hypotheses.push_back(sample.general_position());
  if (v.hypotheses[1].met) v.hypotheses.push_back(classes_decided(sample));
}

std::vector<SiteNormal> site_normals(SampleContext& sample) {
  std::vector<SiteNormal> out;
  for (std::uint32_t i = 0; i < sample.points().size(); ++i)
    out.push_back({sample.points().exact_point(SiteId(i)), sample.site_truth(SiteId(i)).normal});
  return out;
}

Verdict run_reconstruction_check(const Check& check, SampleContext& sample,
                                 Verdict (*judge)(Verdict, const ReconstructionEvidence&, const FinishVerdict&)) {
  Verdict v = start_verdict(check, sample);
  theorem_4_1_hypotheses(v, sample);
  const FinishVerdict finish = [&sample](Verdict& out, const InstanceTally& t) { finish_verdict(out, t, sample); };
  if (!sample.surface() || !v.hypotheses[1].met || !v.hypotheses.back().met) {  // nothing to measure
    finish(v, InstanceTally(Bound::AtMost));
    if (!sample.surface()) v.detail = "needs a surface";
    return v;
  }
  const SampleSigmaTilde& tilde = sample_sigma_tilde_3(sample);
  if (!tilde.surface) {
    finish(v, InstanceTally(Bound::AtMost));
    if (v.status == Status::Holds) v.status = Status::Inconclusive;
    v.detail = tilde.why_not;
    return v;
  }
  ReconstructionEvidence e;
  e.surface = &*tilde.surface;
  e.truth = sample.surface();
  e.eps = sample.epsilon_rational();
  e.sites = site_normals(sample);
  v.measured["inner_critical_points"] = tilde.inner_critical_points;
  v.measured["inconsistencies"] = tilde.inconsistencies;
  return judge(std::move(v), e, finish);
}

}  // namespace flowcert::checks
