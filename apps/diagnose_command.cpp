// flowcert diagnose FILE [--map OUT.ply] [--json FILE] [--surface SPEC] [--sampling-only]
//     what a point sample in R³ (a real scan) says about its own sampling, with no ground truth
//     (proofs/checks/sampling_diagnosis.h): the estimated local sampling ratio ε̂ at every point,
//     the certified ε below which P is no noise-free ε-sample, where ε̂ exceeds what the thesis's
//     statements need (regions, a coloured PLY map), noisy-or-unresolved versus locally sparse;
//     then Separate, and if it finds no inner component, the incidences that join the inner and
//     the outer medial-axis critical points (oriented pole normals, proofs/checks/oriented_separation.h).
#include "flowcert/apps/commands.h"
#include "flowcert/apps/output.h"
#include "flowcert/apps/sample_input.h"
#include "flowcert/io/decimal.h"
#include "flowcert/io/input_error.h"
#include "flowcert/proofs/checks/oriented_separation.h"
#include "flowcert/proofs/checks/sampling_diagnosis.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace flowcert::app {

namespace {

using nlohmann::json;
using checks::SamplingDiagnosis;

struct DiagnoseArguments {
  std::string file, map, json_out, surface;
  bool exact_input = false, sampling_only = false;
  long regions = 10;
  double worst_above = 0.4;
};

/// ε̂ as text: "inf" for an unbounded tangent polygon (a hole or the rim).
std::string estimate_text(double x) {
  if (std::isinf(x)) return "inf";
  std::ostringstream s;
  s << std::setprecision(3) << x;
  return s.str();
}

std::string point_text(const std::array<double, 3>& x) {
  std::ostringstream s;
  s << std::setprecision(4) << "(" << x[0] << ", " << x[1] << ", " << x[2] << ")";
  return s.str();
}
std::array<double, 3> site_point(const PointSet& points, SiteId p) {
  return {points.approx(p, 0), points.approx(p, 1), points.approx(p, 2)};
}

/// The map's colour of a point: by the strictest threshold its ε̂ still meets; magenta where
/// even the certified necessary condition exceeds 1/5.
std::array<int, 3> map_colour(const checks::SiteSampling& s) {
  if (s.epsilon_necessary > certified::q(1, 5)) return {200, 0, 200};
  const double e = s.epsilon_estimate;
  if (e <= 0.05) return {30, 140, 60};    // ≤ 0.05: Chapter 4's cone lemmas
  if (e <= 0.14) return {140, 200, 60};   // ≤ 0.14: Separate's inner/outer split
  if (e <= 0.2) return {240, 200, 40};    // ≤ 1/5: the pole classifier only
  if (std::isfinite(e)) return {230, 90, 30};
  return {200, 20, 20};                   // unbounded tangent polygon: a hole
}

void write_map(const std::string& path, const PointSet& points, const SamplingDiagnosis& d) {
  write_output(path, [&](std::ostream& out) {
    out << "ply\nformat ascii 1.0\n"
        << "comment flowcert diagnose: per sample point the estimated local sampling ratio eps_estimate = r/f_hat\n"
        << "comment (-1: the tangent polygon is unbounded, a hole), the feature-size estimate f_hat (distance to the\n"
        << "comment nearest pole), and eps_necessary, a certified lower bound rounded down (P is no noise-free\n"
        << "comment eps-sample for smaller eps). Colours: green <= 0.05, light green <= 0.14, yellow <= 1/5,\n"
        << "comment orange > 1/5, red hole, magenta eps_necessary > 1/5.\n"
        << "element vertex " << points.size() << "\n"
        << "property double x\nproperty double y\nproperty double z\n"
        << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
        << "property double eps_estimate\nproperty double feature_size\nproperty double eps_necessary\n"
        << "end_header\n";
    for (std::uint32_t i = 0; i < points.size(); ++i) {
      const checks::SiteSampling& s = d.sites[i];
      const auto c = map_colour(s);
      for (int a = 0; a < 3; ++a) out << shortest_decimal(points.approx(SiteId(i), a)) << " ";
      out << c[0] << " " << c[1] << " " << c[2] << " "
          << (std::isinf(s.epsilon_estimate) ? std::string("-1") : shortest_decimal(s.epsilon_estimate)) << " "
          << shortest_decimal(s.feature_size) << " " << rounded_decimal(s.epsilon_necessary, 17, Rounding::Down) << "\n";
    }
  });
}

json regions_json(const std::vector<checks::SparseRegion>& regions, long limit) {
  json out = json::array();
  for (const checks::SparseRegion& r : regions) {
    if (static_cast<long>(out.size()) >= limit) break;
    json sites = json::array();
    for (SiteId p : r.sites) sites.push_back(p.value());
    out.push_back({{"sites", r.sites.size()}, {"centroid", r.centroid},
                   {"worst_estimate", std::isinf(r.worst_estimate) ? json("inf") : json(r.worst_estimate)},
                   {"unbounded_tangent_polygons", r.unbounded}, {"site_ids", sites}});
  }
  return out;
}

const char* side_name(MedialSide s) {
  return s == MedialSide::Surface ? "surface" : s == MedialSide::Inner ? "inner" : "outer";
}

json cell_json(const FlowComplex& fc, std::size_t i, const SamplingDiagnosis& d) {
  const FlowCell& c = fc.cells[i];
  if (c.at_infinity) return {{"cell", i}, {"at_infinity", true}};
  json sites = json::array();
  double worst = 0;
  for (SiteId p : c.simplex) {
    sites.push_back(p.value());
    worst = std::max(worst, d.sites[p.value()].epsilon_estimate);
  }
  return {{"cell", i}, {"index", c.index}, {"sites", sites},
          {"location", {c.location[0].get_d(), c.location[1].get_d(), c.location[2].get_d()}},
          {"sites_worst_estimate", std::isinf(worst) ? json("inf") : json(worst)}};
}

std::string cell_text(const FlowComplex& fc, std::size_t i, const SamplingDiagnosis& d) {
  const FlowCell& c = fc.cells[i];
  if (c.at_infinity) return "∞";
  static const char* names[] = {"minimum", "1-saddle", "2-saddle", "maximum"};
  double worst = 0;
  std::string sites;
  for (SiteId p : c.simplex) {
    sites += (sites.empty() ? "" : " ") + std::to_string(p.value());
    worst = std::max(worst, d.sites[p.value()].epsilon_estimate);
  }
  return std::string(names[std::clamp(c.index, 0, 3)]) + " #" + std::to_string(i) + " at " +
         point_text({c.location[0].get_d(), c.location[1].get_d(), c.location[2].get_d()}) + " (sites " + sites +
         "; their worst ε̂ " + estimate_text(worst) + ")";
}

int run_diagnose(const DiagnoseArguments& args) {
  PointFileOptions read;
  read.exact_input = args.exact_input;
  auto sample = load_sample_points(args.file, load_surface(args.surface), construction_options(), read);
  const PointSet& points = sample->points();
  if (points.dimension() != 3)
    throw InputError(args.file + ": flowcert diagnose takes samples in R³ (this file has " +
                     std::to_string(points.dimension()) + " coordinates per point)");
  const SamplingDiagnosis d = checks::diagnose_sampling(*sample);
  if (!args.map.empty()) write_map(args.map, points, d);

  std::optional<checks::Separation> separation;
  std::optional<checks::OrientedSeparation> oriented;
  if (!args.sampling_only) {
    separation = checks::separate(*sample);
    oriented = checks::separate_by_oriented_poles(*sample, *separation);
  }

  json doc{{"input", args.file}, {"points", points.size()}, {"arithmetic", to_string(points.mode())}};
  json sampling{{"verdict", to_string(d.verdict)},
                {"epsilon_necessary_lower", rounded_decimal(d.epsilon_necessary, 6, Rounding::Down)},
                {"epsilon_necessary_at_site", d.epsilon_necessary_at.value()},
                {"certified_share_beyond_one_fifth", d.certified_share_beyond_fifth},
                {"note", "epsilon_estimate = r/f_hat per point is a floating-point estimate (docs/scans.md); "
                         "epsilon_necessary_lower is certified, rounded down"}};
  json quantiles = json::object();
  const char* names[] = {"50%", "90%", "99%", "99.9%", "max"};
  for (int k = 0; k < 5; ++k)
    quantiles[names[k]] = std::isinf(d.estimate_quantiles[k]) ? json("inf") : json(d.estimate_quantiles[k]);
  sampling["epsilon_estimate_quantiles"] = quantiles;
  json thresholds = json::array();
  for (const checks::ThresholdReport& t : d.thresholds)
    thresholds.push_back({{"epsilon", t.threshold.text}, {"needed_by", t.threshold.statements},
                          {"points_estimated_beyond", t.estimated_beyond}, {"points_certainly_beyond", t.certified_beyond},
                          {"regions", t.regions.size()}, {"largest_regions", regions_json(t.regions, args.regions)}});
  sampling["thresholds"] = thresholds;
  const std::vector<checks::SparseRegion> worst = checks::sparse_regions(*sample, d, args.worst_above);
  sampling["worst_regions"] = {{"epsilon_estimate_above", args.worst_above}, {"regions", worst.size()},
                               {"largest_regions", regions_json(worst, args.regions)}};
  doc["sampling"] = sampling;
  if (sample->epsilon()) {  // --surface: the certificate against the known surface, for comparison
    const auto& e = *sample->epsilon();
    doc["certified_epsilon"] = {{"surface", args.surface}, {"lower", lower_bound_text(e.lower)}, {"upper", upper_bound_text(e.upper)}};
  }
  if (separation) {
    const FlowComplex& fc = separation->poset;
    json sep{{"components", separation->components}, {"undecided_pole_labels", separation->undecided},
             {"incomplete_outflows", separation->incomplete}};
    std::size_t inner = 0;
    for (MedialSide s : separation->side) inner += s == MedialSide::Inner;
    sep["inner_medial"] = inner;
    json joins = json::array();
    for (const checks::MedialJoin& j : oriented->joins)
      joins.push_back({{"lower", cell_json(fc, j.lower, d)}, {"lower_side", side_name(oriented->side[j.lower])},
                       {"upper", cell_json(fc, j.upper, d)}, {"upper_side", side_name(oriented->side[j.upper])}});
    std::size_t oriented_inner = 0, oriented_outer = 0;
    for (std::size_t i = 0; i < oriented->side.size(); ++i) {
      if (oriented->undecided[i]) continue;
      oriented_inner += oriented->side[i] == MedialSide::Inner;
      oriented_outer += oriented->side[i] == MedialSide::Outer;
    }
    doc["separation"] = sep;
    doc["oriented_poles"] = {{"note", "outside the thesis's guarantees (docs/scans.md)"},
                             {"hull_sites", oriented->normals.hull_sites}, {"unreached_sites", oriented->normals.unreached},
                             {"inner_medial", oriented_inner}, {"outer_medial", oriented_outer},
                             {"undecided", oriented->undecided_count}, {"joins", joins}};
  }
  if (!args.json_out.empty()) write_output(args.json_out, [&](std::ostream& out) { out << doc.dump(2) << "\n"; });
  if (args.json_out == "-" || args.map == "-") return 0;

  std::cout << "flowcert diagnose: " << args.file << ": " << points.size() << " points in R³, no ground truth read\n"
            << "  estimated local sampling ratio ε̂ = r/f̂ (floating point): median " << estimate_text(d.estimate_quantiles[0])
            << ", 90% " << estimate_text(d.estimate_quantiles[1]) << ", 99% " << estimate_text(d.estimate_quantiles[2])
            << ", max " << estimate_text(d.estimate_quantiles[4]) << "\n"
            << "  certified: P is no noise-free ε-sample of a smooth closed surface for ε < "
            << rounded_decimal(d.epsilon_necessary, 6, Rounding::Down) << " (at point " << d.epsilon_necessary_at.value() << " "
            << point_text(site_point(points, d.epsilon_necessary_at)) << "); at "
            << std::setprecision(3) << 100 * d.certified_share_beyond_fifth << "% of the points certainly ε > 1/5\n";
  if (sample->epsilon())
    std::cout << "  against " << args.surface << ": certified ε(P) in [" << lower_bound_text(sample->epsilon()->lower) << ", "
              << upper_bound_text(sample->epsilon()->upper) << "]\n";
  for (const checks::ThresholdReport& t : d.thresholds) {
    std::cout << "  ε ≤ " << t.threshold.text << " (" << t.threshold.statements << "): " << t.estimated_beyond
              << " points beyond by the estimate, " << t.certified_beyond << " certainly";
    if (!t.regions.empty())
      std::cout << "; " << t.regions.size() << " regions, the largest " << t.regions.front().sites.size() << " points around "
                << point_text(t.regions.front().centroid) << " (worst ε̂ " << estimate_text(t.regions.front().worst_estimate) << ")";
    std::cout << "\n";
  }
  std::cout << "  where ε̂ > " << args.worst_above << ": " << worst.size() << " regions";
  for (std::size_t k = 0; k < std::min<std::size_t>(worst.size(), 5); ++k)
    std::cout << (k ? "; " : ": ") << worst[k].sites.size() << " points around " << point_text(worst[k].centroid)
              << " (worst " << estimate_text(worst[k].worst_estimate) << ")";
  std::cout << "\n  sampling: " << to_string(d.verdict);
  if (d.verdict == checks::SamplingVerdict::NoisyOrUnresolved)
    std::cout << " — at " << std::setprecision(3) << 100 * d.certified_share_beyond_fifth
              << "% of the points no noise-free 1/5-sample is possible: the points lie off any smooth surface the"
                 " sample resolves (noise), so the thesis's statements do not apply";
  else if (d.verdict != checks::SamplingVerdict::WithinEstimate)
    std::cout << " — by the estimate too sparse for the pole classifier (ε ≤ 1/5) at " << d.thresholds.front().estimated_beyond
              << " of " << points.size() << " points, in " << d.thresholds.front().regions.size() << " regions (--map writes where)";
  std::cout << "\n";
  if (separation) {
    const FlowComplex& fc = separation->poset;
    std::cout << "  Separate (poset rule): " << separation->components << " non-surface components";
    if (separation->components <= 1)
      std::cout << " — no inner component: inner and outer medial-axis critical points are joined";
    std::cout << "\n  oriented pole normals (outside the thesis's guarantees): " << oriented->normals.hull_sites
              << " hull seeds, " << oriented->normals.unreached << " points unreached, " << oriented->undecided_count
              << " medial points undecided; " << oriented->joins.size() << " incidences join an inner and an outer medial point\n";
    const std::size_t shown = std::min<std::size_t>(oriented->joins.size(), 10);
    for (std::size_t k = 0; k < shown; ++k) {
      const checks::MedialJoin& j = oriented->joins[k];
      std::cout << "    " << side_name(oriented->side[j.lower]) << " " << cell_text(fc, j.lower, d) << "  <  "
                << side_name(oriented->side[j.upper]) << " " << cell_text(fc, j.upper, d) << "\n";
    }
    if (shown < oriented->joins.size()) std::cout << "    ... (all " << oriented->joins.size() << " in --json)\n";
  }
  return 0;
}

}  // namespace

Command register_diagnose(CLI::App& app) {
  auto args = std::make_shared<DiagnoseArguments>();
  CLI::App* sub = app.add_subcommand(
      "diagnose", "What a sample in R³ (a scan) says about its own sampling: estimated ε, certified necessary ε, sparse regions, noise, what joins inner and outer medial axis");
  sub->add_option("FILE", args->file, "sample points in R³ (the formats of flowcert critical)")->required();
  sub->add_option("--surface", args->surface, "also certify ε against a known surface (the diagnosis never reads it)");
  sub->add_flag("--exact-input", args->exact_input, "read the points as exact rationals");
  sub->add_flag("--sampling-only", args->sampling_only, "skip Separate and the inner/outer joins (the slow part)");
  sub->add_option("--regions", args->regions, "regions listed per threshold in --json (0-100000)")->check(CLI::Range(0L, 100000L));
  sub->add_option("--worst-above", args->worst_above, "also list the regions where the estimate exceeds E (default 0.4; 0-1000)")
      ->check(CLI::Range(0.0, 1000.0));
  add_output_option(sub, "--map", args->map, "the per-point estimates as a coloured PLY point cloud");
  add_output_option(sub, "--json", args->json_out, "machine-readable diagnosis ('-' = stdout)");
  return [args] { return run_diagnose(*args); };
}

}  // namespace flowcert::app
