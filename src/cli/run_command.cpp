// gouge run: simulate a shear cell into a run folder.
#include <cstdlib>
#include <fmt/format.h>
#include <omp.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "cli/commands.h"
#include "core/error.h"
#include "engine/communicator.h"
#include "engine/resume_configuration.h"
#include "engine/shear_cell_run.h"
#include "io/config_schema.h"
#include "io/config_toml.h"

namespace gouge::cli {

namespace fs = std::filesystem;

namespace {

struct RunArgs {
  std::string config;
  std::string output;
  std::string resume;
  std::vector<std::string> overrides;
  std::vector<std::string> allow_implausible;  // --allow-implausible KEY
  int threads = 0;
  std::int64_t stop_after_steps = -1;
  bool quiet = false;
  bool print_reference = false;
  bool print_default = false;
};

fs::path free_default_folder() {
  fs::path p = "gouge_run";
  for (int k = 2; fs::exists(p) && !fs::is_empty(p); ++k) p = fmt::format("gouge_run_{}", k);
  return p;
}

// --threads, else run.threads, else OMP_NUM_THREADS, else the cores shared among the ranks on
// this node (mpirun says how many there are), else all cores.
void set_threads(int from_command_line, const SimulationConfig& config) {
  if (from_command_line > 0) omp_set_num_threads(from_command_line);
  else if (config.run.threads > 0) omp_set_num_threads(config.run.threads);
  else if (!std::getenv("OMP_NUM_THREADS")) {
    for (const char* v : {"OMPI_COMM_WORLD_LOCAL_SIZE", "SLURM_NTASKS_PER_NODE", "MPI_LOCALNRANKS"}) {
      if (const char* ranks = std::getenv(v); ranks && std::atoi(ranks) > 1) {
        omp_set_num_threads(std::max(1, omp_get_num_procs() / std::atoi(ranks)));
        break;
      }
    }
  }
}

void execute(const RunArgs& a) {
  if (a.print_reference) { std::cout << config_reference_markdown(); return; }
  std::vector<std::string> overrides = a.overrides;
  for (const auto& key : a.allow_implausible) overrides.push_back(fmt::format("{}={}", kAllowImplausibleKey, key));
  if (a.print_default) { std::cout << config_to_toml(parse_config_text("", "<default>", overrides)); return; }
  stop_on_interrupt_signals();
  RunControl control;
  control.progress = !a.quiet;
  control.stop_after_steps = a.stop_after_steps;
  RunSummary summary;
  fs::path dir;
  if (!a.resume.empty()) {
    dir = a.resume;
    if (!a.config.empty())
      throw UsageError("--resume continues with the configuration stored in " + dir.string() +
                       "/config.toml: give no CONFIG with it");
    for (const auto& o : a.overrides)
      if (const std::string key = o.substr(0, o.find('=')); !may_change_on_resume(key))
        throw UsageError("--set " + key + " with --resume: a resume continues the run as it was set up; "
                         "only run.shear_strain (to carry it on), run.threads, run.balance_bricks and the "
                         "output.*, analysis.* and checks.* keys may change");
    const SimulationConfig config = parse_config_toml(dir / "config.toml", overrides);
    set_threads(a.threads, config);
    summary = resume_run(config, dir, control);
  } else {
    const SimulationConfig config = load_config(a.config, overrides);
    dir = a.output.empty() ? free_default_folder() : fs::path(a.output);
    {  // on several ranks, rank 0's choice (the others would see its folder and pick the next)
      const std::string chosen = dir.string();
      const Bytes b = world_communicator().broadcast_from_root(Bytes(
          reinterpret_cast<const std::byte*>(chosen.data()),
          reinterpret_cast<const std::byte*>(chosen.data()) + chosen.size()));
      dir = std::string(reinterpret_cast<const char*>(b.data()), b.size());
    }
    set_threads(a.threads, config);
    if (!a.quiet && world_communicator().is_root()) std::cerr << "gouge run: writing " << dir.string() << "\n";
    summary = start_run(config, dir, control);
  }
  if (summary.nothing_to_do && world_communicator().is_root())
    std::cerr << fmt::format("gouge run: {} finished at shear strain {:.4f} (run.shear_strain): nothing to do; "
                             "carry it on with gouge run --resume {} --set run.shear_strain=LARGER\n",
                             dir.string(), summary.shear_strain, dir.string());
  if (world_communicator().is_root())
    std::cout << fmt::format("{} {} steps={} shear_strain={:.4f} particle_steps_per_s={:.4g}\n",
                           summary.state, dir.string(), summary.steps, summary.shear_strain,
                           summary.particle_steps_per_second);
  if (summary.state == "finished" && !summary.nothing_to_do && !a.quiet && world_communicator().is_root())
    std::cerr << fmt::format("gouge run: next: gouge analyze {0} && gouge report {0} (and gouge figures {0})\n",
                             dir.string());
  if (summary.interrupted) throw CLI::RuntimeError(kExitInterrupted);
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand(
      "run",
      "Simulate a sheared granular layer: loose packing between rough plates, servo compaction "
      "to the target normal stress, then shear at a constant plate velocity (the one that gives "
      "loading.inertial_number, unless loading.shear_velocity_m_per_s is set). Writes a run folder "
      "(config.toml, timeseries.csv, snapshots/, checkpoint.h5). Without CONFIG, runs the "
      "built-in default (the paper's om015 cell: gaussian d = 500 +- 44 um, 15 MPa, I = 1e-3). "
      "The progress line's particle-steps/s is the rate since its previous line, the closing "
      "line's particle_steps_per_s that of the whole call (compaction and output included). "
      "Exit status: 0 finished or stopped by --stop-after-steps, 1 error, 2 usage error, "
      "130 stopped by Ctrl-C / SIGTERM (resumable).");
  cmd->add_option("config", args->config, "TOML configuration file (keys: gouge run --print-config-reference)")
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", args->output, "run folder to create (default: ./gouge_run, or the next free gouge_run_N)");
  cmd->add_option("--set", args->overrides, "override a key: --set loading.normal_stress_pa=30e6 (repeatable)");
  cmd->add_option("--allow-implausible", args->allow_implausible,
                  "accept this key's value outside its plausible range (a value far from any real one, "
                  "e.g. loading.normal_stress_pa=15, is refused as a likely unit slip); the same as "
                  "--set checks.allow_implausible=KEY (repeatable)")
      ->allow_extra_args(false);  // one KEY each: `--allow-implausible KEY CONFIG` keeps CONFIG
  cmd->add_option("--resume", args->resume, "continue the stopped or killed run in this folder from its checkpoint; "
                  "with --set run.shear_strain=S, carry a finished run on to strain S (the same bits as a run "
                  "set to S from the start)")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--threads", args->threads, "OpenMP threads (default: run.threads, else all cores); results are the same bits for any count")
      ->check(CLI::Range(0, 65536));
  cmd->add_flag("-q,--quiet", args->quiet, "no progress line");
  cmd->add_option("--stop-after-steps", args->stop_after_steps,
                  "checkpoint and stop after this many steps of this call (state \"stopped\"; "
                  "continue with --resume): for tests and for splitting a long run");
  cmd->add_flag("--print-config-reference", args->print_reference, "print every configuration key with its unit, default and meaning (Markdown), and exit");
  cmd->add_flag("--print-default-config", args->print_default, "print the resolved default configuration as TOML (with --set applied), and exit");
  cmd->callback([args] { execute(*args); });
}

}  // namespace gouge::cli
