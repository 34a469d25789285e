// The parts of the _flowcert extension module, one translation unit each (CGAL headers compile
// slowly; each part includes only what it binds).
#pragma once

#include <pybind11/pybind11.h>

namespace flowcert::python {

void bind_points(pybind11::module_& m);     // points.cpp: PointSet, readers
void bind_critical(pybind11::module_& m);   // critical.cpp: critical points, flow lines
void bind_checks(pybind11::module_& m);     // checks.cpp: the theorem-check registry
void bind_complexes(pybind11::module_& m);  // complexes.cpp: reconstruct, core, wrap, homology

}  // namespace flowcert::python
