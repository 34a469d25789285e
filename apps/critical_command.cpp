// flowcert critical FILE [--dim 2|3] [--weighted] [--exact-input] [--dedupe] [--json FILE]
//                       [--list FILE] | --builtin NAME
#include "flowcert/algorithms/analysis/site_analysis.h"
#include "flowcert/proofs/surfaces/random_samples.h"
#include "flowcert/apps/commands.h"
#include "flowcert/apps/critical_report.h"
#include "flowcert/apps/option_checks.h"
#include "flowcert/apps/output.h"
#include "flowcert/io/point_io.h"

#include <iostream>
#include <memory>

namespace flowcert::app {

namespace {

struct CriticalArguments {
  std::string file, builtin, json, list;
  int dimension = 0;
  bool weighted = false, exact_input = false, dedupe = false, quiet = false;
  unsigned threads = 1;
};

PointReadResult builtin_sample(const std::string& name) {
  auto wrap = [](PointSet sites) {
    PointReadResult r{std::move(sites), {}, 0, "builtin"};
    for (std::size_t i = 0; i < r.sites.size(); ++i) r.source_line.push_back(i + 1);
    return r;
  };
  if (name == "torus") return wrap(random_torus_points(20000, 2.0, 0.7, 1));
  if (name == "cube") return wrap(random_cube_points(20000, 3, 1));
  if (name == "square") return wrap(random_cube_points(5000, 2, 1));
  if (name == "weighted-square") return wrap(random_cube_points(5000, 2, 1, 0.0002));
  if (name == "grid") return wrap(integer_grid_points(10));
  throw InputError("unknown built-in sample '" + name +
                   "' (known: torus, cube, square, weighted-square, grid)");
}

int run_critical(const CriticalArguments& args) {
  if (args.file.empty() == args.builtin.empty())
    throw InputError("give exactly one of FILE or --builtin NAME");
  PointReadResult input = [&] {
    if (!args.builtin.empty()) return builtin_sample(args.builtin);
    PointReadOptions options;
    options.dimension = args.dimension;
    options.weighted = args.weighted;
    options.mode = args.exact_input ? ArithmeticMode::ExactRational : ArithmeticMode::DoubleInput;
    options.dedupe = args.dedupe;
    return read_points(args.file, options);
  }();
  CriticalOptions critical_options;
  critical_options.threads = args.threads;
  SiteAnalysis pipeline(std::move(input.sites), critical_options);
  const PointSet& sites = pipeline.sites();
  const std::string name = args.builtin.empty() ? args.file : "builtin:" + args.builtin;
  require_full_dimensional(sites, name);
  const CriticalAnalysis& analysis = pipeline.critical();
  // All outputs are produced only after the analysis succeeded.
  if (!args.list.empty()) {
    const Kernel& kernel = pipeline.kernel();
    write_output(args.list, [&](std::ostream& out) { write_critical_list(out, kernel, analysis); });
  }
  if (!args.json.empty())
    write_output(args.json, [&](std::ostream& out) {
      out << critical_to_json(analysis, name, input.duplicates_merged).dump(2) << "\n";
    });
  if (!args.quiet && args.json != "-" && args.list != "-")
    print_critical_summary(std::cout, analysis, name, input.duplicates_merged);
  return 0;
}

}  // namespace

Command register_critical(CLI::App& app) {
  auto args = std::make_shared<CriticalArguments>();
  CLI::App* sub = app.add_subcommand(
      "critical", "Every critical point of the (power) distance function, exactly, with its index");
  sub->add_option("FILE", args->file,
                  "points: one per line (whitespace/comma separated, '#' comments) or an OFF file");
  sub->add_option("--builtin", args->builtin, "use a built-in sample: torus, cube, square, weighted-square, grid");
  sub->add_option("--dim", args->dimension, "ambient dimension (default: from the first line)")
      ->check(CLI::IsMember({2, 3}));
  sub->add_flag("--weighted", args->weighted, "last column is the weight w (power distance ‖x−p‖² − w)");
  sub->add_flag("--exact-input", args->exact_input,
                "read every decimal or p/q as the exact rational it denotes (default: nearest double)");
  sub->add_flag("--dedupe", args->dedupe, "merge duplicate points instead of rejecting the input");
  add_output_option(sub, "--json", args->json, "write the JSON document to FILE ('-' for stdout)");
  add_output_option(sub, "--list", args->list, "write every critical point exactly to FILE ('-' for stdout)");
  sub->add_flag("--quiet", args->quiet, "no human summary on stdout");
  sub->add_option("--threads", args->threads,
                  "workers of the classification passes in R³ (0: all cores; default 1); the result is the same "
                  "for every count")
      ->check(within(0L, kMaxThreads));
  return [args] { return run_critical(*args); };
}

}  // namespace flowcert::app
