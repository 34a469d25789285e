// flowcert wrap FILE [--original] [--simulate-infinity] [--surface SPEC] -o OUT.(off|ply|svg) [--json FILE]
//
// Wrap (thesis Ch. 6) on unweighted sites in R² or R³: the flow of h_Q on Del P (algorithms/
// wrap_flow.h), original Wrap (Fig. 6.2) or modified Wrap (Fig. 6.5, the default). Modified Wrap
// needs Separate's outer medial-axis critical points: Separate on the sample alone, or with
// --surface SPEC the certified ground truth (docs/wrap.md). --simulate-infinity adds a sampled enclosing
// sphere (Sec. 6.2) and reports I ∩ Del P.
#include "flowcert/algorithms/topology/topology_summary.h"
#include "flowcert/algorithms/wrap/wrap.h"
#include "flowcert/apps/commands.h"
#include "flowcert/apps/option_checks.h"
#include "flowcert/apps/complex_output.h"
#include "flowcert/apps/complex_run.h"
#include "flowcert/apps/output.h"
#include "flowcert/apps/sample_input.h"
#include "flowcert/io/point_io.h"
#include "flowcert/proofs/checks/wrap_common.h"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

namespace flowcert::app {

namespace {

struct WrapArguments {
  std::string file, out, json, surface;
  bool original = false, simulate = false, exact_input = false;
  std::size_t sphere_points = 0;
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// Fig. 6.3 style: kept triangles grey, removed ones red, critical simplices marked.
void write_svg(std::ostream& out, const PointSet& sites, const WrapFlow& flow, const WrapResult& r, std::size_t keep_below) {
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (std::uint32_t i = 0; i < keep_below; ++i)
    for (int a = 0; a < 2; ++a) {
      lo[a] = std::min(lo[a], sites.approx(SiteId(i), a));
      hi[a] = std::max(hi[a], sites.approx(SiteId(i), a));
    }
  const double span = std::max(hi[0] - lo[0], hi[1] - lo[1]), margin = 0.05 * span, size = 800;
  auto X = [&](SiteId s) { return (sites.approx(s, 0) - lo[0] + margin) / (span + 2 * margin) * size; };
  auto Y = [&](SiteId s) { return size - (sites.approx(s, 1) - lo[1] + margin) / (span + 2 * margin) * size; };
  auto inside = [&](const Simplex& s) {
    for (SiteId v : s)
      if (v.value() >= keep_below) return false;
    return true;
  };
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << size
      << "\" height=\"" << size << "\" viewBox=\"0 0 " << size << " " << size << "\">\n"
      << "<title>Wrap (flowcert wrap): kept simplices grey, removed red; drawn in doubles, computed exactly</title>\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (std::uint32_t i = flow.first(2); i < flow.first(3); ++i) {
    const Simplex& t = flow.simplex(WrapSimplexId(i));
    if (!inside(t)) continue;
    out << "<polygon class=\"" << (r.removed[i] ? "removed" : "kept") << "\" points=\"" << X(t[0]) << "," << Y(t[0])
        << " " << X(t[1]) << "," << Y(t[1]) << " " << X(t[2]) << "," << Y(t[2]) << "\" fill=\""
        << (r.removed[i] ? "#f4a0a0" : "#c8c8c8") << "\" stroke=\"white\" stroke-width=\"0.5\"/>\n";
  }
  for (std::uint32_t i = flow.first(1); i < flow.first(2); ++i) {
    const Simplex& e = flow.simplex(WrapSimplexId(i));
    if (!inside(e)) continue;
    out << "<line class=\"" << (r.removed[i] ? "removed" : "kept") << "\" x1=\"" << X(e[0]) << "\" y1=\"" << Y(e[0])
        << "\" x2=\"" << X(e[1]) << "\" y2=\"" << Y(e[1]) << "\" stroke=\"" << (r.removed[i] ? "#d62728" : "#333333")
        << "\" stroke-width=\"" << (flow.type(WrapSimplexId(i)) == WrapFlowType::Centred ? 2.5 : 0.8) << "\"/>\n";
  }
  for (std::uint32_t i = 0; i < keep_below; ++i)
    out << "<circle class=\"site\" cx=\"" << X(SiteId(i)) << "\" cy=\"" << Y(SiteId(i)) << "\" r=\"2\" fill=\"black\"/>\n";
  out << "</svg>\n";
}

// The outer medial-axis critical simplices of h_P: the certified ground truth of --surface when
// given, else Separate on the sample alone (the algorithm of Fig. 6.5).
std::vector<WrapSimplexId> outer_of(checks::SampleContext& sample, const WrapFlow& flow, std::size_t& undecided) {
  return sample.surface() ? checks::outer_by_ground_truth(sample, flow, undecided) : checks::outer_by_separate(sample, flow, undecided);
}

// Separate's outer medial-axis critical simplices of the flow on P1 = P ∪ P0 (simulation): the
// classes of P's own critical simplices, every critical simplex mixing P and P0 (it lies between
// Σ and the sphere Σ0: the outer medial axis of Σ ∪ Σ0), none of the sphere's own.
std::vector<WrapSimplexId> outer_with_sphere(checks::SampleContext& sample, const WrapFlow& flow, std::size_t original,
                                             std::size_t& undecided) {
  std::vector<WrapSimplexId> outer;
  const WrapFlow own(sample.kernel(), sample.complex());
  std::vector<WrapSimplexId> own_outer = outer_of(sample, own, undecided);
  std::vector<Simplex> own_outer_simplices;
  for (WrapSimplexId id : own_outer) own_outer_simplices.push_back(own.simplex(id));
  std::sort(own_outer_simplices.begin(), own_outer_simplices.end());
  for (WrapSimplexId id : flow.centred()) {
    const Simplex& s = flow.simplex(id);
    std::size_t in_p = 0;
    for (SiteId v : s) in_p += v.value() < original;
    if (in_p == 0) continue;
    if (in_p < static_cast<std::size_t>(s.size()) ||
        std::binary_search(own_outer_simplices.begin(), own_outer_simplices.end(), s))
      outer.push_back(id);
  }
  return outer;
}

}  // namespace

ComplexRun wrap_sample(checks::SampleContext& sample, const std::string& name, const WrapRunOptions& options) {
  const PointSet& sites = sample.points();
  const int n = sites.dimension();
  std::optional<InfinitySimulation> simulation;
  std::unique_ptr<SiteAnalysis> extended;  // P ∪ the sphere: a site set of its own, its own pipeline
  if (options.simulate_infinity) {
    const std::size_t count = options.sphere_points > 0 ? options.sphere_points : (n == 2 ? 128 : 600);
    try {
      simulation = simulate_infinity(sites, sample.complex(), count);
    } catch (const std::overflow_error& error) {
      throw InputError(name + ": --simulate-infinity: " + error.what());
    }
    extended = std::make_unique<SiteAnalysis>(simulation->points);
  }
  const DelaunayComplex& complex = extended ? extended->complex() : sample.complex();
  const Kernel& kernel = extended ? extended->kernel() : sample.kernel();
  const PointSet* analysed = extended ? &extended->sites() : &sites;
  const WrapFlow flow(kernel, complex);
  std::size_t undecided = 0;
  std::vector<WrapSimplexId> outer;
  WrapResult result;
  if (options.original) {
    result = wrap_original(flow);
  } else {
    outer = simulation ? outer_with_sphere(sample, flow, sites.size(), undecided) : outer_of(sample, flow, undecided);
    if (!sample.surface() && undecided)
      throw InputError(name + ": Separate is inconclusive on " + std::to_string(undecided) +
                       " critical points (pole angles or Outflow work limits): modified Wrap's outer set is not decided");
    result = wrap_modified(flow, outer);
  }
  const std::size_t keep_below = sites.size();
  const auto in_p = [&](SiteId v) { return v.value() < keep_below; };
  const topology::SimplicialComplex kept = kept_complex(flow, result, keep_below, simulation ? in_p : std::function<bool(SiteId)>());
  const topology::TopologySummary topo = topology::summarize(kept);

  // The mesh written: in the plane I itself (triangles, free edges, vertices); in R³ the boundary
  // triangles of I. Its own Betti numbers are reported beside I's, so that `flowcert homology` on
  // the file can be compared with what this command printed.
  topology::ComplexBuilder mesh_builder;
  auto add_to_mesh = [&](const Simplex& f) {
    std::vector<ExactPoint> corners;
    for (SiteId v : f) {
      if (!in_p(v)) return;
      corners.push_back(analysed->exact_point(v));
    }
    mesh_builder.add_simplex(corners);
  };
  if (n == 3) {
    for (const Simplex& f : kept_boundary(flow, result)) add_to_mesh(f);
  } else {
    for (std::uint32_t i = 0; i < flow.size(); ++i)
      if (!result.removed[i]) add_to_mesh(flow.simplex(WrapSimplexId(i)));
  }
  const topology::SimplicialComplex mesh = mesh_builder.build();
  const topology::TopologySummary mesh_topology = topology::summarize(mesh);
  ComplexRun run;
  run.complex = mesh;
  if (options.svg) {
    std::ostringstream o;
    write_svg(o, *analysed, flow, result, keep_below);
    run.svg = o.str();
  }

  nlohmann::json& doc = run.summary;
  doc["input"] = name;
  doc["arithmetic"] = to_string(sites.mode());
  doc["dimension"] = n;
  doc["points"] = sites.size();
  doc["variant"] = options.original ? "original" : "modified";
  const checks::Surface* surface = sample.surface();
  if (surface) doc["surface"] = surface->spec();
  if (sample.epsilon()) doc["epsilon_upper"] = sample.epsilon()->upper;
  if (!options.original) {
    doc["classification"] = surface ? "certified ground truth of the surface (CriticalClass::OuterMedial)"
                                    : "Separate on the sample alone (pole classifier + poset; R³: the saddle poset)";
    doc["outer_medial_critical_simplices"] = outer.size();
    doc["undecided_critical_points"] = undecided;
  }
  if (simulation) {
    doc["simulate_infinity"] = {{"sphere_points", simulation->points.size() - simulation->original},
                                {"sphere_radius", simulation->radius},
                                {"largest_delaunay_radius", simulation->delaunay_radius},
                                {"delaunay_P_subcomplex_of_delaunay_P1", delaunay_is_subcomplex(sample.complex(), flow)}};
  }
  std::vector<std::size_t> per_dim;
  for (int d = 0; d <= n; ++d) per_dim.push_back(flow.first(d + 1) - flow.first(d));
  doc["delaunay_simplices"] = per_dim;
  const auto counts = flow.type_counts();
  doc["flow_types"] = {{"centred", counts[0]}, {"confident", counts[1]}, {"equivocal", counts[2]}};
  doc["kept_per_dimension"] = result.kept_per_dimension;
  doc["removed_per_dimension"] = result.removed_per_dimension;
  doc["I_is_subcomplex"] = result.closed;
  nlohmann::json open = nlohmann::json::array();  // kept simplices with a removed facet (I not closed)
  for (WrapSimplexId w : result.open_witnesses) {
    const Simplex& t = flow.simplex(w);
    nlohmann::json removed = nlohmann::json::array();
    for (int k = 0; k < t.size(); ++k) {
      std::vector<SiteId> f;
      for (int j = 0; j < t.size(); ++j)
        if (j != k) f.push_back(t[j]);
      const WrapSimplexId fid = *flow.find(Simplex(f));
      if (result.removed[fid.value()])
        removed.push_back({{"simplex", checks::site_list(flow.simplex(fid))}, {"flow", to_string(flow.type(fid))},
                           {"driver_face", checks::site_list(flow.simplex(flow.driver_face(fid)))}});
    }
    open.push_back({{"kept", checks::site_list(t)}, {"flow", to_string(flow.type(w))},
                    {"driver_face", checks::site_list(flow.simplex(flow.driver_face(w)))}, {"removed_facets", removed}});
  }
  doc["open_witnesses"] = open;
  nlohmann::json degeneracies = nlohmann::json::array();
  for (std::size_t i = 0; i < flow.degeneracies().size() && i < 20; ++i) {
    const WrapDegeneracy& g = flow.degeneracies()[i];
    nlohmann::json simplices = nlohmann::json::array();
    for (const Simplex& s : g.simplices) simplices.push_back(checks::site_list(s));
    degeneracies.push_back({{"assumption", to_string(g.assumption)}, {"simplices", simplices}, {"detail", g.detail}});
  }
  doc["degeneracies"] = {{"count", flow.degeneracies().size()}, {"first", degeneracies}};
  doc["general_position_h_P"] = sample.analysis().general_position();
  nlohmann::json betti = nlohmann::json::object();
  for (const topology::FieldBetti& b : topo.betti) betti["Z/" + std::to_string(b.prime)] = b.values;
  doc["betti"] = betti;
  doc["euler_characteristic"] = topo.euler_characteristic;
  doc["f_vector"] = topo.f_vector;
  if (!options.svg) {
    nlohmann::json mesh_betti = nlohmann::json::object();
    for (const topology::FieldBetti& b : mesh_topology.betti) mesh_betti["Z/" + std::to_string(b.prime)] = b.values;
    doc["output_mesh"] = {{"file", options.output_name},
                          {"contents", n == 3 ? "the boundary triangles of I" : "I"},
                          {"betti", mesh_betti},
                          {"euler_characteristic", mesh_topology.euler_characteristic},
                          {"f_vector", mesh_topology.f_vector}};
  }
  std::ostringstream out;
  out << "flowcert wrap: " << (options.original ? "original" : "modified") << " Wrap of " << name << " ("
      << sites.size() << " points" << (simulation ? ", minimum at infinity simulated" : "") << "): I keeps";
  for (std::size_t k : result.kept_per_dimension) out << " " << k;
  out << " simplices per dimension; betti(Z/2) =";
  for (int b : topo.betti_over(2)) out << " " << b;
  out << "; euler characteristic " << topo.euler_characteristic
      << (result.closed ? "" : "; WARNING: I is not closed under faces") << " -> " << options.output_name << "\n";
  if (!options.svg) {
    out << "  " << options.output_name << ": " << (n == 3 ? "the boundary triangles of I" : "I") << ", betti(Z/2) =";
    for (int b : mesh_topology.betti_over(2)) out << " " << b;
    out << "; euler characteristic " << mesh_topology.euler_characteristic << "\n";
  }
  if (!flow.general_position())
    out << "  " << flow.degeneracies().size() << " general-position failures of the flow (see --json)\n";
  run.human = out.str();
  return run;
}

namespace {

int run_wrap(const WrapArguments& args) {
  const bool svg = ends_with(args.out, ".svg");
  if (!svg && !ends_with(args.out, ".ply") && !ends_with(args.out, ".off") && !ends_with(args.out, ".json"))
    throw InputError("-o: the output must end in .off, .ply, .json or .svg");
  const auto surface = load_surface(args.surface);
  PointFileOptions read;
  read.exact_input = args.exact_input;
  auto sample = load_sample_points(args.file, surface, construction_options(), read);
  const int n = sample->points().dimension();
  if (svg && n != 2) throw InputError("-o " + args.out + ": SVG output is for planar sites; use .off or .ply");
  WrapRunOptions options;
  options.original = args.original;
  options.simulate_infinity = args.simulate;
  options.sphere_points = args.sphere_points;
  options.output_name = args.out;
  options.svg = svg;
  const ComplexRun run = wrap_sample(*sample, args.file, options);
  if (svg)
    write_output(args.out, [&](std::ostream& o) { o << run.svg; });
  else
    write_complex(args.out, run.complex,
                  std::string(args.original ? "original" : "modified") + " Wrap of " + args.file +
                      (n == 3 ? ": boundary triangles of I" : ": I (triangles, free edges), z = 0"));
  if (!args.json.empty()) write_output(args.json, [&](std::ostream& o) { o << run.summary.dump(2) << "\n"; });
  if (args.json != "-") std::cout << run.human;
  return 0;
}

}  // namespace

Command register_wrap(CLI::App& app) {
  auto args = std::make_shared<WrapArguments>();
  CLI::App* sub = app.add_subcommand("wrap", "Wrap (thesis Ch. 6): original or modified, exact precedence of the flow of h_Q");
  sub->add_option("FILE", args->file, "unweighted sites in R² or R³ (the format of flowcert critical)")->required();
  sub->add_flag("--original", args->original, "Edelsbrunner's original Wrap (Fig. 6.2); default: modified Wrap (Fig. 6.5)");
  sub->add_flag("--simulate-infinity", args->simulate, "add a sampled enclosing sphere (Sec. 6.2); report I ∩ Del P");
  sub->add_option("--sphere-points", args->sphere_points, "points on the enclosing sphere (default 128 in 2D, 600 in 3D)")
      ->check(within(4L, 1000000L));
  sub->add_option("--surface", args->surface, "SPEC of the sampled surface: its certified ground truth classifies the outer medial-axis critical points (modified Wrap; without it Separate does, from the sample alone)");
  sub->add_flag("--exact-input", args->exact_input, "read the sites as exact rationals");
  add_output_option(sub, "-o,--output", args->out, "OUT.off / OUT.ply / OUT.json (exact) (3D: the boundary triangles of I; 2D: I) or OUT.svg (2D, Fig. 6.3 style)")
      ->required();
  add_output_option(sub, "--json", args->json, "machine-readable result ('-' = stdout): betti, euler_characteristic, counts");
  return [args] { return run_wrap(*args); };
}

}  // namespace flowcert::app
