#include "convert.h"

namespace flowcert::python {

namespace {

py::object python_int(const mpz_class& value) {
  const std::string digits = value.get_str(10);
  return py::reinterpret_steal<py::object>(PyLong_FromString(digits.c_str(), nullptr, 10));
}

py::array_t<std::int64_t> simplices_array(const topology::SimplicialComplex& complex, int d) {
  const std::size_t count = complex.count(d), width = static_cast<std::size_t>(d) + 1;
  py::array_t<std::int64_t> out({count, width});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < count; ++i) {
    const topology::SimplexView s = complex.simplex(d, i);
    for (std::size_t k = 0; k < width; ++k) view(i, k) = s[k].value();
  }
  return out;
}

}  // namespace

py::object fraction(const Rational& value) {
  // never destroyed (a static py::object would be released after the interpreter is gone)
  static const py::object& Fraction = *new py::object(py::module_::import("fractions").attr("Fraction"));
  return Fraction(python_int(value.get_num()), python_int(value.get_den()));
}

py::tuple exact_tuple(const ExactPoint& point) {
  py::tuple out(point.size());
  for (std::size_t i = 0; i < point.size(); ++i) out[i] = fraction(point[i]);
  return out;
}

py::tuple exact_strings(const ExactPoint& point) {
  py::tuple out(point.size());
  for (std::size_t i = 0; i < point.size(); ++i) out[i] = py::str(to_exact_string(point[i]));
  return out;
}

py::array_t<double> nearest_array(const std::vector<ExactPoint>& points, std::size_t d) {
  py::array_t<double> out({points.size(), d});
  auto view = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t k = 0; k < d; ++k) view(i, k) = nearest_double(points[i][k]);
  return out;
}

py::object to_python(const nlohmann::json& document) {
  static const py::object& loads = *new py::object(py::module_::import("json").attr("loads"));
  return loads(document.dump());
}

py::dict mesh_dict(const topology::SimplicialComplex& complex) {
  std::vector<ExactPoint> positions;
  std::size_t d = 0;
  if (complex.has_positions())
    for (std::size_t v = 0; v < complex.vertex_count(); ++v) {
      positions.push_back(complex.position(topology::VertexId(static_cast<std::uint32_t>(v))));
      d = positions.back().size();
    }
  py::list exact;
  for (const ExactPoint& p : positions) exact.append(exact_tuple(p));
  py::dict out;
  out["vertices"] = nearest_array(positions, d);
  out["vertices_exact"] = exact;
  out["edges"] = simplices_array(complex, 1);
  out["triangles"] = simplices_array(complex, 2);
  out["tetrahedra"] = simplices_array(complex, 3);
  return out;
}

}  // namespace flowcert::python
