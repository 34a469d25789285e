// Conversions between the engine's values and Python's: exact rationals become fractions.Fraction
// through their numerator and denominator digits (never a double), JSON documents become the
// dicts json.loads gives, point sets the float64 arrays numpy holds.
#pragma once

#include "flowcert/algorithms/topology/simplicial_complex.h"
#include "flowcert/kernel/point_set.h"

#include <nlohmann/json.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace flowcert::python {

namespace py = pybind11;

/// fractions.Fraction(numerator, denominator), both built from their decimal digits.
py::object fraction(const Rational& value);
/// A tuple of Fractions.
py::tuple exact_tuple(const ExactPoint& point);
/// A tuple of the canonical "p/q" strings (the CLI's exact text).
py::tuple exact_strings(const ExactPoint& point);
/// An (n, d) float64 array of the nearest doubles (correctly rounded) of n points of R^d.
py::array_t<double> nearest_array(const std::vector<ExactPoint>& points, std::size_t d);

/// The Python value of a JSON document (dicts, lists, str, int, float, bool, None).
py::object to_python(const nlohmann::json& document);

/// {"vertices": float64 (n, d), "vertices_exact": [tuple of Fraction], "edges": int64 (e, 2),
///  "triangles": int64 (t, 3), "tetrahedra": int64 (k, 4)} of a complex with exact positions.
py::dict mesh_dict(const topology::SimplicialComplex& complex);

/// A point set as the module hands it around: the sites the CLI would read, and their name.
struct Points {
  PointSet sites;
  std::string name;                ///< what messages and summaries call the input
  std::size_t duplicates_merged = 0;
  std::string format;              ///< "xyz", "xyz+normals", "off" or "array"
};

}  // namespace flowcert::python
