#include "engine/memory_estimate.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cmath>

#include "core/error.h"
#include "model/psd.h"

namespace gouge {

namespace {

constexpr double kStepBytesPerParticle = 2000.0;
constexpr double kGatherBytesPerParticle = 1200.0;
constexpr double kBytesPerBond = 200.0;

double physical_memory_bytes() {
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0.0;
}

std::string bytes_text(double b) {
  const char* units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
  int u = 0;
  while (b >= 1000.0 && u < 6) {
    b /= 1000.0;
    ++u;
  }
  return fmt::format("{:.3g} {}", b, units[u]);
}

}  // namespace

MemoryEstimate estimate_memory(const SimulationConfig& config, int ranks) {
  const double mean_d = psd_mean_diameter(config.psd);
  double gouge = static_cast<double>(config.cell.particles), bonds = 0.0;
  double plate_d = config.plates.particle_diameter_m > 0 ? config.plates.particle_diameter_m : mean_d;
  if (config.grains.kind == GrainKind::aggregate) {
    // a grain's sphere filled to about 60 % by particles of fraction x its diameter, 6 bonds each
    const double f = config.grains.particle_diameter_fraction;
    gouge *= 0.6 / (f * f * f);
    bonds = 3.0 * gouge;
    if (config.plates.particle_diameter_m <= 0) plate_d = f * mean_d;
  }
  const double area = config.cell.length_x_diameters * config.cell.width_y_diameters * mean_d * mean_d;
  MemoryEstimate e;
  e.particles = gouge + 2.0 * area / (plate_d * plate_d);
  const double n = std::max(1, ranks);
  e.bytes_on_rank0 = e.particles * kStepBytesPerParticle / n + bonds * kBytesPerBond / n +
                     (ranks > 1 ? e.particles * kGatherBytesPerParticle : 0.0);
  e.machine_bytes = physical_memory_bytes();
  return e;
}

void check_memory_fits(const SimulationConfig& config, int ranks) {
  const MemoryEstimate e = estimate_memory(config, ranks);
  if (e.machine_bytes <= 0.0 || e.bytes_on_rank0 <= e.machine_bytes) return;
  throw Error(fmt::format(
      "this cell would need about {} of memory{} and this machine has {}: {:.4g} particles (cell.particles = {}{}, "
      "plates of cell.length_x_diameters x cell.width_y_diameters = {:g} x {:g} mean diameters), about {:.1f} kB a "
      "particle while it runs. Make the cell smaller, or run it on more ranks (mpirun, docs/scaling.md)",
      bytes_text(e.bytes_on_rank0), ranks > 1 ? fmt::format(" on rank 0 of {}", ranks) : "",
      bytes_text(e.machine_bytes), e.particles, config.cell.particles,
      config.grains.kind == GrainKind::aggregate ? " breakable grains of small particles" : "",
      config.cell.length_x_diameters, config.cell.width_y_diameters, kStepBytesPerParticle / 1000.0));
}

}  // namespace gouge
