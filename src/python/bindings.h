#pragma once
// The pieces of the Python module _gouge (docs/python.md), one file each; module.cpp calls
// them in order. The Python package python/gouge wraps them in the user's API.
#include <pybind11/pybind11.h>

namespace gouge::python {

namespace py = pybind11;

void bind_snapshot(py::module_& m);    // snapshot_binding.cpp: Snapshot, arrays as numpy views
void bind_analysis(py::module_& m);    // analysis_binding.cpp: analyze_snapshot
void bind_readers(py::module_& m);     // reader_binding.cpp: other codes' dumps
void bind_timeseries(py::module_& m);  // timeseries_binding.cpp: timeseries.csv
void bind_simulation(py::module_& m);  // simulation_binding.cpp: start_run / resume_run
void bind_fragments(py::module_& m);   // fragment_binding.cpp: break records, fragment tables

}  // namespace gouge::python
