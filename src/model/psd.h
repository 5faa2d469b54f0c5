#pragma once
// Particle size distributions: the diameters of the gouge particles, and the summary numbers
// the engine needs before it has drawn them (the mean sizes the box, the smallest sets the
// time step, the largest the neighbour-cell size).
#include <cstdint>
#include <vector>

#include "io/diameter_file.h"  // read_diameter_file, for PsdKind::file
#include "core/simulation_config.h"

namespace gouge {

// `count` diameters in metres. The same (psd, count, seed) give the same bits on every
// platform: std::mt19937_64 with transforms written here (no std:: distributions, whose output
// differs between standard libraries, and no libm calls on the drawn values).
//   gaussian:  mean +- std x z, z drawn by rejection from [-k, k] with acceptance exp(-z^2/2),
//              i.e. a normal distribution truncated at k = truncation_sigmas (out-of-range
//              draws are redrawn)
//   power_law: N(>d) ~ d^-D between min and max, by the inverse CDF of the truncated Pareto
//              distribution: d = (min^-D - u (min^-D - max^-D))^(-1/D)
//   file:      the file's diameters in file order when count equals their number; otherwise
//              drawn uniformly with replacement from the list
// Throws gouge::Error for a negative count or an impossible distribution.
std::vector<double> sample_diameters(const PsdConfig& psd, std::int64_t count, std::uint64_t seed);

// The mean of the distribution sample_diameters draws from (analytic for the truncated
// gaussian and power law; the list's mean for a file).
double psd_mean_diameter(const PsdConfig& psd);

// The smallest and largest diameters sample_diameters can return.
double psd_min_diameter(const PsdConfig& psd);
double psd_max_diameter(const PsdConfig& psd);

}  // namespace gouge
