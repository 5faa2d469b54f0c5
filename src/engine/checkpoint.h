#pragma once
// A checkpoint holds every number the next step depends on (particles, forces of the last
// step, the pair list with its contact history, the neighbour list's reference positions, plate
// and stage state), so that a resumed run gives the same bits as one that never stopped.
#include <filesystem>
#include <string>

#include "engine/run_progress.h"
#include "engine/simulation.h"

namespace gouge {

// `run_config_toml`: the resolved configuration the run is under (RUN_DIR/config.toml's text),
// which a resume compares with the folder's config.toml. The file carries a checksum
// (io/hdf5_file); reading refuses a file whose bytes differ from it, and every index and count
// in it that does not fit the state, naming the file.
void write_checkpoint(const std::filesystem::path& path, const Simulation& sim,
                      const RunProgress& progress, const std::string& run_config_toml = "");

// Restores into `sim` (built from the same configuration) and `progress`.
void read_checkpoint(const std::filesystem::path& path, Simulation& sim, RunProgress& progress);

// The cell stored in a checkpoint (to construct the Simulation before restoring into it).
ShearCell read_checkpoint_cell(const std::filesystem::path& path);

// The configuration stored with the checkpoint ("" for a checkpoint of format 3 or older).
std::string read_checkpoint_run_config(const std::filesystem::path& path);

}  // namespace gouge
