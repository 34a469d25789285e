#include "flowcert/apps/flow_report.h"

#include "flowcert/io/input_error.h"

namespace flowcert::app {

namespace {

nlohmann::json exact_json(const ExactPoint& p) {
  nlohmann::json a = nlohmann::json::array();
  for (const Rational& c : p) a.push_back(to_exact_string(c));
  return a;
}

nlohmann::json ids_json(const std::vector<SiteId>& ids) {
  nlohmann::json a = nlohmann::json::array();
  for (SiteId s : ids) a.push_back(s.value());
  return a;
}

}  // namespace

ExactPoint parse_start_point(const std::vector<std::string>& coordinates, int dimension) {
  ExactPoint start;
  for (const std::string& field : coordinates) {
    Rational value;
    std::string error;
    if (!parse_exact_rational(field, value, error)) throw InputError("--from: " + error);
    start.push_back(value);
  }
  if (static_cast<int>(start.size()) != dimension)
    throw InputError("--from needs " + std::to_string(dimension) + " coordinates, got " +
                     std::to_string(start.size()));
  return start;
}

std::string flow_end_name(FlowEnd end) {
  return end == FlowEnd::CriticalPoint ? "critical-point" : end == FlowEnd::Infinity ? "infinity" : "piece-limit";
}

nlohmann::json flow_to_json(const FlowLine& line, const ExactPoint& start, const std::string& input_name,
                            ArithmeticMode mode) {
  nlohmann::json doc;
  doc["input"] = input_name;
  doc["arithmetic"] = to_string(mode);
  doc["from"] = exact_json(start);
  doc["end"] = flow_end_name(line.end);
  if (line.end == FlowEnd::CriticalPoint) {
    doc["critical_simplex"] = ids_json(line.critical.vertices());
    doc["critical_index"] = line.critical.dimension();
  }
  doc["time"] = {line.total_time_lower, line.total_time_upper};
  doc["degeneracies"] = line.degeneracies;
  nlohmann::json pieces = nlohmann::json::array();
  for (const FlowPiece& p : line.pieces) {
    nlohmann::json j{{"start", exact_json(p.start)},
                     {"driver", exact_json(p.driver)},
                     {"driver_face", ids_json(p.driver_face.vertices())},
                     {"voronoi_face", ids_json(p.voronoi_face)},
                     {"h_start", to_exact_string(p.h_start)}};
    if (p.end.empty()) {
      j["end"] = nullptr;
    } else {
      j["end"] = exact_json(p.end);
      j["ratio"] = to_exact_string(p.ratio);
      j["time"] = {p.time_lower, p.time_upper};
      j["h_end"] = to_exact_string(p.h_end);
    }
    pieces.push_back(j);
  }
  doc["pieces"] = pieces;
  return doc;
}

}  // namespace flowcert::app
