#pragma once
// Splitting against abrasion (docs/analysis.md, "Fragments"): a grain that broke into several
// fragments was split when its largest daughter holds at most `abrasion_ratio` of its mass,
// else abraded (chipped at its surface), after Mair & Abe (2011).
#include <cmath>
#include <cstddef>

#include "analysis/fragments.h"

namespace gouge::analysis {

struct GrainBreakage {
  std::size_t grains = 0;         // parent grains (grain id >= 0) in the snapshot
  std::size_t broken_grains = 0;  // those in more than one fragment
  std::size_t splitting = 0;      // broken, largest daughter / parent mass <= abrasion_ratio
  std::size_t abrasion = 0;       // broken, above it
  double splitting_share = NAN;   // splitting / broken_grains (NaN: none broke)
};

// A grain's mass is that of its fragments (the fragments whose parent it is).
GrainBreakage grain_breakage(const FragmentSet& set, double abrasion_ratio);

}  // namespace gouge::analysis
