#pragma once
// `gouge campaign --scheduler slurm` and `gouge campaign --status OUT` (docs/campaign.md):
// the unfinished runs submitted as one sbatch job array, one task per run; the same command
// again resubmits what is neither done, failed in gouge, nor still queued or running, and once
// nothing is left analyses and tabulates exactly as the local mode does.
#include <filesystem>
#include <iosfwd>
#include <map>
#include <string>

#include "campaign/campaign.h"
#include "campaign/campaign_file.h"
#include "campaign/slurm_options.h"
#include "campaign/slurm_run_status.h"

namespace gouge::campaign {

// Exit status: 0 when a job was submitted, tasks are still queued or running, or every run has
// finished (tables written); 1 when nothing is left to submit or wait for and some run failed
// or is unfinished (the tables are written all the same). Throws gouge::Error when sbatch fails.
int submit_slurm_campaign(const CampaignSpec& spec, const CampaignOptions& options,
                          const SlurmOptions& slurm, std::ostream& out);

// Prints every run's status (from OUT/slurm/submissions.json, the run folders and Slurm).
// `campaign_file`: empty to take the one the record names. Exit status 0 when every run is
// done, 1 otherwise.
int show_slurm_status(const std::filesystem::path& folder, const std::filesystem::path& campaign_file,
                      std::ostream& out);

// Each run's status by name; runs never submitted are "not submitted". Without a record in
// the folder: empty.
std::map<std::string, SlurmRunStatus> slurm_run_statuses(const CampaignSpec& spec,
                                                         const std::filesystem::path& folder);

}  // namespace gouge::campaign
