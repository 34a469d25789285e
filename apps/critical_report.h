// Presentation of a critical-point analysis: human summary, JSON document, exact listing.
#pragma once

#include "flowcert/algorithms/critical/critical_points.h"
#include "flowcert/kernel/power_kernel.h"

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>

namespace flowcert::app {

/// InputError naming `input_name` unless the sites span R^n (the critical points of a lower-
/// dimensional set are not those of h on R^n).
void require_full_dimensional(const PointSet& sites, const std::string& input_name);

/// The JSON document of `flowcert critical --json` (keys documented in docs/cli.md).
nlohmann::json critical_to_json(const CriticalAnalysis& analysis, const std::string& input_name,
                                std::size_t duplicates_merged);

void print_critical_summary(std::ostream& out, const CriticalAnalysis& analysis,
                            const std::string& input_name, std::size_t duplicates_merged);

/// Where the critical point of simplex `sigma` lies, exactly: the site itself for a vertex, else
/// the weighted circumcenter of its vertices (thesis Sec. 1.4.2).
ExactPoint critical_location(const Kernel& kernel, const Simplex& sigma);

/// One line per critical point: index, vertex ids, exact coordinates (p/q), exact h.
///   index <TAB> v0,v1,... <TAB> x y [z] <TAB> h
void write_critical_list(std::ostream& out, const Kernel& kernel, const CriticalAnalysis& analysis);

}  // namespace flowcert::app
