// flowcert check --list
// flowcert check [--theorem ID,...] (--suite quick|full | --surface SPEC --eps E1,... [--seeds K]
//                [--delta-ratio R] | --points FILE [--surface SPEC]) [--shard i/N] [--json FILE] [--quiet]
// flowcert classify FILE [--surface SPEC] [--json FILE]
// flowcert bounds --theorem ID --surface SPEC --eps-range A:B:STEPS [--seed S] [--csv FILE]
//
// The theorem-check registry (proofs/checks/, issue [ch3-checks]) on surface samples or point
// files; verdicts per DESIGN.md "Verdicts". Violated statements are results: exit 0.
#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/apps/check_document.h"
#include "flowcert/apps/commands.h"
#include "flowcert/apps/option_checks.h"
#include "flowcert/apps/output.h"
#include "flowcert/io/decimal.h"
#include "flowcert/apps/progress.h"
#include "flowcert/apps/sample_input.h"
#include "flowcert/apps/shard_merge.h"
#include "flowcert/io/point_io.h"
#include "flowcert/proofs/checks/bound_sweep.h"
#include "flowcert/proofs/checks/pole_classifier.h"
#include "flowcert/proofs/checks/suite.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <sstream>

namespace flowcert::app {

namespace {

using namespace flowcert::checks;
using json = nlohmann::json;

// ---- check -----------------------------------------------------------------------------------

struct CheckArguments {
  bool list = false, quiet = false, weighted = false, exact_input = false, exact = false;
  std::string theorems, suite, surface, points, json, shard;
  std::vector<double> eps;
  std::uint64_t seeds = 1;
  double delta_ratio = 0;
  std::size_t probes = 0;
  std::size_t inflow_budget = 0;
  unsigned threads = 0;
};

int run_check(const CheckArguments& args) {
  if (args.list) {
    for (const Check& c : registry())
      std::cout << c.id << "  " << c.reference << " (thesis.txt " << c.lines << ")"
                << (c.needs_surface ? "" : " [no surface needed]") << "\n    " << c.statement
                << "\n    measures: " << c.measures << "\n";
    return 0;
  }
  const std::vector<const Check*> checks = select_checks(args.theorems);
  if ((args.weighted || args.exact_input) && args.points.empty())
    throw InputError("--weighted and --exact-input apply to --points FILE");
  if (args.exact && !args.points.empty())
    throw InputError("--exact makes --surface/--eps samples; a point file's rationals are read with --exact-input");
  const int modes = !args.suite.empty() + !args.points.empty() + (!args.surface.empty() && args.points.empty());
  if (modes != 1)
    throw InputError("give one of --suite quick|full, --surface SPEC --eps E,..., or --points FILE [--surface SPEC]");
  SuiteDefinition suite;
  if (!args.suite.empty()) {
    suite = suite_by_name(args.suite);
  } else {
    suite.name = "custom";
    suite.options.probes = 1500;
  }
  if (args.probes > 0) suite.options.probes = args.probes;
  if (args.inflow_budget > 0) suite.options.inflow_budget = args.inflow_budget;
  suite.options.threads = args.threads;
  if (!args.shard.empty() && !args.points.empty())
    throw InputError("--shard splits a list of samples (--suite, or --surface with --eps), not --points FILE");
  ProgressLine progress(args.quiet);
  if (progress.enabled()) suite.options.activity = [&progress](const std::string& stage) { progress.detail(stage); };
  std::vector<Verdict> verdicts;
  json header;  // a shard's (apps/shard_merge.h); null otherwise
  const auto start = std::chrono::steady_clock::now();
  if (!args.points.empty()) {
    auto sample = load_sample_points(args.points, load_surface(args.surface), suite.options,
                                     {args.weighted, args.exact_input});
    verdicts = run_checks(*sample, checks, progress.callback());
  } else {
    if (args.suite.empty()) {
      if (args.eps.empty()) throw InputError("--surface needs --eps E1,E2,... (or use --points FILE)");
      load_surface(args.surface);  // validates the spec before any work
      for (double e : args.eps) validate_eps(e);
      if (args.seeds < 1) throw InputError("--seeds must be at least 1");
      if (args.delta_ratio < 0) throw InputError("--delta-ratio must be non-negative");
      for (std::uint64_t seed = 1; seed <= args.seeds; ++seed)
        for (double e : args.eps) suite.samples.push_back({args.surface, e, seed, args.delta_ratio, args.exact});
    } else if (args.delta_ratio > 0 || args.exact) {
      throw InputError(std::string(args.exact ? "--exact" : "--delta-ratio") + " applies to --surface/--eps samples, not to a built-in suite");
    }
    if (args.shard.empty()) {
      verdicts = run_suite(suite, checks, progress.callback(), args.threads);
    } else {
      // this shard's samples, in suite order (proofs/checks/shards.h)
      header = shard_header(run_description(suite, checks), checks::parse_shard(args.shard));
      SuiteDefinition part = suite;
      part.samples.clear();
      for (std::size_t j : header.at("jobs").get<std::vector<std::size_t>>()) part.samples.push_back(suite.samples[j - 1]);
      verdicts = run_suite(part, checks, progress.callback(), args.threads);
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  progress.clear();
  if (!args.json.empty()) {
    json doc = check_document(suite.name, seconds, verdicts, DelaunayComplex::triangulations_built());
    if (!header.is_null()) doc["shard"] = header;
    write_output(args.json, [&](std::ostream& out) { out << doc.dump(2) << "\n"; });
  }
  if (args.json != "-") {
    print_check_summary(std::cout, verdicts, seconds);
    if (!header.is_null())
      std::cout << "shard " << header["index"] << "/" << header["count"] << " of run "
                << header["fingerprint"].get<std::string>() << ": samples "
                << (header["jobs"].empty() ? "none" : header["jobs"].dump()) << " of "
                << suite.samples.size() << " (flowcert merge puts the shards together)\n";
  }
  return 0;
}

// ---- classify --------------------------------------------------------------------------------

struct ClassifyArguments {
  std::string file, surface, json;
};

int run_classify(const ClassifyArguments& args) {
  const auto surface = load_surface(args.surface);
  SampleOptions options;
  auto sample = load_sample_points(args.file, surface, options);
  const PoleClassification result = classify_by_poles(*sample);
  const auto& critical = sample->critical_points();
  std::map<std::string, std::size_t> counts;
  std::map<std::string, std::map<std::string, std::size_t>> confusion;  // truth → label
  json list = json::array();
  for (std::size_t i = 0; i < critical.size(); ++i) {
    const std::string label = to_string(result.labels[i]);
    counts[label] += 1;
    json j{{"index", critical[i].index}, {"sites", site_list(critical[i].simplex)},
           {"location", point_json(critical[i].location)}, {"label", label}};
    if (critical[i].index > 0) {
      j["angle_positive"] = interval_json(result.angle_positive[i]);
      if (!result.angle_negative[i].is_nan() && sample->poles(critical[i].simplex[0]).negative_pole)
        j["angle_negative"] = interval_json(result.angle_negative[i]);
    }
    if (surface) {
      const CriticalClass truth = sample->critical_truth()[i].kind;
      const std::string t = is_medial(truth) ? "medial-axis" : to_string(truth);
      j["truth"] = to_string(truth);
      confusion[t][label] += 1;
    }
    list.push_back(j);
  }
  const auto& analysis = sample->analysis();
  std::size_t agree = 0, compared = 0;
  for (const auto& [t, row] : confusion)
    for (const auto& [l, n] : row) {
      if (t == "surface" || t == "medial-axis") compared += n;
      if (t == l) agree += n;
    }
  if (!args.json.empty()) {
    json doc{{"file", args.file}, {"points", sample->points().size()}, {"counts", counts},
             {"general_position", analysis.general_position()}, {"critical_points", list}};
    if (surface) {
      doc["surface"] = surface->spec();
      doc["epsilon_upper"] = sample->epsilon()->upper;
      doc["confusion"] = confusion;
      doc["agreement"] = {{"agree", agree}, {"compared", compared}};
    }
    write_output(args.json, [&](std::ostream& out) { out << doc.dump(2) << "\n"; });
  }
  if (args.json != "-") {
    std::cout << "classify: " << args.file << ", " << sample->points().size() << " points, " << critical.size()
              << " critical points (pole angles, thesis Sec. 3.2; rule of Cor. 3.9/3.11)\n";
    if (!analysis.general_position())
      std::cout << "  general position fails: " << analysis.degeneracies.size()
                << " degeneracies; only the general-position critical points are labelled\n";
    for (const auto& [label, n] : counts) std::cout << "  " << label << ": " << n << "\n";
    if (surface) {
      std::cout << "  against the ground truth of " << surface->spec() << " (certified epsilon <= "
                << sample->epsilon()->upper << "; the rule is proven for epsilon <= 1/5):\n";
      for (const auto& [t, row] : confusion) {
        std::cout << "    truth " << t << ":";
        for (const auto& [l, n] : row) std::cout << " " << n << " labelled " << l;
        std::cout << "\n";
      }
      std::cout << "  agreement: " << agree << " of " << compared << "\n";
    }
  }
  return 0;
}

// ---- bounds ----------------------------------------------------------------------------------

struct BoundsArguments {
  std::string theorem, surface, range, csv;
  std::uint64_t seed = 1;
  bool quiet = false;
};

int run_bounds(const BoundsArguments& args) {
  const Check* check = find_check(args.theorem);
  if (!check) throw InputError("unknown check '" + args.theorem + "' (flowcert check --list)");
  const auto surface = load_surface(args.surface);
  if (!surface) throw InputError("--surface SPEC is required");
  const EpsRange range = parse_eps_range(args.range);
  const bool separation = is_separation_check(check->id);
  ProgressLine progress(args.quiet);
  const std::vector<BoundRow> rows = sweep_bound(*check, surface, eps_targets(range.a, range.b, range.steps),
                                                 sweep_options(args.seed), progress.callback());
  std::ostringstream table;
  table << "eps_target,epsilon_upper,epsilon_lower,points,critical_points,worst,relation,bound,status";
  if (separation) table << ",max_s_over_f_surface,eps2,max_m_over_f_medial,two_eps2,surface_points,medial_points";
  table << "\n";
  for (const BoundRow& row : rows) {
    const Verdict& v = row.verdict;
    static const char* rel[] = {"<=", "<", ">=", ">"};
    // certified numbers rounded outward (6 significant digits); the target as given
    auto up = [](double x) { return rounded_decimal(x, 6, Rounding::Up); };
    table << shortest_decimal(row.eps_target) << "," << up(row.epsilon_upper) << ","
          << rounded_decimal(row.epsilon_lower, 6, Rounding::Down) << "," << row.points << "," << row.critical_points
          << "," << worst_text(v, 6) << "," << rel[static_cast<int>(v.direction)] << "," << bound_text(v, 6) << ","
          << to_string(v.status);
    if (separation) {
      const Rational eu(row.epsilon_upper);
      table << "," << up(*row.max_s_over_f_surface) << "," << rounded_decimal(eu * eu, 6, Rounding::Up) << ","
            << up(*row.max_m_over_f_medial) << "," << rounded_decimal(2 * eu * eu, 6, Rounding::Up) << ","
            << row.surface_points << "," << row.medial_points;
    }
    table << "\n";
  }
  progress.clear();
  if (!args.csv.empty()) write_output(args.csv, [&](std::ostream& out) { out << table.str(); });
  if (args.csv != "-") {
    std::cout << "bounds: " << check->reference << " on " << surface->spec() << " (ε = certified epsilon_upper)\n"
              << table.str();
  }
  return 0;
}

}  // namespace

Command register_check(CLI::App& app) {
  auto args = std::make_shared<CheckArguments>();
  CLI::App* sub = app.add_subcommand("check", "Run theorem checks of the thesis and print their verdicts");
  sub->add_flag("--list", args->list, "list the implemented checks");
  sub->add_option("--theorem", args->theorems, "check ids, comma-separated (default: all)");
  sub->add_option("--suite", args->suite, "built-in suite: quick, full or smoke")->check(CLI::IsMember({"quick", "full", "smoke"}));
  sub->add_option("--surface", args->surface, "surface SPEC (name:key=value,...)");
  sub->add_option("--eps", args->eps, "sampling densities E1,E2,... (certified samples)")->delimiter(',')->check(open_unit_interval());
  sub->add_option("--seeds", args->seeds, "samples per ε (seeds 1..K)")->check(within(1L, kMaxSeeds));
  sub->add_option("--delta-ratio", args->delta_ratio, "tight (ε, δ)-samples with δ/ε >= R")->check(open_unit_interval());
  sub->add_option("--points", args->points, "run on an existing point file (with --surface for ground truth)");
  sub->add_flag("--weighted", args->weighted, "with --points: the last column is the weight");
  sub->add_flag("--exact-input", args->exact_input, "with --points: read coordinates as exact rationals");
  sub->add_flag("--exact", args->exact,
                "with --surface/--eps: samples of exact rationals on the surface (P ⊂ Σ exactly; circle, ellipse, "
                "sphere, spheroid, ellipsoid, torus, torus-in-sphere)");
  sub->add_option("--probes", args->probes, "random probe points per sample")->check(within(0L, kMaxProbes));
  sub->add_option("--inflow-budget", args->inflow_budget,
                  "R³ sites up to which prop-2.14/prop-2.20 compute every stable manifold (default 400; cost ≈ N^1.65)")
      ->check(within(1L, kMaxPoints));
  sub->add_option("--threads", args->threads,
                  "workers: samples checked side by side (heaviest first; the same verdicts in suite order), and the "
                  "streamed Inflow sweep's (default: all cores)")
      ->check(within(1L, kMaxThreads));
  sub->add_option("--shard", args->shard,
                  "run shard i of N (1 <= i <= N): a deterministic share of the samples, each with every check "
                  "(docs/sweeps.md); merge the --json documents with flowcert merge")
      ->type_name("i/N")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string {
            try {
              parse_shard(text);
            } catch (const InputError& e) {
              return e.what();
            }
            return "";
          },
          "", "shard"));
  add_output_option(sub, "--json", args->json, "write {\"verdicts\": [...]} to FILE ('-' for stdout)");
  sub->add_flag("--quiet", args->quiet, "no progress on stderr");
  return [args] { return run_check(*args); };
}

Command register_classify(CLI::App& app) {
  auto args = std::make_shared<ClassifyArguments>();
  CLI::App* sub = app.add_subcommand("classify", "Label every critical point surface / medial-axis by pole angles");
  sub->add_option("FILE", args->file, "sample points")->required();
  sub->add_option("--surface", args->surface, "compare with the ground truth of surface SPEC");
  add_output_option(sub, "--json", args->json, "write the labels to FILE ('-' for stdout)");
  return [args] { return run_classify(*args); };
}

Command register_bounds(CLI::App& app) {
  auto args = std::make_shared<BoundsArguments>();
  CLI::App* sub = app.add_subcommand("bounds", "Reproduce a thesis bound over a range of sampling densities");
  sub->add_option("--theorem", args->theorem, "check id (thm-3.3, cor-3.4, cor-3.9, ...)")->required();
  sub->add_option("--surface", args->surface, "surface SPEC")->required();
  sub->add_option("--eps-range", args->range, "A:B:STEPS")->required();
  sub->add_option("--seed", args->seed, "sampler seed")->check(within(0.0, 18446744073709551615.0));
  add_output_option(sub, "--csv", args->csv, "write the table as CSV to FILE ('-' for stdout)");
  sub->add_flag("--quiet", args->quiet, "no progress on stderr");
  return [args] { return run_bounds(*args); };
}

}  // namespace flowcert::app
