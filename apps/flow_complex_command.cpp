// flowcert complex FILE --json OUT          the stable flow complex's cells and incidence poset
// flowcert unstable FILE [--critical ID | --index K] -o OUT.(svg|json)   unstable manifolds
// complex: planar sites (flow_complex_2.h) and 3D sites (flow_complex_3.h), weighted or not;
// unstable: planar sites (weighted: the planar Outflow, unstable_manifold_2.h) and, on 3D files,
// Outflow (apps/unstable_3_command.h). Weighted input in 3D to unstable exits 2.
#include "flowcert/algorithms/analysis/site_analysis.h"
#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/algorithms/complex/flow_complex_2.h"
#include "flowcert/algorithms/complex/flow_complex_3.h"
#include "flowcert/algorithms/manifolds/unstable_manifold_2.h"
#include "flowcert/apps/commands.h"
#include "flowcert/apps/option_checks.h"
#include "flowcert/apps/output.h"
#include "flowcert/apps/svg_frame.h"
#include "flowcert/apps/unstable_3_command.h"
#include "flowcert/io/point_io.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <iostream>
#include <memory>

namespace flowcert::app {

namespace {

struct ComplexArguments {
  std::string file, out;
  long critical_id = -1;
  int index = -1;
  bool weighted = false, exact_input = false;
  unsigned threads = 0;
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

nlohmann::json point_json(const ExactPoint& p) {
  nlohmann::json a = nlohmann::json::array();
  for (const Rational& x : p) a.push_back(to_exact_string(x));
  return a;
}

nlohmann::json sites_json(const Simplex& s) {
  nlohmann::json a = nlohmann::json::array();
  for (SiteId v : s) a.push_back(v.value());
  return a;
}

nlohmann::json branch_json(const UnstableBranch& b) {
  nlohmann::json branch;
  branch["polyline"] = nlohmann::json::array();
  for (const ExactPoint& p : b.points) branch["polyline"].push_back(point_json(p));
  if (b.ray) branch["ray_direction"] = point_json(*b.ray);
  if (b.line.end == FlowEnd::CriticalPoint) branch["ends_at"] = sites_json(b.line.critical);
  else branch["ends_at"] = b.line.end == FlowEnd::Infinity ? "infinity" : "piece limit";
  return branch;
}

/// Reads planar sites, weighted or not.
PointSet read_planar(const std::string& command, const ComplexArguments& args) {
  PointReadOptions options;
  options.weighted = args.weighted;
  options.mode = args.exact_input ? ArithmeticMode::ExactRational : ArithmeticMode::DoubleInput;
  PointReadResult input = read_points(args.file, options);
  if (input.sites.dimension() != 2)
    throw InputError("flowcert " + command + ": " + args.file + " is " + std::to_string(input.sites.dimension()) +
                     "D: expected planar sites");
  if (affine_rank(input.sites) < 2) throw InputError(args.file + ": the points do not span the plane");
  return std::move(input.sites);
}

void warn_degenerate(const std::string& command, const CriticalAnalysis& critical) {
  if (!critical.general_position())
    std::cerr << "flowcert " << command << ": warning: the sites are not in general position (" << critical.degeneracies.size()
              << " degeneracies; see flowcert critical)\n";
}

/// Reads the sites for `complex`: planar unweighted, or 3D (weighted or not).
PointSet read_for_complex(const ComplexArguments& args) {
  PointReadOptions options;
  options.weighted = args.weighted;
  options.mode = args.exact_input ? ArithmeticMode::ExactRational : ArithmeticMode::DoubleInput;
  PointReadResult input = read_points(args.file, options);
  if (input.sites.dimension() != 3) return read_planar("complex", args);
  if (affine_rank(input.sites) < 3) throw InputError(args.file + ": the points do not span R^3");
  return std::move(input.sites);
}

int run_complex(const ComplexArguments& args) {
  const PointSet sites = read_for_complex(args);
  SiteAnalysis pipeline(sites);
  const CriticalAnalysis& critical = pipeline.critical();
  warn_degenerate("complex", critical);
  const DelaunayComplex& complex = pipeline.complex();
  const Kernel& kernel = pipeline.kernel();
  const FlowComplex fc = sites.dimension() == 3 ? stable_flow_complex_3(kernel, complex, critical.critical, args.threads)
                                                : stable_flow_complex_2(kernel, complex, critical.critical);
  nlohmann::json doc;
  doc["input"] = args.file;
  doc["dimension"] = sites.dimension();
  doc["weighted"] = sites.weighted();
  doc["arithmetic"] = to_string(sites.mode());
  doc["order"] = "Sm(face) < Sm(coface): Sm(face) is a proper face of cl Sm(coface) (thesis Prop. 2.20, Lemma 2.21)";
  nlohmann::json cells = nlohmann::json::array();
  for (std::size_t i = 0; i < fc.cells.size(); ++i) {
    const FlowCell& c = fc.cells[i];
    nlohmann::json j{{"id", i}, {"index", c.index}};
    if (c.at_infinity) {
      j["at_infinity"] = true;
    } else {
      j["simplex"] = sites_json(c.simplex);
      j["location"] = point_json(c.location);
    }
    cells.push_back(j);
  }
  doc["cells"] = cells;
  nlohmann::json incidences = nlohmann::json::array();
  for (const Incidence& i : fc.incidences) incidences.push_back(nlohmann::json::array({i.face.value(), i.coface.value()}));
  doc["incidences"] = incidences;
  doc["infinity"] = fc.infinity().value();
  doc["degeneracies"] = fc.degeneracies;
  if (sites.dimension() == 3) {
    nlohmann::json drivers = nlohmann::json::array();
    for (const Incidence& i : fc.driver_incidences) drivers.push_back(nlohmann::json::array({i.face.value(), i.coface.value()}));
    doc["inflow_drivers"] = drivers;  // (critical driver met by Inflow on ∂Sm(coface), coface)
  }
  write_output(args.out, [&](std::ostream& out) { out << doc.dump(2) << "\n"; });
  if (args.out != "-")
    std::cout << "flowcert complex: " << fc.cells.size() << " cells (with infinity), " << fc.incidences.size()
              << " incidences of " << args.file << " -> " << args.out << "\n";
  return 0;
}

void write_svg(std::ostream& out, const PointSet& sites, const std::vector<UnstableManifold2>& manifolds,
               const std::vector<SiteUnstableManifold2>& site_manifolds) {
  const PlanarSvgFrame frame(sites);
  const double span = frame.span();
  auto X = [&](double x) { return frame.x(x); };
  auto Y = [&](double y) { return frame.y(y); };
  frame.open(out, "Unstable manifolds of saddles (flowcert unstable; drawn in doubles, computed exactly)");
  auto polyline = [&](const UnstableBranch& b) {
    out << "<polyline fill=\"none\" stroke=\"#e15759\" stroke-width=\"1.2\" points=\"";
    for (const ExactPoint& p : b.points) out << X(p[0].get_d()) << "," << Y(p[1].get_d()) << " ";
    if (b.ray) {  // draw the unbounded piece out to the frame
      const ExactPoint& last = b.points.back();
      const double dx = (*b.ray)[0].get_d(), dy = (*b.ray)[1].get_d(), length = std::max(std::hypot(dx, dy), 1e-300);
      out << X(last[0].get_d() + 2 * span * dx / length) << "," << Y(last[1].get_d() + 2 * span * dy / length);
    }
    out << "\"/>\n";
  };
  for (const SiteUnstableManifold2& um : site_manifolds) {
    out << "<g class=\"unstable-manifold\" data-index=\"0\">\n";
    if (um.rays.empty()) {  // a bounded Voronoi cell: the polygon
      out << "<polygon fill=\"#4e79a7\" fill-opacity=\"0.35\" stroke=\"#4e79a7\" stroke-width=\"0.5\" points=\"";
      for (const ExactPoint& v : um.cell) out << X(v[0].get_d()) << "," << Y(v[1].get_d()) << " ";
      out << "\"/>\n";
    }
    for (const UnstableBranch& b : um.flow_lines) polyline(b);
    out << "</g>\n";
  }
  for (const UnstableManifold2& um : manifolds) {
    out << "<g class=\"unstable-manifold\" data-index=\"" << um.critical.dimension() << "\">\n";
    for (const UnstableBranch& b : um.branches) polyline(b);
    out << "<circle class=\"saddle\" cx=\"" << X(um.location[0].get_d()) << "\" cy=\"" << Y(um.location[1].get_d())
        << "\" r=\"2.5\" fill=\"#f28e2b\"/>\n</g>\n";
  }
  for (std::uint32_t i = 0; i < sites.size(); ++i)
    out << "<circle class=\"site\" cx=\"" << X(sites.approx(SiteId(i), 0)) << "\" cy=\"" << Y(sites.approx(SiteId(i), 1))
        << "\" r=\"2\" fill=\"black\"/>\n";
  out << "</svg>\n";
}

/// Weighted planar sites: Um(c) by the planar Outflow (regions swept across transversal power
/// edges, edge pieces, the flow lines of the Voronoi vertices reached), as exact JSON or SVG.
int write_weighted_unstable(const ComplexArguments& args, const PointSet& sites, const Kernel& kernel,
                            const DelaunayComplex& complex, const std::vector<Simplex>& chosen) {
  const PlanarOutflow outflow(kernel, complex);
  std::vector<PlanarUnstableManifold> manifolds;
  for (const Simplex& s : chosen) manifolds.push_back(outflow.manifold(s));
  auto polyline_points = [](const PlanarFlowPath& line) {
    nlohmann::json points = nlohmann::json::array();
    for (const ExactPoint& p : line.points) points.push_back(point_json(p));
    return points;
  };
  if (ends_with(args.out, ".svg")) {
    write_output(args.out, [&](std::ostream& out) {
      const PlanarSvgFrame frame(sites);
      auto X = [&](const Rational& x) { return frame.x(x); };
      auto Y = [&](const Rational& y) { return frame.y(y); };
      frame.open(out, "Unstable manifolds of weighted sites (flowcert unstable --weighted; planar Outflow, drawn in doubles, "
                      "computed exactly)");
      for (const PlanarUnstableManifold& um : manifolds) {
        out << "<g class=\"unstable-manifold\" data-index=\"" << um.critical.dimension() << "\">\n";
        for (const auto& region : um.regions) {
          out << "<polygon fill=\"#4e79a7\" fill-opacity=\"0.35\" stroke=\"#4e79a7\" stroke-width=\"0.5\" points=\"";
          for (const ExactPoint& v : region) out << X(v[0]) << "," << Y(v[1]) << " ";
          out << "\"/>\n";
        }
        for (const auto& seg : um.segments)
          out << "<line stroke=\"#59a14f\" stroke-width=\"1.2\" x1=\"" << X(seg[0][0]) << "\" y1=\"" << Y(seg[0][1])
              << "\" x2=\"" << X(seg[1][0]) << "\" y2=\"" << Y(seg[1][1]) << "\"/>\n";
        for (const PlanarFlowPath& line : um.lines) {
          out << "<polyline fill=\"none\" stroke=\"#e15759\" stroke-width=\"1.2\" points=\"";
          for (const ExactPoint& p : line.points) out << X(p[0]) << "," << Y(p[1]) << " ";
          out << "\"/>\n";
        }
        out << "<circle class=\"critical\" cx=\"" << X(um.location[0]) << "\" cy=\"" << Y(um.location[1])
            << "\" r=\"2.5\" fill=\"#f28e2b\"/>\n</g>\n";
      }
      for (std::uint32_t i = 0; i < sites.size(); ++i)
        out << "<circle class=\"site\" cx=\"" << X(sites.exact(SiteId(i), 0)) << "\" cy=\"" << Y(sites.exact(SiteId(i), 1))
            << "\" r=\"2\" fill=\"black\"/>\n";
      out << "</svg>\n";
    });
  } else {
    nlohmann::json doc;
    doc["input"] = args.file;
    doc["weighted"] = true;
    doc["arithmetic"] = to_string(sites.mode());
    doc["box"] = {point_json({outflow.box_lo()[0], outflow.box_lo()[1]}), point_json({outflow.box_hi()[0], outflow.box_hi()[1]})};
    nlohmann::json list = nlohmann::json::array();
    for (const PlanarUnstableManifold& um : manifolds) {
      nlohmann::json j{{"critical_simplex", sites_json(um.critical)}, {"index", um.critical.dimension()},
                       {"location", point_json(um.location)}, {"unbounded", um.unbounded},
                       {"transversal_sweeps", um.transversal_sweeps}, {"degeneracies", um.degeneracies}};
      j["regions"] = nlohmann::json::array();
      for (const auto& region : um.regions) {
        nlohmann::json polygon = nlohmann::json::array();
        for (const ExactPoint& v : region) polygon.push_back(point_json(v));
        j["regions"].push_back(polygon);
      }
      j["segments"] = nlohmann::json::array();
      for (const auto& seg : um.segments) j["segments"].push_back({point_json(seg[0]), point_json(seg[1])});
      j["flow_lines"] = nlohmann::json::array();
      for (const PlanarFlowPath& line : um.lines) {
        nlohmann::json l{{"points", polyline_points(line)}, {"to_infinity", line.end == FlowEnd::Infinity}};
        if (line.ray) l["ray"] = point_json(*line.ray);
        j["flow_lines"].push_back(l);
      }
      list.push_back(j);
    }
    doc["unstable_manifolds"] = list;
    write_output(args.out, [&](std::ostream& out) { out << doc.dump(2) << "\n"; });
  }
  if (args.out != "-")
    std::cout << "flowcert unstable: " << manifolds.size() << " unstable manifolds of weighted " << args.file << " (planar Outflow) -> "
              << args.out << "\n";
  return 0;
}

int run_unstable(const ComplexArguments& args) {
  {
    PointReadOptions options;
    options.weighted = args.weighted;
    options.mode = args.exact_input ? ArithmeticMode::ExactRational : ArithmeticMode::DoubleInput;
    const PointReadResult input = read_points(args.file, options);
    if (input.sites.dimension() == 3) return run_unstable_3(input.sites, args.file, args.out, args.critical_id, args.index);
  }
  if (!ends_with(args.out, ".svg") && !ends_with(args.out, ".json") && args.out != "-")
    throw InputError("-o: the output must end in .svg or .json (or be '-' for JSON on stdout)");
  const PointSet sites = read_planar("unstable", args);
  if (args.index > 2) throw InputError("--index must be 0, 1 or 2 in the plane");
  SiteAnalysis pipeline(sites);
  const CriticalAnalysis& critical = pipeline.critical();
  warn_degenerate("unstable", critical);
  std::vector<Simplex> chosen;
  if (args.critical_id >= 0) {
    if (static_cast<std::size_t>(args.critical_id) >= critical.critical.size())
      throw InputError("--critical " + std::to_string(args.critical_id) + ": there are " +
                       std::to_string(critical.critical.size()) + " critical points (ids as in flowcert critical --list)");
    chosen.push_back(critical.critical[static_cast<std::size_t>(args.critical_id)]);
  } else {
    const int index = args.index < 0 ? 1 : args.index;
    for (const Simplex& s : critical.critical)
      if (s.dimension() == index) chosen.push_back(s);
  }
  const DelaunayComplex& complex = pipeline.complex();
  const Kernel& kernel = pipeline.kernel();
  if (sites.weighted()) return write_weighted_unstable(args, sites, kernel, complex, chosen);
  std::vector<UnstableManifold2> manifolds;
  std::vector<SiteUnstableManifold2> site_manifolds;
  for (const Simplex& s : chosen) {
    if (s.dimension() == 0) {
      site_manifolds.push_back(site_unstable_manifold_2(kernel, complex, s[0]));
    } else if (s.dimension() == 1) {
      manifolds.push_back(saddle_unstable_manifold_2(kernel, complex, s));
    } else {
      UnstableManifold2 um;  // Um(maximum) = {c}
      um.critical = s;
      um.location = kernel.weighted_circumcenter(s);
      manifolds.push_back(um);
    }
  }
  if (ends_with(args.out, ".svg")) {
    write_output(args.out, [&](std::ostream& out) { write_svg(out, sites, manifolds, site_manifolds); });
  } else {
    nlohmann::json doc;
    doc["input"] = args.file;
    doc["arithmetic"] = to_string(sites.mode());
    nlohmann::json list = nlohmann::json::array();
    for (const UnstableManifold2& um : manifolds) {
      nlohmann::json j{{"critical_simplex", sites_json(um.critical)}, {"index", um.critical.dimension()},
                       {"location", point_json(um.location)}, {"degeneracies", um.degeneracies}};
      j["branches"] = nlohmann::json::array();
      for (const UnstableBranch& b : um.branches) j["branches"].push_back(branch_json(b));
      list.push_back(j);
    }
    for (const SiteUnstableManifold2& um : site_manifolds) {
      nlohmann::json j{{"critical_simplex", nlohmann::json::array({um.site.value()})}, {"index", 0}};
      j["voronoi_cell"] = nlohmann::json::array();
      for (const ExactPoint& v : um.cell) j["voronoi_cell"].push_back(point_json(v));
      j["rays"] = nlohmann::json::array();
      for (const auto& [from, direction] : um.rays)
        j["rays"].push_back({{"from", point_json(from)}, {"direction", point_json(direction)}});
      j["flow_lines"] = nlohmann::json::array();
      for (const UnstableBranch& b : um.flow_lines) j["flow_lines"].push_back(branch_json(b));
      list.push_back(j);
    }
    doc["unstable_manifolds"] = list;
    write_output(args.out, [&](std::ostream& out) { out << doc.dump(2) << "\n"; });
  }
  if (args.out != "-")
    std::cout << "flowcert unstable: " << manifolds.size() + site_manifolds.size() << " unstable manifolds of " << args.file << " -> " << args.out
              << "\n";
  return 0;
}

}  // namespace

Command register_complex(CLI::App& app) {
  auto args = std::make_shared<ComplexArguments>();
  CLI::App* sub = app.add_subcommand("complex", "Stable flow complex: cells and incidence poset (2D and 3D, weighted or not), exact");
  sub->add_option("FILE", args->file, "planar or 3D sites (the format of flowcert critical)")->required();
  sub->add_flag("--weighted", args->weighted, "last column is the weight");
  sub->add_flag("--exact-input", args->exact_input, "read the sites as exact rationals");
  add_output_option(sub, "--json", args->out, "OUT.json with cells and incidences; '-' = stdout")->required();
  sub->add_option("--threads", args->threads,
                  "workers computing the 3D stable manifolds (0: all cores, the default); the output is the same "
                  "for every count")
      ->check(within(0L, kMaxThreads));
  return [args] { return run_complex(*args); };
}

Command register_unstable(CLI::App& app) {
  auto args = std::make_shared<ComplexArguments>();
  CLI::App* sub = app.add_subcommand("unstable", "Unstable manifolds: exact flow closures of Voronoi faces (Prop. 2.19; 2D and 3D, weighted or not)");
  sub->add_option("FILE", args->file, "sites in R^2 or R^3 (the format of flowcert critical)")->required();
  auto* id = sub->add_option("--critical", args->critical_id, "one critical point, by its position in flowcert critical --list")
                 ->check(within(0L, kMaxCriticalId));
  sub->add_option("--index", args->index, "all critical points of this index (default 1: the saddles)")->excludes(id)->check(within(0, 3));
  sub->add_flag("--weighted", args->weighted, "last column is the weight (Outflow across transversal power faces, planar and 3D)");
  sub->add_flag("--exact-input", args->exact_input, "read the sites as exact rationals");
  add_output_option(sub, "-o,--output", args->out,
                  "2D: OUT.svg or OUT.json; 3D: OUT.json (exact), OUT.ply / OUT.off (meshes for viewers); '-' = JSON on stdout")
      ->required();
  return [args] { return run_unstable(*args); };
}

}  // namespace flowcert::app
