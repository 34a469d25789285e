// flowcert figure KIND (--surface SPEC --eps E [--seed S] | --points FILE [--surface SPEC])
//                 -o FILE.svg [--grid K | --random N]
// flowcert export critical (--surface SPEC --eps E [--seed S] | --points FILE [--surface SPEC])
//                 -o FILE.ply|FILE.vtk
//
// Pictures of real computations (issue 11): planar figures as SVG (apps/figures.h), and the
// critical points of planar or spatial samples as ASCII PLY / legacy VTK point sets with index
// and class attributes, for ParaView and MeshLab.
#include "flowcert/apps/commands.h"
#include "flowcert/apps/option_checks.h"
#include "flowcert/apps/figures.h"
#include "flowcert/apps/output.h"
#include "flowcert/io/decimal.h"
#include "flowcert/apps/sample_input.h"
#include "flowcert/io/point_io.h"

#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>

namespace flowcert::app {

namespace {

using checks::SampleContext;

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// What figure and export draw: --surface SPEC --eps E [--seed S], or --points FILE [--surface SPEC].
struct SampleArguments {
  std::string surface, points;
  double eps = 0;
  std::uint64_t seed = 1;

  void add_to(CLI::App* sub) {
    sub->add_option("--surface", surface, "surface SPEC: sample it (with --eps) or give --points ground truth");
    sub->add_option("--eps", eps, "sampling density of the certified adapted sample")->check(open_unit_interval());
    sub->add_option("--seed", seed, "sampler seed (default 1)")->check(within(0.0, 18446744073709551615.0));
    sub->add_option("--points", points, "a point file instead of a surface sample");
  }

  std::unique_ptr<SampleContext> load(std::string& subtitle) const {
    const auto surface_ptr = load_surface(surface);
    checks::SampleOptions options;
    options.seed = seed;
    if (!points.empty()) {
      if (eps != 0) throw InputError("--eps samples a surface; it does not apply to --points FILE");
      auto sample = load_sample_points(points, surface_ptr, options);
      subtitle = points + (surface_ptr ? " on " + surface_ptr->spec() : "");
      return sample;
    }
    if (!surface_ptr) throw InputError("give --surface SPEC --eps E, or --points FILE");
    if (eps == 0) throw InputError("--surface needs --eps E (or give --points FILE)");
    validate_eps(eps);
    auto sample = SampleContext::sample_surface(surface_ptr, eps, 0, options);
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, ", eps <= %g, seed %llu", eps, static_cast<unsigned long long>(seed));
    subtitle = surface_ptr->spec() + buffer;
    return sample;
  }
};

// ---- figure ----------------------------------------------------------------------------------

struct FigureArguments {
  std::string kind, out;
  SampleArguments sample;
  std::size_t grid = 0, random = 0;
};

std::string kind_list() {
  std::string s;
  for (const FigureKind& k : figure_kinds()) s += (s.empty() ? "" : ", ") + k.name;
  return s;
}

int run_figure(const FigureArguments& args) {
  const FigureKind* kind = find_figure_kind(args.kind);
  if (!kind) throw InputError("unknown figure '" + args.kind + "' (known: " + kind_list() + ")");
  if (!kind->draw)
    throw InputError("figure '" + kind->name + "' (" + kind->description + ") is not implemented yet (issue " +
                     std::to_string(kind->issue) + ")");
  if (!ends_with(args.out, ".svg") && args.out != "-") throw InputError("-o: the figure must be FILE.svg (or '-')");
  if (args.grid > 0 && args.random > 0) throw InputError("give --grid K or --random N, not both");
  if ((args.grid > 0 || args.random > 0) && kind->name != "flow")
    throw InputError("--grid and --random choose the start points of the flow figure");
  if (args.grid > 200 || args.random > 40000) throw InputError("--grid at most 200, --random at most 40000");
  FigureOptions options;
  options.seed = args.sample.seed;
  if (args.grid > 0) options.grid = args.grid;
  options.random_starts = args.random;
  auto sample = args.sample.load(options.subtitle);
  const std::string svg = kind->draw(*sample, options);
  write_output(args.out, [&](std::ostream& out) { out << svg; });
  if (args.out != "-")
    std::cout << "figure " << kind->name << ": " << options.subtitle << " (" << sample->points().size() << " points, "
              << sample->critical_points().size() << " critical points) -> " << args.out << "\n";
  return 0;
}

// ---- export ----------------------------------------------------------------------------------

struct ExportArguments {
  std::string kind, out;
  SampleArguments sample;
};

// Integer class codes of the `class` attribute (PLY and VTK carry numbers, not strings).
const std::vector<std::string>& class_codes() {
  static const std::vector<std::string> codes = {"surface", "inner-medial", "outer-medial",
                                                 "medial-axis", "neither", "undecided"};
  return codes;
}

int class_code(const std::string& name) {
  const auto& codes = class_codes();
  for (std::size_t i = 0; i < codes.size(); ++i)
    if (codes[i] == name) return static_cast<int>(i);
  return static_cast<int>(codes.size()) - 1;
}

std::string code_legend() {
  std::string s;
  const auto& codes = class_codes();
  for (std::size_t i = 0; i < codes.size(); ++i) s += (i ? ", " : "") + std::to_string(i) + " " + codes[i];
  return s;
}

struct ExportRow {
  double x[3];
  int index, klass;
};

void write_ply(std::ostream& out, const std::vector<ExportRow>& rows, const std::string& what, const std::string& source) {
  out << "ply\nformat ascii 1.0\ncomment flowcert export critical: " << what << "\n"
      << "comment critical points of the distance function h_P, exact, written as doubles\n"
      << "comment index = Morse index; class (" << source << "): " << code_legend() << "\n"
      << "element vertex " << rows.size() << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "property int index\nproperty int class\nend_header\n";
  for (const ExportRow& r : rows) {
    out << shortest_decimal(r.x[0]) << " " << shortest_decimal(r.x[1]) << " " << shortest_decimal(r.x[2]) << " " << r.index
        << " " << r.klass << "\n";
  }
}

void write_vtk(std::ostream& out, const std::vector<ExportRow>& rows, const std::string& what, const std::string& source) {
  std::string title = "flowcert export critical: " + what + "; class (" + source + "): " + code_legend();
  if (title.size() > 250) title = title.substr(0, 250);  // the legacy format's title line limit
  out << "# vtk DataFile Version 3.0\n" << title << "\nASCII\nDATASET POLYDATA\nPOINTS " << rows.size() << " double\n";
  for (const ExportRow& r : rows) {
    out << shortest_decimal(r.x[0]) << " " << shortest_decimal(r.x[1]) << " " << shortest_decimal(r.x[2]) << "\n";
  }
  out << "VERTICES " << rows.size() << " " << 2 * rows.size() << "\n";
  for (std::size_t i = 0; i < rows.size(); ++i) out << "1 " << i << "\n";
  out << "POINT_DATA " << rows.size() << "\nSCALARS index int 1\nLOOKUP_TABLE default\n";
  for (const ExportRow& r : rows) out << r.index << "\n";
  out << "SCALARS class int 1\nLOOKUP_TABLE default\n";
  for (const ExportRow& r : rows) out << r.klass << "\n";
}

int run_export(const ExportArguments& args) {
  if (args.kind != "critical")
    throw InputError("unknown export '" + args.kind + "' (known: critical; manifolds and Reconstruct/core/Wrap "
                     "outputs come with issues 7, 9, 10)");
  const bool ply = ends_with(args.out, ".ply"), vtk = ends_with(args.out, ".vtk");
  if (!ply && !vtk) throw InputError("-o: the export must be FILE.ply or FILE.vtk");
  std::string what;
  auto sample = args.sample.load(what);
  const auto& critical = sample->critical_points();
  const CriticalLabels labels = label_critical_points(*sample);
  std::vector<ExportRow> rows;
  for (std::size_t i = 0; i < critical.size(); ++i) {
    ExportRow r{{0, 0, 0}, critical[i].index, class_code(labels.names[i])};
    for (std::size_t a = 0; a < critical[i].location.size() && a < 3; ++a) r.x[a] = nearest_double(critical[i].location[a]);
    rows.push_back(r);
  }
  write_output(args.out, [&](std::ostream& out) {
    if (ply)
      write_ply(out, rows, what, labels.source);
    else
      write_vtk(out, rows, what, labels.source);
  });
  std::cout << "export critical: " << what << ": " << rows.size() << " critical points (classes by " << labels.source
            << ") -> " << args.out << "\n";
  return 0;
}

}  // namespace

Command register_figure(CLI::App& app) {
  auto args = std::make_shared<FigureArguments>();
  std::string kinds;
  for (const FigureKind& k : figure_kinds())
    kinds += "\n  " + k.name + ": " + k.description + (k.draw ? "" : " [issue " + std::to_string(k.issue) + "]");
  CLI::App* sub = app.add_subcommand("figure", "Draw a thesis figure from a real computation (planar, SVG)");
  sub->footer("Kinds:" + kinds);
  sub->add_option("KIND", args->kind, "critical, flow, stable (reconstruct, core, wrap: not yet)")->required();
  args->sample.add_to(sub);
  add_output_option(sub, "-o,--output", args->out, "FILE.svg ('-' for stdout)")->required();
  sub->add_option("--grid", args->grid, "flow: a K x K lattice of start points (default 12)")->check(within(1L, 1000L));
  sub->add_option("--random", args->random, "flow: N random start points (seeded by --seed)")->check(within(0L, 1000000L));
  return [args] { return run_figure(*args); };
}

Command register_export(CLI::App& app) {
  auto args = std::make_shared<ExportArguments>();
  CLI::App* sub = app.add_subcommand("export", "Export critical points as a PLY or VTK point set for 3D viewers");
  sub->add_option("KIND", args->kind, "critical")->required();
  args->sample.add_to(sub);
  add_output_option(sub, "-o,--output", args->out, "FILE.ply or FILE.vtk (ASCII)")->required();
  return [args] { return run_export(*args); };
}

}  // namespace flowcert::app
