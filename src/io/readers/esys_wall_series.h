#pragma once
// ESyS-Particle's wall series as a plate-force time series: the RAW_SERIES files of a
// WallVectorFieldSaver for the walls' "Force" and "Position" (one line per save, the walls'
// vectors in the order of its wallName list, e.g. wall_Force.dat / wall_Position.dat).
//   friction of a wall = -F_shear / F_normal of the force the wall exerts on the particles
//                        (positive for both walls of a layer sheared by the top one)
//   shear strain       = top-wall displacement along the shear axis since its first line /
//                        the wall-to-wall distance on the last line before the top wall moves
// Stresses are left unknown (the wall area is not in these files).
#include <cstdint>
#include <filesystem>
#include <vector>

#include "io/timeseries_csv.h"

namespace gouge::readers {

struct EsysWallSeriesLayout {
  std::int64_t first_step = 0;     // the saver's beginTimeStep
  std::int64_t step_interval = 0;  // its timeStepIncr
  int bottom_wall = 0, top_wall = 1;  // positions in its wallName list
  int shear_axis = 0, normal_axis = 1;
  double timestep_s = 0.0;  // > 0: time = step * dt
};

std::vector<TimeseriesRow> read_esys_wall_series(const std::filesystem::path& force_file,
                                                 const std::filesystem::path& position_file,
                                                 const EsysWallSeriesLayout& layout);

}  // namespace gouge::readers
