#include "flowcert/proofs/checks/suite.h"

#include "flowcert/io/point_io.h"

#include <chrono>
#include <cstdio>
#include <map>
#include <ostream>

namespace flowcert::checks {

SuiteDefinition suite_by_name(const std::string& name) {
  SuiteDefinition s;
  s.name = name;
  if (name == "quick") {
    s.samples = {{"ellipse:a=2,b=1", 0.2, 1},   {"ellipse:a=2,b=1", 0.1, 1},
                 {"ellipse:a=2,b=1", 0.05, 1},  {"torus:R=2,r=0.7", 0.2, 1},
                 {"torus:R=2,r=0.7", 0.12, 1},  {"ellipsoid:a=2,b=1.5,c=1", 0.2, 1}};
    s.options.probes = 800;
    s.options.boundary_probes = 200;
    s.options.traced_lines = 25;
  } else if (name == "full") {
    for (std::uint64_t seed = 1; seed <= 3; ++seed) {
      for (double e : {0.3, 0.2, 0.1, 0.05, 0.03}) s.samples.push_back({"ellipse:a=2,b=1", e, seed});
      for (double e : {0.3, 0.2, 0.1, 0.07}) s.samples.push_back({"torus:R=2,r=0.7", e, seed});
      for (double e : {0.3, 0.2, 0.12}) s.samples.push_back({"ellipsoid:a=2,b=1.5,c=1", e, seed});
      // two components (thesis Sec. 3.4, "Handling surfaces with multiple components")
      s.samples.push_back({"torus-in-sphere:R=2,r=0.7,Rs=8", 0.2, seed});
    }
    s.options.probes = 3000;
    s.options.boundary_probes = 800;
    s.options.traced_lines = 150;
  } else if (name == "smoke") {
    // seconds, not minutes: for tests and for trying `flowcert report` out
    s.samples = {{"ellipse:a=2,b=1", 0.2, 1}, {"ellipse:a=2,b=1", 0.15, 1}};
    s.options.probes = 150;
    s.options.boundary_probes = 40;
    s.options.traced_lines = 5;
  } else {
    throw InputError("unknown suite '" + name + "' (known: quick, full, smoke)");
  }
  return s;
}

std::vector<Verdict> run_checks(SampleContext& sample, const std::vector<const Check*>& checks,
                                const Progress& progress) {
  std::vector<Verdict> out;
  for (std::size_t i = 0; i < checks.size(); ++i) {
    const Check& check = *checks[i];
    if (progress) progress(check.id + " on " + sample.label(), i, checks.size());
    if (check.needs_surface && !sample.surface()) {
      Verdict v = start_verdict(check, sample);
      v.hypotheses = {sample.has_surface()};
      v.status = Status::HypothesisUnmet;
      v.detail = "needs a surface (--surface SPEC) for its ground truth";
      out.push_back(std::move(v));
      continue;
    }
    const auto start = std::chrono::steady_clock::now();
    // enclosures are rounded outward at any precision; 64 bits leaves them ~1e-19 wide
    const surfaces::PrecisionScope precision(64);
    Verdict v = check.run(sample);
    // shared work (critical points, poles, probes) is charged to the first check needing it
    v.measured["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<Verdict> run_suite(const SuiteDefinition& suite, const std::vector<const Check*>& checks,
                               const Progress& progress) {
  std::vector<Verdict> out;
  const std::size_t total = suite.samples.size() * (checks.size() + 1);
  std::size_t done = 0;
  for (const SuiteSample& s : suite.samples) {
    SampleOptions options = suite.options;
    options.seed = s.seed;
    if (progress) progress("sampling " + s.surface, done, total);
    std::shared_ptr<const Surface> surface = surfaces::make_surface(s.surface);
    auto sample = SampleContext::sample_surface(surface, s.eps, s.delta_ratio, options);
    ++done;
    auto step = [&](const std::string& what, std::size_t i, std::size_t) {
      if (progress) progress(what, done + i, total);
    };
    for (Verdict& v : run_checks(*sample, checks, step)) out.push_back(std::move(v));
    done += checks.size();
  }
  if (progress) progress("done", total, total);
  return out;
}

std::map<std::string, std::size_t> status_counts(const std::vector<Verdict>& verdicts) {
  std::map<std::string, std::size_t> counts;
  for (const Verdict& v : verdicts) counts[to_string(v.status)] += 1;
  return counts;
}

void print_verdict_table(std::ostream& out, const std::vector<Verdict>& verdicts) {
  char line[512];
  std::snprintf(line, sizeof line, "%-19s %-44s %-4s %11s %4s %-9s %10s  %s\n", "statement", "sample", "hyp",
                "worst", "rel", "bound", "margin", "status");
  out << line;
  static const char* rel[] = {"<=", "<", ">=", ">"};
  for (const Verdict& v : verdicts) {
    std::string sample = v.sample;
    if (sample.size() > 44) sample = sample.substr(0, 41) + "...";
    std::snprintf(line, sizeof line, "%-19s %-44s %-4s %11s %4s %-9s %10s  %s\n", v.id.c_str(), sample.c_str(),
                  v.hypotheses_met() ? "yes" : "no", worst_text(v).c_str(),
                  rel[static_cast<int>(v.direction)], bound_text(v).c_str(), margin_text(v).c_str(),
                  to_string(v.status).c_str());
    out << line;
  }
}

}  // namespace flowcert::checks
