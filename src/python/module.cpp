// The compiled half of the Python package: `import gouge` loads it as gouge._gouge.
#include "core/error.h"
#include "python/bindings.h"

PYBIND11_MODULE(_gouge, m) {
  m.doc() = "gouge's C++ code (snapshots, analysis, readers, simulation); use the gouge package";
  m.attr("__version__") = GOUGE_VERSION;  // the project's version (CMakeLists.txt)
  // The Python the module was compiled against, for the package's message when another one loads it.
  m.attr("built_for_python") = PY_VERSION;
  // gouge::Error carries the message the CLI prints after "error: " (file, line, key, what was
  // expected); it becomes gouge.Error, a ValueError, so that `except ValueError` catches it too.
  static gouge::python::py::exception<gouge::Error> error(m, "Error", PyExc_ValueError);
  gouge::python::py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const gouge::Error& e) {
      PyErr_SetString(error.ptr(), e.what());
    }
  });
  gouge::python::bind_snapshot(m);
  gouge::python::bind_analysis(m);
  gouge::python::bind_readers(m);
  gouge::python::bind_timeseries(m);
  gouge::python::bind_simulation(m);
  gouge::python::bind_fragments(m);
}
