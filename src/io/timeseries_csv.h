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

// How much of the file a writer has written, and the CRC-32 of it: a checkpoint keeps this,
// so that a resume finds out whether the file still holds exactly those bytes.
struct TimeseriesMark {
  std::int64_t bytes = -1;           // -1: unknown (a checkpoint of format 3 or older)
  std::uint32_t crc32 = 0;           // of those bytes
  std::int64_t last_row_at = -1;     // where the last row begins (-1: no row yet)
};

class TimeseriesWriter {
 public:
  // Creates the file with its header (truncating). With bonds: the bond_timeseries_columns too.
  static TimeseriesWriter create(const std::filesystem::path& path, bool with_bonds = false);
  // Resumes after the rows a checkpoint's `mark` covers (cutting off any written after it):
  // throws naming the file when it holds fewer bytes than the mark or other ones (cut or
  // edited), with the line and column of the first cell that is not a number where there is one
  // (as io/timeseries_table reads it).
  // `drop_last_row`: without the mark's last row (a finished run carried on to a larger strain
  // has no closing row there). A mark of unknown size keeps the rows with step <=
  // keep_up_to_step, as gouge before checkpoint format 4 did.
  static TimeseriesWriter resume(const std::filesystem::path& path, const TimeseriesMark& mark,
                                 std::int64_t keep_up_to_step, bool with_bonds = false,
                                 bool drop_last_row = false);
  // Every row is written whole or not at all: a failed write (a full disk) cuts the file back
  // to the rows before it and throws StorageError (core/output_file.h); never skipped.
  void append(const TimeseriesRow& row);
  const TimeseriesMark& mark() const { return m_mark; }

 private:
  TimeseriesWriter(const std::filesystem::path& path, bool with_bonds, const TimeseriesMark& mark);
  OutputFile m_out;
  bool m_with_bonds;
  TimeseriesMark m_mark;
};

}  // namespace gouge
