#pragma once
// JSON forms of a snapshot's analysis (docs/analysis-files.md): the full object of
// snapshots.jsonl and `gouge analyze --json`, and the network file of the 3D view.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/snapshot_analysis.h"
#include "analysis/friction_series.h"

namespace gouge::analysis {

inline constexpr int percolation_curve_samples = 401;

// Needs the per-contact data (call before release_per_contact_data).
nlohmann::json snapshot_json(const SnapshotAnalysis& analysis,
                             const std::optional<FrictionSample>& timeseries,
                             const std::string& file);

// network/snapshot_<step>.json; needs the per-contact data and the snapshot it came from.
std::string network_json(const Snapshot& snapshot, const SnapshotAnalysis& analysis,
                         std::size_t max_contacts);

// A number of the network file: printf's "%.7g" ("null" for NaN or infinity) written to text
// (room for 32 chars); returns its length.
std::size_t compact_number(char* text, double x);

// NaN as JSON null.
nlohmann::json number_or_null(double x);

}  // namespace gouge::analysis
