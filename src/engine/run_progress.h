#pragma once
// Where a shear-cell run is in its stages, and what the stages remember between steps.
#include <cstdint>
#include <string>

#include "io/timeseries_csv.h"

namespace gouge {

enum class Stage : std::int64_t { approach = 0, compaction = 1, shear = 2, finished = 3 };

const char* stage_name(Stage stage);

struct RunProgress {
  Stage stage = Stage::approach;
  // compaction: chunks done and the running means of the plate stresses in the current chunk
  std::int64_t compaction_chunks = 0;
  std::int64_t chunk_start_step = 0;
  std::int64_t chunk_samples = 0;
  double chunk_sum_normal_top_pa = 0.0, chunk_sum_normal_bottom_pa = 0.0;
  // shear
  std::int64_t shear_start_step = 0;
  double shear_start_thickness_m = 0.0;
  double shear_start_displacement_x_m = 0.0;
  double shear_velocity_m_per_s = 0.0;
  // the run folder's outputs as the checkpoint leaves them: what of timeseries.csv was written
  // (a resume checks the file against it), and whether the run's closing snapshot is one the
  // snapshot interval did not ask for (a finished run carried on to a larger strain drops it)
  TimeseriesMark timeseries;
  TimeseriesMark analysis_series;  // of analysis_series.csv (bytes -1: no series)
  bool closing_snapshot_extra = false;
};

}  // namespace gouge
