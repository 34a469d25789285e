// The cone envelopes of Sec. 4.1.1 (thesis.txt lines 4568-4766): see cone_envelope.h.
#include "flowcert/proofs/checks/cone_envelope.h"
#include "flowcert/proofs/checks/testing/doctors.h"

#include <algorithm>
#include <chrono>
#include <set>

namespace flowcert::checks {

namespace {

std::function<void(FlowLine&, const ExactPoint&)>& line_doctor() {
  static std::function<void(FlowLine&, const ExactPoint&)> d;
  return d;
}

/// An uncertain root: it may be a hit at λ ≥ `from`.
struct Uncertain {
  Rational from;
  std::string why;
};

Rational positive_part(const Rational& x) { return x < 0 ? Rational(0) : x; }

}  // namespace

void testing::tamper_lemma_4_5_line(std::function<void(FlowLine& line, const ExactPoint& x)> doctor) {
  line_doctor() = std::move(doctor);
}

void apply_lemma_4_5_doctor(FlowLine& line, const ExactPoint& x) {
  if (line_doctor()) line_doctor()(line, x);
}

ConeEnvelope::ConeEnvelope(SampleContext& sample) : sample_(&sample), eps_(sample.epsilon_rational()) {
  const Ival cos_theta = cos(cone_angle(eps_));
  cos2_ = sqr(cos_theta);
  four_eps2_ = Ival(4) * Ival(eps_) * Ival(eps_);
  const PointSet& points = sample.points();
  const int n = points.dimension();
  std::vector<std::vector<double>> doubles;
  double magnitude = 0;
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    const SiteTruth& t = sample.site_truth(SiteId(i));
    const Ival reach = t.truth.feature_size * cos_theta;
    cones_.push_back({to_ival(points.exact_point(SiteId(i))), t.normal, sqr(reach)});
    reach_max_ = std::max(reach_max_, surfaces::upper_double(reach));
    const Rational depth = (reach + t.truth.distance).upper();
    if (depth > depth_bound_) depth_bound_ = depth;
    std::vector<double> x(n);
    for (int k = 0; k < n; ++k) x[k] = points.approx(SiteId(i), k), magnitude = std::max(magnitude, std::fabs(x[k]));
    doubles.push_back(std::move(x));
  }
  // the doubles are within an ulp of the sites, the fibre's centre within its enclosure's width:
  // a pad a million times larger
  pad_ = 1e-9 * (1 + magnitude);
  grid_ = PointGrid(std::move(doubles));
}

Fibre ConeEnvelope::fibre_at(const std::vector<Ival>& y) const {
  const std::vector<Rational> z = surfaces::midpoint(y);
  const GroundTruth g = sample_->truth_at(z);
  const Ival e = surfaces::distance(y, z);
  return {y, surface_normal(*sample_->surface(), y), g.feature_size + surfaces::ival(-1, 1) * (Ival(2) * e)};
}

Fibre ConeEnvelope::fibre_of(const GroundTruth& truth) const {
  return {truth.closest, surface_normal(*sample_->surface(), truth.closest), truth.feature_size};
}

FirstHit ConeEnvelope::first_hit_within(const Fibre& fibre, int side, const Rational& limit) const {
  FirstHit out;
  out.searched = limit;
  const std::vector<Ival> m = signed_normal(fibre.normal, side);
  const Ival L(limit);
  std::vector<double> centre;
  for (const Ival& c : fibre.y) centre.push_back(mid(c));
  const double radius = (limit.get_d() + reach_max_) * (1 + 1e-9) + pad_;
  std::vector<Uncertain> uncertain;
  std::optional<Rational> best_lo, best_hi;
  std::vector<std::pair<SiteId, Ival>> hits;
  for (std::size_t i : grid_.near(centre, radius)) {
    ++out.candidates;
    const Cone& cone = cones_[i];
    const std::vector<Ival> axis = signed_normal(cone.normal, side);
    const std::vector<Ival> w = difference(fibre.y, cone.apex);
    const LineConeQuadratic qd = line_cone_quadratic(w, m, axis, cos2_);
    const std::optional<bool> a_positive = compare(qd.A, Bound::Above, Ival(0));
    const std::optional<bool> a_negative = compare(qd.A, Bound::Below, Ival(0));
    if (!a_positive.value_or(false) && !a_negative.value_or(false)) {
      uncertain.push_back({Rational(0), "A ≈ 0 (the fibre nearly along a generator of the cone of site " +
                                            std::to_string(i) + ")"});
      continue;
    }
    const Ival D = sqr(qd.B) - Ival(4) * qd.A * qd.C;
    if (compare(D, Bound::Below, Ival(0)) == std::optional<bool>(true)) continue;  // no real root
    const bool exists = compare(D, Bound::AtLeast, Ival(0)) == std::optional<bool>(true);
    const Ival root_d = sqrt(exists ? D : Ival(Rational(0), positive_part(D.upper())));
    for (const Ival& root : {(Ival(0) - qd.B - root_d) / (Ival(2) * qd.A), (Ival(0) - qd.B + root_d) / (Ival(2) * qd.A)}) {
      if (compare(root, Bound::AtMost, Ival(0)) == std::optional<bool>(true)) continue;  // at or behind y
      if (compare(root, Bound::Above, L) == std::optional<bool>(true)) continue;         // beyond the search
      const Rational from = positive_part(root.lower());
      if (!exists) {
        uncertain.push_back({from, "tangency undecided (cone of site " + std::to_string(i) + ")"});
        continue;
      }
      if (compare(root, Bound::Above, Ival(0)) != std::optional<bool>(true) ||
          compare(root, Bound::AtMost, L) != std::optional<bool>(true)) {
        uncertain.push_back({from, "root at an end of the searched range (site " + std::to_string(i) + ")"});
        continue;
      }
      const std::vector<Ival> z = along(w, root, m);  // the root's point − p
      const std::optional<bool> nappe = compare(dot(z, axis), Bound::Above, Ival(0));
      if (nappe == std::optional<bool>(false)) continue;  // the opposite nappe
      if (!nappe) {
        uncertain.push_back({from, "nappe undecided (site " + std::to_string(i) + ")"});
        continue;
      }
      const std::optional<bool> inside = compare(squared_norm(z), Bound::AtMost, cone.reach2);
      if (inside == std::optional<bool>(false)) continue;  // beyond the reach f(p) cos θ
      if (!inside) {
        uncertain.push_back({from, "hit on the boundary circle of the cone of site " + std::to_string(i)});
        continue;
      }
      const Rational lo = root.lower(), hi = root.upper();
      if (!best_lo || lo < *best_lo) best_lo = lo;
      if (!best_hi || hi < *best_hi) best_hi = hi;
      hits.emplace_back(SiteId(static_cast<std::uint32_t>(i)), root);
    }
  }
  for (const Uncertain& u : uncertain)
    if (!best_hi || u.from < *best_hi) {
      out.kind = FirstHit::Kind::Undecided;
      out.why = u.why;
      return out;
    }
  if (!best_lo) {
    out.kind = FirstHit::Kind::None;
    return out;
  }
  out.kind = FirstHit::Kind::Hit;
  out.lambda = Ival(*best_lo, *best_hi);
  for (const auto& [site, root] : hits) {
    if (root.upper() != *best_hi) continue;
    bool first = true;
    for (const auto& [other, r] : hits)
      if (other != site && r.lower() <= root.upper()) first = false;
    if (first) out.site = site;
  }
  return out;
}

FirstHit ConeEnvelope::first_hit(const Fibre& fibre, int side, const Rational& at_least) const {
  const Rational reach = fibre.f.lower();
  if (reach <= 0) {
    FirstHit out;
    out.why = "f(y) not certainly positive";
    return out;
  }
  Rational first = std::max(at_least, (four_eps2_ * fibre.f).upper());
  if (first > reach) first = reach;
  FirstHit hit = first_hit_within(fibre, side, first);
  if (hit.kind != FirstHit::Kind::None || first == reach) return hit;
  return first_hit_within(fibre, side, reach);
}

EnvelopePosition ConeEnvelope::locate(const ExactPoint& x) const {
  EnvelopePosition out;
  out.truth = sample_->truth_at(x);
  const GroundTruth& g = out.truth;
  if (g.side == CGAL::ON_ORIENTED_BOUNDARY) {
    out.kind = EnvelopePosition::Kind::Within;
    out.ratio = Ival(0);
    return out;
  }
  out.side = g.side == CGAL::ON_POSITIVE_SIDE ? +1 : -1;
  if (compare(g.distance, Bound::Above, Ival(depth_bound_)) == std::optional<bool>(true)) {
    // deeper than every point of ∇ ∪ ∆: beyond the envelope on x's side, whatever x̂'s fibre
    out.kind = out.side > 0 ? EnvelopePosition::Kind::BeyondOuter : EnvelopePosition::Kind::BeyondInner;
    out.ratio = g.distance / Ival(depth_bound_);
    out.why = "s(x) beyond every cone point's distance from Σ";
    return out;
  }
  out.hit = first_hit(fibre_of(g), out.side, g.distance.upper());
  switch (out.hit.kind) {
    case FirstHit::Kind::Undecided:
      out.why = "first hit undecided: " + out.hit.why;
      return out;
    case FirstHit::Kind::None:  // first_hit searched the whole reach: the fibre has no envelope point
      out.why = "no envelope point within the reach f(x̂) on x̂'s fibre";
      return out;
    case FirstHit::Kind::Hit:
      break;
  }
  out.ratio = g.distance / out.hit.lambda;
  const std::optional<bool> beyond = compare(g.distance, Bound::Above, out.hit.lambda);
  if (!beyond) {
    out.why = "on the envelope up to the enclosures";
    return out;
  }
  out.kind = !*beyond ? EnvelopePosition::Kind::Within
                      : (out.side > 0 ? EnvelopePosition::Kind::BeyondOuter : EnvelopePosition::Kind::BeyondInner);
  return out;
}

const ConeEnvelope& sample_cone_envelope(SampleContext& sample) {
  return sample.shared_result<ConeEnvelope>("cone_envelope", [&] { return ConeEnvelope(sample); });
}

const EnvelopeFibres& sample_envelope_fibres(SampleContext& sample) {
  return sample.shared_result<EnvelopeFibres>("cone_envelope_fibres", [&] {
    const auto start = std::chrono::steady_clock::now();
    const ConeEnvelope& envelope = sample_cone_envelope(sample);
    EnvelopeFibres out;
    for (const std::vector<Ival>& y : surface_grid(*sample.surface(), 3000)) {
      EnvelopeFibre e;
      e.fibre = envelope.fibre_at(y);
      e.outer = envelope.first_hit(e.fibre, +1);
      e.inner = envelope.first_hit(e.fibre, -1);
      out.fibres.push_back(std::move(e));
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return out;
  });
}

namespace {
ExactPoint centroid(const std::vector<const ExactPoint*>& points) {
  ExactPoint c((*points[0]).size(), Rational(0));
  for (const ExactPoint* p : points)
    for (std::size_t a = 0; a < c.size(); ++a) c[a] += (*p)[a];
  for (Rational& x : c) x /= Rational(static_cast<long>(points.size()));
  return c;
}
}  // namespace

void judge_output_in_cone_neighbourhood(const topology::SimplicialComplex& output, const ConeEnvelope& envelope,
                                        InstanceTally& tally) {
  std::set<ExactPoint> sites;
  const PointSet& points = envelope.sample().points();
  for (std::uint32_t i = 0; i < points.size(); ++i) sites.insert(points.exact_point(SiteId(i)));
  auto measure = [&](const ExactPoint& x, const char* where) {
    if (sites.count(x)) {  // a sample point: on Σ by the hypothesis P ⊂ Σ (off it only by rounding)
      tally.record_decided(true, 0, [&] { return nlohmann::json{{"x", point_json(x)}, {"where", "sample point"}}; });
      return;
    }
    const EnvelopePosition at = envelope.locate(x);
    const Witness witness = [&] {
      nlohmann::json w{{"x", point_json(x)}, {"where", where}, {"side", at.side}, {"s", interval_json(at.truth.distance)},
                       {"x_hat", point_json(at.truth.closest)}};
      if (at.hit.kind == FirstHit::Kind::Hit) w["lambda_star"] = interval_json(at.hit.lambda);
      if (at.hit.site) w["cone_site"] = at.hit.site->value();
      if (!at.why.empty()) w["why"] = at.why;
      return w;
    };
    switch (at.kind) {
      case EnvelopePosition::Kind::Undecided:
        if (at.hit.kind != FirstHit::Kind::Hit) {  // no λ* to compare with: counted, never guessed
          tally.skip(at.why);
          return;
        }
        tally.record(at.ratio, Ival(1), witness);  // on the envelope up to the enclosures: straddles 1
        return;
      case EnvelopePosition::Kind::BeyondOuter:
      case EnvelopePosition::Kind::BeyondInner:
      case EnvelopePosition::Kind::Within:
        tally.record(at.ratio, Ival(1), witness);
        return;
    }
  };
  for (std::uint32_t i = 0; i < output.vertex_count(); ++i) measure(output.position(topology::VertexId(i)), "vertex");
  for (int d = 1; d <= std::min(2, output.dimension()); ++d)
    for (std::size_t k = 0; k < output.count(d); ++k) {
      const auto s = output.simplex(d, k);
      std::vector<const ExactPoint*> corners;
      for (std::size_t j = 0; j < s.size(); ++j) corners.push_back(&output.position(s[j]));
      measure(centroid(corners), d == 1 ? "edge midpoint" : "centroid");
    }
}

}  // namespace flowcert::checks
