// flowcert sample --surface SPEC (--eps E [--delta-ratio R] | --n N) [--exact] [--noise X]
//                 [--seed S] -o FILE [--certificate FILE.json]
// flowcert certify FILE --surface SPEC [--delta] [--exact-input] [--json FILE]
// flowcert surface SPEC --query x,y[,z] [--json FILE]
//
// Analytic surfaces with certified ground truth, samplers, and certified ε/δ bounds
// (proofs/surfaces/; thesis Sec. 1.6).
#include "flowcert/apps/commands.h"
#include "flowcert/apps/option_checks.h"
#include "flowcert/apps/output.h"
#include "flowcert/io/decimal.h"
#include "flowcert/apps/progress.h"
#include "flowcert/io/point_io.h"
#include "flowcert/proofs/surfaces/epsilon_certificate.h"
#include "flowcert/proofs/surfaces/samplers.h"
#include "flowcert/proofs/surfaces/ellipsoid.h"
#include "flowcert/proofs/surfaces/surface.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

namespace flowcert::app {

namespace {

using namespace flowcert::surfaces;
using json = nlohmann::json;

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

json interval_json(const Ival& x) { return json::array({lower_double(x), upper_double(x)}); }
json vector_json(const std::vector<Ival>& v) {
  json a = json::array();
  for (const Ival& c : v) a.push_back(interval_json(c));
  return a;
}

std::string interval_text(const Ival& x) { return x.exact() ? to_exact_string(*x.exact()) : x.to_string(10); }

void write_double_points(std::ostream& out, const std::vector<SamplePoint>& points, int n,
                         const std::string& what) {
  out << "# flowcert sample: " << what << "\n"
      << "# " << points.size()
      << " points; each coordinate is an IEEE double, written as the shortest decimal that reads back to it\n";
  for (const SamplePoint& p : points) {
    out << shortest_decimal(p[0]) << " " << shortest_decimal(p[1]);
    if (n == 3) out << " " << shortest_decimal(p[2]);
    out << "\n";
  }
}

json bounds_json(const Surface& s, const EpsilonBounds& e, double epsilon_upper) {
  json j;
  j["epsilon_upper"] = epsilon_upper;
  j["epsilon_lower"] = e.lower;
  j["epsilon_witness"] = json::array();
  for (int i = 0; i < s.dimension(); ++i) j["epsilon_witness"].push_back(e.witness[i]);
  j["boxes"] = e.boxes;
  j["complete"] = e.complete;
  j["f0"] = interval_json(s.min_feature_size());
  return j;
}

// ---- sample ----------------------------------------------------------------------------------

struct SampleArguments {
  std::string surface, output, certificate;
  double eps = 0, delta_ratio = 0, noise = 0;
  std::size_t n = 0;
  std::uint64_t seed = 1;
  bool exact = false, quiet = false;
};

int run_sample(const SampleArguments& args) {
  const auto start = std::chrono::steady_clock::now();
  const std::unique_ptr<Surface> s = make_surface(args.surface);
  if ((args.eps > 0) == (args.n > 0)) throw InputError("give exactly one of --eps E or --n N");
  if (args.eps < 0 || args.eps > 1) throw InputError("--eps must lie in (0, 1]");
  if (args.delta_ratio < 0 || args.delta_ratio > 0.8)
    throw InputError("--delta-ratio must lie in (0, 0.8]");
  if (args.delta_ratio > 0 && args.eps == 0) throw InputError("--delta-ratio needs --eps");
  if (args.noise < 0 || args.noise >= 1) throw InputError("--noise must lie in [0, 1)");
  auto write_exact = [&](const PointSet& points, const std::string& how) {
    write_output(args.output, [&](std::ostream& out) {
      out << "# flowcert sample: " << s->spec() << " " << how << " --exact, " << points.size()
          << " points, every one exactly on the surface (exact rationals p/q; read with --exact-input)\n";
      for (std::size_t i = 0; i < points.size(); ++i) {
        for (int a = 0; a < points.dimension(); ++a)
          out << (a ? " " : "") << to_exact_string(points.exact(SiteId(static_cast<std::uint32_t>(i)), a));
        out << "\n";
      }
    });
  };
  if (args.exact && args.eps > 0) {
    // An ε-sample of rationals exactly on Σ (the families with a rational parametrisation)
    if (args.noise > 0) throw InputError("--exact puts every point on the surface: no --noise");
    ProgressLine progress(args.quiet);
    progress.update("sampling " + s->spec() + " exactly", 0, 2);
    ExactSurfaceSample sample = sample_epsilon_exact(*s, args.eps, args.seed, args.delta_ratio);
    progress.update("certifying " + std::to_string(sample.points.size()) + " exact points", 1, 2);
    const ExactSampleBounds b = exact_sample_bounds(*s, sample.points, sample.target);
    progress.clear();
    if (!b.on_surface) throw std::logic_error("sample --exact: a point off the surface");
    write_exact(sample.points, "--eps " + shortest_decimal(args.eps));
    json j = bounds_json(*s, b.epsilon, b.epsilon.upper);
    j["surface"] = s->spec();
    j["points"] = sample.points.size();
    j["points_file"] = args.output;
    j["coordinates"] = "exact rational";
    j["on_surface"] = "exactly: F(p) = 0 for every p";
    j["rounding_distance"] = b.rounding;
    j["seed"] = args.seed;
    j["sampler"] = args.delta_ratio > 0 ? "tight-epsilon exact" : "epsilon exact";
    j["target_epsilon"] = args.eps;
    j["delta_lower"] = b.spacing.delta_lower;
    if (args.delta_ratio > 0) {
      j["delta_ratio_requested"] = args.delta_ratio;
      j["delta_ratio_met"] = b.spacing.delta_lower >= args.delta_ratio * args.eps;
    }
    j["seconds"] = seconds_since(start);
    if (!args.certificate.empty())
      write_output(args.certificate, [&](std::ostream& out) { out << j.dump(2) << "\n"; });
    if (args.output != "-" && args.certificate != "-")
      std::cout << "sample: " << sample.points.size() << " exact points on " << s->spec() << " -> " << args.output
                << "\n  epsilon in [" << lower_bound_text(b.epsilon.lower) << ", " << upper_bound_text(b.epsilon.upper)
                << "] (certified, rounded outward), delta >= " << lower_bound_text(b.spacing.delta_lower)
                << ", every point exactly on the surface\n  " << j["seconds"].get<double>() << " s\n";
    return 0;
  }
  if (args.exact) {
    // Exact degenerate family: rational points exactly on a circle or sphere (cocircular /
    // cospherical by construction); read them back with `flowcert critical --exact-input`.
    const auto* e = dynamic_cast<const Ellipsoid*>(s.get());
    const bool round = s->name() == "circle" || s->name() == "sphere";
    if (!e || !round || args.noise > 0 || !args.certificate.empty())
      throw InputError("--exact with --n needs circle:r= or sphere:r= (no --noise, no --certificate); "
                       "--exact with --eps E samples any surface with a rational parametrisation");
    const Rational r = e->semi_axes()[0];
    const PointSet points = s->dimension() == 2 ? exact_circle_points(r, args.n, args.seed)
                                                : exact_sphere_points(r, args.n, args.seed);
    write_exact(points, "--n " + std::to_string(args.n));
    if (args.output != "-")
      std::cout << "sample: " << points.size() << " exact points on " << s->spec() << " -> "
                << args.output << "\n";
    return 0;
  }
  // the sampler and the certificates are single calls: progress is by phase
  const bool want_delta = args.delta_ratio > 0 || args.noise > 0;
  const std::size_t phases = want_delta ? 3 : 2;
  ProgressLine progress(args.quiet);
  progress.update("sampling " + s->spec(), 0, phases);
  std::vector<SamplePoint> points = args.eps > 0
                                        ? sample_epsilon(*s, args.eps, args.seed, args.delta_ratio)
                                        : sample_uniform(*s, args.n, args.seed);
  if (args.noise > 0) {
    add_noise(*s, points, args.noise, args.seed);
    if (args.eps > 0) {
      // Noise can open holes; refill them (with points on Σ) so the promise ε(P) ≤ E holds.
      SampleIndex index(s->dimension(), default_cell(*s, points.size()));
      for (const SamplePoint& p : points) index.insert(p);
      cover_to_target(*s, index, args.eps);
      points = index.points();
    }
  }
  progress.update("certifying epsilon of " + std::to_string(points.size()) + " points", 1, phases);
  const EpsilonBounds e = certify_epsilon(*s, points);
  // Both are proven bounds: the refinement proved ε(P) ≤ E, the certificate proved e.upper.
  const double epsilon_upper = args.eps > 0 ? std::min(args.eps, e.upper) : e.upper;
  SampleBounds d;
  if (want_delta) {
    progress.update("certifying delta", 2, phases);
    d = certify_delta(*s, points);
  }
  progress.clear();
  write_output(args.output, [&](std::ostream& out) {
    write_double_points(out, points, s->dimension(), s->spec() + (args.eps > 0 ? " --eps " : " --n ") +
                                                         (args.eps > 0 ? std::to_string(args.eps) : std::to_string(args.n)));
  });
  json j = bounds_json(*s, e, epsilon_upper);
  j["surface"] = s->spec();
  j["points"] = points.size();
  j["points_file"] = args.output;
  j["coordinates"] = "double";
  j["seed"] = args.seed;
  j["sampler"] = args.eps > 0 ? (args.delta_ratio > 0 ? "tight-epsilon" : "epsilon") : "uniform";
  if (args.eps > 0) j["target_epsilon"] = args.eps;
  if (args.noise > 0) j["noise"] = args.noise;
  if (want_delta) {
    j["delta_lower"] = d.delta_lower;
    j["offset_upper"] = d.offset_upper;
    j["duplicates"] = d.duplicates;
  }
  if (args.delta_ratio > 0) {
    j["delta_ratio_requested"] = args.delta_ratio;
    j["delta_ratio_met"] = d.delta_lower >= args.delta_ratio * args.eps;
  }
  j["seconds"] = seconds_since(start);
  if (!args.certificate.empty())
    write_output(args.certificate, [&](std::ostream& out) { out << j.dump(2) << "\n"; });
  if (args.output != "-" && args.certificate != "-") {
    std::cout << "sample: " << points.size() << " points on " << s->spec() << " -> " << args.output
              << "\n  epsilon in [" << lower_bound_text(e.lower) << ", " << upper_bound_text(epsilon_upper)
              << "] (certified, rounded outward)";
    if (want_delta)
      std::cout << ", delta >= " << lower_bound_text(d.delta_lower) << ", offset <= " << upper_bound_text(d.offset_upper);
    std::cout << "\n  " << j["seconds"].get<double>() << " s\n";
  }
  if (args.delta_ratio > 0 && !j["delta_ratio_met"].get<bool>())
    std::cerr << "flowcert sample: warning: certified delta " << lower_bound_text(d.delta_lower)
              << " is below the requested " << args.delta_ratio << " * eps\n";
  return 0;
}

// ---- certify ---------------------------------------------------------------------------------

struct CertifyArguments {
  std::string file, surface, json;
  bool delta = false, quiet = false, exact_input = false;
  double gap = CertifyOptions{}.relative_gap;
};

// The rationals of the file, certified through their nearest doubles (exact_sample_bounds).
int certify_exact_points(const CertifyArguments& args, const Surface& s, const PointSet& points,
                         std::chrono::steady_clock::time_point start) {
  if (points.empty()) throw InputError(args.file + ": no points");
  if (!(args.gap > 0)) throw InputError("--relative-gap must be positive");
  CertifyOptions copt;
  copt.relative_gap = args.gap;
  ProgressLine progress(args.quiet);
  progress.update("certifying " + std::to_string(points.size()) + " exact points", 0, 1);
  const ExactSampleBounds b = exact_sample_bounds(s, points, std::numeric_limits<double>::infinity(), copt);
  progress.clear();
  json j = bounds_json(s, b.epsilon, b.epsilon.upper);
  j["surface"] = s.spec();
  j["points"] = points.size();
  j["points_file"] = args.file;
  j["coordinates"] = "exact rational";
  j["on_surface"] = b.on_surface;
  j["rounding_distance"] = b.rounding;
  j["delta_lower"] = b.spacing.delta_lower;
  j["offset_upper"] = b.spacing.offset_upper;
  j["duplicates"] = b.spacing.duplicates;
  j["seconds"] = seconds_since(start);
  if (!args.json.empty()) write_output(args.json, [&](std::ostream& out) { out << j.dump(2) << "\n"; });
  if (args.json != "-") {
    std::cout << "certify: " << args.file << ": " << points.size() << " points (exact rationals) on " << s.spec()
              << "\n  epsilon in [" << lower_bound_text(b.epsilon.lower) << ", " << upper_bound_text(b.epsilon.upper)
              << "] (certified, rounded outward" << (b.epsilon.complete ? "" : "; box budget exhausted, upper bound loose")
              << "), delta >= " << lower_bound_text(b.spacing.delta_lower) << ", "
              << (b.on_surface ? "every point exactly on the surface"
                               : "offset <= " + upper_bound_text(b.spacing.offset_upper))
              << "\n  " << b.epsilon.boxes << " boxes, " << j["seconds"].get<double>() << " s\n";
  }
  return 0;
}

int run_certify(const CertifyArguments& args) {
  const auto start = std::chrono::steady_clock::now();
  const std::unique_ptr<Surface> s = make_surface(args.surface);
  PointReadOptions options;
  options.dimension = s->dimension();
  options.mode = args.exact_input ? ArithmeticMode::ExactRational : ArithmeticMode::DoubleInput;
  const PointReadResult input = read_points(args.file, options);
  if (args.exact_input) return certify_exact_points(args, *s, input.sites, start);
  const std::vector<SamplePoint> points = rounded_points(input.sites);
  if (points.empty()) throw InputError(args.file + ": no points");
  if (!(args.gap > 0)) throw InputError("--relative-gap must be positive");
  CertifyOptions copt;
  copt.relative_gap = args.gap;
  ProgressLine progress(args.quiet);
  progress.update("certifying epsilon of " + std::to_string(points.size()) + " points", 0, args.delta ? 2 : 1);
  const EpsilonBounds e = certify_epsilon(*s, points, copt);
  SampleBounds d;
  if (args.delta) {
    progress.update("certifying delta", 1, 2);
    d = certify_delta(*s, points);
  }
  progress.clear();
  json j = bounds_json(*s, e, e.upper);
  j["surface"] = s->spec();
  j["points"] = points.size();
  j["points_file"] = args.file;
  j["coordinates"] = "double";
  if (args.delta) {
    j["delta_lower"] = d.delta_lower;
    j["offset_upper"] = d.offset_upper;
    j["duplicates"] = d.duplicates;
  }
  j["seconds"] = seconds_since(start);
  if (!args.json.empty()) write_output(args.json, [&](std::ostream& out) { out << j.dump(2) << "\n"; });
  if (args.json != "-") {
    std::cout << "certify: " << args.file << ": " << points.size() << " points (doubles) on "
              << s->spec() << "\n  epsilon in [" << lower_bound_text(e.lower) << ", " << upper_bound_text(e.upper)
              << "] (certified, rounded outward"
              << (e.complete ? "" : "; box budget exhausted, upper bound loose") << ")";
    if (args.delta)
      std::cout << ", delta >= " << lower_bound_text(d.delta_lower) << ", offset <= " << upper_bound_text(d.offset_upper);
    std::cout << "\n  " << e.boxes << " boxes, " << j["seconds"].get<double>() << " s\n";
  }
  return 0;
}

// ---- surface --query -------------------------------------------------------------------------

struct SurfaceArguments {
  std::string spec, query, json;
};

std::string side_name(CGAL::Oriented_side side) {
  return side == CGAL::ON_NEGATIVE_SIDE ? "inside" : side == CGAL::ON_POSITIVE_SIDE ? "outside" : "on-surface";
}

int run_surface(const SurfaceArguments& args) {
  const std::unique_ptr<Surface> s = make_surface(args.spec);
  std::vector<Rational> x;
  std::stringstream items(args.query);
  std::string item;
  while (std::getline(items, item, ',')) {
    Rational v;
    std::string error;
    if (!parse_exact_rational(item, v, error)) throw InputError("--query: '" + item + "': " + error);
    x.push_back(v);
  }
  if (static_cast<int>(x.size()) != s->dimension())
    throw InputError("--query needs " + std::to_string(s->dimension()) + " coordinates for " + s->spec());
  const GroundTruth g = s->ground_truth(x);
  const bool medial = g.closest_status == GroundTruth::Closest::OnMedialAxis;
  const bool has_centre = !g.centre_at_infinity && !g.centre.empty();
  json j;
  j["surface"] = s->spec();
  j["query"] = json::array();
  for (const Rational& c : x) j["query"].push_back(to_exact_string(c));
  j["side"] = side_name(g.side);
  j["on_medial_axis"] = medial;
  j["closest"] = vector_json(g.closest);
  j["distance"] = interval_json(g.distance);
  j["centre_at_infinity"] = g.centre_at_infinity;
  if (has_centre) {
    j["centre"] = vector_json(g.centre);
    j["mu"] = interval_json(g.mu);
    j["m"] = interval_json(g.m);
  }
  j["feature_size"] = interval_json(g.feature_size);
  j["f0"] = interval_json(s->min_feature_size());
  j["betti_surface"] = s->betti_surface();
  j["betti_inner_shape"] = s->betti_inner_shape();
  if (!args.json.empty()) write_output(args.json, [&](std::ostream& out) { out << j.dump(2) << "\n"; });
  if (args.json != "-") {
    std::cout << s->spec() << " at (" << args.query << "): " << side_name(g.side)
              << (medial ? ", on the medial axis (closest point not unique; one shown)" : "") << "\n";
    std::cout << "  closest x^ =";
    for (const Ival& c : g.closest) std::cout << " " << interval_text(c);
    std::cout << "\n  s(x)       = " << interval_text(g.distance) << "\n";
    if (g.centre_at_infinity) {
      std::cout << "  centre x^v = at infinity (mu = m = infinity)\n";
    } else if (has_centre) {
      std::cout << "  centre x^v =";
      for (const Ival& c : g.centre) std::cout << " " << interval_text(c);
      std::cout << "\n  mu(x)      = " << interval_text(g.mu) << "\n  m(x)       = " << interval_text(g.m) << "\n";
    }
    std::cout << "  f(x^)      = " << interval_text(g.feature_size) << "\n  f0         = "
              << interval_text(s->min_feature_size()) << "\n";
  }
  return 0;
}

}  // namespace

Command register_sample(CLI::App& app) {
  auto args = std::make_shared<SampleArguments>();
  CLI::App* sub = app.add_subcommand("sample", "Sample an analytic surface, with a certified epsilon (and delta)");
  sub->add_option("--surface", args->surface, "name:key=value,... (" + known_surfaces() + ")")->required();
  sub->add_option("--eps", args->eps, "target epsilon: refine until the certified epsilon(P) <= E")
      ->check(open_unit_interval());
  sub->add_option("--delta-ratio", args->delta_ratio, "tight sample: aim for delta/eps >= R (certified delta reported)")
      ->check(open_unit_interval());
  sub->add_option("--n", args->n, "n points uniform by area (epsilon reported, not promised)")
      ->check(within(1L, kMaxPoints));
  sub->add_flag("--exact", args->exact,
                "exact rational points on the surface: with --eps any of circle, ellipse, sphere, spheroid, ellipsoid, "
                "torus, torus-in-sphere; with --n circle/sphere");
  sub->add_option("--noise", args->noise, "move points off the surface by up to X * f along the normal")
      ->check(within(0.0, 1.0));
  sub->add_option("--seed", args->seed, "random seed (default 1)")->check(within(0.0, 18446744073709551615.0));
  add_output_option(sub, "-o,--output", args->output, "point file to write ('-' for stdout)")->required();
  add_output_option(sub, "--certificate", args->certificate, "write the certificate JSON to FILE");
  sub->add_flag("--quiet", args->quiet, "no progress on stderr");
  return [args] { return run_sample(*args); };
}

Command register_certify(CLI::App& app) {
  auto args = std::make_shared<CertifyArguments>();
  CLI::App* sub = app.add_subcommand("certify", "Certified bounds on epsilon(P) (and delta(P)) of a sample");
  sub->add_option("FILE", args->file, "points, one per line (read as doubles, or with --exact-input as rationals)")->required();
  sub->add_flag("--exact-input", args->exact_input,
                "read exact rationals (p/q), certified through their nearest doubles; delta and the exact test "
                "F(p) = 0 always");
  sub->add_option("--surface", args->surface, "name:key=value,...")->required();
  sub->add_flag("--delta", args->delta, "also bound delta(P) below and the offset from the surface above");
  sub->add_option("--relative-gap", args->gap, "refine until upper <= (1 + gap) * best estimate (default 0.02)")
      ->check(within(1e-6, 10.0));
  sub->add_flag("--quiet", args->quiet, "no progress on stderr");
  add_output_option(sub, "--json", args->json, "write the certificate JSON to FILE ('-' for stdout)");
  return [args] { return run_certify(*args); };
}

Command register_surface(CLI::App& app) {
  auto args = std::make_shared<SurfaceArguments>();
  CLI::App* sub = app.add_subcommand("surface", "Certified ground truth of an analytic surface at one point");
  sub->add_option("SPEC", args->spec, "name:key=value,...")->required();
  sub->add_option("--query", args->query, "x,y[,z] (exact decimals or p/q)")->required();
  add_output_option(sub, "--json", args->json, "write the JSON document to FILE ('-' for stdout)");
  return [args] { return run_surface(*args); };
}

}  // namespace flowcert::app
