// The fprm Python module: the library facade (docs/library.md) for Python (docs/python.md).
// fprm's bad-input errors become ValueError with the same message; every other C++ exception
// becomes RuntimeError, so that no error reaches Python as a crash.

#include "conversions.hpp"
#include "fprm/geometry/input_error.hpp"

PYBIND11_MODULE(_fprm, m) {
  namespace py = pybind11;
  m.doc() = "fprm: quasi-static path planning for elastic plates held by two opposite edges";
  py::register_exception_translator([](std::exception_ptr raised) {
    try {
      if (raised) std::rethrow_exception(raised);
    } catch (const fprm::InputError& error) {
      PyErr_SetString(PyExc_ValueError, error.what());
    }
  });
  fprm::python::bind_mechanics(m);
  fprm::python::bind_scene(m);
  fprm::python::bind_paths(m);
  fprm::python::bind_outputs(m);
#ifdef FPRM_VERSION
  m.attr("__version__") = FPRM_VERSION;
#endif
}
