#pragma once
// The friction and stresses of a run by step, for joining them to its snapshots: the rows of
// RUN_DIR/timeseries.csv (docs/run-folder.md) as io/timeseries_table (the one reader of the
// file) reads them, with a nearest-step lookup. Not io's TimeseriesRow (the row the engine
// writes) nor io's TimeseriesTable (the file's columns by name).
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <istream>
#include <optional>
#include <string>
#include <vector>

#include "io/timeseries_table.h"

namespace gouge::analysis {

// What the time series says at one step.
struct FrictionSample {
  std::int64_t step = 0;
  std::string stage;  // empty when the file has no stage column
  double shear_strain = NAN, friction = NAN, friction_top = NAN, friction_bottom = NAN;
  double normal_stress_pa = NAN, shear_stress_pa = NAN;
};

class FrictionSeries {
 public:
  // Needs a `step` column of integers; the others are read when present. Throws gouge::Error
  // naming the file, the line and the column of a value that is not a number.
  static FrictionSeries read(const std::filesystem::path& path);
  // The same from text that is not (yet) a file, e.g. the timeseries.csv that `gouge analyze
  // --format ... --plate-forces` makes; `file_name` stands for the file in messages.
  static FrictionSeries read(std::istream& in, const std::string& file_name);
  FrictionSeries() = default;  // no rows
  explicit FrictionSeries(const gouge::TimeseriesTable& table);
  // The row nearest to `step` (the earlier one on a tie); nothing when the table is empty.
  std::optional<FrictionSample> nearest(std::int64_t step) const;
  bool has_stage() const { return m_has_stage; }
  std::size_t size() const { return m_rows.size(); }
  const std::vector<FrictionSample>& rows() const { return m_rows; }  // ascending step

 private:
  std::vector<FrictionSample> m_rows;  // ascending step
  bool m_has_stage = false;
};

}  // namespace gouge::analysis
