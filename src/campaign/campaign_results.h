#pragma once
// The end of every `gouge campaign` invocation that has nothing (more) to wait for, whether its
// runs ran here or through a batch system: campaign_status.json, the analysis of every finished
// run, the paper's tables and the page across all runs, and the summary lines.
#include <filesystem>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

#include "campaign/campaign_file.h"
#include "campaign/paper_tables.h"
#include "campaign/run_folder_state.h"
#include "campaign/run_plan.h"

namespace gouge::campaign {

// Every run's folder state, by run name.
std::map<std::string, RunFolderState> run_folder_states(const CampaignSpec& spec,
                                                        const std::filesystem::path& folder);

// OUT/campaign_status.json: per planned run its state, what this invocation did, wall time and
// message (docs/campaign.md).
void write_campaign_status(const std::filesystem::path& folder, const std::vector<Planned>& plans,
                           const std::map<std::string, RunFolderState>& states);

// Writes campaign_status.json, then (with analyse) analyses every finished run and writes the
// tables and the page, then prints which runs are not finished. Returns 0 when every run has
// finished (and was analysed), 1 otherwise.
int finish_campaign(const CampaignSpec& spec, const std::filesystem::path& folder,
                    const std::vector<Planned>& plans, const PaperTables* paper, bool analyse,
                    int analysis_threads, std::ostream& out);

}  // namespace gouge::campaign
