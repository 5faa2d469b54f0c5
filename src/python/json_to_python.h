#pragma once
// nlohmann::json -> Python objects (dict, list, int, float, str, bool, None): the analysis's
// JSON objects (analysis_json) handed to Python as they are, so that Python sees the numbers
// `gouge analyze --json` prints.
#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

namespace gouge::python {

pybind11::object json_to_python(const nlohmann::json& j);

}  // namespace gouge::python
