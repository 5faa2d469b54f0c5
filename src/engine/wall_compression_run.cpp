#include "engine/wall_compression_run.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/folder_lock.h"
#include "core/output_file.h"
#include "engine/communicator.h"
#include "engine/resolved_config.h"
#include "engine/simulation.h"
#include "io/bond_breaks_hdf5.h"
#include "io/config_toml.h"
#include "io/run_status_json.h"
#include "model/file_block.h"

namespace gouge {

namespace fs = std::filesystem;

namespace {

// The wall speed of step s (0-based): ramped linearly from 0, as ESyS's WallLoaderRunnable.
double wall_speed_m_per_s(const CompressionConfig& c, std::int64_t s) {
  if (c.wall_ramp_steps <= 0 || s >= c.wall_ramp_steps) return c.wall_speed_m_per_s;
  return c.wall_speed_m_per_s * static_cast<double>(s) / static_cast<double>(c.wall_ramp_steps);
}

bool empty_or_absent(const fs::path& dir) {
  if (!fs::exists(dir)) return true;
  if (!fs::is_directory(dir)) return false;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename() != kRunFolderLockFile) return false;
  return true;
}

struct Sample {
  std::int64_t step;
  double time_s, wall_lo_m, wall_hi_m, closure_m, strain;
  Vec3 force_lo_n, force_hi_n;
  double stress_pa;
  std::int64_t intact, broken_tension, broken_shear;
  double kinetic_energy_j;
};

std::string csv_row(const Sample& s) {
  return fmt::format("{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{},{},{},{:.17g}\n", s.step,
                     s.time_s, s.wall_lo_m, s.wall_hi_m, s.closure_m, s.strain, s.force_lo_n.y, s.force_hi_n.y,
                     s.stress_pa, s.intact, s.broken_tension, s.broken_shear, s.kinetic_energy_j);
}

}  // namespace

const std::vector<std::string>& wall_compression_columns() {
  static const std::vector<std::string> columns = {
      "step", "time_s", "wall_lo_y_m", "wall_hi_y_m", "closure_m", "axial_strain", "wall_lo_force_y_n",
      "wall_hi_force_y_n", "axial_stress_pa", "intact_bonds", "broken_bonds_tension", "broken_bonds_shear",
      "kinetic_energy_j"};
  return columns;
}

double wall_travel_m(const CompressionConfig& c, double dt_s, std::int64_t steps) {
  double travel = 0.0;
  for (std::int64_t s = 0; s < steps; ++s) travel += wall_speed_m_per_s(c, s) * dt_s;
  return travel;
}

RunSummary start_wall_compression_run(const SimulationConfig& config, const fs::path& run_dir,
                                      const RunControl& control) {
  if (world_communicator().size() > 1)
    throw Error("a wall_compression run runs on one MPI rank in this version: run it without mpirun");
  if (!empty_or_absent(run_dir))
    throw Error(run_dir.string() + " already exists and is not empty: choose another -o");
  const auto t0 = std::chrono::steady_clock::now();
  // everything that can fail on bad input before the folder is made
  FileBlock block = build_file_block(config);
  const bool talk = control.progress && config.output.progress;
  if (talk)
    fmt::print(stderr, "gouge run: wall compression of {}{} particles, {} bonds, between y = {} and {}; section {:g}\n",
               config.compression.block == CompressionBlock::aggregate_grain ? "one aggregate grain of " : "",
               block.cell.particles.size(), block.cell.bonds.size(), block.wall_lo_y_m, block.wall_hi_y_m,
               block.section_area_m2);
  Simulation sim(config, std::move(block.cell));
  SimulationConfig resolved = resolved_config(config, sim);
  resolved.compression.section_area_m2 = block.section_area_m2;

  fs::create_directories(run_dir);
  FolderLock lock(run_dir, kRunFolderLockFile, "another gouge run", "let it end before running in this folder");
  std::vector<BondBreakRecord> breaks;
  try {
    write_text_atomically(run_dir / "config.toml", config_to_toml(resolved));
    write_run_status(run_dir / "run_status.json", RunStatus{"running", 0, 0.0, ""});
    OutputFile csv(run_dir / "timeseries.csv", OutputFile::Mode::truncate);
    std::string header;
    for (const auto& c : wall_compression_columns()) header += (header.empty() ? "" : ",") + c;
    csv.write(header + "\n");

    const CompressionConfig& c = config.compression;
    const double dt = sim.dt_s();
    // (a grain's walls start at its surface, not at the configured planes: file_block.h)
    const double lo0 = block.wall_lo_y_m, hi0 = block.wall_hi_y_m;
    const double gap0 = hi0 - lo0;
    double lo = lo0, hi = hi0;
    std::int64_t tension = 0, shear = 0;
    const auto sample = [&] {
      const auto [f_lo, f_hi] = sim.side_wall_forces_n();
      Sample s{};
      s.step = sim.step_count();
      s.time_s = sim.time_s();
      s.wall_lo_m = lo;
      s.wall_hi_m = hi;
      s.closure_m = (lo - lo0) + (hi0 - hi);
      s.strain = s.closure_m / gap0;
      s.force_lo_n = f_lo;
      s.force_hi_n = f_hi;
      // ESyS-Particle's axial stress: the mean of the two walls' |F_y| over the section
      s.stress_pa = 0.5 * (std::abs(f_lo.y) + std::abs(f_hi.y)) / block.section_area_m2;
      s.intact = sim.bonds().intact_count();
      s.broken_tension = tension;
      s.broken_shear = shear;
      s.kinetic_energy_j = sim.measure().kinetic_energy_j;
      return s;
    };
    csv.write(csv_row(sample()));
    std::string state = "finished";
    const std::int64_t every = std::max<std::int64_t>(1, config.output.timeseries_every_steps);
    const std::int64_t progress_every = 5000;
    auto last_progress = std::chrono::steady_clock::now();
    while (sim.step_count() < c.steps) {
      if (stop_was_requested() ||
          (control.stop_after_steps >= 0 && sim.step_count() >= control.stop_after_steps)) {
        state = "stopped";
        break;
      }
      const double v = wall_speed_m_per_s(c, sim.step_count());
      lo += v * dt;
      hi -= v * dt;
      sim.set_side_walls_y(lo, hi);
      sim.step();
      for (BondBreakRecord& r : sim.take_bond_breaks()) {
        (r.mode == 1 ? tension : shear) += 1;
        r.shear_strain = (lo - lo0 + hi0 - hi) / gap0;  // (the axial strain here)
        breaks.push_back(r);
      }
      if (sim.step_count() % every == 0 || sim.step_count() == c.steps) {
        const Sample s = sample();
        csv.write(csv_row(s));
        if (talk && (sim.step_count() % progress_every == 0) &&
            std::chrono::steady_clock::now() - last_progress > std::chrono::seconds(2)) {
          last_progress = std::chrono::steady_clock::now();
          fmt::print(stderr, "\rstep {} of {}: axial strain {:.3e}, stress {:.4g}, {} bonds intact   ", s.step,
                     c.steps, s.strain, s.stress_pa, s.intact);
        }
      }
    }
    if (talk) fmt::print(stderr, "\n");
    csv.close();
    write_bond_breaks(run_dir / "bond_breaks.h5", breaks);
    write_run_status(run_dir / "run_status.json", RunStatus{state, sim.step_count(), 0.0, ""});
    RunSummary summary;
    summary.state = state;
    summary.steps = sim.step_count();
    summary.particles = sim.particle_count();
    summary.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    summary.timed_steps = summary.steps;
    summary.timed_seconds = summary.wall_seconds;
    if (summary.wall_seconds > 0)
      summary.particle_steps_per_second =
          static_cast<double>(summary.steps) * static_cast<double>(summary.particles) / summary.wall_seconds;
    return summary;
  } catch (const Error& e) {
    // (the folder stays, as a shear cell's does, with run_status.json saying why)
    try {
      write_run_status(run_dir / "run_status.json", RunStatus{"failed", sim.step_count(), 0.0, e.what()});
    } catch (const Error&) {
    }
    throw;
  }
}

}  // namespace gouge
