// flowcert merge FILE... [--json FILE] [--report DIR [--bounds ID,...|none] [--bound-surface SPEC]
//                [--bound-range A:B:STEPS] [--figure-surface SPEC|none] [--figure-eps E]] [--quiet]
//
// The shards of one `flowcert check --shard i/N --json` run put back together (apps/shard_merge.h,
// docs/sweeps.md): the document, the text summary and — with --report — the page of the run done
// in one process. The bound sweeps and the figure of the page are not suite work: they run here.
#include "flowcert/apps/check_document.h"
#include "flowcert/apps/commands.h"
#include "flowcert/apps/output.h"
#include "flowcert/apps/progress.h"
#include "flowcert/apps/shard_merge.h"
#include "flowcert/apps/suite_report.h"
#include "flowcert/io/input_error.h"
#include "flowcert/proofs/checks/verdict_from_json.h"

#include <chrono>
#include <cstdio>
#include <iostream>
#include <optional>

namespace flowcert::app {

namespace {

using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

struct MergeArguments {
  std::vector<std::string> files;
  std::string json, report;
  ReportExtras extras;
  bool extras_given = false, quiet = false;
};

/// The `flowcert report` command that gives this page in one process.
std::string report_command(const json& run, const ReportExtras& extras) {
  const std::string suite = run.at("suite").get<std::string>();
  const std::vector<checks::SuiteSample> samples = run_samples(run);
  std::string c = "flowcert report";
  std::size_t default_probes = 1500;
  if (suite != "custom") {
    c += " --suite " + suite;
    default_probes = checks::suite_by_name(suite).options.probes;
  } else if (!samples.empty()) {
    c += " --surface " + samples.front().surface + " --eps ";
    for (std::size_t i = 0; i < samples.size(); ++i) {
      char eps[32];
      std::snprintf(eps, sizeof eps, "%s%g", i ? "," : "", samples[i].eps);
      c += eps;
    }
  }
  const std::vector<std::string> ids = run.at("checks").get<std::vector<std::string>>();
  std::vector<std::string> all;
  for (const checks::Check& check : checks::registry()) all.push_back(check.id);
  if (ids != all) {
    c += " --theorem ";
    for (std::size_t i = 0; i < ids.size(); ++i) c += (i ? "," : "") + ids[i];
  }
  const std::size_t probes = run.at("options").at("probes").get<std::size_t>();
  if (probes != default_probes) c += " --probes " + std::to_string(probes);
  return c + report_extras_command(extras);
}

std::string seconds_text(double s) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f s", s);
  return buffer;
}

int run_merge(const MergeArguments& args) {
  // ---- validate everything before any work
  if (args.extras_given && args.report.empty())
    throw InputError("--bounds, --bound-surface, --bound-range, --figure-surface and --figure-eps belong to --report DIR");
  std::optional<ReportExtrasRun> extras;
  if (!args.report.empty()) extras.emplace(args.extras);
  std::vector<ShardPart> parts;
  for (const std::string& file : args.files) parts.push_back(read_shard_part(file));
  const MergedRun merged = merge_shards(parts);
  std::vector<checks::Verdict> verdicts;
  const json& list = merged.document.at("verdicts");
  for (std::size_t k = 0; k < list.size(); ++k)
    verdicts.push_back(checks::verdict_from_json(list[k], "merge: verdict " + std::to_string(k + 1)));
  const double suite_seconds = merged.document.at("seconds").get<double>();
  std::string per_shard;
  for (std::size_t n : merged.samples_per_shard) per_shard += (per_shard.empty() ? "" : ", ") + std::to_string(n);

  // ---- write
  if (!args.json.empty())
    write_output(args.json, [&](std::ostream& out) { out << merged.document.dump(2) << "\n"; });
  if (extras) {
    prepare_output_directory(args.report);
    const auto start = Clock::now();
    ProgressLine progress(args.quiet);
    ReportContent content;
    content.suite = merged.run.at("suite").get<std::string>();
    content.command = report_command(merged.run, args.extras);
    content.verdicts = verdicts;
    const std::pair<double, double> extras_seconds = extras->run(content, progress, 0, extras->steps());
    const double here = std::chrono::duration<double>(Clock::now() - start).count();
    progress.clear();
    content.environment = report_environment(
        suite_seconds + here, suite_seconds, " summed over " + std::to_string(merged.count) + " shards", extras_seconds,
        merged.run.at("samples").size(), merged.run.at("options").at("probes").get<std::size_t>());
    content.environment.emplace_back("shards", std::to_string(merged.count) + " (flowcert check --shard i/" +
                                                   std::to_string(merged.count) + ", flowcert merge), samples per shard " +
                                                   per_shard + ", run " + run_fingerprint(merged.run));
    write_report(args.report, content, merged.document, suite_seconds + here);
  }
  if (args.json != "-") {
    print_check_summary(std::cout, verdicts, suite_seconds);
    std::cout << "merged " << merged.count << " shards of run " << run_fingerprint(merged.run) << " (suite "
              << merged.run.at("suite").get<std::string>() << ", " << merged.run.at("samples").size()
              << " samples; per shard " << per_shard << "); " << seconds_text(suite_seconds)
              << " is the shards' sum\n";
  }
  return 0;
}

}  // namespace

Command register_merge(CLI::App& app) {
  auto args = std::make_shared<MergeArguments>();
  CLI::App* sub = app.add_subcommand(
      "merge", "Put the shards of a check run (check --shard i/N --json) back together: document, summary, report");
  sub->add_option("FILES", args->files, "the N shard documents of one run (each exactly once)")->required();
  add_output_option(sub, "--json", args->json, "write the merged document (that of the run in one process) to FILE");
  add_output_directory_option(sub, "--report", args->report,
                              "also write DIR/index.html and DIR/verdicts.json, as flowcert report does");
  add_report_extra_options(sub, args->extras);
  sub->add_flag("--quiet", args->quiet, "no progress on stderr");
  return [args, sub] {
    for (const char* option : {"--bounds", "--bound-surface", "--bound-range", "--figure-surface", "--figure-eps"})
      if (sub->count(option) > 0) args->extras_given = true;
    return run_merge(*args);
  };
}

}  // namespace flowcert::app
