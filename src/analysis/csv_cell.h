#pragma once
// One number in the analysis' CSV files: ten significant digits, and an empty cell for a value
// that does not exist (NaN: no F_c, no friction), never 0 or a sentinel (docs/analysis-files.md).
#include <cmath>
#include <string>

#include <fmt/format.h>

namespace gouge::analysis {

inline std::string csv_cell(double x) {
  return std::isfinite(x) ? fmt::format("{:.10g}", x) : std::string();
}

}  // namespace gouge::analysis
