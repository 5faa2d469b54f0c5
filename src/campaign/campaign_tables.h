#pragma once
// The tables across a campaign's runs, each beside the paper's value for the same row
// (docs/campaign.md): Table 1 (conditions, friction), Table 2 (percolation measures), the data
// of Figs S1 and S2 (K+1, F_c, F_mean, F_max against normal stress for both grain sizes) and
// of Figs 7 and 8 (F_c/F_max at strain 1 of the gaussian / power-law pair), and what each run
// says about the paper's statements (statements: cluster shapes, F_c > F_mean, friction drops).
#include <filesystem>
#include <string>
#include <vector>

#include "campaign/paper_tables.h"
#include "campaign/run_outcome.h"
#include "campaign/text_table.h"

namespace gouge::campaign {

struct CampaignTables {
  TextTable table1, table2, figs_s1_s2, figs_7_8, statements;
};

// `paper` may be null (no paper columns are filled then).
CampaignTables campaign_tables(const std::vector<RunOutcome>& runs, const PaperTables* paper,
                               double steady_state_strain);

// OUT/table1.{csv,md}, table2.{csv,md}, figs_s1_s2.{csv,md}, figs_7_8.{csv,md},
// statements.{csv,md}.
void write_campaign_tables(const std::filesystem::path& out, const CampaignTables& tables,
                           double steady_state_strain);

}  // namespace gouge::campaign
