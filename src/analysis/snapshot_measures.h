#pragma once
// The per-snapshot measures as named table cells: the one list that both `gouge analyze`'s
// per_snapshot.csv (between its time-series columns and the file name) and the in-run series
// of `gouge run` (RUN_DIR/analysis_series.csv, after step, time_s and shear_strain) take their
// columns from, so that a measure added here appears in both, formatted alike.
#include <string>
#include <vector>

#include "analysis/snapshot_analysis.h"

namespace gouge::analysis {

struct MeasureCell {
  std::string name;
  std::string text;  // empty where the measure does not exist (no F_c, no threshold)
};

// The measures of one analysed snapshot (after release_per_contact_data is fine: only the
// counts and per-snapshot numbers are read).
std::vector<MeasureCell> snapshot_measures(const SnapshotAnalysis& analysis);

// The names snapshot_measures gives for an analysis made with `options` (the thresholds name
// some of the columns), before any snapshot is analysed.
std::vector<std::string> snapshot_measure_names(const AnalysisOptions& options);

}  // namespace gouge::analysis
