// flowcert reconstruct FILE [-o OUT] [--volume OUT2] [--json FILE] [--surface SPEC]
//     algorithm Reconstruct (thesis Fig. 4.1): Σ̃ = ∂ ⋃ Sm(c) over the inner medial axis critical
//     points, Separate run on the sample alone (pole classifier + poset, proofs/checks/separate.h)
// flowcert core FILE [--extend ratio=R,angle=DEG] [-o OUT] [--json FILE] [--surface SPEC]
//     the medial-axis core C_P = ⋃ Um(c) over the same points (Ch. 5), optionally extended by the
//     flow closure of Dey–Zhao-filtered Voronoi edges (R²) or facets (R³) (Thm 5.4, Sec. 5.4)
// reconstruct: unweighted samples in R² and R³ (in R³ Σ̃ only: the maxima's cones are not
// triangulated); core: R² and R³ (R³: the refined union of Outflow's unstable manifolds).
#include "flowcert/algorithms/reconstruct/medial_core.h"
#include "flowcert/algorithms/reconstruct/medial_core_3.h"
#include "flowcert/algorithms/reconstruct/reconstruct.h"
#include "flowcert/algorithms/complex/saddle_poset_3.h"
#include "flowcert/algorithms/topology/surface_topology.h"
#include "flowcert/algorithms/topology/topology_summary.h"
#include "flowcert/apps/commands.h"
#include "flowcert/apps/complex_output.h"
#include "flowcert/apps/complex_run.h"
#include "flowcert/apps/output.h"
#include "flowcert/apps/sample_input.h"
#include "flowcert/io/decimal.h"
#include "flowcert/io/point_io.h"
#include "flowcert/kernel/certified/interval.h"
#include "flowcert/proofs/checks/oriented_separation.h"
#include "flowcert/proofs/checks/sampling_diagnosis.h"
#include "flowcert/proofs/checks/separate.h"

#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

namespace flowcert::app {

namespace {

using nlohmann::json;

struct ReconstructArguments {
  std::string file, out, volume, json_out, surface, extend;
  bool exact_input = false;
  SeparateOptions separate;
};

std::unique_ptr<checks::SampleContext> load_sample(const ReconstructArguments& args) {
  PointFileOptions read;
  read.exact_input = args.exact_input;
  return load_sample_points(args.file, load_surface(args.surface), construction_options(), read);
}

/// The sample's general-position events (Assumptions 1.3, 2.2: non-simplicial Delaunay cells,
/// critical points on the boundary of their faces), with the offending sites: the algorithms
/// still run through them, but their answer then carries no guarantee, and the output says so.
json general_position_json(checks::SampleContext& sample) {
  const CriticalAnalysis& analysis = sample.analysis();
  json events = json::array();
  for (const Degeneracy& d : analysis.degeneracies) events.push_back(describe_degeneracy(d));
  return {{"holds", analysis.general_position()}, {"events", events}};
}

void print_general_position(std::ostream& out, checks::SampleContext& sample) {
  const CriticalAnalysis& analysis = sample.analysis();
  if (analysis.general_position()) return;
  out << "  general position (Assumptions 1.3, 2.2): NO — " << analysis.degeneracies.size()
            << " events, e.g. " << describe_degeneracy(analysis.degeneracies.front()) << " (all in --json)\n";
}

bool is_svg(const std::string& path) { return path.size() >= 4 && path.compare(path.size() - 4, 4, ".svg") == 0; }

/// Separate on the sample; an undecided pole label stops the command (never guessed).
checks::Separation separate_or_stop(checks::SampleContext& sample, const std::string& file) {
  checks::Separation s = checks::separate(sample);
  if (s.undecided)
    throw InputError(file + ": Separate is inconclusive: " + std::to_string(s.undecided) +
                     " critical points have a pole angle the certified enclosure cannot separate from 70°");
  if (s.incomplete)
    throw InputError(file + ": Separate is inconclusive: Outflow stopped at its work limit on " + std::to_string(s.incomplete) +
                     " medial 1-saddles, whose cofaces decide inner versus outer");
  return s;
}

/// The inner medial-axis critical points by the chosen rule: the thesis's poset components
/// (Sec. 3.4), or --separate oriented-poles (proofs/checks/oriented_separation.h; outside the
/// thesis's guarantees, R³ only), whose undecided points are left out and counted in `note`.
std::vector<bool> inner_by_rule(const SeparateOptions& options, checks::SampleContext& sample,
                                const checks::Separation& separation, json& note) {
  note = {{"rule", options.rule}};
  if (options.rule == "poset") return separation.inner();
  if (options.rule != "oriented-poles") throw InputError("--separate " + options.rule + ": poset or oriented-poles");
  if (sample.points().dimension() != 3)
    throw InputError("--separate oriented-poles: samples in R³ only (the plane has the whole stable flow complex)");
  const checks::OrientedSeparation oriented = checks::separate_by_oriented_poles(sample, separation);
  std::vector<bool> inner = oriented.inner();
  for (std::size_t i = 0; i < inner.size(); ++i) inner[i] = inner[i] && !oriented.undecided[i];
  note["outside_thesis_guarantees"] = true;
  note["undecided_left_out"] = oriented.undecided_count;
  note["unreached_sites"] = oriented.normals.unreached;
  note["joins_under_poset_rule"] = oriented.joins.size();
  return inner;
}

/// R³: the sample's own sampling diagnosis (docs/scans.md; the poles it reads are Separate's), run
/// before Separate. A sample the certified necessary condition calls noisy or unresolved stops
/// the command with the reason (exit 2) unless --force: the thesis's algorithms do not apply to it,
/// and their output would be fragments without meaning.
std::optional<checks::SamplingDiagnosis> diagnose_or_stop(const SeparateOptions& options, checks::SampleContext& sample,
                                                          const std::string& name) {
  if (sample.points().dimension() != 3) return std::nullopt;
  checks::SamplingDiagnosis d = checks::diagnose_sampling(sample);
  if (d.verdict == checks::SamplingVerdict::NoisyOrUnresolved && !options.force) {
    std::ostringstream share;
    share << std::setprecision(3) << 100 * d.certified_share_beyond_fifth;
    throw InputError(name + ": noisy or unresolved sample: at " + share.str() +
                     "% of the points it is certainly no noise-free ε-sample with ε ≤ 1/5 (no noise-free ε-sample at all "
                     "for ε < " + rounded_decimal(d.epsilon_necessary, 6, Rounding::Down) +
                     "), so the thesis's algorithms do not apply; `flowcert diagnose " + name +
                     " --map m.ply` shows where; --force runs anyway");
  }
  if (d.verdict != checks::SamplingVerdict::WithinEstimate)  // before the long part: Separate's Outflows
    std::cerr << "flowcert: " << name << ": sampling " << to_string(d.verdict) << ": the estimated ε exceeds the pole "
              << "classifier's 1/5 at " << d.thresholds.front().estimated_beyond << " of " << sample.points().size()
              << " points; Separate may find no inner component (flowcert diagnose shows where)\n";
  return d;
}

json sampling_json(const checks::SamplingDiagnosis& d) {
  const checks::ThresholdReport& fifth = d.thresholds.front();
  return {{"verdict", to_string(d.verdict)},
          {"epsilon_necessary_lower", rounded_decimal(d.epsilon_necessary, 6, Rounding::Down)},
          {"points_estimated_beyond_one_fifth", fifth.estimated_beyond},
          {"epsilon_estimate_median", d.estimate_quantiles[0]},
          {"note", "flowcert diagnose (docs/scans.md)"}};
}

/// Why Σ̃ is empty when Separate finds no inner component: the estimate's count of points too
/// sparse for the pole classifier, and what to run next.
std::string no_inner_reason(const checks::SamplingDiagnosis& d, const std::string& name) {
  std::ostringstream s;
  s << "  no inner medial axis component: inner and outer medial axis critical points are joined; the estimated "
       "sampling ratio exceeds the pole classifier's 1/5 at "
    << d.thresholds.front().estimated_beyond << " points and the sample is certainly no noise-free ε-sample for ε < "
    << rounded_decimal(d.epsilon_necessary, 6, Rounding::Down) << " (`flowcert diagnose " << name
    << "` names the joins; --separate oriented-poles is a rule outside the thesis's guarantees)\n";
  return s.str();
}

json betti_json(const topology::TopologySummary& t) {
  json j{{"euler_characteristic", t.euler_characteristic}, {"components", t.components}, {"f_vector", t.f_vector}};
  j["betti"] = t.betti.empty() ? std::vector<int>{} : t.betti.front().values;
  j["betti_by_field"] = json::object();
  for (const auto& f : t.betti) j["betti_by_field"]["Z/" + std::to_string(f.prime)] = f.values;
  return j;
}

std::string betti_text(const topology::TopologySummary& t) {
  std::string s = "(";
  const std::vector<int> b = t.betti.empty() ? std::vector<int>{} : t.betti.front().values;
  for (std::size_t i = 0; i < b.size(); ++i) s += (i ? ", " : "") + std::to_string(b[i]);
  return s + ")";
}

json separation_json(const checks::Separation& s, const FlowComplex2& fc) {
  std::map<std::string, std::map<int, std::size_t>> counts;
  for (std::size_t i = 0; i + 1 < fc.cells.size(); ++i) {
    const char* name = s.side[i] == MedialSide::Surface ? "surface" : s.side[i] == MedialSide::Inner ? "inner_medial" : "outer_medial";
    counts[name][fc.cells[i].index] += 1;
  }
  json j{{"components", s.components}};
  for (const auto& [name, by_index] : counts) {
    json c = json::object();
    for (const auto& [index, n] : by_index) c["index_" + std::to_string(index)] = n;
    j[name] = c;
  }
  return j;
}

}  // namespace

ComplexRun reconstruct_sample(checks::SampleContext& sample, const std::string& name, const SeparateOptions& options) {
  const int dimension = sample.points().dimension();
  const std::optional<checks::SamplingDiagnosis> sampling = diagnose_or_stop(options, sample, name);
  const checks::Separation separation = separate_or_stop(sample, name);
  const FlowComplex& fc = separation.poset;
  json rule;
  const std::vector<bool> selected = inner_by_rule(options, sample, separation, rule);
  const Reconstruction r =
      dimension == 2
          ? reconstruct_2(sample.kernel(), fc, selected,
                          [&](const Simplex& s) -> const StableManifold2& { return sample.stable_manifold(s); })
          : reconstruct_3(fc, selected,
                          [&](const Simplex& s) -> const StableManifold3& { return sample.stable_manifold_3(s); },
                          false);  // the saddle poset: no cells below the 2-saddles
  const topology::TopologySummary surface = topology::summarize(r.surface), volume = topology::summarize(r.volume),
                                  open_volume = topology::summarize(r.open_volume_model);
  const bool closed_curve = is_closed_curve(r.surface);
  std::size_t inner = 0, boundary = 0;
  for (std::size_t i = 0; i < fc.cells.size(); ++i) {
    inner += r.cells.selected[i];
    boundary += r.cells.on_boundary[i];
  }
  ComplexRun run;
  json& doc = run.summary;
  doc = json{{"input", name}, {"points", sample.points().size()}, {"dimension", dimension},
             {"arithmetic", to_string(sample.points().mode())}};
  doc["separation"] = separation_json(separation, fc);
  doc["separation"]["rule"] = rule;
  if (sampling) doc["sampling"] = sampling_json(*sampling);
  doc["inner_critical_points"] = inner;
  doc["boundary_cells"] = boundary;
  doc["surface"] = betti_json(surface);
  doc["surface"]["edges"] = r.surface.count(1);
  if (dimension == 2) doc["surface"]["closed_curve"] = closed_curve;
  if (surface.surface) {
    const topology::SurfaceTopology& st = *surface.surface;
    doc["surface"]["triangles"] = r.surface.count(2);
    doc["surface"]["manifold"] = st.is_manifold;
    doc["surface"]["closed"] = st.is_closed;
    if (st.orientable) doc["surface"]["orientable"] = *st.orientable;
    if (st.genus) doc["surface"]["genus"] = *st.genus;
    doc["surface"]["components_of_manifold"] = st.components.size();
    if (st.witness) doc["surface"]["non_manifold_witness"] = st.witness->reason;
  }
  if (r.volume_computed) {
    doc["volume_closure"] = betti_json(volume);
    doc["volume_closure"]["triangles"] = r.volume.count(2);
    doc["volume"] = betti_json(open_volume);
    doc["volume"]["note"] = "homology of the union of open stable manifolds itself, through its order-complex model";
  }
  doc["inconsistencies"] = r.inconsistencies;
  doc["degeneracies"] = fc.degeneracies;
  doc["general_position"] = general_position_json(sample);

  std::ostringstream out;
  out << "flowcert reconstruct: " << name << ": " << sample.points().size() << " points, "
      << fc.cells.size() - 1 << " critical points, " << inner << " inner medial axis (Separate: "
      << separation.components << " non-surface components"
      << (options.rule == "poset" ? std::string() : "; inner by --separate " + options.rule + ", OUTSIDE the thesis's guarantees")
      << ")\n";
  print_general_position(out, sample);
  if (sampling && inner == 0) out << no_inner_reason(*sampling, name);
  if (dimension == 2) {
    out << "  surface  Σ̃: " << r.surface.count(0) << " vertices, " << r.surface.count(1) << " edges, χ = "
        << surface.euler_characteristic << ", Betti " << betti_text(surface)
        << (closed_curve ? ", a closed curve (every vertex in two edges)" : ", NOT a closed curve") << "\n"
        << "  volume   S̃: " << r.volume.count(2) << " triangles, Betti " << betti_text(open_volume)
        << " (its closure: " << betti_text(volume) << ")\n";
  } else {
    out << "  surface  Σ̃: " << r.surface.count(0) << " vertices, " << r.surface.count(1) << " edges, "
        << r.surface.count(2) << " patch triangles, χ = " << surface.euler_characteristic << ", Betti "
        << betti_text(surface);
    if (surface.surface) {
      const topology::SurfaceTopology& st = *surface.surface;
      if (st.is_closed) out << ", a closed " << (st.orientable && *st.orientable ? "orientable" : "non-orientable") << " 2-manifold";
      else if (st.is_manifold) out << ", a 2-manifold with " << st.boundary_components << " boundary circles";
      else out << ", NOT a 2-manifold (" << (st.witness ? st.witness->reason : std::string("?")) << ")";
      if (st.genus) out << " of genus " << *st.genus;
    }
    out << "\n";
  }
  if (!r.inconsistencies.empty()) out << "  " << r.inconsistencies.size() << " inconsistencies (see --json)\n";
  run.human = out.str();
  run.complex = r.surface;
  run.volume = r.volume;
  return run;
}

namespace {

int run_reconstruct(const ReconstructArguments& args) {
  if (!args.out.empty()) require_complex_extension(args.out, "-o");
  if (!args.volume.empty()) require_complex_extension(args.volume, "--volume");
  auto sample = load_sample(args);
  for (const std::string* path : {&args.out, &args.volume})
    if (sample->points().dimension() == 3 && is_svg(*path))
      throw InputError(*path + ": SVG output is for planar complexes; write .off, .ply or .json");
  if (sample->points().dimension() == 3 && !args.volume.empty())
    throw InputError("--volume: the 3D volume (the maxima's cones) is not triangulated yet; Σ̃ is (-o)");
  const ComplexRun run = reconstruct_sample(*sample, args.file, args.separate);
  if (!args.out.empty()) write_complex(args.out, run.complex, "flowcert reconstruct: the boundary of the union of inner stable manifolds");
  if (!args.volume.empty()) write_complex(args.volume, run.volume, "flowcert reconstruct: cl of the union of inner stable manifolds");
  if (!args.json_out.empty())
    write_output(args.json_out, [&](std::ostream& out) { out << run.summary.dump(2) << "\n"; });
  if (args.json_out != "-" && args.out != "-" && args.volume != "-") std::cout << run.human;
  return 0;
}

}  // namespace

CoreExtension parse_extension(const std::string& text) {
  CoreExtension e;
  for (const std::string& item : split_commas(text)) {
    const auto eq = item.find('=');
    if (eq == std::string::npos) throw InputError("--extend " + text + ": expected ratio=R and/or angle=DEGREES");
    const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
    Rational q;
    std::string error;
    if (!parse_exact_rational(value, q, error)) throw InputError("--extend " + key + "=" + value + ": " + error);
    if (key == "ratio") {
      if (q <= 0) throw InputError("--extend ratio must be positive");
      e.ratio = q;
    } else if (key == "angle") {
      if (q <= 0 || q >= 180) throw InputError("--extend angle must lie in (0, 180) degrees");
      const certified::Ival c = certified::cos(certified::degrees(q));
      e.angle_cosine = std::make_pair(c.enclosure_lower(), c.enclosure_upper());
    } else {
      throw InputError("--extend " + key + ": unknown condition (ratio, angle)");
    }
  }
  if (!e.ratio && !e.angle_cosine) throw InputError("--extend: give ratio=R and/or angle=DEGREES");
  return e;
}

namespace {

/// The core in R³: Separate (saddle poset), then the union of the inner unstable manifolds.
/// With --extend: the flow closures of the selected bounded Voronoi facets are added
/// (algorithms/reconstruct/medial_core_3.h).
ComplexRun core_sample_3(checks::SampleContext& sample, const std::string& name, const std::optional<CoreExtension>& extension,
                         const SeparateOptions& options) {
  const std::optional<checks::SamplingDiagnosis> sampling = diagnose_or_stop(options, sample, name);
  const checks::Separation separation = separate_or_stop(sample, name);
  const FlowComplex& fc = separation.poset;
  std::vector<UnstableManifold3> inner;
  std::vector<Simplex> critical;
  json rule;
  const std::vector<bool> selected = inner_by_rule(options, sample, separation, rule);
  for (std::size_t i = 0; i + 1 < fc.cells.size(); ++i) {
    critical.push_back(fc.cells[i].simplex);
    if (selected[i]) inner.push_back(sample.unstable_manifold(fc.cells[i].simplex));
  }
  std::optional<ExtendedCore3> extended;
  if (extension) {
    VoronoiGeometry3 geometry(sample.kernel(), sample.complex());
    extended = medial_core_3(geometry, inner, critical, *extension);
  }
  const MedialCore3 core = extended ? std::move(extended->core) : medial_core_3(inner);
  if (core.incomplete)
    throw InputError(name + ": the core is incomplete: Outflow stopped at its work limit on " +
                     std::to_string(core.incomplete) + " inner critical points");
  const topology::TopologySummary t = topology::summarize(core.complex);
  ComplexRun run;
  json& doc = run.summary;
  doc = json{{"input", name}, {"points", sample.points().size()}, {"dimension", 3}};
  doc["separation"] = separation_json(separation, fc);
  doc["separation"]["rule"] = rule;
  if (sampling) doc["sampling"] = sampling_json(*sampling);
  const json b = betti_json(t);
  for (auto it = b.begin(); it != b.end(); ++it) doc[it.key()] = it.value();
  doc["inner_maxima"] = core.maxima;
  doc["inner_2_saddles"] = core.saddles_2;
  doc["inner_1_saddles"] = core.saddles_1;
  doc["clipped_by_box"] = core.clipped;
  doc["notes"] = core.notes;
  if (extended) {
    doc["extension"] = {{"facets_bounded", extended->facets_bounded}, {"facets", extended->facets_selected},
                        {"undecided_filters", extended->undecided_filters}, {"outside_inner_flow", extended->outside_filters},
                        {"incomplete_facets", extended->incomplete_facets}, {"degeneracies", extended->degeneracies}};
    if (extension->ratio) doc["extension"]["ratio"] = to_exact_string(*extension->ratio);
  }
  doc["degeneracies"] = fc.degeneracies;
  doc["general_position"] = general_position_json(sample);
  std::ostringstream out;
  out << "flowcert core: " << name << ": " << core.maxima << " inner maxima, " << core.saddles_2
      << " inner 2-saddles, " << core.saddles_1 << " inner 1-saddles"
      << (extended ? ", " + std::to_string(extended->facets_selected) + " Voronoi facets in W" : "")
      << "; the core has " << core.complex.count(0)
      << " vertices, " << core.complex.count(1) << " edges, " << core.complex.count(2) << " triangles, χ = "
      << t.euler_characteristic << ", Betti " << betti_text(t) << "\n";
  print_general_position(out, sample);
  if (sampling && core.maxima + core.saddles_2 + core.saddles_1 == 0) out << no_inner_reason(*sampling, name);
  run.human = out.str();
  run.complex = core.complex;
  return run;
}

}  // namespace

ComplexRun core_sample(checks::SampleContext& sample, const std::string& name,
                       const std::optional<CoreExtension>& extension, const SeparateOptions& options) {
  if (sample.points().dimension() == 3) return core_sample_3(sample, name, extension, options);
  const checks::Separation separation = separate_or_stop(sample, name);
  const FlowComplex2& fc = sample.flow_complex();
  json rule;
  const std::vector<bool> selected = inner_by_rule(options, sample, separation, rule);  // the plane: poset only
  const MedialCore core = medial_core_2(sample.kernel(), sample.complex(), fc, selected, extension);
  const topology::TopologySummary t = topology::summarize(core.complex);
  ComplexRun run;
  json& doc = run.summary;
  doc = json{{"input", name}, {"points", sample.points().size()}, {"dimension", 2}};
  doc["separation"] = separation_json(separation, fc);
  doc["separation"]["rule"] = rule;
  const json b = betti_json(t);
  for (auto it = b.begin(); it != b.end(); ++it) doc[it.key()] = it.value();
  doc["unstable_polylines"] = core.polylines.size();
  doc["maxima"] = core.points.size();
  doc["extension"] = {{"edges", core.extension_edges.size()}, {"flow_lines", core.extension_lines.size()},
                      {"undecided_filters", core.undecided_filters}, {"outside_inner_flow", core.outside_filters}};
  if (extension && extension->ratio) doc["extension"]["ratio"] = to_exact_string(*extension->ratio);
  doc["truncated_rays"] = core.truncated_rays;
  doc["degeneracies"] = core.degeneracies;
  doc["general_position"] = general_position_json(sample);
  std::ostringstream out;
  out << "flowcert core: " << name << ": " << core.points.size() << " inner maxima, " << core.polylines.size()
      << " unstable flow lines of inner saddles" << (extension ? ", " + std::to_string(core.extension_edges.size()) + " Voronoi edges in W" : "")
      << "; the core has " << core.complex.count(0) << " vertices, " << core.complex.count(1)
      << " edges, χ = " << t.euler_characteristic << ", Betti " << betti_text(t) << "\n";
  print_general_position(out, sample);
  run.human = out.str();
  run.complex = core.complex;
  return run;
}

namespace {

int run_core(const ReconstructArguments& args) {
  if (!args.out.empty()) require_complex_extension(args.out, "-o");
  std::optional<CoreExtension> extension;
  if (!args.extend.empty()) extension = parse_extension(args.extend);
  auto sample = load_sample(args);
  if (sample->points().dimension() == 3 && is_svg(args.out))
    throw InputError(args.out + ": SVG output is for planar complexes; write .off, .ply or .json");
  const ComplexRun run = core_sample(*sample, args.file, extension, args.separate);
  if (!args.out.empty()) write_complex(args.out, run.complex, "flowcert core: the inner medial-axis core");
  if (!args.json_out.empty())
    write_output(args.json_out, [&](std::ostream& out) { out << run.summary.dump(2) << "\n"; });
  if (args.json_out != "-" && args.out != "-") std::cout << run.human;
  return 0;
}

void add_common(CLI::App* sub, ReconstructArguments& args) {
  sub->add_option("FILE", args.file, "sample points in R² or R³ (the formats of flowcert critical)")->required();
  sub->add_option("--surface", args.surface, "the sampled surface, e.g. ellipse:a=2,b=1 (only certifies ε; Separate never reads it)");
  sub->add_flag("--exact-input", args.exact_input, "read the points as exact rationals");
  add_output_option(sub, "--json", args.json_out, "machine-readable summary ('-' = stdout)");
  sub->add_flag("--force", args.separate.force, "R³: run even on a sample `flowcert diagnose` calls noisy or unresolved");
  sub->add_option("--separate", args.separate.rule,
                  "inner vs outer medial axis: poset (thesis Sec. 3.4, default) or oriented-poles (R³; OUTSIDE the thesis's "
                  "guarantees, for scans the poset rule fails on; docs/scans.md)")
      ->check(CLI::IsMember({"poset", "oriented-poles"}));
}

}  // namespace

Command register_reconstruct(CLI::App& app) {
  auto args = std::make_shared<ReconstructArguments>();
  CLI::App* sub = app.add_subcommand("reconstruct", "Algorithm Reconstruct (thesis Fig. 4.1): the boundary of the union of inner stable manifolds");
  add_common(sub, *args);
  add_output_option(sub, "-o,--output", args->out, "Σ̃ as OUT.svg / .off / .ply / .json (exact)");
  add_output_option(sub, "--volume", args->volume, "cl S̃ (the union of inner stable manifolds) as .svg / .off / .ply / .json");
  return [args] { return run_reconstruct(*args); };
}

Command register_core(CLI::App& app) {
  auto args = std::make_shared<ReconstructArguments>();
  CLI::App* sub = app.add_subcommand("core", "The medial-axis core (thesis Ch. 5): the union of inner unstable manifolds");
  add_common(sub, *args);
  sub->add_option("--extend", args->extend, "ratio=R,angle=DEGREES: add the flow closure of the Voronoi edges (R²) or facets (R³) meeting either condition (Dey–Zhao style, Thm 5.4)");
  add_output_option(sub, "-o,--output", args->out, "the core as OUT.svg / .off / .ply / .json (exact)");
  return [args] { return run_core(*args); };
}

}  // namespace flowcert::app
