#pragma once
// The bonds of breakable grains as another code wrote them (docs/readers.md, "Bonds of
// breakable grains"): the intact bonds of one frame (an ESyS-Particle checkpoint's bonded
// groups, a LAMMPS data file's Bonds section or a `dump local` of `compute property/local
// batom1 batom2`), and what follows from a run's frames taken together: each bond's grain
// (the connected component of the first frame's bonds it belongs to) and the bonds that broke
// between two frames, as the same records gouge's own runs write (core/bond_break.h).
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/bond_break.h"

namespace gouge::readers {

struct ForeignParticles;

struct ForeignBonds {
  std::vector<std::int64_t> id_i, id_j;
  std::vector<std::int64_t> grain;     // filled by attach_bond_history (-1: unknown)
  std::size_t size() const { return id_i.size(); }
  // Where bond k was read, "file:line" (messages).
  std::string where(std::size_t k) const;
  // The bonds add()ed from now on come from the file `name`.
  void from_file(std::string name) { m_files.push_back({size(), std::move(name)}); }
  void add(std::int64_t i, std::int64_t j, std::size_t at_line) {
    id_i.push_back(i);
    id_j.push_back(j);
    m_line.push_back(at_line);
  }
  // A copy of bond k of `other` (its place in the files too).
  void add_from(const ForeignBonds& other, std::size_t k);

 private:
  struct FileStart {
    std::size_t first_bond;
    std::string name;
  };
  std::vector<FileStart> m_files;   // the bonds from first_bond on came from name
  std::vector<std::size_t> m_line;  // the file line of each bond
};

// Frames in step order, those with bonds giving the intact bonds at their step. Checks that
// every bond names two particles of its frame (an error naming the bond's file and line
// otherwise) and that no bond is listed twice; numbers the grains 0, 1, ... as the connected
// components of the first frame's bonds (in the order of their smallest particle id) and gives
// every bond the grain of its particles there; returns the bonds of each frame missing from
// the next frame with bonds, as breaks at the later frame's step, with the midpoint and bond
// vector of the earlier frame (minimum image) and unknown loads (NaN, mode 0).
std::vector<BondBreakRecord> attach_bond_history(std::vector<ForeignParticles>& frames);

// LAMMPS: each frame without bonds after the first frame with bonds gets that frame's bonds
// less those `breaks` (a `fix store/local` dump) names at or before its step.
void fill_bonds_from_breaks(std::vector<ForeignParticles>& frames, const std::vector<BondBreakRecord>& breaks);

// The records of a break file completed by what the frames tell (attach_bond_history's records
// `from_frames`, and the frames): each break's grain, and where the file gave no position, the
// midpoint and bond vector of the last frame in which the bond was intact.
void complete_break_records(std::vector<BondBreakRecord>& breaks, const std::vector<BondBreakRecord>& from_frames,
                            const std::vector<ForeignParticles>& frames);

}  // namespace gouge::readers
