#pragma once
// timeseries.csv of a run (docs/run-folder.md): one row per sample, flushed as it goes, so
// that a crashed or running simulation can be plotted at any time.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/output_file.h"

namespace gouge {

struct TimeseriesRow {
  std::int64_t step;
  double time_s;
  std::string stage;
  double shear_strain;
  double shear_stress_pa, normal_stress_pa;
  double shear_stress_top_pa, shear_stress_bottom_pa;
  double normal_stress_top_pa, normal_stress_bottom_pa;
  double friction_top, friction_bottom, friction;
  double thickness_m;
  double inertial_number;
  double kinetic_energy_j;
  std::int64_t contacts;
  double coordination;
  // runs with breakable grains only (the writer's with_bonds): intact bonds now, bonds broken
  // so far by each term of the criterion
  std::int64_t intact_bonds = 0, broken_bonds_tension = 0, broken_bonds_shear = 0;
};

const std::vector<std::string>& timeseries_columns();
// The columns a run with breakable grains adds after those.
const std::vector<std::string>& bond_timeseries_columns();

class TimeseriesWriter {
 public:
  // Creates the file with its header (truncating), or, when resuming, keeps the rows with
  // step <= keep_up_to_step and appends after them.
  // With bonds: the bond_timeseries_columns too.
  static TimeseriesWriter create(const std::filesystem::path& path, bool with_bonds = false);
  static TimeseriesWriter resume(const std::filesystem::path& path, std::int64_t keep_up_to_step,
                                 bool with_bonds = false);
  // Every row is written whole or not at all: a failed write (a full disk) cuts the file back
  // to the rows before it and throws StorageError (core/output_file.h); never skipped.
  void append(const TimeseriesRow& row);

 private:
  TimeseriesWriter(const std::filesystem::path& path, bool with_bonds);
  OutputFile m_out;
  bool m_with_bonds;
};

}  // namespace gouge
