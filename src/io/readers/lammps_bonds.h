#pragma once
// LAMMPS's bonds of breakable grains (the BPM package; docs/readers.md, "Bonds of breakable
// grains"):
//   intact bonds: `dump local` of `compute property/local batom1 batom2 [btype]`, one frame a
//     step (the bonds present at that step; broken bonds, of type 0, are not listed);
//   broken bonds: the rows of `bond_style bpm/... store/local FIX N attributes` written by
//     `dump local N FILE f_FIX[1] f_FIX[2] ...`, with or without the dump's ITEM header lines
//     (`dump_modify write_header no`), the attributes id1 id2 time x y z x/ref y/ref z/ref in the
//     order the bond_style command listed them; `time` is the step the bond broke at, x y z the
//     centre of mass of the two atoms then.
// The dumps' column names (f_FIX[k], c_ID[k]) do not say which attribute each is: `columns`
// does (or the header, when dump_modify colname named them).
#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/bond_break.h"
#include "io/readers/foreign_bonds.h"

namespace gouge::readers {

// (step, intact bonds) of every frame. columns: batom1 batom2 btype or '-' (skip), one a column.
std::vector<std::pair<std::int64_t, ForeignBonds>> read_lammps_bond_dump(const std::filesystem::path& path,
                                                                         const std::vector<std::string>& columns);

// Every break the file records, in step order (loads unknown: NaN, mode 0; grain -1 until
// complete_break_records). columns: the store/local attributes, or '-' (skip).
std::vector<BondBreakRecord> read_lammps_broken_bonds(const std::filesystem::path& path,
                                                      const std::vector<std::string>& columns);

}  // namespace gouge::readers
