#pragma once
// RUN_DIR/analysis_series.csv (docs/run-folder.md): the per-snapshot measures of `gouge analyze`
// taken during the run, one row per sample: step, time_s, shear_strain, then the columns of
// analysis/snapshot_measures (those of per_snapshot.csv, formatted alike). Appended as it goes,
// with a mark (bytes, CRC-32, last row) that the checkpoint keeps, as timeseries.csv does, so
// that a resume continues the file with the same bytes.
#include <cstdint>
#include <filesystem>
#include <string>

#include "analysis/snapshot_analysis.h"
#include "core/output_file.h"
#include "io/timeseries_csv.h"

namespace gouge::analysis {

constexpr const char* kAnalysisSeriesFile = "analysis_series.csv";

// The header line (with its newline) for an analysis made with `options`.
std::string analysis_series_header(const AnalysisOptions& options);

class AnalysisSeriesWriter {
 public:
  // Creates the file with its header (truncating).
  static AnalysisSeriesWriter create(const std::filesystem::path& path, const AnalysisOptions& options);
  // Continues after the rows a checkpoint's `mark` covers, cutting off any written after it;
  // throws naming the file when it holds fewer bytes or other ones. A mark of unknown size (a
  // checkpoint without one): the rows with step <= keep_up_to_step are kept, after a header
  // that must be this version's (a missing file starts again with the header).
  static AnalysisSeriesWriter resume(const std::filesystem::path& path, const TimeseriesMark& mark,
                                     std::int64_t keep_up_to_step, const AnalysisOptions& options);
  // One row, written whole or not at all (a failed write cuts the file back and throws
  // StorageError).
  void append(const SnapshotAnalysis& analysis);
  const TimeseriesMark& mark() const { return m_mark; }

 private:
  AnalysisSeriesWriter(const std::filesystem::path& path, const TimeseriesMark& mark);
  OutputFile m_out;
  TimeseriesMark m_mark;
};

}  // namespace gouge::analysis
