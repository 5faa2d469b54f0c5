// gouge campaign: many runs from one campaign file, several at a time, resumable; then the
// paper's tables across them and a campaign page (docs/campaign.md).
#include <iostream>

#include "campaign/campaign.h"
#include "campaign/campaign_file.h"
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
};

void execute(const CampaignArgs& a) {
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
  const int status = campaign::run_campaign(spec, o, std::cout);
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
      "Exit status: 0 all finished, 1 some run failed or is unfinished, 130 interrupted.");
  cmd->add_option("file", args->file, "campaign file (see docs/campaign.md, examples/campaign.toml)")->required();
  cmd->add_option("-o,--output", args->output, "campaign folder (default: campaign.output of the file, else its name)");
  cmd->add_option("-j,--jobs", args->jobs, "runs at the same time (default: campaign.jobs, else 1)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--threads-per-job", args->threads_per_job, "OpenMP threads of each run (default: campaign.threads_per_job, else 1)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--only", args->only, "run only this run (repeatable); the tables still cover every finished run");
  cmd->add_option("--stop-after-steps", args->stop_after_steps, "every run started or resumed now checkpoints and stops after this many steps (for tests)");
  cmd->add_flag("--retry-failed", args->retry_failed, "start failed runs again from scratch (their folders are removed)");
  cmd->add_flag("--no-analysis", args->no_analysis, "only run; no analysis, tables or page");
  cmd->add_flag("--list", args->list, "print every run's state and exit");
  cmd->add_option("--progress-every", args->progress_every_s, "seconds between lines with the running runs' strain (default 60)");
  cmd->callback([args] { execute(*args); });
}

}  // namespace gouge::cli
