#pragma once
// The report's block of the in-run series (RUN_DIR/analysis_series.csv, `[analysis]
// every_steps`; docs/report.md): the percolation measures at every sample of the shear stage,
// which the page draws under the snapshots' markers.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "io/timeseries_table.h"

namespace gouge {

// null for a run without analysis_series.csv. Otherwise {every_steps, step, shear_strain,
// k_plus_1, chain_length, backbone, f_c_n, f_c_rel, f_max_n, f_mean_n}: one entry a sample at the
// step of one of `timeseries`' shear rows (joined by step; the strain is that row's, with all
// its digits; without a time series every sample, with its own strain). Numbers rounded to
// `significant_digits`, counts whole, an empty cell null. Throws gouge::Error naming the file
// for a malformed one or one without the columns it needs.
nlohmann::json analysis_series_block(const std::filesystem::path& run_dir, const TimeseriesTable* timeseries,
                                     int significant_digits);

}  // namespace gouge
