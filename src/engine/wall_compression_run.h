#pragma once
// A wall_compression run in a run folder: a bonded block read from files (model/file_block)
// pressed between two planar walls (y) that approach each other at a ramped speed, the
// uniaxial compression of ESyS-Particle's tutorial (rot_compress). The same Simulation and
// stages as the shear cell; the walls are its side walls, moved before every step. Writes
// config.toml (resolved), timeseries.csv (its own columns: wall_compression_columns),
// bond_breaks.h5 and run_status.json. Not resumable in this version (no checkpoint): a
// stopped run is started again.
#include <filesystem>
#include <string>
#include <vector>

#include "core/simulation_config.h"
#include "engine/shear_cell_run.h"

namespace gouge {

// The columns of this run kind's timeseries.csv, in order.
const std::vector<std::string>& wall_compression_columns();

// Where the walls are after `steps` steps: each has moved by speed dt sum_{s < steps} min(s, ramp) / ramp.
double wall_travel_m(const CompressionConfig& c, double dt_s, std::int64_t steps);

// Starts the run in `run_dir` (which must not exist or be empty); on one MPI rank only.
RunSummary start_wall_compression_run(const SimulationConfig& config, const std::filesystem::path& run_dir,
                                      const RunControl& control = {});

}  // namespace gouge
