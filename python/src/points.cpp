// Point input: files through the CLI's reader, arrays through the same reader. An array's
// doubles are written as their shortest round-trip decimals and parsed by parse_points in
// double-input mode, so every rule (finite, no duplicates, 2 or 3 columns) and every message is
// the CLI's; row r of the array is "line r" (1-based) in those messages.
#include "bindings.h"
#include "convert.h"

#include "flowcert/io/point_io.h"

#include <pybind11/stl.h>

#include <charconv>
#include <cstdint>
#include <optional>

namespace flowcert::python {

namespace {

Points wrap(PointReadResult input, const std::string& name) {
  Points p{std::move(input.sites), name, input.duplicates_merged, input.format};
  return p;
}

PointReadOptions read_options(int dimension, bool weighted, bool exact_input, bool dedupe) {
  PointReadOptions options;
  options.dimension = dimension;
  options.weighted = weighted;
  options.mode = exact_input ? ArithmeticMode::ExactRational : ArithmeticMode::DoubleInput;
  options.dedupe = dedupe;
  return options;
}

void append_double(std::string& text, double value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);  // shortest round trip
  text.append(buffer, result.ptr);
}

Points from_array(const py::array_t<double, py::array::c_style | py::array::forcecast>& coordinates,
                  const std::optional<py::array_t<double, py::array::c_style | py::array::forcecast>>& weights,
                  bool dedupe, const std::string& name) {
  if (coordinates.ndim() != 2 || (coordinates.shape(1) != 2 && coordinates.shape(1) != 3))
    throw InputError(name + ": expected an (n, 2) or (n, 3) array of coordinates, got shape (" +
                     [&] {
                       std::string s;
                       for (py::ssize_t k = 0; k < coordinates.ndim(); ++k)
                         s += (k ? ", " : "") + std::to_string(coordinates.shape(k));
                       return s;
                     }() + ")");
  const auto n = static_cast<std::size_t>(coordinates.shape(0));
  const auto d = static_cast<std::size_t>(coordinates.shape(1));
  if (weights && (weights->ndim() != 1 || static_cast<std::size_t>(weights->shape(0)) != n))
    throw InputError(name + ": the weights must be a 1-dimensional array of " + std::to_string(n) + " values");
  const auto x = coordinates.unchecked<2>();
  std::string text;
  text.reserve(n * d * 12);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < d; ++k) {
      if (k) text += ' ';
      append_double(text, x(i, k));
    }
    if (weights) {
      text += ' ';
      append_double(text, weights->at(i));
    }
    text += '\n';
  }
  PointReadResult input = parse_points(text, name, read_options(static_cast<int>(d), weights.has_value(), false, dedupe));
  Points p = wrap(std::move(input), name);
  p.format = "array";
  return p;
}

py::array_t<double> coordinate_array(const PointSet& sites) {
  const std::size_t n = sites.size(), d = static_cast<std::size_t>(sites.dimension());
  py::array_t<double> out({n, d});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < d; ++k) view(i, k) = sites.approx(SiteId(static_cast<std::uint32_t>(i)), static_cast<int>(k));
  return out;
}

}  // namespace

void bind_points(py::module_& m) {
  py::class_<Points>(m, "PointSet", "Sites in R^2 or R^3 as FlowCert analyses them (exactly).")
      .def_property_readonly("dimension", [](const Points& p) { return p.sites.dimension(); })
      .def_property_readonly("weighted", [](const Points& p) { return p.sites.weighted(); })
      .def_property_readonly("arithmetic", [](const Points& p) { return to_string(p.sites.mode()); })
      .def_property_readonly("name", [](const Points& p) { return p.name; })
      .def_property_readonly("format", [](const Points& p) { return p.format; })
      .def_property_readonly("duplicates_merged", [](const Points& p) { return p.duplicates_merged; })
      .def("__len__", [](const Points& p) { return p.sites.size(); })
      .def_property_readonly("coordinates", [](const Points& p) { return coordinate_array(p.sites); },
                             "(n, d) float64: the nearest doubles (the values themselves in double-input mode)")
      .def_property_readonly(
          "weights",
          [](const Points& p) {
            py::array_t<double> out(p.sites.size());
            for (std::size_t i = 0; i < p.sites.size(); ++i)
              out.mutable_at(i) = p.sites.approx_weight(SiteId(static_cast<std::uint32_t>(i)));
            return out;
          },
          "(n,) float64 weights (zeros when unweighted)")
      .def(
          "exact_coordinates",
          [](const Points& p) {
            py::list out;
            for (std::size_t i = 0; i < p.sites.size(); ++i)
              out.append(exact_tuple(p.sites.exact_point(SiteId(static_cast<std::uint32_t>(i)))));
            return out;
          },
          "the analysed coordinates as tuples of fractions.Fraction")
      .def(
          "exact_weights",
          [](const Points& p) {
            py::list out;
            for (std::size_t i = 0; i < p.sites.size(); ++i)
              out.append(fraction(p.sites.exact_weight(SiteId(static_cast<std::uint32_t>(i)))));
            return out;
          },
          "the analysed weights as fractions.Fraction")
      .def("__repr__", [](const Points& p) {
        return "<flowcert.PointSet " + p.name + ": " + std::to_string(p.sites.size()) + " sites in R^" +
               std::to_string(p.sites.dimension()) + (p.sites.weighted() ? ", weighted" : "") + ", " +
               to_string(p.sites.mode()) + ">";
      });

  m.def(
      "_read_points",
      [](const std::string& path, int dimension, bool weighted, bool exact_input, bool dedupe) {
        return wrap(read_points(path, read_options(dimension, weighted, exact_input, dedupe)), path);
      },
      py::arg("path"), py::arg("dim"), py::arg("weighted"), py::arg("exact_input"), py::arg("dedupe"));
  m.def(
      "_parse_points",
      [](const std::string& text, const std::string& name, int dimension, bool weighted, bool exact_input, bool dedupe) {
        return wrap(parse_points(text, name, read_options(dimension, weighted, exact_input, dedupe)), name);
      },
      py::arg("text"), py::arg("name"), py::arg("dim"), py::arg("weighted"), py::arg("exact_input"), py::arg("dedupe"));
  m.def("_points_from_array", &from_array, py::arg("coordinates"), py::arg("weights"), py::arg("dedupe"),
        py::arg("name"));
}

}  // namespace flowcert::python
