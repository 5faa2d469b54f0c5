#include "engine/shear_cell_run.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <chrono>
#include <cmath>
#include <deque>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <optional>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/folder_lock.h"
#include "core/output_file.h"
#include "core/snapshot_file_name.h"
#include "analysis/analysis_series.h"
#include "analysis/snapshot_analysis.h"
#include "engine/checkpoint.h"
#include "engine/memory_estimate.h"
#include "engine/progress_line.h"
#include "engine/resolved_config.h"
#include "engine/resume_configuration.h"
#include "engine/run_progress.h"
#include "engine/simulation.h"
#include "engine/snapshot_trigger.h"
#include "engine/state_snapshot.h"
#include "engine/timestep.h"
#include "engine/wall_compression_run.h"
#include "io/bond_breaks_hdf5.h"
#include "io/config_toml.h"
#include "io/run_status_json.h"
#include "io/snapshot_hdf5.h"
#include "io/timeseries_csv.h"
#include "io/vtk/vtk_writer.h"
#include "model/psd.h"
#include "model/shear_cell.h"

namespace gouge {

namespace fs = std::filesystem;

namespace {

std::atomic<bool> g_stop_requested{false};

// Files are written by rank 0 only; every rank runs the same steps and the same collectives.
bool is_root() { return world_communicator().is_root(); }

void write_status(const fs::path& run_dir, const std::string& state, std::int64_t step,
                  double strain, const std::string& message = "") {
  if (!is_root()) return;
  write_run_status(run_dir / "run_status.json", RunStatus{state, step, strain, message});
}

// Engineering shear strain: x displacement of the top plate since shear began / the thickness
// then; 0 before shear.
double shear_strain(const Simulation& sim, const RunProgress& progress) {
  if (progress.stage < Stage::shear || progress.shear_start_thickness_m <= 0) return 0.0;
  return (sim.top_plate_displacement_x_m() - progress.shear_start_displacement_x_m) /
         progress.shear_start_thickness_m;
}

void write_resolved_config(const fs::path& run_dir, const SimulationConfig& resolved) {
  if (!is_root()) return;
  write_text_atomically(run_dir / "config.toml", config_to_toml(resolved));
}

constexpr const char* kBondBreaksFile = "bond_breaks.h5";
// The snapshots written for an event (engine/snapshot_trigger), one row each (docs/run-folder.md).
constexpr const char* kTriggeredSnapshotsFile = "triggered_snapshots.csv";
constexpr const char* kTriggeredSnapshotsHeader = "step,trigger,role,event_step,file\n";

bool with_bonds(const SimulationConfig& config) { return config.grains.kind == GrainKind::aggregate; }

class Runner {
 public:
  Runner(const SimulationConfig& config, const fs::path& run_dir, Simulation sim,
         RunProgress progress, const RunControl& control)
      : m_config(config), m_dir(run_dir), m_sim(std::move(sim)), m_progress(progress),
        m_control(control), m_line(control.progress && config.output.progress && is_root()),
        m_resolved(resolved_config(config, m_sim)) {
    // A checkpoint holds the state after its step, so the strain of the step before the next
    // one is the restored strain: a resumed run sees the same crossings as one that never
    // stopped, and the checkpoint format needs nothing new.
    m_previous_strain = strain();
    if (config.output.vtk && is_root()) open_vtk_series();
    m_triggers = make_snapshot_triggers(config);
    for (const auto& t : m_triggers) m_keep_steps = std::max(m_keep_steps, t->steps_before());
    if (!m_triggers.empty() && is_root()) read_triggered_snapshots();
    // (a new run has no mark and no file: resume makes it with its header)
    if (config.analysis.every_steps > 0 && is_root())
      m_series.emplace(analysis::AnalysisSeriesWriter::resume(m_dir / analysis::kAnalysisSeriesFile,
                                                               m_progress.analysis_series, m_sim.step_count(),
                                                               m_analysis_options));
    // a resumed run keeps the breaks up to its checkpoint (the file may hold later ones)
    if (fs::exists(m_dir / kBondBreaksFile)) {
      m_breaks = read_bond_breaks(m_dir / kBondBreaksFile);
      std::erase_if(m_breaks, [&](const BondBreakRecord& r) { return r.step > m_sim.step_count(); });
      for (const auto& r : m_breaks) (r.mode == 1 ? m_broken_tension : m_broken_shear) += 1;
    }
    const BrickGrid& bricks = m_sim.bricks();
    if (m_sim.comm().size() > 1 && is_root() && control.progress)
      fmt::print(stderr, "gouge run: {} ranks, the box cut into {} x {} bricks (x, y)\n",
                 m_sim.comm().size(), bricks.nx, bricks.ny);
  }

  RunSummary run(std::optional<TimeseriesWriter> timeseries) {
    m_timeseries = std::move(timeseries);
    const auto t0 = std::chrono::steady_clock::now();
    const std::int64_t first_step = m_sim.step_count();
    auto timed_from = t0;
    std::int64_t timed_first_step = m_control.untimed_steps > 0 ? -1 : first_step;  // (-1: not yet)
    std::string state = "finished";
    bool interrupted = false;
    try {
      while (m_progress.stage != Stage::finished) {
        // (ranks get a signal at slightly different times: they agree on the step to stop at)
        if (stop_agreed()) {
          state = "stopped";
          interrupted = !m_stop_asked;  // (a progress callback that said stop is not an interruption)
          break;
        }
        if (m_control.stop_after_steps >= 0 &&
            m_sim.step_count() - first_step >= m_control.stop_after_steps) {
          state = "stopped";
          break;
        }
        if (timed_first_step < 0 && m_sim.step_count() - first_step == m_control.untimed_steps) {
          timed_from = std::chrono::steady_clock::now();
          timed_first_step = m_sim.step_count();
        }
        m_sim.step();
        after_step();
      }
    } catch (const StorageError& e) {
      stop_on_storage_error(e);
    } catch (const Error& e) {
      write_status(m_dir, "failed", m_sim.step_count(), strain(), e.what());
      m_line.finish("");
      throw;
    }
    const auto timed_to = std::chrono::steady_clock::now();
    try {
      checkpoint();
      write_status(m_dir, state, m_sim.step_count(), strain());
    } catch (const StorageError& e) {
      stop_on_storage_error(e);
    }
    RunSummary s;
    s.state = state;
    s.interrupted = interrupted;
    s.steps = m_sim.step_count();
    s.shear_strain = strain();
    s.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    s.particles = m_sim.particle_count();
    s.timed_steps = timed_first_step < 0 ? 0 : m_sim.step_count() - timed_first_step;
    s.timed_seconds = std::chrono::duration<double>(timed_to - timed_from).count();
    if (s.timed_steps > 0 && s.timed_seconds > 0)
      s.particle_steps_per_second = static_cast<double>(s.timed_steps) * s.particles / s.timed_seconds;
    m_line.finish(state == "finished"
                      ? fmt::format("finished: shear strain {:.3f} after {} steps", strain(), s.steps)
                      : fmt::format("stopped at step {} (strain {:.3f}): continue with gouge run --resume {}",
                                    s.steps, strain(), m_dir.string()));
    print_brick_faces();
    return s;
  }

 private:
  double strain() const { return shear_strain(m_sim, m_progress); }

  // A write failed (a full disk): a stop, not a failure. The run keeps its last checkpoint
  // (no new one: the outputs since it are incomplete, and a resume from it rewrites them, with
  // the same bits); run_status.json says "stopped" at that checkpoint's step and why, so that a
  // campaign resumes it. If even run_status.json cannot be written, the one there says
  // "running" at the last checkpoint, which a campaign resumes too.
  [[noreturn]] void stop_on_storage_error(const StorageError& e) {
    m_line.finish("");
    const bool checkpointed = fs::exists(m_dir / "checkpoint.h5");
    const std::string message =
        checkpointed ? fmt::format("{}; stopped: resumable from the last checkpoint once there is room "
                                   "(gouge run --resume {})",
                                   e.what(), m_dir.string())
                     : fmt::format("{}; stopped before the first checkpoint: nothing to resume, start "
                                   "it again once there is room",
                                   e.what());
    try {
      if (is_root() && checkpointed) {
        const RunStatus last = read_run_status(m_dir / "run_status.json");
        write_status(m_dir, "stopped", last.step, last.shear_strain, message);
      }
    } catch (const Error&) {
      // (the disk is still full: the status of the last checkpoint stays)
    }
    throw StorageError(message, e.error_number());
  }

  // Where the load balance left the cuts (on several ranks, with the progress line).
  void print_brick_faces() const {
    if (m_sim.comm().size() == 1 || !is_root() || !m_control.progress) return;
    const BrickGrid& bricks = m_sim.bricks();
    for (int dim = 0; dim < 2; ++dim) {
      if (bricks.count(dim) == 1) continue;
      std::string faces;
      for (double f : bricks.faces_along(dim)) faces += fmt::format(" {:.3f}", f * 1e3);
      fmt::print(stderr, "gouge run: the brick faces along {} at{} mm (run.balance_bricks)\n", dim == 0 ? "x" : "y",
                 faces);
    }
  }

  // Ranks get a signal at slightly different times: they agree on the step to stop at, every
  // 50 steps on several ranks (a message each), every step on one.
  bool stop_agreed() const {
    Communicator& comm = m_sim.comm();
    const bool asked = g_stop_requested || m_stop_asked;
    if (comm.size() == 1) return asked;
    return m_sim.step_count() % 50 == 0 && comm.any(asked);
  }

  void after_step() {
    const auto& out = m_config.output;
    const std::int64_t step = m_sim.step_count();
    for (BondBreakRecord& r : m_sim.take_bond_breaks()) {
      r.shear_strain = strain();
      (r.mode == 1 ? m_broken_tension : m_broken_shear) += 1;
      m_breaks.push_back(r);
    }
    const Measurement m = m_sim.measure_plates_only();
    switch (m_progress.stage) {
      case Stage::approach:
        if (m_sim.plate_forces().top_n.z > 0.5 * m_sim.servo().target_force_n) {
          m_progress.stage = Stage::compaction;
          TopPlateMotion motion = m_sim.motion();
          motion.vertical = VerticalControl::servo;
          m_sim.set_motion(motion);
          m_progress.chunk_start_step = step;
        }
        break;
      case Stage::compaction: compaction_step(m); break;
      case Stage::shear:
        if (strain() >= m_config.run.shear_strain) m_progress.stage = Stage::finished;
        break;
      case Stage::finished: break;
    }
    const bool row_now = out.timeseries_every_steps > 0 && step % out.timeseries_every_steps == 0;
    if (row_now) sample();
    const double strain_now = strain();
    // The state as a snapshot (gathered to rank 0: a collective, so every rank asks for it on
    // the same steps), made once a step for all that need it; dropped at the end of the step
    // unless a trigger's look-back holds it: no per-contact copy between samples otherwise.
    std::shared_ptr<const Snapshot> state;
    const auto state_now = [&]() -> const std::shared_ptr<const Snapshot>& {
      if (!state) state = std::make_shared<const Snapshot>(snapshot_of(m_sim, strain_now));
      return state;
    };
    if (m_config.analysis.every_steps > 0 && step % m_config.analysis.every_steps == 0) analyse(*state_now());
    if (m_progress.stage == Stage::shear && step > m_progress.shear_start_step &&
        periodic_snapshot_due(step, strain_now) && strain_now >= out.snapshot_from_strain)
      snapshot(*state_now());
    // (the rows of shear on the time series' grid: the closing row of a run is offered only there)
    if (row_now && !m_triggers.empty() && m_progress.stage >= Stage::shear && step > m_progress.shear_start_step)
      offer_to_triggers(state_now());
    m_previous_strain = strain_now;
    if (m_progress.stage == Stage::finished) {
      sample();
      if (out.snapshot_every_steps > 0 || out.snapshot_every_strain > 0) {
        m_progress.closing_snapshot_extra = m_last_snapshot_step != step;
        snapshot(*state_now());
      }
    }
    if (out.checkpoint_every_steps > 0 && step % out.checkpoint_every_steps == 0) {
      checkpoint();
      // Where the checkpoint stands, for `gouge campaign --list` and for anyone watching.
      write_status(m_dir, "running", step, strain());
    }
    if (step % 200 == 0) show_progress();
  }

  // Every snapshot_every_strain of strain (at the first step at or after each multiple:
  // the step whose strain is in a later multiple's interval than the previous step's), else
  // every snapshot_every_steps steps of shear.
  bool periodic_snapshot_due(std::int64_t step, double strain_now) const {
    const auto& out = m_config.output;
    if (out.snapshot_every_strain > 0)
      return std::floor(strain_now / out.snapshot_every_strain) >
             std::floor(m_previous_strain / out.snapshot_every_strain);
    return out.snapshot_every_steps > 0 &&
           (step - m_progress.shear_start_step) % out.snapshot_every_steps == 0;
  }

  void compaction_step(const Measurement& m) {
    const auto& load = m_config.loading;
    m_progress.chunk_sum_normal_top_pa += m.normal_stress_top_pa;
    m_progress.chunk_sum_normal_bottom_pa += m.normal_stress_bottom_pa;
    ++m_progress.chunk_samples;
    if (m_sim.step_count() - m_progress.chunk_start_step < load.compaction_chunk_steps) return;
    const double top = m_progress.chunk_sum_normal_top_pa / m_progress.chunk_samples;
    const double bottom = m_progress.chunk_sum_normal_bottom_pa / m_progress.chunk_samples;
    ++m_progress.compaction_chunks;
    m_progress.chunk_start_step = m_sim.step_count();
    m_progress.chunk_samples = 0;
    m_progress.chunk_sum_normal_top_pa = m_progress.chunk_sum_normal_bottom_pa = 0.0;
    const double target = load.normal_stress_pa;
    const bool converged = m_progress.compaction_chunks >= 3 &&
                           std::abs(top / target - 1.0) < load.compaction_tolerance &&
                           std::abs(bottom / target - 1.0) < load.compaction_tolerance;
    if (converged) {
      begin_shear();
      return;
    }
    if (m_progress.compaction_chunks * load.compaction_chunk_steps > load.compaction_max_steps)
      throw Error(fmt::format(
          "compaction did not reach the target normal stress {:.4g} Pa within {} steps "
          "(loading.compaction_max_steps): the plates carry {:.4g} Pa (top) and {:.4g} Pa "
          "(bottom). Raise loading.compaction_max_steps, loosen loading.compaction_tolerance, "
          "or stiffen the servo (smaller loading.servo_time_constant_steps)",
          target, load.compaction_max_steps, top, bottom));
  }

  void begin_shear() {
    m_progress.stage = Stage::shear;
    m_progress.shear_start_step = m_sim.step_count();
    m_progress.shear_start_thickness_m = m_sim.thickness_m();
    m_progress.shear_start_displacement_x_m = m_sim.top_plate_displacement_x_m();
    const auto& load = m_config.loading;
    double v = load.shear_velocity_m_per_s;
    if (v <= 0.0) {
      // I = gamma_dot d sqrt(rho / sigma), gamma_dot = V / H
      v = load.inertial_number * m_progress.shear_start_thickness_m /
          (m_sim.cell().mean_diameter_m *
           std::sqrt(m_config.material.density_kg_m3 / load.normal_stress_pa));
    }
    m_progress.shear_velocity_m_per_s = v;
    TopPlateMotion motion = m_sim.motion();
    motion.shear_velocity_m_per_s = v;
    m_sim.set_motion(motion);
    // config.toml now says the velocity too; written before the checkpoint, so that a resume
    // from a shear checkpoint always finds it (a rerun with it set gives the same bits).
    m_resolved.loading.shear_velocity_m_per_s = v;
    write_resolved_config(m_dir, m_resolved);
    if (m_config.output.snapshot_after_compaction) snapshot();
    checkpoint();
  }

  void sample() {
    const Measurement m = m_sim.measure();
    if (!std::isfinite(m.kinetic_energy_j) || !std::isfinite(m.normal_stress_top_pa))
      throw Error(fmt::format("the run went unstable at step {}: NaN in the state. Lower "
                              "run.timestep_safety or the plate velocities",
                              m_sim.step_count()));
    // 10 % of the shear-wave speed: nothing in a shear cell moves that fast unless it exploded.
    // Fast shear (I ~ 0.1 moves the plate at several % of it) is allowed 3 x the plate speed:
    // a grain struck by the rough plate leaves at up to (1 + e) times its speed.
    const double speed_limit =
        std::max(0.1 * std::sqrt(m_config.material.shear_modulus_pa / m_config.material.density_kg_m3),
                 3.0 * std::abs(m_sim.motion().shear_velocity_m_per_s));
    if (m.max_speed_m_per_s > speed_limit)
      throw Error(fmt::format(
          "the run went unstable at step {}: a particle moves at {:.3g} m/s (over 10 % of the "
          "shear-wave speed and 3 x the plate speed, {:.3g} m/s): the kinetic energy exploded. "
          "Lower run.timestep_safety (time step {:.3g} s) or the plate velocities",
          m_sim.step_count(), m.max_speed_m_per_s, speed_limit, m_sim.dt_s()));
    TimeseriesRow r{};
    r.step = m_sim.step_count();
    r.time_s = m_sim.time_s();
    r.stage = m_progress.stage == Stage::shear || m_progress.stage == Stage::finished ? "shear" : "compaction";
    r.shear_strain = strain();
    r.shear_stress_top_pa = m.shear_stress_top_pa;
    r.shear_stress_bottom_pa = m.shear_stress_bottom_pa;
    r.normal_stress_top_pa = m.normal_stress_top_pa;
    r.normal_stress_bottom_pa = m.normal_stress_bottom_pa;
    r.shear_stress_pa = 0.5 * (m.shear_stress_top_pa + m.shear_stress_bottom_pa);
    r.normal_stress_pa = 0.5 * (m.normal_stress_top_pa + m.normal_stress_bottom_pa);
    auto ratio = [](double a, double b) { return b != 0.0 ? a / b : 0.0; };
    r.friction_top = ratio(m.shear_stress_top_pa, m.normal_stress_top_pa);
    r.friction_bottom = ratio(m.shear_stress_bottom_pa, m.normal_stress_bottom_pa);
    r.friction = ratio(r.shear_stress_pa, r.normal_stress_pa);
    r.thickness_m = m.thickness_m;
    r.inertial_number = m.thickness_m > 0 ? m_sim.motion().shear_velocity_m_per_s / m.thickness_m *
                                                m_sim.cell().mean_diameter_m *
                                                std::sqrt(m_config.material.density_kg_m3 /
                                                          m_config.loading.normal_stress_pa)
                                          : 0.0;
    r.kinetic_energy_j = m.kinetic_energy_j;
    r.contacts = m.contacts;
    r.coordination = m_sim.gouge_count()
                         ? static_cast<double>(m.contacts + m.gouge_contacts) / m_sim.gouge_count()
                         : 0.0;
    r.intact_bonds = m_sim.bonds().intact_count();
    r.broken_bonds_tension = m_broken_tension;
    r.broken_bonds_shear = m_broken_shear;
    if (m_timeseries) m_timeseries->append(r);
    m_last_row = r;
    m_last_friction = r.friction;
    m_last_normal = r.normal_stress_pa;
  }

  void snapshot() { snapshot(snapshot_of(m_sim, strain())); }

  // Writes `s`, the state of this step (on rank 0; empty on the others).
  void snapshot(const Snapshot& s) {
    m_last_snapshot_step = m_sim.step_count();
    if (!is_root()) return;
    fs::create_directories(m_dir / "snapshots");
    write_snapshot_hdf5(m_dir / "snapshots" / snapshot_file_name(s.step), s);
    if (m_vtk) m_vtk->write(s);
  }

  // Every trigger sees the row just written; one that keeps the step gets the snapshot of this
  // step and the one steps_before() earlier (when the look-back holds it: not within that many
  // steps after the start of shear or a resume). The look-back then takes this step's state.
  void offer_to_triggers(const std::shared_ptr<const Snapshot>& now) {
    const std::int64_t step = m_sim.step_count();
    while (!m_recent.empty() && m_recent.front().first < step - m_keep_steps) m_recent.pop_front();
    for (const auto& trigger : m_triggers) {
      if (!trigger->keep(m_last_row)) continue;
      write_triggered(*now, step, trigger->name(), "at", step);
      const std::int64_t before = step - trigger->steps_before();
      for (const auto& [recent_step, recent] : m_recent)
        if (recent_step == before) write_triggered(*recent, before, trigger->name(), "before", step);
    }
    if (m_keep_steps > 0) m_recent.emplace_back(step, now);
  }

  // A triggered snapshot: the file (unless the step has one already: the same state) and its
  // row in triggered_snapshots.csv (rewritten whole, atomically).
  void write_triggered(const Snapshot& s, std::int64_t step, const std::string& trigger, const char* role,
                       std::int64_t event_step) {
    if (!is_root()) return;
    const std::string name = snapshot_file_name(step);
    fs::create_directories(m_dir / "snapshots");
    if (!fs::exists(m_dir / "snapshots" / name)) {
      write_snapshot_hdf5(m_dir / "snapshots" / name, s);
      if (m_vtk) m_vtk->write(s);
    }
    m_triggered += fmt::format("{},{},{},{},snapshots/{}\n", step, trigger, role, event_step, name);
    write_text_atomically(m_dir / kTriggeredSnapshotsFile, kTriggeredSnapshotsHeader + m_triggered);
  }

  // A resumed run keeps the rows of the events up to its checkpoint.
  void read_triggered_snapshots() {
    std::ifstream in(m_dir / kTriggeredSnapshotsFile);
    if (!in) return;
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      std::istringstream cells(line);
      std::string cell;
      for (int k = 0; k < 4; ++k) std::getline(cells, cell, ',');  // event_step: the 4th
      try {
        if (std::stoll(cell) <= m_sim.step_count()) m_triggered += line + "\n";
      } catch (const std::exception&) {
        throw Error(fmt::format("{}: a row whose event_step is not a number: '{}'",
                                (m_dir / kTriggeredSnapshotsFile).string(), line));
      }
    }
    // (rows of events after the checkpoint, from a run that stopped without one, go)
    write_text_atomically(m_dir / kTriggeredSnapshotsFile, kTriggeredSnapshotsHeader + m_triggered);
  }

  // One row of analysis_series.csv: the state analysed as `gouge analyze` analyses a snapshot
  // file (the same function, the same default options), on rank 0.
  void analyse(const Snapshot& s) {
    if (!m_series) return;
    m_series->append(analysis::analyze_snapshot(s, m_analysis_options));
  }

  // The .pvd collections list every snapshot of the run, also those before a resume.
  void open_vtk_series() {
    m_vtk.emplace(m_dir / "vtk", vtk::TimeAxis::shear_strain);
    if (!fs::exists(m_dir / "snapshots")) return;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(m_dir / "snapshots"))
      if (e.path().extension() == ".h5") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      const Snapshot s = read_snapshot_hdf5(f);
      if (s.step <= m_sim.step_count()) m_vtk->add_existing(s);
    }
  }

  void show_progress() {
    if (!is_root()) return;
    const double target = m_config.run.shear_strain;
    std::string text;
    double fraction = -1.0;
    if (m_progress.stage == Stage::shear) {
      fraction = std::min(1.0, strain() / target);
      text = fmt::format("shear  strain {:.3f}/{:.3f}  friction {:.3f}  sigma_n {:.2f} MPa", strain(),
                         target, m_last_friction, m_last_normal * 1e-6);
    } else {
      text = fmt::format("{}  sigma_top {:.2f}/{:.2f} MPa", stage_name(m_progress.stage),
                         m_sim.plate_forces().top_n.z / m_sim.area_m2() * 1e-6,
                         m_config.loading.normal_stress_pa * 1e-6);
    }
    const auto [steps_left, estimated] = steps_left_estimate();
    m_line.update(text, m_sim.step_count(), m_sim.particle_count(), steps_left, estimated);
    if (m_control.on_progress &&
        !m_control.on_progress({stage_name(m_progress.stage), m_sim.step_count(), strain(), fraction, text}))
      m_stop_asked = true;
  }

  // The steps still to go, and whether that is a rough guess. In shear: from the strain per
  // step (exact at constant plate speed). Before: the shear steps at the inertial number's
  // speed, strain x d sqrt(rho / sigma) / (I dt) (the layer's thickness cancels), after the
  // approach and compaction, guessed at 22 compaction chunks in all (what the om015 cell takes).
  std::pair<std::int64_t, bool> steps_left_estimate() const {
    const std::int64_t step = m_sim.step_count();
    const double target = m_config.run.shear_strain;
    const double dt = m_sim.dt_s();
    if (m_progress.stage == Stage::shear) {
      const double v = m_progress.shear_velocity_m_per_s, h = m_progress.shear_start_thickness_m;
      if (!(v > 0 && h > 0)) return {-1, false};
      return {static_cast<std::int64_t>(std::max(0.0, target - strain()) * h / (v * dt)), false};
    }
    const auto& load = m_config.loading;
    double shear_steps = -1.0;
    if (load.shear_velocity_m_per_s > 0) {
      shear_steps = target * m_sim.thickness_m() / (load.shear_velocity_m_per_s * dt);  // (an upper bound)
    } else if (load.inertial_number > 0) {
      shear_steps = target * m_sim.cell().mean_diameter_m *
                    std::sqrt(m_config.material.density_kg_m3 / load.normal_stress_pa) / (load.inertial_number * dt);
    }
    if (shear_steps < 0) return {-1, false};
    const double before_shear = std::max<double>(
        0.0, 22.0 * static_cast<double>(load.compaction_chunk_steps) - static_cast<double>(step));
    return {static_cast<std::int64_t>(before_shear + shear_steps), true};
  }

  const SimulationConfig& m_config;
  fs::path m_dir;
  Simulation m_sim;
  RunProgress m_progress;
  RunControl m_control;
  ProgressLine m_line;
  std::optional<TimeseriesWriter> m_timeseries;
  std::optional<vtk::SeriesWriter> m_vtk;
  const analysis::AnalysisOptions m_analysis_options{};  // gouge analyze's defaults
  std::optional<analysis::AnalysisSeriesWriter> m_series;  // analysis.every_steps > 0, rank 0
  std::vector<std::unique_ptr<SnapshotTrigger>> m_triggers;
  std::int64_t m_keep_steps = 0;  // the look-back of the triggers: the longest steps_before()
  std::deque<std::pair<std::int64_t, std::shared_ptr<const Snapshot>>> m_recent;  // step, state
  std::string m_triggered;        // the rows of triggered_snapshots.csv
  TimeseriesRow m_last_row{};     // the last row of timeseries.csv written
  double m_last_friction = 0.0, m_last_normal = 0.0;
  // breakable grains: every break so far (RUN_DIR/bond_breaks.h5), and their counts by mode
  std::vector<BondBreakRecord> m_breaks;
  std::int64_t m_broken_tension = 0, m_broken_shear = 0;

  // The checkpoint, after the breaks up to its step (so the file never lacks one it holds).
  void checkpoint() {
    if (with_bonds(m_config) && is_root()) write_bond_breaks(m_dir / kBondBreaksFile, m_breaks);
    if (m_timeseries) m_progress.timeseries = m_timeseries->mark();
    if (m_series) m_progress.analysis_series = m_series->mark();
    write_checkpoint(m_dir / "checkpoint.h5", m_sim, m_progress, config_to_toml(m_resolved));
  }
  double m_previous_strain = 0.0;  // strain() after the previous step (for snapshot_every_strain)
  std::int64_t m_last_snapshot_step = -1;
  bool m_stop_asked = false;       // by RunControl::on_progress
  SimulationConfig m_resolved;     // what config.toml says: m_config with the derived values
};

// RUN_DIR/.lock (core/folder_lock, docs/run-folder.md): one process writes in a run folder.
constexpr const char* kRunLockFile = kRunFolderLockFile;

// Taken by rank 0 for the run's whole life; throws naming the holder when another process has it.
FolderLock run_folder_lock(const fs::path& run_dir) {
  return FolderLock(run_dir, kRunLockFile, "another gouge run",
                    "let it end, or stop it (Ctrl-C or kill -TERM: it checkpoints), before running in this folder");
}

// (a lock file left by a run that ended counts as nothing)
bool folder_is_empty_or_absent(const fs::path& dir) {
  if (!fs::exists(dir)) return true;
  if (!fs::is_directory(dir)) return false;
  for (const auto& entry : fs::directory_iterator(dir))
    if (entry.path().filename() != kRunLockFile) return false;
  return true;
}

}  // namespace

void request_stop() { g_stop_requested = true; }

bool stop_was_requested() { return g_stop_requested; }

extern "C" void on_interrupt_signal(int) { request_stop(); }

void stop_on_interrupt_signals() {
  std::signal(SIGINT, on_interrupt_signal);
  std::signal(SIGTERM, on_interrupt_signal);
  // A batch system's warning before the time limit (Slurm: sbatch --signal=USR1@SECONDS).
  std::signal(SIGUSR1, on_interrupt_signal);
}

namespace {

// What a cell of breakable grains is made of, as it is built.
void print_aggregates(const ShearCell& cell) {
  std::map<std::int64_t, std::int64_t> per_grain;
  for (std::size_t p = 0; p < cell.gouge_count; ++p) ++per_grain[cell.particles.grain[p]];
  std::int64_t low = std::numeric_limits<std::int64_t>::max(), high = 0;
  for (const auto& [grain, count] : per_grain) {
    low = std::min(low, count);
    high = std::max(high, count);
  }
  const double grains = static_cast<double>(per_grain.size());
  fmt::print(stderr,
             "gouge run: {} breakable grains of {} particles ({:.1f} a grain, {} to {}), {} bonds: bonded "
             "coordination {:.2f}\n",
             per_grain.size(), cell.gouge_count, static_cast<double>(cell.gouge_count) / std::max(1.0, grains), low,
             high, cell.bonds.size(), 2.0 * static_cast<double>(cell.bonds.size()) / std::max<double>(1.0, static_cast<double>(cell.gouge_count)));
}

}  // namespace

RunSummary start_run(const SimulationConfig& config, const fs::path& run_dir,
                     const RunControl& control) {
  if (config.run.kind == RunKind::wall_compression) return start_wall_compression_run(config, run_dir, control);
  Communicator& comm = world_communicator();
  const auto not_empty = [&] {
    std::string state;
    try {
      if (fs::exists(run_dir / "run_status.json")) state = read_run_status(run_dir / "run_status.json").state;
    } catch (const Error&) {
    }
    if (state == "failed")
      return Error(run_dir.string() + " holds a run that failed (its run_status.json says why): remove the "
                   "folder to start it again, or choose another -o");
    return Error(run_dir.string() + " already exists and is not empty: choose another -o, or "
                 "continue the run in it with gouge run --resume " + run_dir.string());
  };
  std::optional<FolderLock> lock;
  // A folder another process is writing in is refused naming it (not just as "not empty").
  if (comm.is_root() && fs::exists(run_dir / kRunLockFile)) lock.emplace(run_folder_lock(run_dir));
  // every rank looks before rank 0 makes the folder (any() waits for all of them)
  if (comm.any(!folder_is_empty_or_absent(run_dir))) throw not_empty();
  // Everything that can fail on bad input happens before the folder is made.
  check_memory_fits(config, comm.size());
  const auto diameters = sample_diameters(config.psd, config.cell.particles, config.seed);
  ShearCell cell = build_shear_cell(config, diameters, psd_mean_diameter(config.psd));
  check_timestep_is_stable(config, cell);
  if (with_bonds(config) && comm.is_root() && control.progress) print_aggregates(cell);
  Simulation sim(config, std::move(cell), comm);
  TopPlateMotion approach;
  approach.vertical = VerticalControl::approach;
  approach.approach_velocity_m_per_s = config.loading.approach_velocity_m_per_s;
  sim.set_motion(approach);

  if (comm.is_root()) {
    // Locked before anything is written or could be removed: of two processes started on one
    // folder at once, the second stops here, leaving the first one's folder alone.
    fs::create_directories(run_dir);
    if (!lock) lock.emplace(run_folder_lock(run_dir));
    if (!folder_is_empty_or_absent(run_dir)) throw not_empty();  // (a run that ran meanwhile)
  }
  try {
    write_resolved_config(run_dir, resolved_config(config, sim));
    write_status(run_dir, "running", 0, 0.0);
    Runner runner(config, run_dir, std::move(sim), RunProgress{}, control);
    return runner.run(comm.is_root() ? std::optional(TimeseriesWriter::create(run_dir / "timeseries.csv", with_bonds(config)))
                                     : std::nullopt);
  } catch (const Error& e) {
    // A run that failed before its first checkpoint keeps its folder, with run_status.json
    // saying why (the error may name a file in it). (After one, the runner wrote it.)
    if (comm.is_root() && !fs::exists(run_dir / "checkpoint.h5")) {
      try {
        // (the runner says "failed" at the step itself when it got that far)
        if (!fs::exists(run_dir / "run_status.json") || read_run_status(run_dir / "run_status.json").state == "running")
          write_status(run_dir, dynamic_cast<const StorageError*>(&e) ? "stopped" : "failed", 0, 0.0, e.what());
      } catch (const Error&) {
        // (a full disk: the status stays "running" at step 0, which a campaign starts again)
      }
    }
    throw;
  }
}

RunSummary resume_run(const SimulationConfig& config, const fs::path& run_dir,
                      const RunControl& control) {
  if (config.run.kind == RunKind::wall_compression)
    throw Error(run_dir.string() + ": a wall_compression run keeps no checkpoint in this version: start it again");
  const fs::path checkpoint = run_dir / "checkpoint.h5";
  Communicator& comm = world_communicator();
  // Before the checkpoint is read: another process may be writing it (one before its first
  // checkpoint is named too, rather than as "no checkpoint").
  std::optional<FolderLock> lock;
  if (comm.is_root() && fs::exists(run_dir / kRunLockFile)) lock.emplace(run_folder_lock(run_dir));
  if (!fs::exists(checkpoint))
    throw Error(run_dir.string() + ": no checkpoint.h5 to resume from");
  if (comm.is_root() && !lock) lock.emplace(run_folder_lock(run_dir));
  // (every rank reads the same file: they all refuse alike)
  // (`config` may leave to be derived what the stored one holds derived: the two run the same)
  if (const std::string stored = read_checkpoint_run_config(checkpoint); !stored.empty())
    check_resume_configuration(
        config_to_toml(undo_derived_values(parse_config_text(stored, checkpoint.string()), config)), checkpoint,
        config_to_toml(config), run_dir / "config.toml");
  Simulation sim(config, read_checkpoint_cell(checkpoint), comm);
  RunProgress progress;
  read_checkpoint(checkpoint, sim, progress);
  const std::int64_t step = sim.step_count();
  const double strain_reached = shear_strain(sim, progress);
  // A finished run carried on to a larger strain (--set run.shear_strain): the state after
  // its last step is the one a longer run had there; only the closing row and snapshot go.
  const bool carried_on = progress.stage == Stage::finished && config.run.shear_strain > strain_reached;
  if (progress.stage == Stage::finished && !carried_on) {
    RunSummary s;
    s.state = "finished";
    s.nothing_to_do = true;
    s.steps = step;
    s.shear_strain = strain_reached;
    s.particles = sim.particle_count();
    return s;
  }
  if (carried_on) {
    progress.stage = Stage::shear;
    if (progress.closing_snapshot_extra && comm.is_root()) {
      std::error_code ignored;
      fs::remove(run_dir / "snapshots" / snapshot_file_name(step), ignored);
    }
    progress.closing_snapshot_extra = false;
  }
  if (comm.is_root()) write_resolved_config(run_dir, config);  // (with what --set changed)
  write_status(run_dir, "running", step, strain_reached);
  Runner runner(config, run_dir, std::move(sim), progress, control);
  return runner.run(comm.is_root() ? std::optional(TimeseriesWriter::resume(run_dir / "timeseries.csv",
                                                                            progress.timeseries, step,
                                                                            with_bonds(config), carried_on))
                                   : std::nullopt);
}

}  // namespace gouge
