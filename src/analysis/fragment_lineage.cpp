#include "analysis/fragment_lineage.h"

#include <algorithm>
#include <memory>
#include <optional>
#include <tuple>

#include "analysis/fragment_analysis.h"
#include "analysis/run_analysis.h"
#include "core/atomic_file.h"
#include "io/bond_breaks_hdf5.h"
#include "io/snapshot_hdf5.h"

namespace gouge::analysis {

namespace fs = std::filesystem;

std::vector<std::uint32_t> fragment_origins(const Snapshot& before, const FragmentSet& before_set,
                                            const Snapshot& after, const FragmentSet& after_set) {
  // (particle id, fragment before), sorted: the fragment of an id by binary search.
  std::vector<std::pair<std::int64_t, std::uint32_t>> was;
  was.reserve(before.particles.size());
  for (std::size_t k = 0; k < before.particles.size(); ++k)
    if (before_set.fragment_of_particle[k] != no_fragment)
      was.emplace_back(before.particles.id[k], before_set.fragment_of_particle[k]);
  std::sort(was.begin(), was.end());
  // (fragment after, fragment before) of every particle in both, sorted: runs are the votes.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> votes;
  votes.reserve(after.particles.size());
  for (std::size_t k = 0; k < after.particles.size(); ++k) {
    const std::uint32_t f = after_set.fragment_of_particle[k];
    if (f == no_fragment) continue;
    const std::int64_t id = after.particles.id[k];
    const auto it = std::lower_bound(was.begin(), was.end(), std::make_pair(id, std::uint32_t{0}));
    if (it != was.end() && it->first == id) votes.emplace_back(f, it->second);
  }
  std::sort(votes.begin(), votes.end());
  std::vector<std::uint32_t> origin(after_set.fragments.size(), no_fragment);
  std::vector<std::size_t> best(after_set.fragments.size(), 0);
  for (std::size_t a = 0; a < votes.size();) {
    std::size_t b = a;
    while (b < votes.size() && votes[b] == votes[a]) ++b;
    const std::uint32_t f = votes[a].first;
    // runs of one fragment come in increasing `before` index: strictly more wins, a tie keeps the lower
    if (b - a > best[f]) {
      best[f] = b - a;
      origin[f] = votes[a].second;
    }
    a = b;
  }
  return origin;
}

void write_fragment_lineage(const fs::path& analysis_dir, const RunAnalysis& run, const FragmentOptions& options) {
  const fs::path run_dir = analysis_dir.parent_path();
  // The grains of detached particles, as the tables were first written with (analyze_run reads
  // bond_breaks.h5 into its own options).
  std::shared_ptr<const BreakGrains> breaks = options.breaks;
  if (!breaks && fs::exists(run_dir / "bond_breaks.h5"))
    breaks = std::make_shared<const BreakGrains>(read_bond_breaks(run_dir / "bond_breaks.h5"));
  std::optional<std::pair<Snapshot, FragmentSet>> previous;
  for (const SnapshotRecord& r : run.snapshots) {
    const fs::path file = run_dir / r.file;
    if (!r.fragments || !fs::is_regular_file(file)) {
      previous.reset();
      continue;
    }
    Snapshot s = read_snapshot_hdf5(file, SnapshotContent::analysis);
    FragmentSet set = find_fragments(s, breaks.get());
    // (only the tables the analysis wrote: --network-every may leave some out)
    const fs::path table = analysis_dir / "fragments" / fragment_table_file_name(s.step);
    if (previous && fs::exists(table)) {
      const std::vector<std::uint32_t> origins = fragment_origins(previous->first, previous->second, s, set);
      write_text_atomically(table, fragment_table_csv(set, &origins));
    }
    previous.emplace(std::move(s), std::move(set));
  }
}

}  // namespace gouge::analysis
