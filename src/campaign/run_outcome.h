#pragma once
// What the campaign knows about one of its runs once it has run: its folder's state, its
// configuration (as given), Table 1's friction from timeseries.csv and the analysis summary.
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analysis/run_analysis.h"
#include "campaign/campaign_file.h"
#include "campaign/friction_statistics.h"
#include "campaign/run_folder_state.h"
#include "campaign/statement_measures.h"
#include "core/simulation_config.h"

namespace gouge::campaign {

struct LastSnapshot {
  double shear_strain = NAN, F_c_rel = NAN, K_plus_1 = NAN;
  std::vector<std::pair<std::string, unsigned>> spanning_clusters;  // per named threshold
};

struct RunOutcome {
  CampaignRun run;
  std::filesystem::path dir;
  RunFolderState state;
  std::string action;  // what this invocation did: started, resumed, skipped, ...
  std::optional<SimulationConfig> config;
  std::optional<FrictionStatistics> friction;
  std::optional<analysis::Table2Row> table2;
  double strain_increment = NAN;  // median shear strain between consecutive analysed snapshots
  std::optional<LastSnapshot> last_snapshot;
  std::optional<StatementMeasures> statements;
  std::string error;              // why some of the above is missing
};

// Reads the configuration and the friction of a finished run and analyses its snapshots
// (analyze_run + write_run_files into RUN_DIR/analysis/). Errors land in outcome.error.
void collect_outcome(RunOutcome& outcome, double steady_state_strain, int analysis_threads);

}  // namespace gouge::campaign
