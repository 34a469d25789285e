// flowcert homology FILE.(off|ply|json) [--json FILE] [--quiet]
#include "flowcert/io/mesh_io.h"
#include "flowcert/algorithms/topology/topology_summary.h"
#include "flowcert/apps/commands.h"
#include "flowcert/apps/homology_report.h"
#include "flowcert/apps/output.h"

#include <iostream>
#include <memory>

namespace flowcert::app {

namespace {

struct HomologyArguments {
  std::string file, json;
  bool quiet = false;
};

int run_homology(const HomologyArguments& args) {
  const topology::MeshReadResult mesh = topology::read_mesh(args.file);
  const topology::TopologySummary summary = topology::summarize(mesh.complex, {2, 3});
  // Outputs only after the whole computation succeeded.
  if (!args.json.empty())
    write_output(args.json, [&](std::ostream& out) { out << homology_to_json(summary, mesh, args.file).dump(2) << "\n"; });
  if (!args.quiet && args.json != "-") print_homology_summary(std::cout, summary, mesh, args.file);
  return 0;
}

}  // namespace

Command register_homology(CLI::App& app) {
  auto args = std::make_shared<HomologyArguments>();
  CLI::App* sub = app.add_subcommand(
      "homology", "Euler characteristic, Betti numbers over Z/2 and Z/3, components; for surfaces manifoldness, "
                  "boundary, orientability, genus");
  sub->add_option("FILE", args->file, "mesh or complex: .off, .ply (ASCII) or .json (docs/cli-homology.md)")
      ->required();
  add_output_option(sub, "--json", args->json, "write the JSON document to FILE ('-' for stdout)");
  sub->add_flag("--quiet", args->quiet, "no human summary on stdout");
  return [args] { return run_homology(*args); };
}

}  // namespace flowcert::app
