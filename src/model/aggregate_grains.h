#pragma once
// Breakable grains as bonded aggregates of small spheres: the geometry the bonded-particle model
// starts from (ESyS-Particle's SphAggGougeBlock by S. Abe: spherical grains filled with small
// particles, each grain's touching pairs bonded; GenGeo's tagParticlesToClosest: a dense packing
// cut into pseudo-angular clusters by the nearest of a set of seeds, Abe & Mair 2009). Pure
// geometry with explicit parameters: no configuration, no engine. The bond law is
// physics/brittle_beam_bond.h; the engine turns an AggregateFill into particles and bonds.
#include <cstdint>
#include <utility>
#include <vector>

#include "core/vec3.h"

namespace gouge {

struct AggregateOptions {
  // The small particles' nominal diameter d_p: the FCC lattice's nearest-neighbour distance.
  double particle_diameter_m = 0.0;
  // Radii uniform in [1 - spread/2, 1] * d_p/2 (polydisperse, to break the lattice's symmetry).
  // The 12 FCC neighbours of a particle then sit at gaps in [0, spread * d_p/2]. In [0, 1).
  double diameter_spread = 0.2;
  // Two particles of one grain are bonded when their gap |x_i - x_j| - r_i - r_j is at most
  // bond_gap_fraction * d_p. The default 0.125 bonds all 12 FCC neighbours for any spread up to
  // 0.25 (their gap is at most spread * d_p/2 = 0.1 d_p at the default spread) and never the
  // second shell (at distance sqrt(2) d_p: gap >= (sqrt(2) - 1) d_p = 0.414 d_p).
  double bond_gap_fraction = 0.125;
  std::uint64_t seed = 1;  // the same seed and inputs give the same bits
};

// Small particles with their grain and the bonds among them.
struct AggregateFill {
  std::vector<Vec3> position_m;
  std::vector<double> radius_m;
  std::vector<std::int32_t> grain;  // grain index of each particle
  // Indices into the particles, first < second, sorted (lexicographically).
  std::vector<std::pair<std::int32_t, std::int32_t>> bonds;

  std::size_t size() const { return position_m.size(); }
};

// Fills each grain sphere (centre, radius) with small particles and bonds the pairs of the same
// grain whose gap is at most bond_gap_fraction * d_p. Method: an FCC lattice of nearest-neighbour
// distance d_p, randomly rotated (uniform over rotations) and shifted by a random offset per
// grain, keeps the sites whose sphere of diameter d_p lies inside the grain (|x - c| + d_p/2 <=
// R); each radius is then shrunk by a random factor in [1 - spread/2, 1] (and by a relative 1e-12
// plus a few ulp of the grain's coordinates, so that the rounding of the rotated lattice never
// makes two touching neighbours overlap).
// Particles never overlap and lie inside their grain. The expected count of a grain is the FCC
// site density sqrt(2)/d_p^3 times the volume of the sphere of the sites, radius R - d_p/2:
// N = (pi / (3 sqrt(2))) (R - d_p/2)^3 / (d_p/2)^3 = 0.7405 (R_eff / (d_p/2))^3 (exact on average
// over the random offset). Order: grain by grain, within a grain in lattice order. Each grain
// draws from its own generator (seed, grain index): a grain does not depend on the others.
// Bonded pairs come from a cell list (linear in the particle count). Throws gouge::Error on bad
// options, sizes that differ or more particles than an int32 indexes.
AggregateFill fill_spherical_grains(const std::vector<Vec3>& grain_centre_m,
                                    const std::vector<double>& grain_radius_m,
                                    const AggregateOptions& options);

// Pseudo-angular grains (Abe & Mair 2009; GenGeo tagParticlesToClosest + generateClusterBonds):
// the particles of a dense packing (kept as given, in the given order) are each assigned to the
// closest seed (ties to the smaller seed index; x periodic of length period_x_m when > 0, by the
// minimum image), and the touching pairs of the same cluster (gap |x_i - x_j| - r_i - r_j <=
// bond_gap_m, minimum image in x) are bonded. Linear in the particle count (grids for the seeds
// and the pairs).
AggregateFill cluster_grains(const std::vector<Vec3>& position_m,
                             const std::vector<double>& radius_m,
                             const std::vector<Vec3>& seeds_m, double period_x_m,
                             double bond_gap_m);

struct AggregateStats {
  std::int64_t grain_count = 0;  // max(grain_radius_m.size(), largest grain index + 1)
  double particles_per_grain_mean = 0.0;
  std::int64_t min_per_grain = 0, max_per_grain = 0;
  double bonded_coordination = 0.0;  // 2 bonds / particles: the mean bonds per particle
  // Volume of the particles over the volume of the grain spheres; 0 when grain_radius_m is empty
  // (clusters have no sphere).
  double solid_fraction_in_grains = 0.0;
};

// Particles per grain and bonded coordination: what every build should report.
AggregateStats aggregate_stats(const AggregateFill& fill,
                               const std::vector<double>& grain_radius_m);

}  // namespace gouge
