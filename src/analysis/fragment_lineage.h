#pragma once
// Fragment lineage (docs/analysis.md, "Fragments"): which fragment of the snapshot before each
// fragment came from, the one that held most of its particles. The run analysis writes it as
// the `previous_rank` column of analysis/fragments/snapshot_<step>.csv.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "analysis/fragments.h"

namespace gouge::analysis {

struct FragmentOptions;
struct RunAnalysis;

// For each fragment of `after` (index into after_set.fragments), the index into
// before_set.fragments of the fragment that held most of its particles (matched by particle
// id; a tie goes to the larger fragment, the lower index); no_fragment when none of its
// particles was in a fragment of `before` (a particle that was not there, or a plate).
std::vector<std::uint32_t> fragment_origins(const Snapshot& before, const FragmentSet& before_set,
                                            const Snapshot& after, const FragmentSet& after_set);

// Rewrites each fragment table the run analysis wrote (analysis_dir/fragments/) with its
// previous_rank column: the rank, in the table of the snapshot before, of each fragment's origin. Reads the
// snapshot files again (analysis_dir/../<record file>), one pair in memory at a time; a run
// whose snapshot files are not there (a foreign run analysed without -o) keeps the column empty.
void write_fragment_lineage(const std::filesystem::path& analysis_dir, const RunAnalysis& run,
                            const FragmentOptions& options);

}  // namespace gouge::analysis
