// Presentation of one traced flow line: the JSON document of `flowcert flow --json` (keys in
// docs/cli.md) and the exact start point read from its coordinates.
#pragma once

#include "flowcert/algorithms/flow/flow.h"
#include "flowcert/kernel/point_set.h"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace flowcert::app {

/// The start point from its coordinates' text (decimals or p/q, read exactly); InputError for
/// malformed text or a count other than `dimension`.
ExactPoint parse_start_point(const std::vector<std::string>& coordinates, int dimension);

/// "critical-point" | "infinity" | "piece-limit".
std::string flow_end_name(FlowEnd end);

/// The JSON document of `flowcert flow --json`: the line traced from `start` on `input_name`'s sites.
nlohmann::json flow_to_json(const FlowLine& line, const ExactPoint& start, const std::string& input_name,
                            ArithmeticMode mode);

}  // namespace flowcert::app
