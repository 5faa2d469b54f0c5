#pragma once
// What became of every contact row that `gouge convert` and `gouge analyze --format` read: each
// snapshot's counts by reason (input_rows.csv in the run folder), and a one-line total on
// stderr, so that no row is dropped without a word (docs/readers.md).
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "io/foreign_input.h"

namespace gouge::cli {

class InputRowsLedger {
 public:
  // Records one snapshot; says on stderr when its particles are of another step.
  void add(std::int64_t step, const ForeignSnapshotInfo& info);
  // RUN_DIR/input_rows.csv, written to a temporary name and renamed.
  void write(const std::filesystem::path& run_dir) const;
  // The total on stderr (stdout may be --json lines).
  void print_summary() const;

 private:
  std::string m_csv = input_rows_csv_header();
  readers::AssemblyReport m_total;
  std::size_t m_snapshots = 0;
};

}  // namespace gouge::cli
