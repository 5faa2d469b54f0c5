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
  // ESyS-Particle's measure: the new surface of the split grains over that of all broken
  // grains, each bond broken up to the snapshot's step counting (pi/4) rbar^2, rbar the mean
  // of its two radii (NaN without the breaks, or none in a broken grain).
  double splitting_area_share = NAN;
};

// A grain's mass is that of its fragments (the fragments whose parent it is). With the
// snapshot and the run's breaks, also the area share.
GrainBreakage grain_breakage(const FragmentSet& set, double abrasion_ratio,
                             const Snapshot* snapshot = nullptr, const BreakGrains* breaks = nullptr);

}  // namespace gouge::analysis
