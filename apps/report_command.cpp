// flowcert report (--suite quick|full|smoke | --surface SPEC --eps E1,... | --document FILE) [--theorem ID,...]
//                 [-o DIR] [--bounds ID,...|none] [--bound-surface SPEC] [--bound-range A:B:STEPS]
//                 [--figure-surface SPEC|none] [--figure-eps E] [--quiet]
//
// A suite run as a self-contained HTML page (apps/report_html.h): the suite runner of
// proofs/checks/suite.h for the verdicts, the bound sweep of proofs/checks/bound_sweep.h for the
// plots, the `critical` figure of apps/figures.h. Writes DIR/index.html and DIR/verdicts.json
// (the document of `flowcert check --json`). With --document the verdicts are read from a
// `flowcert check --json` document instead of being computed.
#include "flowcert/apps/commands.h"
#include "flowcert/apps/option_checks.h"
#include "flowcert/apps/figures.h"
#include "flowcert/apps/output.h"
#include "flowcert/apps/progress.h"
#include "flowcert/apps/report_html.h"
#include "flowcert/apps/sample_input.h"
#include "flowcert/proofs/checks/verdict_from_json.h"
#include "flowcert/io/point_io.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace flowcert::app {

namespace {

using namespace flowcert::checks;
using Clock = std::chrono::steady_clock;

struct ReportArguments {
  std::string suite, surface, document, theorems, out = "flowcert-report";
  std::vector<double> eps;
  std::string bounds = "cor-3.4", bound_surface = "ellipse:a=2,b=1", bound_range = "0.02:0.3:8";
  std::string figure_surface = "ellipse:a=2,b=1";
  double figure_eps = 0.1;
  std::size_t probes = 0;
  bool quiet = false;
};

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

std::string seconds_text(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f s", s);
  return buffer;
}

std::string command_line(const ReportArguments& a) {
  std::string c = "flowcert report";
  if (!a.suite.empty()) c += " --suite " + a.suite;
  if (!a.document.empty()) c += " --document " + a.document;
  if (!a.surface.empty()) {
    c += " --surface " + a.surface + " --eps ";
    for (std::size_t i = 0; i < a.eps.size(); ++i) {
      char eps[32];
      std::snprintf(eps, sizeof eps, "%s%g", i ? "," : "", a.eps[i]);
      c += eps;
    }
  }
  if (!a.theorems.empty()) c += " --theorem " + a.theorems;
  if (a.probes) c += " --probes " + std::to_string(a.probes);
  c += " --bounds " + a.bounds;
  if (a.bounds != "none") c += " --bound-surface " + a.bound_surface + " --bound-range " + a.bound_range;
  c += " --figure-surface " + a.figure_surface;
  if (a.figure_surface != "none") {
    char eps[32];
    std::snprintf(eps, sizeof eps, "%g", a.figure_eps);
    c += std::string(" --figure-eps ") + eps;
  }
  return c;
}

/// The verdicts of a `flowcert check --json` document (its "suite" name and "seconds" when present).
struct VerdictDocument {
  std::string suite = "document";
  double seconds = 0;
  std::vector<Verdict> verdicts;
};

VerdictDocument read_verdict_document(const std::string& path) {
  constexpr int kMaxDepth = 64;  // a verdict's witness nests a few levels; refuse hostile depth
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(read_text_file(path), [&](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
      if (depth > kMaxDepth) throw InputError(path + ": JSON nested deeper than " + std::to_string(kMaxDepth) + " levels");
      return true;
    });
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": invalid JSON: " + e.what());
  }
  if (!doc.is_object() || !doc.contains("verdicts") || !doc["verdicts"].is_array())
    throw InputError(path + ": expected the document of `flowcert check --json` (an object with \"verdicts\")");
  VerdictDocument out;
  if (doc.contains("suite") && doc["suite"].is_string()) out.suite = doc["suite"].get<std::string>();
  if (doc.contains("seconds") && doc["seconds"].is_number()) out.seconds = doc["seconds"].get<double>();
  const nlohmann::json& verdicts = doc["verdicts"];
  for (std::size_t i = 0; i < verdicts.size(); ++i)
    out.verdicts.push_back(verdict_from_json(verdicts[i], path + ": verdict " + std::to_string(i + 1)));
  return out;
}

int run_report(const ReportArguments& args) {
  // ---- validate everything before any work
  const std::vector<const Check*> checks = select_checks(args.theorems);
  if (!args.suite.empty() + !args.surface.empty() + !args.document.empty() != 1)
    throw InputError("give one of --suite quick|full|smoke, --surface SPEC --eps E1,... or --document FILE");
  SuiteDefinition suite;
  VerdictDocument document;
  if (!args.document.empty()) {
    if (!args.eps.empty()) throw InputError("--eps belongs to --surface, not to --document");
    if (args.probes > 0) throw InputError("--probes applies to a run, not to --document");
    document = read_verdict_document(args.document);
    suite.name = document.suite;
    if (!args.theorems.empty()) {  // the chosen statements only
      std::vector<Verdict> chosen;
      for (Verdict& v : document.verdicts)
        if (std::any_of(checks.begin(), checks.end(), [&](const Check* c) { return c->id == v.id; }))
          chosen.push_back(std::move(v));
      document.verdicts = std::move(chosen);
    }
  } else if (!args.suite.empty()) {
    if (!args.eps.empty()) throw InputError("--eps belongs to --surface, not to a built-in suite");
    suite = suite_by_name(args.suite);
  } else {
    if (args.eps.empty()) throw InputError("--surface needs --eps E1,E2,...");
    load_surface(args.surface);
    for (double e : args.eps) validate_eps(e);
    suite.name = "custom";
    suite.options.probes = 1500;
    for (double e : args.eps) suite.samples.push_back({args.surface, e, 1, 0});
  }
  if (args.probes > 0) suite.options.probes = args.probes;
  std::vector<const Check*> bound_checks;
  std::shared_ptr<const Surface> bound_surface;
  EpsRange range;
  if (args.bounds != "none") {
    bound_checks = select_checks(args.bounds);
    bound_surface = load_surface(args.bound_surface);
    if (!bound_surface) throw InputError("--bound-surface SPEC is required for --bounds");
    range = parse_eps_range(args.bound_range, "--bound-range");
  }
  std::shared_ptr<const Surface> figure_surface;
  if (args.figure_surface != "none") {
    figure_surface = load_surface(args.figure_surface);
    if (!figure_surface || figure_surface->dimension() != 2)
      throw InputError("--figure-surface must be a planar curve (ellipse:..., circle:...) or 'none'");
    validate_eps(args.figure_eps);
  }
  if (args.out.empty()) throw InputError("-o DIR must not be empty");
  prepare_output_directory(args.out);

  // ---- run: suite, bound sweeps, figure (one progress line over all of them)
  const auto start = Clock::now();
  const std::size_t suite_steps = suite.samples.size() * (checks.size() + 1);
  const std::vector<double> targets =
      bound_checks.empty() ? std::vector<double>{} : eps_targets(range.a, range.b, range.steps);
  const std::size_t total = suite_steps + bound_checks.size() * targets.size() + (figure_surface ? 1 : 0);
  ProgressLine progress(args.quiet);
  ReportContent content;
  content.suite = suite.name;
  content.command = command_line(args);
  if (args.document.empty()) {
    content.verdicts = run_suite(suite, checks, progress.phase(0, total));
  } else {
    content.verdicts = std::move(document.verdicts);
  }
  const double suite_seconds = args.document.empty() ? seconds_since(start) : document.seconds;
  std::size_t done = suite_steps;
  const auto bounds_start = Clock::now();
  for (const Check* check : bound_checks) {
    BoundPlot plot;
    plot.check = check;
    plot.surface = bound_surface->spec();
    plot.rows = sweep_bound(*check, bound_surface, targets, sweep_options(1), progress.phase(done, total));
    done += targets.size();
    content.bounds.push_back(std::move(plot));
  }
  const double bounds_seconds = seconds_since(bounds_start);
  const auto figure_start = Clock::now();
  if (figure_surface) {
    progress.update("figure critical", done, total);
    SampleOptions options;
    auto sample = SampleContext::sample_surface(figure_surface, args.figure_eps, 0, options);
    FigureOptions figure;
    char eps[32];
    std::snprintf(eps, sizeof eps, "%g", args.figure_eps);
    figure.subtitle = figure_surface->spec() + ", eps <= " + eps + ", seed 1";
    figure.id = "critical";
    std::string svg = critical_figure(*sample, figure);
    svg.erase(0, svg.find("<svg"));  // inline: no XML declaration
    content.figure_svg = svg;
    content.figure_caption = "flowcert figure critical --surface " + args.figure_surface + " --eps " + eps + ": " +
                             std::to_string(sample->critical_points().size()) +
                             " critical points of " + std::to_string(sample->points().size()) +
                             " sample points, classes by the certified ground truth (thesis Fig. 3.2).";
  }
  const double figure_seconds = seconds_since(figure_start);
  const double seconds = seconds_since(start);
  progress.clear();

  content.environment = build_environment();
  content.environment.emplace_back("arithmetic", "double-input: every sample coordinate is an IEEE double, analysed "
                                                 "exactly; predicates filtered, exact GMP rationals on filter failure; "
                                                 "enclosures MPFI at 64 bits, rounded outward");
  const std::string suite_time = args.document.empty() ? seconds_text(suite_seconds) : "read from the document";
  content.environment.emplace_back("elapsed", seconds_text(seconds) + " (suite " + suite_time +
                                                  ", bound sweeps " + seconds_text(bounds_seconds) + ", figure " +
                                                  seconds_text(figure_seconds) + ")");
  if (args.document.empty()) {
    content.environment.emplace_back("suite samples", std::to_string(suite.samples.size()) + ", probes " +
                                                          std::to_string(suite.options.probes) + " per sample");
  } else {
    content.environment.emplace_back("document", args.document + ": " + std::to_string(content.verdicts.size()) +
                                                     " verdicts, suite " + suite.name + ", run in " +
                                                     seconds_text(suite_seconds) + " (environment: of this rendering)");
  }
  const std::string html = report_html(content);
  nlohmann::json doc{{"suite", suite.name}, {"seconds", suite_seconds}, {"verdicts", nlohmann::json::array()}};
  for (const Verdict& v : content.verdicts) doc["verdicts"].push_back(to_json(v));
  doc["status_counts"] = status_counts(content.verdicts);
  const std::string index = (std::filesystem::path(args.out) / "index.html").string();
  write_output((std::filesystem::path(args.out) / "verdicts.json").string(),
               [&](std::ostream& out) { out << doc.dump(2) << "\n"; });
  write_output(index, [&](std::ostream& out) { out << html; });
  std::cout << "report: " << content.verdicts.size() << " verdicts (";
  bool first = true;
  for (const auto& [status, count] : status_counts(content.verdicts)) {
    std::cout << (first ? "" : ", ") << count << " " << status;
    first = false;
  }
  std::cout << "), " << content.bounds.size() << " bound sweeps, in " << seconds_text(seconds) << " -> " << index
            << " (" << html.size() / 1024 << " KiB)\n";
  return 0;
}

}  // namespace

Command register_report(CLI::App& app) {
  auto args = std::make_shared<ReportArguments>();
  CLI::App* sub = app.add_subcommand("report", "Run a theorem-check suite and write a self-contained HTML report");
  sub->add_option("--suite", args->suite, "built-in suite: quick, full or smoke")
      ->check(CLI::IsMember({"quick", "full", "smoke"}));
  sub->add_option("--surface", args->surface, "instead of a suite: samples of surface SPEC ...");
  sub->add_option("--document", args->document, "instead of a run: the verdicts of a `flowcert check --json` document")
      ->check(CLI::ExistingFile);
  sub->add_option("--eps", args->eps, "... at these densities E1,E2,...")->delimiter(',')->check(open_unit_interval());
  sub->add_option("--theorem", args->theorems, "check ids, comma-separated (default: all)");
  sub->add_option("--probes", args->probes, "random probe points per sample")->check(within(0L, kMaxProbes));
  add_output_directory_option(sub, "-o,--output", args->out, "directory for index.html and verdicts.json (default flowcert-report)");
  sub->add_option("--bounds", args->bounds, "checks to reproduce over a range of ε (default cor-3.4; 'none')");
  sub->add_option("--bound-surface", args->bound_surface, "surface of the bound sweeps (default ellipse:a=2,b=1)");
  sub->add_option("--bound-range", args->bound_range, "A:B:STEPS of the bound sweeps (default 0.02:0.3:8)");
  sub->add_option("--figure-surface", args->figure_surface, "planar surface of the critical figure ('none' to omit)");
  sub->add_option("--figure-eps", args->figure_eps, "ε of the figure's sample (default 0.1)")->check(open_unit_interval());
  sub->add_flag("--quiet", args->quiet, "no progress on stderr");
  return [args] { return run_report(*args); };
}

}  // namespace flowcert::app
