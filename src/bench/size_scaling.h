#pragma once
// `gouge bench --sizes`: gouge's throughput and memory per particle on bigger cells of the same
// sheared layer, the default cell tiled k times along x (bench/tiled_state), so that cache
// effects show. A size asks for a number of grains; it gets the nearest whole number of copies.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/throughput_sample.h"

namespace gouge::bench {

struct CellSize {
  std::int64_t asked_grains = 0;  // as --sizes gave it
  int copies = 1;                 // of the default cell, side by side along x
  std::int64_t grains = 0;        // gouge particles of the tiled cell: copies x the cell's
  std::int64_t particles = 0;     // with the plate particles (what particle-steps count)
};

// The nearest whole number of copies (at least 1) for each asked size, in the order given.
// Throws Error naming --sizes for a size below 1.
std::vector<CellSize> cell_sizes(const std::vector<std::int64_t>& asked_grains,
                                 std::int64_t grains_per_cell, std::int64_t particles_per_cell);

// One tiled cell at one thread count, with all its repeats.
struct SizeSeries {
  CellSize size;
  ThroughputSeries series;
};

// Per size and thread count: particles, medians of particle-steps/s and contacts/s, peak RSS,
// bytes per particle (peak RSS / particles) and the throughput over the smallest cell's at the
// same thread count.
std::string size_table(const std::vector<SizeSeries>& sizes);
nlohmann::json to_json(const std::vector<SizeSeries>& sizes);

}  // namespace gouge::bench
