#pragma once
// The options that say how to read another code's run (--format, --contacts, --particles,
// --columns, the boundaries, axes, box, --plate-forces, ...). `gouge convert` and `gouge analyze
// --format` both add them from here, so the two read the same files the same way.
// docs/readers.md.
#include <CLI/CLI.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "core/snapshot.h"
#include "core/snapshot_file_name.h"  // snapshot_file_name, for the converted snapshots
#include "io/foreign_input.h"
#include "io/timeseries_csv.h"

namespace gouge::cli {

struct ForeignInputOptions {
  std::string format;  // empty: not given (gouge analyze then reads gouge snapshots)
  std::vector<std::string> contacts, particles;
  std::string columns, pair_style = "granular";
  std::vector<std::string> bonds, broken_bonds;  // LAMMPS breakable grains
  std::string bond_columns, broken_bond_columns;
  std::string plate_types, top_types, bottom_types, top_ids, bottom_ids, top_walls, bottom_walls;
  std::string shear_axis = "x", normal_axis = "z", periodic;
  std::vector<double> box;
  double timestep_s = 0.0;
  std::string esys_steps;
  double position_tolerance_m = 0.0;
  bool allow_step_mismatch = false, csv_native_walls = false, drop_untouching_forces = false;
  std::string plate_forces, plate_force_columns;
  std::string plate_positions, plate_force_steps, esys_wall_order = "bottom,top";  // ESyS wall series
};

// What add_foreign_input_options added, for a command to make some required or to check them.
struct ForeignInputOptionSet {
  CLI::Option* format = nullptr;
  CLI::Option* contacts = nullptr;
  CLI::Option* particles = nullptr;
  std::vector<CLI::Option*> all;  // every option added, --format first
};

// Adds the options to `cmd` in the "Foreign input" group, writing into `options` (which must
// outlive the parse). A non-empty options.format is shown as the default.
ForeignInputOptionSet add_foreign_input_options(CLI::App* cmd, ForeignInputOptions& options);

// Checks the options and expands the file patterns. Throws gouge::Error naming the option.
ForeignInput to_foreign_input(const ForeignInputOptions& options);
// The same for `gouge convert` and `gouge analyze --format`: every mistake it finds is in the
// command line (an option missing or malformed, a pattern that matches no file), so it throws
// cli::UsageError (exit status 2).
ForeignInput foreign_input_of_command_line(const ForeignInputOptions& options);

// The --plate-forces series as timeseries.csv rows (none without --plate-forces).
std::vector<TimeseriesRow> read_plate_forces(const ForeignInputOptions& options);

// RUN_DIR/bond_breaks.h5 of another code's breakable grains (ForeignInput::on_bond_breaks),
// the breaks' times from --timestep when the files do not give them.
void write_foreign_bond_breaks(const std::filesystem::path& run_dir, std::vector<BondBreakRecord> breaks,
                               const ForeignInput& input);

// Gives `snapshot` the shear strain of the series at its step, when the series covers it.
void join_plate_strain(Snapshot& snapshot, const std::vector<TimeseriesRow>& series);

}  // namespace gouge::cli
