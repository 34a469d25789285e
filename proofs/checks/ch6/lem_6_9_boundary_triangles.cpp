// Lemma 6.9 (thesis.txt lines 7604-7823): "Let ε ≤ 0.03 and δ = ε. Let D be as defined in Lemma
// 6.8 for λ = δ = ε. Let τ be a Delaunay triangle on the boundary of |D| and let v_i be the vertex
// of the Voronoi edge dual to τ that is contained in S*_δ. Furthermore, let x be any intersection
// point of e and the outer boundary of Σ_δ. Then (1) τ is flat, (2) for every point y ∈ τ, the
// angle between the vectors x − y and n⁺_τ (n⁻_τ), is at most
//     r/(1 − 3r) + β(ℓ/(1 − r)) + arcsin(r/ℓ),
// where r = r(ε, δ) and ℓ = ℓ(ε, δ) are defined in Lemma 3.2. Finally (3) v_i is on the same side
// of the plane of τ as x and is farther away from this plane than x." (Lemma 6.9 is for R³: the
// proof uses Lemma 4.9 of [35], proven in R³ only.)
//
// Measured on the sample itself (P1 = P): D = the cells whose circumcentre is certified in S*_ε
// (`in_outer_reduced_shape`, all cells). τ: up to 400 triangles with one cell σ_i ∈ D and one
// σ_o ∉ D (hull triangles, whose dual is a ray, are skipped); v_i, v_o their circumcentres; e =
// [v_o, v_i]. x: bisection on e (48 steps, exact rational points) between a point certainly not in
// S*_ε and one certainly in it; x is the box spanned by the final bracket (an intersection point
// of e with ∂S*_ε, the outer boundary of Σ_ε, lies in it; the statement is for any such point,
// the one bisection finds is measured). n_τ = the exact normal (q − p) × (r − p);
//   (1) flat: ⟨n_τ, n_q⟩ has the same certified sign at the three vertices q (n_q the outward
//       normal of Σ at q); n⁺_τ is n_τ oriented by that sign;
//   (2) ∠(x − y, n⁺_τ) ≤ r/(1−3r) + β(ℓ/(1−r)) + arcsin(r/ℓ) (degrees, MPFI) at the vertices y of
//       τ — the angle grows with ‖y − x₀‖ (the proof's argument), so the vertices are the worst y;
//       r = ε√((1+ε)/(1−ε)), ℓ = ε√(2+ε) (Lemma 3.2 with λ = ε), β of Lemma 4.9 (claims' reading);
//   (3) ⟨v_i − p, n_τ⟩ / ⟨x − p, n_τ⟩ > 1 (same side, farther).
// (2) is the primary family; (1) and (3) are secondary families of the verdict.
// `tamper_lemma_6_9_point` lets tests doctor x (a constructed counterexample).
#include "flowcert/proofs/checks/wrap_common.h"
#include "flowcert/proofs/checks/testing/doctors.h"
#include "flowcert/proofs/claims/thesis_claims.h"

#include <algorithm>

namespace flowcert::checks {

namespace {
std::function<ExactPoint(const ExactPoint&, const ExactPoint&)>& point_doctor() {
  static std::function<ExactPoint(const ExactPoint&, const ExactPoint&)> d;
  return d;
}

ExactPoint along(const ExactPoint& a, const ExactPoint& b, const Rational& t) {
  ExactPoint y(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) y[k] = a[k] + t * (b[k] - a[k]);
  return y;
}
}  // namespace

void testing::tamper_lemma_6_9_point(std::function<ExactPoint(const ExactPoint& x, const ExactPoint& centroid)> doctor) {
  point_doctor() = std::move(doctor);
}

static Verdict run_lemma_6_9(const Check& check, SampleContext& sample) {
  Verdict v = start_verdict(check, sample);
  if (missing_surface(v, sample)) return v;
  push_wrap_hypotheses(v, sample, Rational(3, 100), "0.03");
  v.quantity = "max ∠(x − y, n⁺_τ) (degrees) over vertices y of triangles τ on ∂|D|, against the bound";
  InstanceTally angle(Bound::AtMost), flat(Bound::AtMost), side(Bound::Above);
  // Below the hypotheses only small samples are measured (tests, the quick suite): costly, decided.
  if (!v.hypotheses_met() && (sample.points().size() > 5000 || sample.points().dimension() != 3)) {
    finish_verdict(v, angle, sample);
    return v;
  }
  const PointSet& points = sample.points();
  const Kernel& kernel = sample.kernel();
  const DelaunayComplex& complex = sample.complex();
  const Rational e = sample.epsilon_rational();
  const Ival eps(e);
  const Ival r = eps * sqrt((Ival(1) + eps) / (Ival(1) - eps)), ell = eps * sqrt(Ival(2) + eps);
  const Ival to_degrees = Ival(180) / certified::pi();
  Ival bound;
  try {
    bound = (r / (Ival(1) - Ival(3) * r) + claims::lemma_4_9_beta(ell / (Ival(1) - r)) + asin(r / ell)) * to_degrees;
  } catch (const certified::IntervalDomainError&) {
    // Far outside the hypotheses (ε ≫ 1/10) Lemma 4.9's β is undefined: there is no bound to
    // measure against. Within them the arguments stay in the arcsines' domains.
    if (v.hypotheses_met()) throw;
    v.measured["angle_bound_degrees"] = "undefined at this ε (an arcsine argument of Lemma 4.9's β leaves [-1, 1])";
    finish_verdict(v, angle, sample);
    return v;
  }
  v.measured["angle_bound_degrees"] = interval_json(bound);

  const std::size_t cells = complex.finite_cells().size();
  std::vector<ExactPoint> centre(cells);
  std::vector<std::optional<bool>> in_d(cells);
  for (std::uint32_t ci = 0; ci < cells; ++ci) {
    centre[ci] = kernel.weighted_circumcenter(cell_simplex(complex, ci));
    in_d[ci] = in_outer_reduced_shape(sample.truth_at(centre[ci]), eps);
  }
  SampleRandom random(sample.options().seed * 3041 + 23);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> boundary;  // (σ_i ∈ D, σ_o ∉ D) across τ
  std::vector<Simplex> triangles;
  std::size_t undecided_pairs = 0, hull_triangles = 0;
  for (std::uint32_t ci = 0; ci < cells; ++ci) {
    if (!in_d[ci] || !*in_d[ci]) continue;
    const Simplex cell = cell_simplex(complex, ci);
    for (int k = 0; k < cell.size(); ++k) {
      const Simplex tau = facet_opposite(cell, k);
      const auto co = neighbour_cell(complex, ci, tau);
      if (!co) {
        ++hull_triangles;
        continue;
      }
      if (!in_d[*co]) ++undecided_pairs;
      if (in_d[*co] && !*in_d[*co]) {
        boundary.emplace_back(ci, *co);
        triangles.push_back(tau);
      }
    }
  }
  const std::size_t budget = std::min<std::size_t>(boundary.size(), 400);
  for (std::size_t k = 0; k < budget; ++k) {
    const std::size_t j = k + random.next() % (boundary.size() - k);
    std::swap(boundary[k], boundary[j]);
    std::swap(triangles[k], triangles[j]);
  }
  if (undecided_pairs > 0) angle.skip("triangles of ∂|D| not decided (a neighbour cell's membership straddles)");
  std::size_t bisections_stopped = 0;
  for (std::size_t k = 0; k < budget; ++k) {
    const Simplex& tau = triangles[k];
    const ExactPoint& vi = centre[boundary[k].first];
    const ExactPoint& vo = centre[boundary[k].second];
    // Bisection on e = [v_o, v_i] for the crossing of ∂S*_ε.
    Rational lo(0), hi(1);
    for (int step = 0; step < 48; ++step) {
      const Rational mid = (lo + hi) / 2;
      const auto in = in_outer_reduced_shape(sample.truth_at(along(vo, vi, mid)), eps);
      if (!in) {
        ++bisections_stopped;
        break;
      }
      (*in ? hi : lo) = mid;
    }
    ExactPoint x_lo = along(vo, vi, lo), x_hi = along(vo, vi, hi);
    const ExactPoint g = point_in_simplex(points, tau, nullptr);
    if (point_doctor()) {
      x_lo = point_doctor()(x_lo, g);
      x_hi = point_doctor()(x_hi, g);
    }
    std::vector<Ival> x;
    for (std::size_t a = 0; a < 3; ++a)
      x.push_back(Ival(std::min(x_lo[a], x_hi[a]), std::max(x_lo[a], x_hi[a])));
    const std::vector<Ival> p = to_ival(points.exact_point(tau[0]));
    const std::vector<Ival> u = difference(to_ival(points.exact_point(tau[1])), p),
                            w = difference(to_ival(points.exact_point(tau[2])), p);
    std::vector<Ival> normal{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    auto witness = [&, k](const char* what) {
      return nlohmann::json{{"claim", what}, {"tau", site_list(tau)}, {"v_i", point_json(vi)}, {"v_o", point_json(vo)},
                            {"x", point_json(x)}};
    };
    // (1) flatness: the orientation of n_τ by the normal at each vertex.
    int sign = 0;
    bool decided = true, consistent = true;
    for (SiteId q : tau) {
      const Ival c = dot(normal, sample.site_truth(q).normal);
      const auto positive = compare(c, Bound::Above, Ival(0)), negative = compare(c, Bound::Below, Ival(0));
      const int s = positive && *positive ? 1 : (negative && *negative ? -1 : 0);
      if (s == 0) decided = false;
      else if (sign == 0) sign = s;
      else if (s != sign) consistent = false;
    }
    if (!consistent) {
      flat.record_decided(false, 1, [&] { return witness("(1) τ is flat"); });
      continue;
    }
    if (!decided) {
      flat.record(Ival(Rational(-1), Rational(1)), Ival(0), [&] { return witness("(1) τ is flat (sign undecided)"); });
      continue;
    }
    flat.record_decided(true, 0, [&] { return witness("(1) τ is flat"); });
    if (sign < 0)
      for (Ival& c : normal) c = -c;
    // (2) the angle at the vertices.
    for (SiteId q : tau) {
      const Ival a = angle_degrees(difference(x, to_ival(points.exact_point(q))), normal);
      angle.record(a, bound, [&, q] {
        nlohmann::json j = witness("(2) angle bound");
        j["y"] = q.value();
        j["angle_degrees"] = interval_json(a);
        return j;
      });
    }
    // (3) v_i beyond x on the same side of the plane of τ.
    const Ival di = dot(difference(to_ival(vi), p), normal), dx = dot(difference(x, p), normal);
    const auto dx_positive = compare(dx, Bound::Above, Ival(0)), dx_negative = compare(dx, Bound::Below, Ival(0));
    if ((dx_positive && *dx_positive) || (dx_negative && *dx_negative)) {
      const Ival ratio = di / dx;
      side.record(ratio, Ival(1), [&] {
        nlohmann::json j = witness("(3) v_i on x's side, farther");
        j["ratio"] = interval_json(ratio);
        return j;
      });
    } else {
      side.record(Ival(Rational(-1), Rational(1)), Ival(1), [&] { return witness("(3) x's side undecided"); });
    }
  }
  v.measured["cells_in_D"] = std::count_if(in_d.begin(), in_d.end(), [](const auto& b) { return b && *b; });
  v.measured["boundary_triangles"] = boundary.size();
  v.measured["boundary_triangles_measured"] = budget;
  v.measured["hull_triangles_of_D_skipped"] = hull_triangles;
  v.measured["bisections_stopped_undecided"] = bisections_stopped;
  v.bound = surfaces::lower_double(bound);
  finish_verdict(v, angle, sample);
  flat.finish_secondary(v, "flat", "(1) triangles of ∂|D| not flat (must be 0)");
  side.finish_secondary(v, "v_i_beyond_x", "(3) ⟨v_i − p, n_τ⟩/⟨x − p, n_τ⟩ > 1");
  return v;
}

Check lemma_6_9() {
  Check c;
  c.id = "lem-6.9";
  c.reference = "Lemma 6.9";
  c.lines = "7604-7823";
  c.statement = "ε ≤ 0.03, δ = λ = ε, τ a triangle on ∂|D|, e its dual edge, x ∈ e ∩ outer ∂Σ_δ ⇒ (1) τ is flat, (2) "
                "∠(x − y, n⁺_τ) ≤ r/(1−3r) + β(ℓ/(1−r)) + arcsin(r/ℓ) for y ∈ τ, (3) v_i is beyond x on x's side of τ";
  c.measures = "D from certified circumcentre positions; up to 400 triangles of ∂|D|; x bracketed on e by exact "
               "bisection; flatness by certified normal signs, the angle at τ's vertices (MPFI), the side ratio";
  c.run = [c](SampleContext& s) { return run_lemma_6_9(c, s); };
  return c;
}

}  // namespace flowcert::checks
