// The complex-building commands (`flowcert reconstruct`, `core`, `wrap`) on a point set, and the
// topology of a mesh (`flowcert homology`), through the functions the commands call.
#include "bindings.h"
#include "convert.h"

#include "flowcert/algorithms/topology/topology_summary.h"
#include "flowcert/apps/complex_run.h"
#include "flowcert/apps/homology_report.h"
#include "flowcert/apps/sample_input.h"
#include "flowcert/io/input_error.h"
#include "flowcert/io/mesh_io.h"

#include <pybind11/stl.h>

#include <cmath>

namespace flowcert::python {

namespace {

std::unique_ptr<checks::SampleContext> sample_of(const Points& points, const std::string& surface) {
  return app::make_sample(points.name, points.sites, app::load_surface(surface), app::construction_options());
}

app::SeparateOptions separate_options(const std::string& rule, bool force) {
  app::SeparateOptions options;
  options.rule = rule;
  options.force = force;
  return options;
}

py::dict reconstruct(const Points& points, const std::string& surface, const std::string& separate, bool force) {
  auto sample = sample_of(points, surface);
  const app::ComplexRun run = app::reconstruct_sample(*sample, points.name, separate_options(separate, force));
  py::dict out;
  out["summary"] = to_python(run.summary);
  out["surface"] = mesh_dict(run.complex);
  if (points.sites.dimension() == 2) out["volume"] = mesh_dict(run.volume);
  return out;
}

py::dict core(const Points& points, const std::string& surface, const std::string& extend, const std::string& separate,
              bool force) {
  std::optional<CoreExtension> extension;
  if (!extend.empty()) extension = app::parse_extension(extend);
  auto sample = sample_of(points, surface);
  const app::ComplexRun run = app::core_sample(*sample, points.name, extension, separate_options(separate, force));
  py::dict out;
  out["summary"] = to_python(run.summary);
  out["core"] = mesh_dict(run.complex);
  return out;
}

py::dict wrap(const Points& points, const std::string& surface, bool original, bool simulate_infinity,
              std::size_t sphere_points) {
  auto sample = sample_of(points, surface);
  app::WrapRunOptions options;
  options.original = original;
  options.simulate_infinity = simulate_infinity;
  options.sphere_points = sphere_points;
  const app::ComplexRun run = app::wrap_sample(*sample, points.name, options);
  nlohmann::json summary = run.summary;
  summary["output_mesh"].erase("file");  // no file was written
  py::dict out;
  out["summary"] = to_python(summary);
  out["mesh"] = mesh_dict(run.complex);
  return out;
}

py::object homology_of(const topology::MeshReadResult& mesh, const std::string& name) {
  const topology::TopologySummary summary = topology::summarize(mesh.complex, {2, 3});
  return to_python(app::homology_to_json(summary, mesh, name));
}

/// A mesh given as arrays goes through the JSON mesh reader (its validation and messages): each
/// coordinate as the exact rational of its double, each face as its vertex indices.
py::object homology_of_arrays(const py::array_t<double, py::array::c_style | py::array::forcecast>& vertices,
                              const std::vector<std::vector<long long>>& faces, const std::string& name) {
  if (vertices.ndim() != 2) throw InputError(name + ": vertices must be an (n, d) array");
  const auto x = vertices.unchecked<2>();
  nlohmann::json document{{"vertices", nlohmann::json::array()}, {"simplices", faces}};
  for (py::ssize_t i = 0; i < x.shape(0); ++i) {
    nlohmann::json p = nlohmann::json::array();
    for (py::ssize_t k = 0; k < x.shape(1); ++k) {
      if (!std::isfinite(x(i, k)))
        throw InputError(name + ": vertices[" + std::to_string(i) + "]: coordinate " + std::to_string(k) +
                         " is not a finite number");
      p.push_back(to_exact_string(Rational(x(i, k))));
    }
    document["vertices"].push_back(p);
  }
  return homology_of(topology::parse_mesh(document.dump(), name, topology::MeshFormat::Json), name);
}

}  // namespace

void bind_complexes(py::module_& m) {
  m.def("_reconstruct", &reconstruct, py::arg("points"), py::arg("surface"), py::arg("separate"), py::arg("force"));
  m.def("_core", &core, py::arg("points"), py::arg("surface"), py::arg("extend"), py::arg("separate"), py::arg("force"));
  m.def("_wrap", &wrap, py::arg("points"), py::arg("surface"), py::arg("original"), py::arg("simulate_infinity"),
        py::arg("sphere_points"));
  m.def(
      "_homology_file", [](const std::string& path) { return homology_of(topology::read_mesh(path), path); },
      py::arg("path"));
  m.def(
      "_homology_json",
      [](const std::string& text, const std::string& name) {
        return homology_of(topology::parse_mesh(text, name, topology::MeshFormat::Json), name);
      },
      py::arg("text"), py::arg("name"));
  m.def("_homology_arrays", &homology_of_arrays, py::arg("vertices"), py::arg("faces"), py::arg("name"));
}

}  // namespace flowcert::python
