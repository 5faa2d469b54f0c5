#pragma once
// The run analysis of snapshots that arrive one at a time, e.g. another code's dumps read as a
// stream (`gouge analyze --format ...`): the same records, files and summary as
// analyze_snapshots, holding at most one batch of snapshots in memory. Snapshots are analysed
// a batch (one per thread) at a time, in parallel; the result does not depend on the batch size.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "analysis/run_analysis.h"

namespace gouge::analysis {

class StreamedRunAnalysis {
 public:
  // network_dir: where network/snapshot_<step>.json files go (none when not given).
  StreamedRunAnalysis(std::optional<FrictionSeries> timeseries, RunOptions options,
                      std::optional<std::filesystem::path> network_dir);

  // Takes one snapshot; `name` is its "file" in the outputs and in messages. Analyses the
  // batch when it is full (errors of a snapshot surface here or in finish()).
  void add(std::string name, Snapshot&& snapshot);
  std::size_t added() const { return m_added; }

  // Analyses what is left and returns the run in step order.
  RunAnalysis finish(const std::string& run_name);

 private:
  void analyze_batch();

  std::optional<FrictionSeries> m_timeseries;
  RunOptions m_options;
  std::optional<std::filesystem::path> m_network_dir;
  std::size_t m_batch_size = 1;
  std::vector<std::pair<std::string, Snapshot>> m_batch;
  std::vector<AnalysedSnapshot> m_analysed;
  std::size_t m_added = 0;
};

}  // namespace gouge::analysis
