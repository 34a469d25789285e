// Critical points (what `flowcert critical` computes) and flow lines (`flowcert flow`), through
// the functions those commands call.
#include "bindings.h"
#include "convert.h"

#include "flowcert/algorithms/analysis/site_analysis.h"
#include "flowcert/apps/critical_report.h"
#include "flowcert/apps/flow_report.h"
#include "flowcert/apps/sample_input.h"

#include <pybind11/stl.h>

namespace flowcert::python {

namespace {

/// {"summary": the --json document, "index", "simplices", "exact", "exact_strings", "height",
///  "height_strings", "coordinates"}: one entry per critical point, in the engine's order.
py::dict critical_points(const Points& points, unsigned threads) {
  CriticalOptions options;
  options.threads = threads;
  SiteAnalysis pipeline(points.sites, options);
  app::require_full_dimensional(pipeline.sites(), points.name);
  const CriticalAnalysis& analysis = pipeline.critical();
  const Kernel& kernel = pipeline.kernel();
  py::list index, simplices, exact, strings, height, height_strings;
  std::vector<ExactPoint> locations;
  for (const Simplex& sigma : analysis.critical) {
    index.append(sigma.dimension());
    py::list vertices;
    for (SiteId v : sigma) vertices.append(v.value());
    simplices.append(py::tuple(vertices));
    locations.push_back(app::critical_location(kernel, sigma));
    exact.append(exact_tuple(locations.back()));
    strings.append(exact_strings(locations.back()));
    const Rational h = kernel.power(sigma[0], locations.back());
    height.append(fraction(h));
    height_strings.append(py::str(to_exact_string(h)));
  }
  py::dict out;
  out["summary"] = to_python(app::critical_to_json(analysis, points.name, points.duplicates_merged));
  out["index"] = index;
  out["simplices"] = simplices;
  out["exact"] = exact;
  out["exact_strings"] = strings;
  out["height"] = height;
  out["height_strings"] = height_strings;
  out["coordinates"] = nearest_array(locations, static_cast<std::size_t>(points.sites.dimension()));
  return out;
}

/// The --json document of `flowcert flow` for the line from `start` (coordinates as text, read
/// exactly).
py::object flow_line(const Points& points, const std::vector<std::string>& start, std::size_t max_pieces) {
  app::require_spanning(points.sites, points.name);
  const ExactPoint x = app::parse_start_point(start, points.sites.dimension());
  SiteAnalysis pipeline(points.sites);
  const FlowLine line = trace_flow(pipeline.kernel(), pipeline.complex(), x, max_pieces);
  return to_python(app::flow_to_json(line, x, points.name, points.sites.mode()));
}

}  // namespace

void bind_critical(py::module_& m) {
  m.def("_critical_points", &critical_points, py::arg("points"), py::arg("threads"));
  m.def("_flow", &flow_line, py::arg("points"), py::arg("start"), py::arg("max_pieces"));
}

}  // namespace flowcert::python
