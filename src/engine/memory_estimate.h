#pragma once
// What a shear cell will need in memory, from its configuration alone (before anything is
// allocated), so that a cell far too big for the machine is refused with the numbers instead
// of failing with std::bad_alloc.
#include <cstdint>

#include "core/simulation_config.h"

namespace gouge {

struct MemoryEstimate {
  double particles = 0.0;        // gouge (for aggregates: their small particles) and plates
  double bytes_on_rank0 = 0.0;   // while the run steps and checkpoints
  double machine_bytes = 0.0;    // this machine's physical memory
};

// On `ranks` ranks: each holds its share (about 1.6 kB a particle measured while stepping,
// counted as 2 kB) and rank 0 gathers the whole cell for checkpoints (about 1.2 kB a particle).
MemoryEstimate estimate_memory(const SimulationConfig& config, int ranks);

// Throws gouge::Error with the estimate, the keys that set the size and the machine's memory
// when rank 0 would need more than the machine has.
void check_memory_fits(const SimulationConfig& config, int ranks);

}  // namespace gouge
