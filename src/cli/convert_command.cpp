// `gouge convert`: another code's dumps -> a gouge run folder (snapshots/, timeseries.csv), so
// that `gouge analyze` and `gouge report` work on a LIGGGHTS, LAMMPS, ESyS-Particle or MercuryDPM
// run. Formats and options (shared with `gouge analyze --format`): docs/readers.md.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <memory>

#include "cli/commands.h"
#include "cli/foreign_input_options.h"
#include "cli/input_rows_ledger.h"
#include "core/atomic_file.h"
#include "io/foreign_input.h"
#include "io/readers/plate_force_file.h"
#include "io/snapshot_hdf5.h"

namespace gouge::cli {
namespace {

struct ConvertOptions {
  ForeignInputOptions input;
  std::string run_dir;
};

void run_convert(const ConvertOptions& o) {
  ForeignInput in = foreign_input_of_command_line(o.input);
  const std::filesystem::path run = o.run_dir;
  const std::filesystem::path snapshots = run / "snapshots";
  std::filesystem::create_directories(snapshots);
  in.on_bond_breaks = [&](const std::vector<BondBreakRecord>& breaks) { write_foreign_bond_breaks(run, breaks, in); };
  const std::vector<TimeseriesRow> series = read_plate_forces(o.input);
  std::size_t count = 0, contacts = 0;
  InputRowsLedger ledger;
  for_each_foreign_snapshot(in, [&](Snapshot&& s, const ForeignSnapshotInfo& info) {
    ledger.add(s.step, info);
    join_plate_strain(s, series);
    const auto path = snapshots / snapshot_file_name(s.step);
    write_snapshot_hdf5(path, s);
    ++count;
    contacts += s.contacts.size();
    std::cout << fmt::format("step {:>10}  {:>7} particles  {:>8} contacts  -> {}\n", s.step,
                             s.particles.size(), s.contacts.size(), path.string());
  });
  if (!series.empty()) write_text_atomically(run / "timeseries.csv", readers::timeseries_csv_text(series));
  ledger.write(run);
  ledger.print_summary();
  std::cout << fmt::format("converted {} snapshot(s), {} contacts, from {} into {}{}\n", count,
                           contacts, foreign_format_name(in.format), run.string(),
                           series.empty() ? "" : fmt::format(" (+ timeseries.csv, {} rows)", series.size()));
  std::cout << fmt::format("what became of every contact row: {}\n", (run / "input_rows.csv").string());
}

}  // namespace

void add_convert_command(CLI::App& app) {
  auto opts = std::make_shared<ConvertOptions>();
  auto* cmd = app.add_subcommand(
      "convert",
      "Convert another code's dumps into a gouge run folder (RUN_DIR/snapshots/*.h5 and, with\n"
      "--plate-forces, timeseries.csv), so that `gouge analyze RUN_DIR` and `gouge report RUN_DIR`\n"
      "work on a LIGGGHTS, LAMMPS, ESyS-Particle or MercuryDPM run. See docs/readers.md.\n"
      "Example: gouge convert --format liggghts --contacts 'dump/contacts_*.dump' --columns\n"
      "  'id force contactPoint' --particles atoms.dump --plate-types 2 -o RUN_DIR\n"
      "(`gouge analyze --format ...` takes the same options and analyses in one command.)");
  opts->input.format = "liggghts";  // convert's default format
  const ForeignInputOptionSet set = add_foreign_input_options(cmd, opts->input);
  set.contacts->required();
  set.particles->required();
  cmd->add_option("-o,--output", opts->run_dir, "the run folder to write")->required();
  cmd->callback([opts] { run_convert(*opts); });
}

}  // namespace gouge::cli
