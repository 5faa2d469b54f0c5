#include "cli/input_rows_ledger.h"

#include <fmt/format.h>

#include <iostream>

#include "core/atomic_file.h"

namespace gouge::cli {

void InputRowsLedger::add(std::int64_t step, const ForeignSnapshotInfo& info) {
  m_csv += input_rows_csv_line(step, info);
  m_total += info.rows;
  ++m_snapshots;
  if (info.particle_step != step && info.particle_step >= 0) {
    std::cerr << fmt::format("note: the contacts of step {} ({}) are analysed with the particles of step {} ({}) "
                             "(--allow-step-mismatch): the geometry is not the one the forces came from\n",
                             step, info.contact_file.string(), info.particle_step, info.particle_file);
  }
}

void InputRowsLedger::write(const std::filesystem::path& run_dir) const {
  write_text_atomically(run_dir / "input_rows.csv", m_csv);
}

void InputRowsLedger::print_summary() const { std::cerr << input_rows_summary(m_total, m_snapshots) << "\n"; }

}  // namespace gouge::cli
