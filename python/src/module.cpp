// The _flowcert extension module: the engine's commands as functions (python/flowcert/__init__.py
// gives them their public shape). Bad input raises flowcert.InputError (a ValueError) with the
// message the CLI prints after "flowcert: error: ".
#include "bindings.h"

#include "flowcert/io/input_error.h"

#include <stdexcept>

PYBIND11_MODULE(_flowcert, m) {
  m.doc() = "FlowCert: exact critical points, flows, Reconstruct, core, Wrap and theorem checks";
  m.attr("__version__") = FLOWCERT_VERSION;
  // Held for the interpreter's lifetime, never destroyed: a static's destructor would run after
  // the interpreter is gone.
  static PyObject* input_error = pybind11::exception<flowcert::InputError>(m, "InputError", PyExc_ValueError).release().ptr();
  // What the CLI reports as bad input (exit status 2): InputError and std::invalid_argument.
  pybind11::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const flowcert::InputError& e) {
      PyErr_SetString(input_error, e.what());
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(input_error, e.what());
    }
  });
  flowcert::python::bind_points(m);
  flowcert::python::bind_critical(m);
  flowcert::python::bind_checks(m);
  flowcert::python::bind_complexes(m);
}
