#pragma once
// A plate-force time series written by the foreign run, e.g. LIGGGHTS/LAMMPS `fix print` with a
// title line naming the columns:
//   # step time[s] disp_x[m] shear_strain H[m] Fx_top[N] ... sigma_n_top[Pa] tau_top[Pa] mu_top mu_bot
// Column names are matched without their [unit] and case (aliases below); `columns` given by
// the user replaces the title line (one gouge name per column, '-' to skip).
#include <filesystem>
#include <string>
#include <vector>

#include "io/timeseries_csv.h"

namespace gouge::readers {

// Rows in file order (a repeated last step, as `run 0` writes it, is dropped). Quantities the
// file does not have are NaN. Needs at least step (or time with timestep_s) and shear_strain.
std::vector<TimeseriesRow> read_plate_force_file(const std::filesystem::path& path,
                                                 const std::vector<std::string>& columns,
                                                 double timestep_s);

// The shear strain at `step`, interpolated linearly (NaN outside the series).
double shear_strain_at(const std::vector<TimeseriesRow>& rows, std::int64_t step);

// timeseries.csv text (docs/run-folder.md columns; unknown values written as nan).
std::string timeseries_csv_text(const std::vector<TimeseriesRow>& rows);

std::string plate_force_column_names();  // for --help

// A shear-stage row with every quantity unknown (NaN; step -1, contacts -1).
TimeseriesRow unknown_shear_row();

}  // namespace gouge::readers
