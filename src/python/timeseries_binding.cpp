// timeseries.csv through the one reader every part of gouge uses (io/timeseries_table): the
// same rows (a last line still being written is left out) and the same errors.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "io/timeseries_table.h"
#include "python/bindings.h"

namespace gouge::python {

namespace {

// {"columns": {name: float64 array}, "stage": [str] or None, "line": int array}
py::dict read_timeseries(const std::filesystem::path& path) {
  const TimeseriesTable t = read_timeseries_csv(path);
  py::dict columns;
  for (const auto& name : t.names) {
    const auto& v = t.columns.at(name);
    columns[py::str(name)] = py::array_t<double>(py::ssize_t(v.size()), v.data());
  }
  py::dict out;
  out["columns"] = columns;
  if (t.has_stage) {
    py::list stage;
    for (int code : t.stage) stage.append(stage_name(code));
    out["stage"] = stage;
  } else {
    out["stage"] = py::none();
  }
  out["line"] = py::array_t<std::size_t>(py::ssize_t(t.line.size()), t.line.data());
  return out;
}

}  // namespace

void bind_timeseries(py::module_& m) { m.def("read_timeseries", &read_timeseries, py::arg("path")); }

}  // namespace gouge::python
