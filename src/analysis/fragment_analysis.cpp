#include "analysis/fragment_analysis.h"

#include <cmath>

#include <fmt/format.h>

#include "analysis/csv_cell.h"

namespace gouge::analysis {

namespace {


}  // namespace

bool has_fragments(const Snapshot& snapshot, const FragmentOptions& options) {
  return snapshot.bonds.size() > 0 || (options.breaks && !options.breaks->empty());
}

FragmentSummary summarize_fragments(const Snapshot& snapshot, const FragmentSet& set,
                                    const FragmentOptions& options) {
  FragmentSummary s;
  s.intact_bonds = set.intact_bonds;
  s.fragments = set.fragments.size();
  std::vector<double> diameters;
  diameters.reserve(set.fragments.size());
  double total = 0;
  for (const Fragment& f : set.fragments) {
    s.gouge_particles += f.particles;
    total += f.volume_m3;
    diameters.push_back(f.diameter_m);
  }
  if (!set.fragments.empty()) {
    s.largest_fragment_particles = set.fragments.front().particles;
    if (total > 0) s.largest_fragment_mass_fraction = set.fragments.front().volume_m3 / total;
  }
  s.fit = fit_size_distribution(diameters, options.fit);
  s.breakage = grain_breakage(set, options.abrasion_ratio, &snapshot, options.breaks.get());
  return s;
}

std::string fragment_table_csv(const FragmentSet& set, const std::vector<std::uint32_t>* origins) {
  std::vector<double> volumes;
  volumes.reserve(set.fragments.size());
  for (const Fragment& f : set.fragments) volumes.push_back(f.volume_m3);
  const CumulativeSizes cumulative = cumulative_sizes(volumes);
  std::string csv =
      "rank,particles,volume_m3,diameter_m,mass_fraction_finer,centre_x_m,centre_y_m,centre_z_m,"
      "gyration_l1_m2,gyration_l2_m2,gyration_l3_m2,radius_of_gyration_m,grain,first_id,previous_rank\n";
  csv.reserve(csv.size() + 160 * set.fragments.size());
  for (std::size_t k = 0; k < set.fragments.size(); ++k) {
    const Fragment& f = set.fragments[k];
    const auto& g = f.gyration_m2;
    const bool known = origins && k < origins->size() && (*origins)[k] != no_fragment;
    fmt::format_to(std::back_inserter(csv), "{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", k + 1,
                   f.particles, csv_cell(f.volume_m3), csv_cell(f.diameter_m),
                   csv_cell(cumulative.mass_fraction_finer[k]), csv_cell(f.centre_m.x), csv_cell(f.centre_m.y),
                   csv_cell(f.centre_m.z), csv_cell(g[0]), csv_cell(g[1]), csv_cell(g[2]),
                   csv_cell(std::sqrt(g[0] + g[1] + g[2])),
                   f.grain >= 0 ? std::to_string(f.grain) : std::string(), f.first_id,
                   known ? std::to_string((*origins)[k] + 1) : std::string());
  }
  return csv;
}

}  // namespace gouge::analysis
