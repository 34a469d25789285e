// The theorem-check registry (`flowcert check`): on certified samples of a named surface, or on
// a given point set (with a surface for ground truth, or without), through the functions the
// command calls. Verdicts are the command's JSON objects.
#include "bindings.h"
#include "convert.h"

#include "flowcert/apps/sample_input.h"
#include "flowcert/io/input_error.h"
#include "flowcert/proofs/checks/suite.h"

#include <pybind11/stl.h>

namespace flowcert::python {

namespace {

py::list check_list() {
  py::list out;
  for (const checks::Check& c : checks::registry()) {
    py::dict entry;
    entry["id"] = c.id;
    entry["reference"] = c.reference;
    entry["lines"] = c.lines;
    entry["statement"] = c.statement;
    entry["measures"] = c.measures;
    entry["needs_surface"] = c.needs_surface;
    out.append(entry);
  }
  return out;
}

/// `flowcert check --theorem IDS (--surface SPEC --eps E,... | --points FILE [--surface SPEC])`:
/// the verdicts' JSON objects in the command's order (samples, then checks).
py::object run_checks(const std::string& ids, const std::string& surface, const std::vector<double>& eps,
                      const Points* points, std::uint64_t seed, double delta_ratio, std::size_t probes,
                      unsigned threads) {
  const std::vector<const checks::Check*> selected = app::select_checks(ids);
  checks::SuiteDefinition suite;
  suite.name = "custom";
  suite.options.probes = probes;
  suite.options.threads = threads;
  std::vector<checks::Verdict> verdicts;
  if (points) {
    if (!eps.empty()) throw InputError("eps applies to surface samples, not to given points");
    auto sample = app::make_sample(points->name, points->sites, app::load_surface(surface), suite.options);
    verdicts = checks::run_checks(*sample, selected);
  } else {
    if (surface.empty()) throw InputError("give a surface SPEC with eps, or points");
    if (eps.empty()) throw InputError("--surface needs --eps E1,E2,... (or use --points FILE)");
    app::load_surface(surface);  // validates the spec before any work
    for (double e : eps) app::validate_eps(e);
    if (seed < 1) throw InputError("--seeds must be at least 1");
    if (!(delta_ratio >= 0 && delta_ratio < 1)) throw InputError("--delta-ratio must lie in [0, 1)");
    for (double e : eps) suite.samples.push_back({surface, e, seed, delta_ratio});
    verdicts = checks::run_suite(suite, selected);
  }
  nlohmann::json list = nlohmann::json::array();
  for (const checks::Verdict& v : verdicts) list.push_back(checks::to_json(v));
  return to_python(list);
}

}  // namespace

void bind_checks(py::module_& m) {
  m.def("_check_list", &check_list);
  m.def("_run_checks", &run_checks, py::arg("ids"), py::arg("surface"), py::arg("eps"), py::arg("points"),
        py::arg("seed"), py::arg("delta_ratio"), py::arg("probes"), py::arg("threads"));
}

}  // namespace flowcert::python
