// flowcert report (--suite quick|full|smoke | --surface SPEC --eps E1,... | --document FILE) [--theorem ID,...]
//                 [-o DIR] [--bounds ID,...|none] [--bound-surface SPEC] [--bound-range A:B:STEPS]
//                 [--figure-surface SPEC|none] [--figure-eps E] [--quiet]
//
// A suite run as a self-contained HTML page (apps/report_html.h): the suite runner of
// proofs/checks/suite.h for the verdicts, the bound sweep of proofs/checks/bound_sweep.h for the
// plots, the `critical` figure of apps/figures.h. Writes DIR/index.html and DIR/verdicts.json
// (the document of `flowcert check --json`). The part after the suite (apps/suite_report.h) is
// shared with `flowcert merge --report`. With --document the verdicts are read from a
// `flowcert check --json` document instead of being computed.
#include "flowcert/algorithms/delaunay/delaunay_complex.h"
#include "flowcert/apps/check_document.h"
#include "flowcert/apps/commands.h"
#include "flowcert/apps/option_checks.h"
#include "flowcert/apps/figures.h"
#include "flowcert/apps/output.h"
#include "flowcert/apps/progress.h"
#include "flowcert/apps/report_html.h"
#include "flowcert/apps/sample_input.h"
#include "flowcert/apps/suite_report.h"
#include "flowcert/proofs/checks/verdict_from_json.h"
#include "flowcert/io/point_io.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

namespace flowcert::app {

using namespace flowcert::checks;
using Clock = std::chrono::steady_clock;

namespace {

struct ReportArguments {
  std::string suite, surface, document, theorems, out = "flowcert-report";
  std::vector<double> eps;
  ReportExtras extras;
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
  return c + report_extras_command(a.extras);
}

/// The verdicts of a `flowcert check --json` document (its "suite" name and "seconds" when present).
struct VerdictDocument {
  std::string suite = "document";
  double seconds = 0;
  std::size_t triangulations_built = 0;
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
  if (doc.contains("triangulations_built") && doc["triangulations_built"].is_number_unsigned())
    out.triangulations_built = doc["triangulations_built"].get<std::size_t>();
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
  const ReportExtrasRun extras(args.extras);
  if (args.out.empty()) throw InputError("-o DIR must not be empty");
  prepare_output_directory(args.out);

  // ---- run: suite, bound sweeps, figure (one progress line over all of them)
  const auto start = Clock::now();
  const std::size_t suite_steps = suite.samples.size() * (checks.size() + 1);
  const std::size_t total = suite_steps + extras.steps();
  ProgressLine progress(args.quiet);
  ReportContent content;
  content.suite = suite.name;
  content.command = command_line(args);
  if (args.document.empty()) {
    content.verdicts = run_suite(suite, checks, progress.phase(0, total), 0);  // samples on every core
  } else {
    content.verdicts = std::move(document.verdicts);
  }
  const double suite_seconds = args.document.empty() ? seconds_since(start) : document.seconds;
  // the suite's, not the sweeps' (a document's own count when rendering one)
  const std::size_t triangulations =
      args.document.empty() ? DelaunayComplex::triangulations_built() : document.triangulations_built;
  const std::pair<double, double> extras_seconds = extras.run(content, progress, suite_steps, total);
  const double seconds = seconds_since(start);
  progress.clear();
  content.environment = report_environment(seconds, suite_seconds, args.document.empty() ? "" : ", read from the document",
                                           extras_seconds, suite.samples.size(), suite.options.probes);
  if (!args.document.empty()) {  // no suite ran: the document's row instead of the samples'
    content.environment.pop_back();
    content.environment.emplace_back("document", args.document + ": " + std::to_string(content.verdicts.size()) +
                                                     " verdicts, suite " + suite.name + ", run in " +
                                                     seconds_text(suite_seconds) + " (environment: of this rendering)");
  }
  write_report(args.out, content, check_document(suite.name, suite_seconds, content.verdicts, triangulations), seconds);
  return 0;
}

}  // namespace

void add_report_extra_options(CLI::App* sub, ReportExtras& e) {
  sub->add_option("--bounds", e.bounds, "checks to reproduce over a range of ε (default cor-3.4; 'none')");
  sub->add_option("--bound-surface", e.bound_surface, "surface of the bound sweeps (default ellipse:a=2,b=1)");
  sub->add_option("--bound-range", e.bound_range, "A:B:STEPS of the bound sweeps (default 0.02:0.3:8)");
  sub->add_option("--figure-surface", e.figure_surface, "planar surface of the critical figure ('none' to omit)");
  sub->add_option("--figure-eps", e.figure_eps, "ε of the figure's sample (default 0.1)")->check(open_unit_interval());
}

std::string report_extras_command(const ReportExtras& e) {
  std::string c = " --bounds " + e.bounds;
  if (e.bounds != "none") c += " --bound-surface " + e.bound_surface + " --bound-range " + e.bound_range;
  c += " --figure-surface " + e.figure_surface;
  if (e.figure_surface != "none") {
    char eps[32];
    std::snprintf(eps, sizeof eps, "%g", e.figure_eps);
    c += std::string(" --figure-eps ") + eps;
  }
  return c;
}

ReportExtrasRun::ReportExtrasRun(const ReportExtras& extras) : extras_(extras) {
  if (extras.bounds != "none") {
    bound_checks_ = select_checks(extras.bounds);
    bound_surface_ = load_surface(extras.bound_surface);
    if (!bound_surface_) throw InputError("--bound-surface SPEC is required for --bounds");
    const EpsRange range = parse_eps_range(extras.bound_range, "--bound-range");
    targets_ = eps_targets(range.a, range.b, range.steps);
  }
  if (extras.figure_surface != "none") {
    figure_surface_ = load_surface(extras.figure_surface);
    if (!figure_surface_ || figure_surface_->dimension() != 2)
      throw InputError("--figure-surface must be a planar curve (ellipse:..., circle:...) or 'none'");
    validate_eps(extras.figure_eps);
  }
}

std::size_t ReportExtrasRun::steps() const { return bound_checks_.size() * targets_.size() + (figure_surface_ ? 1 : 0); }

std::pair<double, double> ReportExtrasRun::run(ReportContent& content, ProgressLine& progress, std::size_t done,
                                               std::size_t total) const {
  const auto bounds_start = Clock::now();
  for (const Check* check : bound_checks_) {
    BoundPlot plot;
    plot.check = check;
    plot.surface = bound_surface_->spec();
    plot.rows = sweep_bound(*check, bound_surface_, targets_, sweep_options(1), progress.phase(done, total));
    done += targets_.size();
    content.bounds.push_back(std::move(plot));
  }
  const double bounds_seconds = seconds_since(bounds_start);
  const auto figure_start = Clock::now();
  if (figure_surface_) {
    progress.update("figure critical", done, total);
    SampleOptions options;
    auto sample = SampleContext::sample_surface(figure_surface_, extras_.figure_eps, 0, options);
    FigureOptions figure;
    char eps[32];
    std::snprintf(eps, sizeof eps, "%g", extras_.figure_eps);
    figure.subtitle = figure_surface_->spec() + ", eps <= " + eps + ", seed 1";
    figure.id = "critical";
    std::string svg = critical_figure(*sample, figure);
    svg.erase(0, svg.find("<svg"));  // inline: no XML declaration
    content.figure_svg = svg;
    content.figure_caption = "flowcert figure critical --surface " + extras_.figure_surface + " --eps " + eps + ": " +
                             std::to_string(sample->critical_points().size()) +
                             " critical points of " + std::to_string(sample->points().size()) +
                             " sample points, classes by the certified ground truth (thesis Fig. 3.2).";
  }
  return {bounds_seconds, seconds_since(figure_start)};
}

std::vector<std::pair<std::string, std::string>> report_environment(double seconds, double suite_seconds,
                                                                    const std::string& suite_note,
                                                                    std::pair<double, double> extras_seconds,
                                                                    std::size_t samples, std::size_t probes) {
  std::vector<std::pair<std::string, std::string>> env = build_environment();
  env.emplace_back("arithmetic", "double-input: every sample coordinate is an IEEE double, analysed "
                                 "exactly; predicates filtered, exact GMP rationals on filter failure; "
                                 "enclosures MPFI at 64 bits, rounded outward");
  env.emplace_back("elapsed", seconds_text(seconds) + " (suite " + seconds_text(suite_seconds) + suite_note +
                                  ", bound sweeps " + seconds_text(extras_seconds.first) + ", figure " +
                                  seconds_text(extras_seconds.second) + ")");
  env.emplace_back("suite samples", std::to_string(samples) + ", probes " + std::to_string(probes) + " per sample");
  return env;
}

void write_report(const std::string& dir, const ReportContent& content, const nlohmann::json& document,
                  double seconds) {
  const std::string html = report_html(content);
  const std::string index = (std::filesystem::path(dir) / "index.html").string();
  write_output((std::filesystem::path(dir) / "verdicts.json").string(),
               [&](std::ostream& out) { out << document.dump(2) << "\n"; });
  write_output(index, [&](std::ostream& out) { out << html; });
  std::cout << "report: " << content.verdicts.size() << " verdicts (";
  bool first = true;
  for (const auto& [status, count] : status_counts(content.verdicts)) {
    std::cout << (first ? "" : ", ") << count << " " << status;
    first = false;
  }
  std::cout << "), " << content.bounds.size() << " bound sweeps, in " << seconds_text(seconds) << " -> " << index
            << " (" << html.size() / 1024 << " KiB)\n";
}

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
  add_report_extra_options(sub, args->extras);
  sub->add_flag("--quiet", args->quiet, "no progress on stderr");
  return [args] { return run_report(*args); };
}

}  // namespace flowcert::app
