#pragma once
// The report's numbers of a run of breakable grains (docs/report.md, "Breakable grains"): D and
// the fragment counts against strain (analysis/fragments.csv), the fragment sizes of a few
// snapshots with their fits (analysis/fragments/snapshot_<step>.csv), and the percolation
// measures at each network level (snapshots.jsonl's network_levels). The bonds broken come with
// the time series (its bond columns).
#include <filesystem>

#include <nlohmann/json.hpp>

#include "report/analysis_results.h"

namespace gouge {

// How many snapshots' fragment sizes the page gets: evenly spread from the first to the last.
inline constexpr std::size_t report_size_snapshots = 4;

// null for a run without fragments.csv and without network levels. Numbers rounded to
// `significant_digits`; a missing value is null. Throws gouge::Error naming a malformed file.
nlohmann::json breakage_block(const std::filesystem::path& run_dir, const AnalysisResults& analysis,
                              int significant_digits);

}  // namespace gouge
