#include "bench/size_scaling.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace gouge::bench {

std::vector<CellSize> cell_sizes(const std::vector<std::int64_t>& asked_grains,
                                 std::int64_t grains_per_cell, std::int64_t particles_per_cell) {
  std::vector<CellSize> out;
  for (const std::int64_t asked : asked_grains) {
    if (asked < 1) throw Error(fmt::format("--sizes: {} is not a number of grains (give e.g. 5000,50000,500000)", asked));
    CellSize c;
    c.asked_grains = asked;
    c.copies = static_cast<int>(std::max<std::int64_t>(
        1, std::llround(static_cast<double>(asked) / static_cast<double>(grains_per_cell))));
    c.grains = c.copies * grains_per_cell;
    c.particles = c.copies * particles_per_cell;
    out.push_back(c);
  }
  return out;
}

namespace {

double bytes_per_particle(const SizeSeries& s) {
  return static_cast<double>(s.series.max_peak_rss_bytes()) / static_cast<double>(s.size.particles);
}

// The series of the fewest particles at the same thread count, if it has samples.
const SizeSeries* smallest_at(const std::vector<SizeSeries>& sizes, int workers) {
  const SizeSeries* smallest = nullptr;
  for (const auto& s : sizes)
    if (s.series.workers == workers && !s.series.samples.empty() &&
        (!smallest || s.size.particles < smallest->size.particles))
      smallest = &s;
  return smallest;
}

double over_smallest(const std::vector<SizeSeries>& sizes, const SizeSeries& s) {
  const SizeSeries* smallest = smallest_at(sizes, s.series.workers);
  if (!smallest || s.series.samples.empty()) return 0.0;
  return s.series.median_particle_steps_per_second() / smallest->series.median_particle_steps_per_second();
}

}  // namespace

std::string size_table(const std::vector<SizeSeries>& sizes) {
  std::string out = fmt::format("{:>9} {:>6} {:>9} {:>10} {:<10} {:>14} {:>12} {:>10} {:>10} {:>12}\n", "asked",
                                "copies", "grains", "particles", "workers", "median p-st/s", "contacts/s",
                                "peak RSS", "bytes/p", "vs smallest");
  for (const auto& s : sizes) {
    const auto& t = s.series;
    const bool measured = !t.samples.empty();
    out += fmt::format("{:>9} {:>6} {:>9} {:>10} {:<10} {:>14} {:>12} {:>10} {:>10} {:>12}\n", s.size.asked_grains,
                       s.size.copies, s.size.grains, s.size.particles,
                       fmt::format("{} thread{}", t.workers, t.workers == 1 ? "" : "s"),
                       measured ? fmt::format("{:.3e}", t.median_particle_steps_per_second()) : "-",
                       measured && t.median_contacts_per_second() > 0 ? fmt::format("{:.3e}", t.median_contacts_per_second()) : "-",
                       measured ? fmt::format("{:.0f} MiB", t.max_peak_rss_bytes() / 1048576.0) : "-",
                       measured ? fmt::format("{:.0f}", bytes_per_particle(s)) : "-",
                       measured ? fmt::format("{:.2f}", over_smallest(sizes, s)) : t.status());
  }
  return out + "(grains: gouge particles; particles: with the plates, what particle-steps/s counts; bytes/p = "
               "peak RSS / particles; vs smallest: median particle-steps/s over the smallest cell's)\n";
}

nlohmann::json to_json(const std::vector<SizeSeries>& sizes) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& s : sizes) {
    const bool measured = !s.series.samples.empty();
    out.push_back({{"asked_grains", s.size.asked_grains},
                   {"copies", s.size.copies},
                   {"grains", s.size.grains},
                   {"particles", s.size.particles},
                   {"bytes_per_particle", measured ? bytes_per_particle(s) : 0.0},
                   {"throughput_over_smallest", over_smallest(sizes, s)},
                   {"series", to_json(s.series)}});
  }
  return out;
}

}  // namespace gouge::bench
