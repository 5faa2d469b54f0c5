// gouge campaign: many runs from one campaign file, several at a time on this host or as a
// Slurm job array, resumable; then the paper's tables across them and a campaign page
// (docs/campaign.md).
#include <iostream>

#include "campaign/campaign.h"
#include "campaign/campaign_file.h"
#include "campaign/slurm_campaign.h"
#include "cli/commands.h"
#include "core/error.h"

namespace gouge::cli {

namespace {

struct CampaignArgs {
  std::string file, output;
  int jobs = 0, threads_per_job = 0;
  std::vector<std::string> only;
  std::int64_t stop_after_steps = -1;
  bool retry_failed = false, no_analysis = false, list = false;
  double progress_every_s = 60.0;
  std::string scheduler = "local", status_of;
  campaign::SlurmOptions slurm;
};

// Slurm's options given without --scheduler slurm are a mistake, not something to ignore.
void check_scheduler_options(const CLI::App& cmd, const CampaignArgs& a) {
  if (a.scheduler == "slurm") return;
  for (const char* name : {"--partition", "--time", "--account", "--ranks", "--sbatch-arg",
                           "--signal-before-limit", "--chain"})
    if (cmd.count(name) > 0)
      throw CLI::ValidationError(name, "only with --scheduler slurm");
}

void execute(const CLI::App& cmd, const CampaignArgs& a) {
  check_scheduler_options(cmd, a);
  if (!a.status_of.empty()) {
    const int status = campaign::show_slurm_status(a.status_of, a.file, std::cout);
    if (status != 0) throw CLI::RuntimeError(status);
    return;
  }
  if (a.file.empty()) throw CLI::RequiredError("file (the campaign file; only --status OUT goes without it)");
  const campaign::CampaignSpec spec = campaign::read_campaign_file(a.file);
  campaign::CampaignOptions o;
  if (!a.output.empty()) o.output = a.output;
  if (a.jobs > 0) o.jobs = a.jobs;
  if (a.threads_per_job > 0) o.threads_per_job = a.threads_per_job;
  o.only = a.only;
  o.stop_after_steps = a.stop_after_steps;
  o.retry_failed = a.retry_failed;
  o.analyse = !a.no_analysis;
  o.list_only = a.list;
  o.progress_every_s = a.progress_every_s;
  const int status = a.scheduler == "slurm" && !a.list ? campaign::submit_slurm_campaign(spec, o, a.slurm, std::cout)
                                                       : campaign::run_campaign(spec, o, std::cout);
  if (status != 0) throw CLI::RuntimeError(status);
}

}  // namespace

void add_campaign_command(CLI::App& app) {
  auto args = std::make_shared<CampaignArgs>();
  auto* cmd = app.add_subcommand(
      "campaign",
      "Run the runs of a campaign file (TOML: [campaign] options, one [[run]] per run with its "
      "config and --set overrides) several at a time as child `gouge run` processes, into "
      "OUT/runs/NAME. Resumable: run it again and finished runs are skipped, stopped or killed "
      "ones continue from their checkpoints; a failed run is reported and the others go on. "
      "Then analyses every finished run and writes the paper's Table 1, Table 2 and the data of "
      "Figs S1/S2 and 7/8 across the runs (OUT/*.csv, *.md, beside the paper's values) and "
      "OUT/campaign_report.html. Ctrl-C / SIGTERM stops the running runs with a checkpoint. "
      "--scheduler slurm submits the unfinished runs as one sbatch job array instead (one task "
      "per run) and returns; the same command again resubmits what did not finish, or writes "
      "the tables once all have; --status OUT shows where each run stands. "
      "Exit status: 0 all finished (slurm: or submitted, or still queued), 1 some run failed or "
      "is unfinished, 130 interrupted.");
  cmd->add_option("file", args->file, "campaign file (see docs/campaign.md, examples/campaign.toml)")
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", args->output, "campaign folder (default: campaign.output of the file, else its name)");
  cmd->add_option("-j,--jobs", args->jobs, "runs at the same time (default: campaign.jobs, else 1)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--threads-per-job,--threads", args->threads_per_job, "OpenMP threads of each run (of each MPI rank with --ranks; default: campaign.threads_per_job, else 1)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--only", args->only, "run only this run (repeatable); the tables still cover every finished run");
  cmd->add_option("--stop-after-steps", args->stop_after_steps, "every run started or resumed now checkpoints and stops after this many steps (for tests)");
  cmd->add_flag("--retry-failed", args->retry_failed, "start failed runs again from scratch (their folders are removed)");
  cmd->add_flag("--no-analysis", args->no_analysis, "only run; no analysis, tables or page");
  cmd->add_flag("--list", args->list, "print every run's state and exit");
  cmd->add_option("--progress-every", args->progress_every_s, "seconds between lines with the running runs' strain (default 60)");
  cmd->add_option("--scheduler", args->scheduler, "where the runs run: local (child processes here, the default) or slurm (one sbatch job array)")
      ->check(CLI::IsMember({"local", "slurm"}));
  cmd->add_option("--status", args->status_of, "show where each run of the Slurm campaign in this folder stands (pending, running, done, failed, with Slurm's state and exit code) and exit")
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--partition", args->slurm.partition, "slurm: sbatch --partition");
  cmd->add_option("--time", args->slurm.time_limit, "slurm: time limit of each task, as sbatch --time (HH:MM:SS, D-HH:MM:SS, ...)");
  cmd->add_option("--account", args->slurm.account, "slurm: sbatch --account");
  cmd->add_option("--ranks", args->slurm.ranks, "slurm: MPI ranks of each run (> 1: launched with srun --mpi=pmix; default 1)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--sbatch-arg", args->slurm.sbatch_args, "slurm: one more #SBATCH line of the script, e.g. --sbatch-arg=--mem=8G (repeatable)");
  cmd->add_option("--signal-before-limit", args->slurm.signal_before_limit_s, "slurm: seconds before the time limit at which each run checkpoints and stops (sbatch --signal=B:USR1@S; default 300)")
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--chain", args->slurm.chain, "slurm: also submit a job that runs this command again once the array has ended, this many times (for runs longer than the time limit)")
      ->check(CLI::NonNegativeNumber);
  cmd->callback([cmd, args] { execute(*cmd, *args); });
}

}  // namespace gouge::cli
