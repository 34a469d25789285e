#include "flowcert/proofs/checks/wrap_common.h"
#include "flowcert/proofs/checks/testing/doctors.h"

#include "flowcert/proofs/checks/separate.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace flowcert::checks {

namespace {
/// The simplex of h_Q's flow for the critical point `critical` of h_P (Sec. 6.1: the critical
/// simplices of h_Q are those of h_P, all centred).
WrapSimplexId centred_simplex(const WrapFlow& flow, const CriticalPoint& critical) {
  const auto id = flow.find(critical.simplex);
  if (!id || flow.type(*id) != WrapFlowType::Centred)
    throw std::logic_error("wrap: a critical simplex of h_P is not centred for h_Q");
  return *id;
}
}  // namespace

std::vector<WrapSimplexId> outer_by_ground_truth(SampleContext& sample, const WrapFlow& flow, std::size_t& undecided,
                                                 std::map<std::string, std::size_t>* classes) {
  if (!sample.surface()) throw std::invalid_argument("outer_by_ground_truth: needs a surface");
  std::vector<WrapSimplexId> outer;
  undecided = 0;
  const auto& points = sample.critical_points();
  const auto& truth = sample.critical_truth();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (classes) (*classes)[to_string(truth[i].kind)] += 1;
    if (truth[i].kind == CriticalClass::Undecided) ++undecided;
    if (truth[i].kind == CriticalClass::OuterMedial) outer.push_back(centred_simplex(flow, points[i]));
  }
  return outer;
}

std::vector<WrapSimplexId> outer_by_separate(SampleContext& sample, const WrapFlow& flow, std::size_t& undecided) {
  const Separation separation = separate(sample);
  undecided = separation.undecided + separation.incomplete;
  std::vector<WrapSimplexId> outer;
  const auto& points = sample.critical_points();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (separation.side[i] == MedialSide::Outer) outer.push_back(centred_simplex(flow, points[i]));
  }
  return outer;
}

namespace {
std::function<void(WrapRun&)>& doctor() {
  static std::function<void(WrapRun&)> d;
  return d;
}
}  // namespace

void testing::tamper_wrap(std::function<void(WrapRun&)> d) { doctor() = std::move(d); }

WrapRun run_modified_wrap(SampleContext& sample) {
  WrapRun run;
  run.flow = std::make_unique<WrapFlow>(sample.kernel(), sample.complex());
  run.outer = outer_by_ground_truth(sample, *run.flow, run.undecided, &run.classes);
  run.result = wrap_modified(*run.flow, run.outer);
  if (doctor()) doctor()(run);
  run.topology = topology::summarize(kept_complex(*run.flow, run.result, sample.points().size()));
  return run;
}

void push_wrap_hypotheses(Verdict& v, SampleContext& sample, const Rational& eps, const std::string& eps_text,
                          bool strict) {
  v.hypotheses.push_back(in_space(sample));
  v.hypotheses.push_back(sample.epsilon_at_most(eps, eps_text, strict));
  v.hypotheses.push_back(sample.samples_on_surface());
  v.hypotheses.push_back(sample.general_position());
}

void push_flow_hypotheses(Verdict& v, const WrapFlow& flow, const std::size_t* undecided) {
  v.hypotheses.push_back({"general position of the flow of h_Q (Sec. 6.1)", "no tie reported by WrapFlow",
                          std::to_string(flow.degeneracies().size()) + " ties", flow.general_position(),
                          HypothesisKind::GeneralPosition});
  if (undecided)
    v.hypotheses.push_back({"Separate decided every critical point (ground-truth classes)", "0 undecided",
                            std::to_string(*undecided) + " undecided", *undecided == 0});
}

bool beyond_measuring_budget(const Verdict& v, const SampleContext& sample, std::size_t max_points) {
  return !v.hypotheses_met() && sample.points().size() > max_points;
}

namespace {
std::map<std::string, CentreDoctor>& centre_doctors() {
  static std::map<std::string, CentreDoctor> d;
  return d;
}
}  // namespace

void testing::tamper_centre(const std::string& id, CentreDoctor doctor) {
  if (doctor) centre_doctors()[id] = std::move(doctor);
  else centre_doctors().erase(id);
}

ExactPoint probe_circumcentre(SampleContext& sample, const NormalProbe& probe, const std::string& id,
                              const ExtendedComplex* extended) {
  const Kernel& kernel = probe.in_extension ? extended->kernel() : sample.kernel();
  const ExactPoint c = kernel.weighted_circumcenter(*probe.cell);
  const auto it = centre_doctors().find(id);
  return it == centre_doctors().end() ? c : it->second(c, probe.x, midpoint(probe.truth.closest));
}

bool probe_applies(const NormalProbe& probe, InstanceTally& tally, const Ival& low, const Ival& high, bool high_closed,
                   const std::string& range_text, bool need_cell, const std::string& no_cell_text) {
  if (!probe.skip.empty()) {
    tally.skip(probe.skip);
    return false;
  }
  const auto above = compare(probe.delta, Bound::Above, low),
             below = compare(probe.delta, high_closed ? Bound::AtMost : Bound::Below, high);
  if (!above || !below || !*above || !*below) {
    tally.skip("δ_x not certainly in " + range_text);
    return false;
  }
  if (need_cell && !probe.cell) {
    tally.skip(no_cell_text);
    return false;
  }
  return true;
}

Hypothesis in_space(SampleContext& sample) {
  const int n = sample.points().dimension();
  return {"Σ ⊂ R³ (Sec. 6.4: the guarantees are proven in three dimensions)", "n = 3", "n = " + std::to_string(n),
          n == 3};
}

Ival relative_distance(const GroundTruth& t) { return t.distance / t.feature_size; }

InfinitySimulation sphere_extension(SampleContext& sample) {
  const int n = sample.points().dimension();
  const double eps = sample.epsilon_rational().get_d();
  const std::size_t count = n == 2 ? static_cast<std::size_t>(std::ceil(2 * M_PI / eps))
                                   : std::min<std::size_t>(20000, static_cast<std::size_t>(std::ceil(8 / (eps * eps))));
  return simulate_infinity(sample.points(), sample.complex(), std::max<std::size_t>(count, 2 * n + 2));
}

PointSet dual_weighted_sites(const PointSet& sites, const DelaunayComplex& complex) {
  const Kernel kernel(sites);
  PointSet q(sites.dimension(), true, ArithmeticMode::ExactRational);
  for (std::uint32_t ci = 0; ci < complex.finite_cells().size(); ++ci) {
    const Simplex cell = cell_simplex(complex, ci);
    q.add_exact(kernel.weighted_circumcenter(cell), kernel.circumcenter_power(cell));
  }
  return q;
}

std::optional<FlowLine> trace_flow_within_limits(const Kernel& kernel, const DelaunayComplex& complex, const ExactPoint& x,
                                                 std::size_t max_pieces, bool* truncated) {
  if (truncated) *truncated = false;
  try {
    return trace_flow(kernel, complex, x, max_pieces);
  } catch (const std::invalid_argument&) {
  }
  std::size_t ok = 0, bad = max_pieces;
  while (bad - ok > 1) {
    const std::size_t mid = (ok + bad) / 2;
    try {
      trace_flow(kernel, complex, x, mid);
      ok = mid;
    } catch (const std::invalid_argument&) {
      bad = mid;
    }
  }
  if (ok == 0) return std::nullopt;
  if (truncated) *truncated = true;
  return trace_flow(kernel, complex, x, ok);
}

std::optional<bool> in_outer_reduced_shape(const GroundTruth& t, const Ival& lambda) {
  if (t.side != CGAL::ON_POSITIVE_SIDE) return false;
  return compare(relative_distance(t), Bound::AtLeast, lambda);
}

std::optional<std::uint32_t> neighbour_cell(const DelaunayComplex& complex, std::uint32_t cell, const Simplex& facet) {
  for (std::uint32_t other : complex.star(facet[0])) {
    if (other == cell) continue;
    const Simplex s = cell_simplex(complex, other);
    if (std::all_of(facet.begin(), facet.end(), [&](SiteId q) { return s.contains(q); })) return other;
  }
  return std::nullopt;
}

Simplex facet_opposite(const Simplex& cell, int k) {
  std::vector<SiteId> f;
  for (int j = 0; j < cell.size(); ++j)
    if (j != k) f.push_back(cell[j]);
  return Simplex(f);
}

Simplex cell_simplex(const DelaunayComplex& complex, std::uint32_t cell) {
  std::vector<SiteId> s;
  for (int j = 0; j <= complex.dimension(); ++j) s.emplace_back(complex.finite_cells()[cell][static_cast<std::size_t>(j)]);
  return Simplex(s);
}

ExactPoint midpoint(const std::vector<Ival>& x) {
  ExactPoint m(x.size());
  for (std::size_t a = 0; a < x.size(); ++a)
    m[a] = Rational(0.5 * (surfaces::lower_double(x[a]) + surfaces::upper_double(x[a])));
  return m;
}

ExactPoint point_in_simplex(const PointSet& points, const Simplex& sigma, SampleRandom* random) {
  const int n = points.dimension();
  std::vector<Rational> w;
  Rational total(0);
  for (int k = 0; k < sigma.size(); ++k) {
    w.emplace_back(random ? static_cast<long>(1 + random->next() % 97) : 1L);
    total += w.back();
  }
  ExactPoint y(static_cast<std::size_t>(n), Rational(0));
  for (int k = 0; k < sigma.size(); ++k)
    for (int a = 0; a < n; ++a) y[a] += w[k] / total * points.exact(sigma[k], a);
  return y;
}

const ExtendedComplex& extended_complex(SampleContext& sample) {
  return sample.shared_result<ExtendedComplex>("P1 = P ∪ P0 (Sec. 6.2)", [&sample] {
    ExtendedComplex p1{sphere_extension(sample), nullptr};
    p1.pipeline = std::make_shared<SiteAnalysis>(p1.sim.points);
    return p1;
  });
}

std::vector<NormalProbe> normal_probes(SampleContext& sample, std::uint64_t seed, std::size_t sites,
                                       const std::vector<double>& offsets, bool ring, const ExtendedComplex* extended) {
  const PointSet& points = sample.points();
  const int n = points.dimension();
  const Kernel& kernel = sample.kernel();
  const DelaunayComplex& complex = sample.complex();
  SampleRandom random(seed);
  std::vector<NormalProbe> out;
  sites = std::min<std::size_t>(points.size(), sites);
  auto holding = [](const Kernel& kernel, const DelaunayComplex& complex, std::uint32_t ci,
                    const ExactPoint& x) -> std::optional<Simplex> {
    const Simplex s = cell_simplex(complex, ci);
    if (kernel.barycentric_signs(s, x).any_negative()) return std::nullopt;
    return s;
  };
  // The cell of `complex` holding x among p's star (and, if `ring`, the stars of its vertices).
  auto locate = [&](const Kernel& kernel, const DelaunayComplex& complex, SiteId p,
                    const ExactPoint& x) -> std::optional<Simplex> {
    for (std::uint32_t ci : complex.star(p))
      if (auto c = holding(kernel, complex, ci, x)) return c;
    if (!ring) return std::nullopt;
    for (std::uint32_t ci : complex.star(p))
      for (int j = 0; j <= n; ++j)
        for (std::uint32_t cj : complex.star(SiteId(complex.finite_cells()[ci][static_cast<std::size_t>(j)])))
          if (auto c = holding(kernel, complex, cj, x)) return c;
    return std::nullopt;
  };
  for (std::size_t k = 0; k < sites; ++k) {
    const SiteId p(static_cast<std::uint32_t>(random.next() % points.size()));
    const GroundTruth tp = sample.truth_at(points.exact_point(p));
    const std::vector<Ival> normal = surface_normal(*sample.surface(), tp.closest);
    const double f = surfaces::lower_double(tp.feature_size);
    for (double offset : offsets) {
      NormalProbe probe;
      probe.site = p;
      probe.x = points.exact_point(p);
      for (int a = 0; a < n; ++a) {
        const double na = 0.5 * (surfaces::lower_double(normal[a]) + surfaces::upper_double(normal[a]));
        probe.x[a] += Rational(offset * f * na);  // a rational point near the normal line; δ_x is certified
      }
      probe.truth = sample.truth_at(probe.x);
      if (probe.truth.closest_status != GroundTruth::Closest::Unique ||
          probe.truth.side == CGAL::ON_ORIENTED_BOUNDARY) {
        probe.skip = "x on Σ or on the medial axis";
        out.push_back(std::move(probe));
        continue;
      }
      probe.delta = relative_distance(probe.truth);
      probe.cell = locate(kernel, complex, p, probe.x);
      if (!probe.cell && extended) {
        probe.cell = locate(extended->kernel(), extended->complex(), p, probe.x);
        probe.in_extension = probe.cell.has_value();
      }
      out.push_back(std::move(probe));
    }
  }
  return out;
}

}  // namespace flowcert::checks
