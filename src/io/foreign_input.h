#pragma once
// Reading another code's run: which files, which format, which particles are the boundaries,
// which axes. read_foreign() turns it into gouge snapshots (core/snapshot.h), so that the
// analysis runs the same on a LIGGGHTS, LAMMPS, ESyS-Particle or MercuryDPM run as on gouge's.
// See docs/readers.md.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/bond_break.h"
#include "core/snapshot.h"
#include "io/readers/boundary_spec.h"
#include "io/readers/snapshot_assembly.h"

namespace gouge {

enum class ForeignFormat {
  liggghts,              // dump local of compute pair/gran/local
  lammps,                // dump local of compute pair/local + property/local
  esys_raw_with_id,      // ESyS-Particle InteractionFieldSaver RAW_WITH_ID
  esys_raw_with_pos_id,  // ... RAW_WITH_POS_ID
  esys_raw2,             // ... RAW2
  mercury,               // MercuryDPM .fstat + .data
  csv,                   // plain CSV tables
};

ForeignFormat parse_foreign_format(const std::string& name);  // "liggghts", "esys-raw2", ...
const char* foreign_format_name(ForeignFormat format);
std::string foreign_format_names();  // for help texts

struct ForeignInput {
  ForeignFormat format = ForeignFormat::liggghts;
  std::vector<std::filesystem::path> contact_files;   // one or more frames each
  std::vector<std::filesystem::path> particle_files;  // data file, atom dumps, checkpoints, ...
  // LIGGGHTS: the keywords of compute pair/gran/local; LAMMPS: the quantity of each column.
  std::vector<std::string> columns;
  std::string lammps_pair_style = "granular";
  readers::AssemblyOptions assembly;  // boundaries, axes, periodicity, box, time step
  double position_tolerance_m = 0.0;  // ESyS RAW2 position matching (0: automatic)
  // ESyS field-saver files are numbered n: step = first + n * interval. Not given: inferred
  // from the checkpoints' steps (reported through on_note), or an error when it cannot be.
  std::optional<std::array<std::int64_t, 2>> esys_steps;  // {first, interval}
  bool csv_native_walls = false;  // CSV j < 0 are -(w+1) of native wall numbers w
  // With one particle frame and contacts at other steps: use it anyway (approximate).
  bool allow_step_mismatch = false;
  // Breakable grains (docs/readers.md, "Bonds of breakable grains"). ESyS-Particle checkpoints
  // and LAMMPS data files list their intact bonds themselves; LAMMPS also: `dump local` files of
  // compute property/local batom1 batom2 (bond_files, bond_columns says what each column is),
  // and the broken bonds of `store/local` (broken_bond_files, broken_bond_columns: the
  // attributes, e.g. time id1 id2).
  std::vector<std::filesystem::path> bond_files, broken_bond_files;
  std::vector<std::string> bond_columns, broken_bond_columns;
  // Called once, before the first snapshot, with the run's bond breaks (step order) when its
  // frames list bonds or a broken-bond file is given: what RUN_DIR/bond_breaks.h5 holds for a
  // gouge run (their loads are unknown: NaN).
  std::function<void(const std::vector<BondBreakRecord>&)> on_bond_breaks;
  // Told what the reading inferred or assumed (a step mapping, a master file found beside the
  // workers), for the command to print.
  std::function<void(const std::string&)> on_note;
};

// What one snapshot was made of: the files, and what became of every contact row.
struct ForeignSnapshotInfo {
  std::filesystem::path contact_file;
  std::string particle_file;
  std::int64_t particle_step = -1;  // the step of the particle frame used (differs from the
                                    // snapshot's only with allow_step_mismatch)
  readers::AssemblyReport rows;
};

// Each snapshot, one at a time, with the contact file it came from: a long run need not fit
// in memory (the particle frames are read first; then one contact file at a time). The order
// is that of contact_files (expand_file_pattern's natural order, i.e. step order for dumps
// named by step), each file's frames by step. read_foreign collects them in step order.
void for_each_foreign_snapshot(
    const ForeignInput& input,
    const std::function<void(Snapshot&&, const ForeignSnapshotInfo& info)>& consume);
void for_each_foreign_snapshot(
    const ForeignInput& input,
    const std::function<void(Snapshot&&, const std::filesystem::path& contact_file)>& consume);
void for_each_foreign_snapshot(const ForeignInput& input,
                               const std::function<void(Snapshot&&)>& consume);
std::vector<Snapshot> read_foreign(const ForeignInput& input);

// Shell-style pattern ('dump/contacts_*.dump') -> matching files, in natural order
// (contacts_200 before contacts_1000). A name without wildcards is returned as is.
std::vector<std::filesystem::path> expand_file_pattern(const std::string& pattern);

// input_rows.csv: one line per snapshot saying what became of every contact row (docs/readers.md).
std::string input_rows_csv_header();
std::string input_rows_csv_line(std::int64_t step, const ForeignSnapshotInfo& info);
// One line for a person: the rows of all snapshots, by what became of them.
std::string input_rows_summary(const readers::AssemblyReport& total, std::size_t snapshots);

}  // namespace gouge
