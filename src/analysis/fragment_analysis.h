#pragma once
// The fragments of one snapshot of breakable grains as the run analysis records them: one row
// of analysis/fragments.csv, and the snapshot's fragment table (docs/analysis-files.md).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "analysis/fragments.h"
#include "analysis/grain_breakage.h"
#include "analysis/size_distribution.h"

namespace gouge::analysis {

struct FragmentOptions {
  double abrasion_ratio = 0.5;  // largest daughter / parent mass above it: abrasion
  SizeFitOptions fit;
  // The grain of particles whose bonds all broke (RUN_DIR/bond_breaks.h5); null: none known.
  std::shared_ptr<const BreakGrains> breaks;
};

struct FragmentSummary {
  std::size_t gouge_particles = 0, intact_bonds = 0, fragments = 0;
  std::size_t largest_fragment_particles = 0;
  double largest_fragment_mass_fraction = NAN;
  SizeDistributionFit fit;  // of the fragments' equivalent diameters
  GrainBreakage breakage;
};

// Whether a snapshot has fragments to analyse: it holds bonds, or the run has broken some.
bool has_fragments(const Snapshot& snapshot, const FragmentOptions& options);

FragmentSummary summarize_fragments(const Snapshot& snapshot, const FragmentSet& set,
                                    const FragmentOptions& options);

// The fragment table (analysis/fragments/snapshot_<step>.csv): one row a fragment, largest first.
// previous_rank: with `origins` (fragment_lineage), the rank in the previous snapshot's table of
// the fragment each came from; empty without, or where none.
std::string fragment_table_csv(const FragmentSet& set, const std::vector<std::uint32_t>* origins = nullptr);

}  // namespace gouge::analysis
