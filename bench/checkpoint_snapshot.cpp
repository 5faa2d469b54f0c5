// checkpoint_snapshot RUN_DIR OUT.h5: the snapshot (docs/run-folder.md) of the state in
// RUN_DIR/checkpoint.h5, for a run stopped before it wrote one (a large cell still in approach
// or compaction, as the million-grain demonstration of docs/scaling.md), so that `gouge
// analyze OUT.h5` can read it. One process; the checkpoint may come from any rank count.
#include <fmt/format.h>

#include <exception>
#include <filesystem>
#include <iostream>

#include "engine/checkpoint.h"
#include "engine/communicator.h"
#include "engine/run_progress.h"
#include "engine/simulation.h"
#include "engine/state_snapshot.h"
#include "io/config_toml.h"
#include "io/snapshot_hdf5.h"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: checkpoint_snapshot RUN_DIR OUT.h5\n";
    return 2;
  }
  try {
    const fs::path run_dir = argv[1], checkpoint = run_dir / "checkpoint.h5";
    const gouge::SimulationConfig config = gouge::parse_config_toml(run_dir / "config.toml");
    gouge::Simulation sim(config, gouge::read_checkpoint_cell(checkpoint), gouge::serial_communicator());
    gouge::RunProgress progress;
    gouge::read_checkpoint(checkpoint, sim, progress);
    // engineering shear strain as the run defines it (0 before shear)
    const double strain = progress.stage >= gouge::Stage::shear && progress.shear_start_thickness_m > 0
                              ? (sim.top_plate_displacement_x_m() - progress.shear_start_displacement_x_m) /
                                    progress.shear_start_thickness_m
                              : 0.0;
    const gouge::Snapshot s = gouge::snapshot_of(sim, strain);
    gouge::write_snapshot_hdf5(argv[2], s);
    std::cout << fmt::format("{}: step {}, stage {}, shear strain {:.4f}, {} particles, {} contacts\n", argv[2],
                             s.step, gouge::stage_name(progress.stage), strain, s.particles.id.size(),
                             s.contacts.id_i.size());
  } catch (const std::exception& e) {
    std::cerr << "checkpoint_snapshot: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
