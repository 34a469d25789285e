#include "flowcert/proofs/checks/sample_context.h"

#include "flowcert/io/point_io.h"
#include "flowcert/proofs/surfaces/samplers.h"

#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <sstream>

namespace flowcert::checks {

using surfaces::lower_double;
using surfaces::upper_double;

std::string to_string(CriticalClass c) {
  switch (c) {
    case CriticalClass::Surface: return "surface";
    case CriticalClass::InnerMedial: return "inner-medial";
    case CriticalClass::OuterMedial: return "outer-medial";
    case CriticalClass::Neither: return "neither";
    case CriticalClass::Undecided: return "undecided";
  }
  return "?";
}

bool is_medial(CriticalClass c) { return c == CriticalClass::InnerMedial || c == CriticalClass::OuterMedial; }

// ---- helpers ---------------------------------------------------------------------------------

Ival rational_ival(const Rational& q) {
  // an outward enclosure without the exact-rational tag: arithmetic on it stays in MPFI (the
  // tagged Ival would also carry every product exactly, at the cost of big rationals)
  Ival r;
  certified::IvalAccess::clear_exact(r);
  mpfi_set_q(r.get(), q.get_mpq_t());
  return r;
}

namespace {
using SafeInterval = CGAL::Interval_nt<true>;
SafeInterval enclose(const Rational& q) {
  const std::pair<double, double> i = CGAL::to_interval(CGAL::Gmpq(q.get_mpq_t()));
  return SafeInterval(i.first, i.second);
}
CGAL::Sign sign_of(const Rational& q) { return q < 0 ? CGAL::NEGATIVE : (q > 0 ? CGAL::POSITIVE : CGAL::ZERO); }
}  // namespace

CGAL::Sign inner_product_sign(const ExactPoint& a, const ExactPoint& b, const ExactPoint& c, const ExactPoint& d) {
  SafeInterval s(0);
  for (std::size_t i = 0; i < a.size(); ++i)
    s += (enclose(a[i]) - enclose(b[i])) * (enclose(c[i]) - enclose(d[i]));
  if (s.inf() > 0) return CGAL::POSITIVE;
  if (s.sup() < 0) return CGAL::NEGATIVE;
  Rational e = 0;
  for (std::size_t i = 0; i < a.size(); ++i) e += (a[i] - b[i]) * (c[i] - d[i]);
  return sign_of(e);
}

CGAL::Sign distance_order(const ExactPoint& v, const ExactPoint& w, const ExactPoint& p) {
  SafeInterval s(0);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const SafeInterval pi = enclose(p[i]), a = enclose(v[i]) - pi, b = enclose(w[i]) - pi;
    s += a * a - b * b;
  }
  if (s.inf() > 0) return CGAL::POSITIVE;
  if (s.sup() < 0) return CGAL::NEGATIVE;
  Rational e = 0;
  for (std::size_t i = 0; i < v.size(); ++i) e += (v[i] - p[i]) * (v[i] - p[i]) - (w[i] - p[i]) * (w[i] - p[i]);
  return sign_of(e);
}

Ival untagged(const Ival& x) {
  Ival r = x;
  certified::IvalAccess::clear_exact(r);
  return r;
}

std::vector<Ival> untagged(const std::vector<Ival>& x) {
  std::vector<Ival> out;
  out.reserve(x.size());
  for (const Ival& c : x) out.push_back(untagged(c));
  return out;
}

std::vector<Ival> to_exact_ival(const ExactPoint& x) {
  return std::vector<Ival>(x.begin(), x.end());
}

std::vector<Ival> to_ival(const ExactPoint& x) {
  std::vector<Ival> v;
  v.reserve(x.size());
  for (const Rational& c : x) v.push_back(rational_ival(c));
  return v;
}

std::vector<Ival> difference(const std::vector<Ival>& a, const std::vector<Ival>& b) {
  std::vector<Ival> d;
  d.reserve(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) d.push_back(a[i] - b[i]);
  return d;
}

Ival dot(const std::vector<Ival>& a, const std::vector<Ival>& b) {
  Ival s(0);
  for (std::size_t i = 0; i < a.size(); ++i) s = s + a[i] * b[i];
  return s;
}

Ival squared_norm(const std::vector<Ival>& a) {
  Ival s(0);  // sqr, not a·a: an enclosure containing 0 must not square to a negative lower end
  for (const Ival& c : a) s = s + sqr(c);
  return s;
}

static Ival clamp_cosine(const Ival& c) {
  // cos of an angle lies in [−1, 1]; intersect the enclosure (outward rounding may exceed it)
  const Rational lo = std::max(c.lower(), Rational(-1)), hi = std::min(c.upper(), Rational(1));
  if (lo > hi) return c;  // empty intersection: cannot happen for a true enclosure
  return Ival(lo, hi);
}

Ival angle_degrees(const std::vector<Ival>& u, const std::vector<Ival>& v) {
  const Ival norms = squared_norm(u) * squared_norm(v);
  // A vector whose certified length reaches 0 (a degenerate pole direction; fuzz_reconstruct)
  // makes any angle possible.
  if (norms.lower() <= 0) return Ival(Rational(0), Rational(180));
  const Ival c = clamp_cosine(dot(u, v) / sqrt(norms));
  return acos(c) * Ival(180) / certified::pi();
}

Ival line_angle_degrees(const std::vector<Ival>& u, const std::vector<Ival>& v) {
  const Ival a = angle_degrees(u, v);
  const Ival other = Ival(180) - a;
  return surfaces::ival_min(a, other);
}

std::vector<Ival> surface_normal(const Surface& surface, const std::vector<Ival>& y) {
  const std::size_t n = y.size();
  std::vector<certified::Ad> x;
  for (std::size_t i = 0; i < n; ++i) x.push_back(certified::Ad::variable(y[i], i, n));
  const certified::Ad F = surface.implicit_ad(x);
  std::vector<Ival> g = F.gradient;
  g.resize(n, Ival(0));
  const Ival length = sqrt(squared_norm(g));
  for (Ival& c : g) c = c / length;
  return g;
}

nlohmann::json point_json(const ExactPoint& x) {
  nlohmann::json a = nlohmann::json::array();
  for (const Rational& c : x) a.push_back(to_exact_string(c));
  return a;
}

nlohmann::json interval_json(const Ival& x) {
  return nlohmann::json::array({lower_double(x), upper_double(x)});
}

nlohmann::json point_json(const std::vector<Ival>& x) {
  nlohmann::json a = nlohmann::json::array();
  for (const Ival& c : x) a.push_back(interval_json(c));
  return a;
}

// ---- construction ----------------------------------------------------------------------------

SampleContext::SampleContext(std::string label, PointSet points, std::shared_ptr<const Surface> surface,
                             const SampleOptions& options)
    : label_(std::move(label)), pipeline_(std::move(points)), surface_(std::move(surface)), options_(options) {}

static PointSet to_point_set(const std::vector<surfaces::SamplePoint>& sample, int n) {
  PointSet points(n, false, ArithmeticMode::DoubleInput);
  for (const auto& p : sample) points.add_double(std::vector<double>(p.begin(), p.begin() + n), 0);
  return points;
}

std::unique_ptr<SampleContext> SampleContext::sample_surface(std::shared_ptr<const Surface> surface,
                                                             double eps, double delta_ratio,
                                                             const SampleOptions& options, bool exact) {
  std::ostringstream label;
  label << surface->spec() << " eps<=" << eps;
  if (delta_ratio > 0) label << " delta/eps>=" << delta_ratio;
  if (exact) label << " exact";
  label << " seed " << options.seed;
  if (exact) {
    surfaces::ExactSurfaceSample sample = surfaces::sample_epsilon_exact(*surface, eps, options.seed, delta_ratio);
    std::unique_ptr<SampleContext> context(new SampleContext(label.str(), std::move(sample.points), surface, options));
    context->target_epsilon = eps;
    // the cover proved ε(P̃) ≤ sample.target for the rounded points; the rationals are within η
    context->adopt(surfaces::exact_sample_bounds(*surface, context->points(), sample.target));
    return context;
  }
  const auto sample = surfaces::sample_epsilon(*surface, eps, options.seed, delta_ratio);
  std::unique_ptr<SampleContext> context(
      new SampleContext(label.str(), to_point_set(sample, surface->dimension()), surface, options));
  context->target_epsilon = eps;
  context->epsilon_ = surfaces::certify_epsilon(*surface, sample);
  // the sampler refined until the certified bound met the target: both are proven bounds
  context->epsilon_->upper = std::min(context->epsilon_->upper, eps);
  context->spacing_ = surfaces::certify_delta(*surface, sample);
  return context;
}

std::unique_ptr<SampleContext> SampleContext::from_points(std::string label, PointSet points,
                                                          std::shared_ptr<const Surface> surface,
                                                          const SampleOptions& options) {
  std::unique_ptr<SampleContext> context(new SampleContext(std::move(label), std::move(points), surface, options));
  if (surface) {
    if (context->points().dimension() != surface->dimension())
      throw InputError("the points are " + std::to_string(context->points().dimension()) +
                       "-dimensional but surface " + surface->spec() + " lives in R^" +
                       std::to_string(surface->dimension()));
    if (context->points().mode() == ArithmeticMode::ExactRational) {
      context->adopt(surfaces::exact_sample_bounds(*surface, context->points()));
    } else {
      const auto sample = surfaces::rounded_points(context->points());
      context->epsilon_ = surfaces::certify_epsilon(*surface, sample);
      context->spacing_ = surfaces::certify_delta(*surface, sample);
    }
  }
  return context;
}

void SampleContext::adopt(const surfaces::ExactSampleBounds& bounds) {
  epsilon_ = bounds.epsilon;
  spacing_ = bounds.spacing;
  exactly_on_surface_ = bounds.on_surface;
}

Rational SampleContext::epsilon_rational() const {
  if (!epsilon_) throw std::logic_error("epsilon_rational: no surface");
  return Rational(epsilon_->upper);
}

const Kernel& SampleContext::kernel() {
  return pipeline_.kernel();
}

const DelaunayComplex& SampleContext::complex() {
  return pipeline_.complex();
}

const CriticalAnalysis& SampleContext::analysis() {
  return pipeline_.critical();
}

const std::vector<CriticalPoint>& SampleContext::critical_points() {
  if (!critical_) {
    critical_.emplace();
    const Kernel& k = kernel();
    for (const Simplex& sigma : analysis().critical) {
      CriticalPoint c;
      c.simplex = sigma;
      c.index = sigma.dimension();
      c.location = c.index == 0 ? points().exact_point(sigma[0]) : k.weighted_circumcenter(sigma);
      critical_->push_back(std::move(c));
    }
  }
  return *critical_;
}

const std::vector<CriticalTruth>& SampleContext::critical_truth() {
  if (!truth_) {
    if (!surface_) throw std::logic_error("critical_truth: no surface");
    truth_.emplace();
    const Ival eps = Ival(epsilon_rational());
    const Ival eps2 = eps * eps;
    for (const CriticalPoint& c : critical_points()) {
      CriticalTruth t;
      t.truth = surface_->ground_truth(c.location);
      const Ival& f = t.truth.feature_size;
      t.surface_ratio = t.truth.distance / (eps2 * f);
      const bool on_medial_axis = t.truth.closest_status == GroundTruth::Closest::OnMedialAxis;
      const bool medial_defined = on_medial_axis || (!t.truth.centre_at_infinity && !t.truth.centre.empty());
      if (medial_defined) t.medial_ratio = on_medial_axis ? Ival(0) : t.truth.m / (Ival(2) * eps2 * f);
      const auto surface_side = compare(t.surface_ratio, Bound::AtMost, Ival(1));
      const auto medial_side = medial_defined ? compare(t.medial_ratio, Bound::AtMost, Ival(1))
                                              : std::optional<bool>(false);
      if (t.truth.side == CGAL::ON_ORIENTED_BOUNDARY || (surface_side && *surface_side))
        t.kind = CriticalClass::Surface;
      else if (medial_side && *medial_side)
        t.kind = t.truth.side == CGAL::ON_NEGATIVE_SIDE ? CriticalClass::InnerMedial : CriticalClass::OuterMedial;
      else if (surface_side && medial_side)
        t.kind = CriticalClass::Neither;
      else
        t.kind = CriticalClass::Undecided;
      truth_->push_back(std::move(t));
    }
  }
  return *truth_;
}

void SampleContext::tamper_critical_points(std::vector<CriticalPoint> tampered) {
  critical_ = std::move(tampered);
  truth_.reset();
  flow_complex_.reset();
  pipeline_.drop_derived();
}

void SampleContext::tamper_gradient(std::function<GeneralizedGradient(const ExactPoint&)> doctored) {
  doctored_gradient_ = std::move(doctored);
  probes_.reset();
  pipeline_.drop_derived();
  boundary_probes_.reset();
}

void SampleContext::tamper_stable_manifold(const Simplex& critical, StableManifold2 doctored) {
  stable_manifolds_[critical] = std::move(doctored);
  flow_complex_.reset();
  pipeline_.drop_derived();
}

void SampleContext::tamper_stable_manifold(const Simplex& critical, StableManifold3 doctored) {
  stable_manifolds_3_[critical] = std::move(doctored);
  flow_complex_.reset();
  pipeline_.drop_derived();
}

const StableManifold3& SampleContext::stable_manifold_3(const Simplex& critical) {
  auto it = stable_manifolds_3_.find(critical);
  if (it == stable_manifolds_3_.end())
    it = stable_manifolds_3_.emplace(critical, flowcert::stable_manifold_3(kernel(), complex(), critical)).first;
  return it->second;
}

void SampleContext::tamper_unstable_manifold(const Simplex& critical, UnstableManifold3 doctored) {
  unstable_manifolds_3_[critical] = std::move(doctored);
  pipeline_.drop_derived();
}

const UnstableManifold3& SampleContext::unstable_manifold(const Simplex& critical) {
  auto it = unstable_manifolds_3_.find(critical);
  if (it == unstable_manifolds_3_.end()) {
    // One list for every call: Outflow keys its set of critical simplices on the list
    // (critical_set_of), so a fresh copy per manifold rebuilt that set each time — quadratic over
    // a sample's ~10⁵ inner critical points (the 100k-point bench_reconstruct core).
    const std::vector<Simplex>& all = shared_result<std::vector<Simplex>>("critical simplices", [this] {
      std::vector<Simplex> list;
      for (const CriticalPoint& c : critical_points()) list.push_back(c.simplex);
      return list;
    });
    if (points().dimension() == 2) {
      it = unstable_manifolds_3_.emplace(critical, unstable_manifold_2_embedded(kernel(), complex(), critical, all)).first;
    } else {
      if (!voronoi3_) voronoi3_ = std::make_unique<VoronoiGeometry3>(kernel(), complex());
      it = unstable_manifolds_3_.emplace(critical, flowcert::unstable_manifold_3(*voronoi3_, critical, all)).first;
    }
  }
  return it->second;
}

const FlowComplex& SampleContext::flow_complex() {
  if (!flow_complex_) {
    std::vector<Simplex> critical;
    for (const CriticalPoint& c : critical_points()) critical.push_back(c.simplex);
    if (points().dimension() == 3) {
      flow_complex_ = stable_flow_complex_3(kernel(), complex(), critical,
                                            [this](const Simplex& s) -> const StableManifold3& { return stable_manifold_3(s); });
      return *flow_complex_;
    }
    flow_complex_ = stable_flow_complex_2(kernel(), complex(), critical,
                                          [this](const Simplex& s) -> const StableManifold2& { return stable_manifold(s); });
  }
  return *flow_complex_;
}

GeneralizedGradient SampleContext::gradient(const ExactPoint& x) {
  return doctored_gradient_ ? doctored_gradient_(x) : kernel().generalized_gradient(x);
}

const StableManifold2& SampleContext::stable_manifold(const Simplex& critical) {
  auto it = stable_manifolds_.find(critical);
  if (it == stable_manifolds_.end())
    it = stable_manifolds_.emplace(critical, stable_manifold_2(kernel(), complex(), critical)).first;
  return it->second;
}

// ---- poles -----------------------------------------------------------------------------------

const Poles& SampleContext::poles(SiteId p) {
  if (!poles_) compute_poles();
  return (*poles_)[p.value()];
}

void SampleContext::compute_poles() {
  const DelaunayComplex& del = complex();
  const Kernel& k = kernel();
  const int n = points().dimension();
  const auto& cells = del.finite_cells();
  std::vector<ExactPoint> vertex(cells.size());
  for (std::size_t i = 0; i < cells.size(); ++i) {
    std::vector<SiteId> ids;
    for (int a = 0; a <= n; ++a) ids.emplace_back(cells[i][a]);
    vertex[i] = k.weighted_circumcenter(Simplex(ids));
  }
  // p's star: the complex's own site → cells index (cells in increasing order, as before)
  auto star = [&del](std::uint32_t site) { return del.star(SiteId(site)); };
  poles_.emplace(points().size());
  for (std::uint32_t site = 0; site < points().size(); ++site) {
    Poles& pole = (*poles_)[site];
    const ExactPoint p = points().exact_point(SiteId(site));
    const std::vector<Ival> pi = to_ival(p);
    // hull facets through p: facets of p's star cells that contain p and bound one cell only
    std::map<std::vector<std::uint32_t>, std::pair<int, std::uint32_t>> facets;  // → (count, opposite)
    for (std::uint32_t ci : star(site)) {
      for (int drop = 0; drop <= n; ++drop) {
        if (cells[ci][drop] == site) continue;
        std::vector<std::uint32_t> f;
        for (int a = 0; a <= n; ++a)
          if (a != drop) f.push_back(cells[ci][a]);
        std::sort(f.begin(), f.end());
        auto& e = facets[f];
        e.first += 1;
        e.second = cells[ci][drop];
      }
    }
    std::vector<std::vector<Ival>> outward;
    for (const auto& [f, e] : facets) {
      if (e.first != 1) continue;
      // outward normal of the hull facet f, oriented away from the opposite vertex
      std::vector<ExactPoint> fp;
      for (std::uint32_t v : f) fp.push_back(points().exact_point(SiteId(v)));
      const ExactPoint o = points().exact_point(SiteId(e.second));
      ExactPoint normal(n);
      if (n == 2) {
        normal = {-(fp[1][1] - fp[0][1]), fp[1][0] - fp[0][0]};
      } else {
        const Rational ux = fp[1][0] - fp[0][0], uy = fp[1][1] - fp[0][1], uz = fp[1][2] - fp[0][2];
        const Rational vx = fp[2][0] - fp[0][0], vy = fp[2][1] - fp[0][1], vz = fp[2][2] - fp[0][2];
        normal = {uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx};
      }
      Rational side = 0;
      for (int a = 0; a < n; ++a) side += normal[a] * (o[a] - fp[0][a]);
      if (side > 0)
        for (Rational& c : normal) c = -c;
      std::vector<Ival> unit = to_ival(normal);
      const Ival length = sqrt(squared_norm(unit));
      for (Ival& c : unit) c = c / length;
      outward.push_back(std::move(unit));
    }
    pole.bounded = outward.empty();
    if (pole.bounded) {
      std::optional<std::uint32_t> far;
      for (std::uint32_t ci : star(site))
        if (!far || distance_order(vertex[ci], vertex[*far], p) == CGAL::POSITIVE) far = ci;
      if (!far) continue;  // a site in no finite cell (cannot happen for spanning input)
      pole.positive_pole = vertex[*far];
      pole.positive = difference(to_ival(vertex[*far]), pi);
    } else {
      pole.positive.assign(n, Ival(0));
      for (const auto& u : outward)
        for (int a = 0; a < n; ++a) pole.positive[a] = pole.positive[a] + u[a];
      const Ival count(static_cast<int>(outward.size()));
      for (Ival& c : pole.positive) c = c / count;
    }
    // p⁻: farthest vertex on the negative side of ν⁺
    std::optional<std::uint32_t> far;
    for (std::uint32_t ci : star(site)) {
      CGAL::Sign sign;
      if (pole.bounded) {
        sign = inner_product_sign(vertex[ci], p, *pole.positive_pole, p);
      } else {
        const Ival s = dot(difference(to_ival(vertex[ci]), pi), pole.positive);
        const auto negative = compare(s, Bound::Below, Ival(0));
        if (!negative) {
          pole.sign_undecided = true;
          continue;
        }
        sign = *negative ? CGAL::NEGATIVE : CGAL::POSITIVE;
      }
      if (sign != CGAL::NEGATIVE) continue;
      if (!far || distance_order(vertex[ci], vertex[*far], p) == CGAL::POSITIVE) far = ci;
    }
    if (far) {
      pole.negative_pole = vertex[*far];
      pole.negative = difference(to_ival(vertex[*far]), pi);
    }
  }
}

const SiteTruth& SampleContext::site_truth(SiteId p) {
  if (!site_truth_) {
    if (!surface_) throw std::logic_error("site_truth: no surface");
    site_truth_.emplace();
    site_truth_->reserve(points().size());
    for (std::uint32_t i = 0; i < points().size(); ++i) {
      SiteTruth t;
      t.truth = surface_->ground_truth(points().exact_point(SiteId(i)));
      t.normal = surface_normal(*surface_, t.truth.closest);
      site_truth_->push_back(std::move(t));
    }
  }
  return (*site_truth_)[p.value()];
}

// ---- probes ----------------------------------------------------------------------------------

const std::vector<Probe>& SampleContext::probes() {
  if (!probes_) {
    probes_.emplace();
    const int n = points().dimension();
    std::vector<double> lo(n, INFINITY), hi(n, -INFINITY);
    for (std::uint32_t i = 0; i < points().size(); ++i)
      for (int a = 0; a < n; ++a) {
        lo[a] = std::min(lo[a], points().approx(SiteId(i), a));
        hi[a] = std::max(hi[a], points().approx(SiteId(i), a));
      }
    std::mt19937_64 random(options_.seed * 0x9E3779B97F4A7C15ULL + 17);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (std::size_t i = 0; i < options_.probes; ++i) {
      Probe probe;
      for (int a = 0; a < n; ++a) {
        const double pad = 0.25 * (hi[a] - lo[a]);
        probe.x.emplace_back(lo[a] - pad + (hi[a] - lo[a] + 2 * pad) * unit(random));
      }
      probe.gradient = gradient(probe.x);
      if (surface_) probe.truth = surface_->ground_truth(probe.x);
      probes_->push_back(std::move(probe));
    }
  }
  return *probes_;
}

const std::vector<FlowLine>& SampleContext::probe_lines() {
  if (!probe_lines_) {
    probe_lines_.emplace();
    const auto& p = probes();
    for (std::size_t i = 0; i < p.size() && i < options_.traced_lines; ++i)
      probe_lines_->push_back(trace_flow(kernel(), complex(), p[i].x));
  }
  return *probe_lines_;
}

const std::vector<BoundaryProbe>& SampleContext::boundary_probes() {
  if (!boundary_probes_) {
    if (!surface_) throw std::logic_error("boundary_probes: no surface");
    boundary_probes_.emplace();
    const int n = points().dimension();
    const auto domain = surface_->parameter_domain();
    const double eps = epsilon_->upper;
    std::mt19937_64 random(options_.seed * 0xD1B54A32D192ED03ULL + 29);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (std::size_t attempt = 0; attempt < 4 * options_.boundary_probes &&
                                  boundary_probes_->size() < options_.boundary_probes; ++attempt) {
      const surfaces::ParamBox& box = domain[static_cast<std::size_t>(unit(random) * domain.size()) % domain.size()];
      surfaces::ParamBox at = box;
      double u[2] = {0, 0};
      for (int a = 0; a < surface_->parameter_dimension(); ++a) {
        u[a] = box.lo[a] + (box.hi[a] - box.lo[a]) * unit(random);
        at.lo[a] = at.hi[a] = u[a];
      }
      const auto y = surface_->point_double(box.patch, u);
      const auto normal = surface_->normal(at);
      const double f = surface_->feature_size_double(box.patch, u);
      const double delta = eps * eps * (1 + 9 * unit(random));  // δ ∈ [ε², 10ε²]
      BoundaryProbe probe;
      for (int a = 0; a < n; ++a) {
        const double nm = 0.5 * lower_double(normal[a]) + 0.5 * upper_double(normal[a]);
        probe.x.emplace_back(y[a] - delta * f * nm);
      }
      probe.truth = surface_->ground_truth(probe.x);
      if (probe.truth.side != CGAL::ON_NEGATIVE_SIDE ||
          probe.truth.closest_status != GroundTruth::Closest::Unique || probe.truth.centre_at_infinity)
        continue;
      probe.delta = probe.truth.distance / probe.truth.feature_size;
      probe.gradient = gradient(probe.x);
      boundary_probes_->push_back(std::move(probe));
    }
  }
  return *boundary_probes_;
}

// ---- hypotheses ------------------------------------------------------------------------------

static std::string short_double(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

Hypothesis SampleContext::epsilon_at_most(const Rational& bound, const std::string& bound_text, bool strict) const {
  Hypothesis h;
  h.name = std::string("ε ") + (strict ? "< " : "≤ ") + bound_text;
  h.required = std::string("certified epsilon_upper ") + (strict ? "< " : "<= ") + bound_text;
  if (!epsilon_) {
    h.actual = "no surface: ε unknown";
    return h;
  }
  h.actual = short_double(epsilon_->upper);
  const Rational e(epsilon_->upper);
  h.met = strict ? e < bound : e <= bound;
  return h;
}

Hypothesis SampleContext::has_surface() const {
  Hypothesis h{"known surface Σ", "--surface SPEC (ground truth)", surface_ ? surface_->spec() : "none", surface_ != nullptr};
  return h;
}

Hypothesis SampleContext::samples_on_surface() const {
  // The thesis takes P ⊂ Σ. Samples are doubles: X(u) rounded, off Σ by a few ulps. We accept
  // max s(p)/f(p̂) ≤ 2^-40 as "on Σ" (docs/checks.md); noisy samples fail this hypothesis.
  Hypothesis h;
  if (exactly_on_surface_) {  // exact rationals with F(p) = 0 decided for every p
    h.name = "P ⊂ Σ (exact rationals)";
    h.required = "F(p) = 0 for every p";
    h.actual = "F(p) = 0 for all " + std::to_string(points().size());
    h.met = true;
    return h;
  }
  h.name = "P ⊂ Σ (up to rounding to doubles)";
  h.required = "max s(p)/f(p̂) <= 2^-40";
  if (!spacing_) {
    h.actual = "no surface";
    return h;
  }
  h.actual = short_double(spacing_->offset_upper);
  h.met = spacing_->offset_upper <= std::ldexp(1.0, -40);
  return h;
}

Hypothesis SampleContext::general_position() {
  const CriticalAnalysis& a = analysis();
  Hypothesis h{"general position (Assumptions 1.3, 2.2)", "no degeneracy reported",
               std::to_string(a.degeneracies.size()) + " degeneracies", a.general_position(),
               HypothesisKind::GeneralPosition};
  return h;
}

std::vector<Hypothesis> SampleContext::surface_sample_hypotheses(const Rational& eps_bound,
                                                                 const std::string& bound_text, bool strict) {
  std::vector<Hypothesis> hs{has_surface()};
  if (!surface_) return hs;
  hs.push_back(epsilon_at_most(eps_bound, bound_text, strict));
  hs.push_back(samples_on_surface());
  hs.push_back(general_position());
  return hs;
}

}  // namespace flowcert::checks
