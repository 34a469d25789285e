// What the sample-based subcommands (check, classify, figure, export, report) run on: a
// certified ε-sample of a named surface, or a point file with or without a surface.
#pragma once

#include "flowcert/proofs/checks/check.h"

#include <memory>
#include <string>

namespace flowcert::app {

/// make_surface(spec), or nullptr for an empty spec. Bad specs: InputError (exit 2).
std::shared_ptr<const checks::Surface> load_surface(const std::string& spec);

/// How a point file is read (the options of `flowcert critical`).
struct PointFileOptions {
  bool weighted = false;     ///< last column is the weight (Chapter 2 statements allow weights)
  bool exact_input = false;  ///< each decimal or p/q is the rational it denotes
};

/// Sites as a sample named `name` (its ε certified when `surface` is given). The points must
/// span R^n; with a surface, their dimension must be the surface's and they must be unweighted.
std::unique_ptr<checks::SampleContext> make_sample(const std::string& name, PointSet sites,
                                                   const std::shared_ptr<const checks::Surface>& surface,
                                                   const checks::SampleOptions& options);

/// A point file as a sample: read_points with the surface's dimension, then make_sample.
std::unique_ptr<checks::SampleContext> load_sample_points(const std::string& file,
                                                          const std::shared_ptr<const checks::Surface>& surface,
                                                          const checks::SampleOptions& options,
                                                          const PointFileOptions& read_options = {});

/// InputError "<name>: the points do not span R^n" unless the sites span R^n.
void require_spanning(const PointSet& sites, const std::string& name);

/// The options of the commands that build complexes from a sample (reconstruct, core, wrap):
/// no random probes, no traced lines.
checks::SampleOptions construction_options();

/// --eps-range A:B:STEPS with 0 < A <= B < 1 and 1 <= STEPS <= 200 (InputError otherwise).
struct EpsRange {
  double a = 0, b = 0;
  long steps = 0;
};
EpsRange parse_eps_range(const std::string& text, const std::string& option = "--eps-range");

/// "a,b,,c" -> {a, b, c}.
std::vector<std::string> split_commas(const std::string& text);
/// Check ids, comma-separated (empty: every registered check); unknown ids: InputError.
std::vector<const checks::Check*> select_checks(const std::string& ids);

/// --eps values must lie in (0, 1).
void validate_eps(double eps);

}  // namespace flowcert::app
