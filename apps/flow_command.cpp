// flowcert flow FILE --from x,y[,z] [--weighted] [--exact-input] [--dim 2|3] [--json FILE]
#include "flowcert/algorithms/analysis/site_analysis.h"
#include "flowcert/algorithms/flow/flow.h"
#include "flowcert/apps/commands.h"
#include "flowcert/apps/flow_report.h"
#include "flowcert/apps/option_checks.h"
#include "flowcert/apps/output.h"
#include "flowcert/apps/sample_input.h"
#include "flowcert/io/point_io.h"

#include <nlohmann/json.hpp>

#include <iostream>
#include <memory>
#include <sstream>

namespace flowcert::app {

namespace {

struct FlowArguments {
  std::string file, from, json;
  int dimension = 0;
  bool weighted = false, exact_input = false;
  std::size_t max_pieces = 100000;
};

std::string point_text(const ExactPoint& p) {
  std::string s = "(";
  for (std::size_t i = 0; i < p.size(); ++i) s += (i ? ", " : "") + to_exact_string(p[i]);
  return s + ")";
}

int run_flow(const FlowArguments& args) {
  PointReadOptions options;
  options.dimension = args.dimension;
  options.weighted = args.weighted;
  options.mode = args.exact_input ? ArithmeticMode::ExactRational : ArithmeticMode::DoubleInput;
  const PointReadResult input = read_points(args.file, options);
  const PointSet& sites = input.sites;
  require_spanning(sites, args.file);
  // The start point is always read exactly: it is a rational point of R^n.
  std::vector<std::string> coordinates;
  {
    std::string field;
    std::istringstream in(args.from);
    while (std::getline(in, field, ',')) coordinates.push_back(field);
  }
  const ExactPoint start = parse_start_point(coordinates, sites.dimension());
  SiteAnalysis pipeline(sites);
  const DelaunayComplex& complex = pipeline.complex();
  const Kernel& kernel = pipeline.kernel();
  const FlowLine line = trace_flow(kernel, complex, start, args.max_pieces);

  const std::string end_name = flow_end_name(line.end);
  if (!args.json.empty()) {
    const nlohmann::json doc = flow_to_json(line, start, args.file, sites.mode());
    write_output(args.json, [&](std::ostream& out) { out << doc.dump(2) << "\n"; });
  }
  if (args.json != "-") {
    std::cout << "flowcert flow: " << args.file << " (" << to_string(sites.mode()) << "), from "
              << point_text(start) << "\n";
    for (std::size_t i = 0; i < line.pieces.size(); ++i) {
      const FlowPiece& p = line.pieces[i];
      std::cout << "  piece " << i << ": Voronoi face {";
      for (std::size_t k = 0; k < p.voronoi_face.size(); ++k) std::cout << (k ? "," : "") << p.voronoi_face[k];
      std::cout << "}, driver " << point_text(p.driver) << ", to "
                << (p.end.empty() ? std::string("infinity") : point_text(p.end));
      if (!p.end.empty()) std::cout << ", t in [" << p.time_lower << ", " << p.time_upper << "]";
      std::cout << "\n";
    }
    std::cout << "  ends at " << end_name;
    if (line.end == FlowEnd::CriticalPoint) {
      std::cout << ": index-" << line.critical.dimension() << " critical point of {";
      for (int k = 0; k < line.critical.size(); ++k) std::cout << (k ? "," : "") << line.critical[k];
      std::cout << "}";
    }
    std::cout << "; total time in [" << line.total_time_lower << ", " << line.total_time_upper << "]\n";
    for (const std::string& d : line.degeneracies) std::cout << "  degenerate: " << d << "\n";
  }
  return 0;
}

}  // namespace

Command register_flow(CLI::App& app) {
  auto args = std::make_shared<FlowArguments>();
  CLI::App* sub = app.add_subcommand("flow", "Trace the exact flow line of the generalized gradient from a point");
  sub->add_option("FILE", args->file, "sites (the format of flowcert critical)")->required();
  sub->add_option("--from", args->from, "start point x,y[,z] (decimals or p/q, read exactly)")->required();
  sub->add_option("--dim", args->dimension, "ambient dimension (default: from the first line)")
      ->check(CLI::IsMember({2, 3}));
  sub->add_flag("--weighted", args->weighted, "last column is the weight");
  sub->add_flag("--exact-input", args->exact_input, "read the sites as exact rationals");
  sub->add_option("--max-pieces", args->max_pieces, "stop after this many pieces")->check(within(1L, 1000000000L));
  add_output_option(sub, "--json", args->json, "write the JSON document to FILE ('-' for stdout)");
  return [args] { return run_flow(*args); };
}

}  // namespace flowcert::app
