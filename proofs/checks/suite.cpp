#include "flowcert/proofs/checks/suite.h"

#include "flowcert/io/point_io.h"
#include "flowcert/proofs/checks/shards.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <numeric>
#include <thread>
#include <cstdio>
#include <map>
#include <ostream>

namespace flowcert::checks {

SuiteDefinition suite_by_name(const std::string& name) {
  SuiteDefinition s;
  s.name = name;
  if (name == "quick") {
    // the torus at ε ≤ 0.12 exactly on Σ (rational points): P ⊂ Σ holds exactly, and the sample
    // points on the circles where the inner medial balls touch Σ are decided (docs/checks.md)
    s.samples = {{"ellipse:a=2,b=1", 0.2, 1},   {"ellipse:a=2,b=1", 0.1, 1},
                 {"ellipse:a=2,b=1", 0.05, 1, 0, true},  {"torus:R=2,r=0.7", 0.2, 1},
                 {"torus:R=2,r=0.7", 0.12, 1, 0, true},  {"ellipsoid:a=2,b=1.5,c=1", 0.2, 1}};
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
    Verdict v;
    try {
      v = check.run(sample);
    } catch (const certified::IntervalDomainError& error) {
      // A certified operation left its domain (an arcsine beyond 1, a division by an interval
      // holding 0) on this sample: nothing was decided, so the verdict is inconclusive.
      v = start_verdict(check, sample);
      v.status = Status::Inconclusive;
      v.detail = std::string("a certified interval operation left its domain: ") + error.what();
    }
    // shared work (critical points, poles, probes) is charged to the first check needing it
    v.measured["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.push_back(std::move(v));
  }
  return out;
}

std::vector<Verdict> run_suite(const SuiteDefinition& suite, const std::vector<const Check*>& checks,
                               const Progress& progress, unsigned sample_workers) {
  const std::size_t samples = suite.samples.size();
  const std::size_t total = samples * (checks.size() + 1);
  std::mutex report;  // progress and activity: one thread at a time
  std::atomic<std::size_t> done{0};
  auto tell = [&](const std::string& what) {
    if (!progress) return;
    const std::lock_guard<std::mutex> lock(report);
    progress(what, done.load(), total);
  };
  SampleOptions base = suite.options;
  if (base.activity) {
    const std::function<void(const std::string&)> activity = base.activity;
    base.activity = [&report, activity](const std::string& stage) {
      const std::lock_guard<std::mutex> lock(report);
      activity(stage);
    };
  }
  std::vector<std::vector<Verdict>> by_sample(samples);
  auto run_sample = [&](std::size_t j) {
    const SuiteSample& s = suite.samples[j];
    SampleOptions options = base;
    options.seed = s.seed;
    tell("sampling " + s.surface);
    std::shared_ptr<const Surface> surface = surfaces::make_surface(s.surface);
    auto sample = SampleContext::sample_surface(surface, s.eps, s.delta_ratio, options, s.exact);
    ++done;
    auto step = [&](const std::string& what, std::size_t, std::size_t) {
      tell(what);
      ++done;
    };
    by_sample[j] = run_checks(*sample, checks, step);
  };

  unsigned workers = sample_workers ? sample_workers : std::max(1u, std::thread::hardware_concurrency());
  workers = static_cast<unsigned>(std::min<std::size_t>(workers, samples));
  if (workers <= 1) {
    for (std::size_t j = 0; j < samples; ++j) run_sample(j);
  } else {
    // heaviest first, so that the last sample to start is a light one (equal weights: suite order)
    std::vector<std::size_t> order(samples);
    std::iota(order.begin(), order.end(), 0);
    std::vector<Rational> weight;
    for (const SuiteSample& s : suite.samples) weight.push_back(sample_weight(s));
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return weight[a] > weight[b]; });
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::mutex failure_lock;
    auto worker = [&] {
      for (std::size_t k; (k = next++) < samples;) {
        try {
          run_sample(order[k]);
        } catch (...) {
          const std::lock_guard<std::mutex> lock(failure_lock);
          if (!failure) failure = std::current_exception();
          next = samples;  // the others stop after their sample
        }
      }
    };
    std::vector<std::thread> pool;
    for (unsigned w = 0; w < workers; ++w) pool.emplace_back(worker);
    for (std::thread& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
  }
  std::vector<Verdict> out;
  for (std::vector<Verdict>& verdicts : by_sample)
    for (Verdict& v : verdicts) out.push_back(std::move(v));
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
