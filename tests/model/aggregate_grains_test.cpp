#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "core/error.h"
#include "model/aggregate_grains.h"

namespace gouge {
namespace {

using Bonds = std::vector<std::pair<std::int32_t, std::int32_t>>;

double gap(const AggregateFill& f, std::size_t i, std::size_t j) {
  return norm(f.position_m[i] - f.position_m[j]) - f.radius_m[i] - f.radius_m[j];
}

// Every pair of one grain within the tolerance, by brute force.
Bonds brute_force_bonds(const AggregateFill& f, double tolerance) {
  Bonds bonds;
  for (std::size_t i = 0; i < f.size(); ++i)
    for (std::size_t j = i + 1; j < f.size(); ++j)
      if (f.grain[i] == f.grain[j] && gap(f, i, j) <= tolerance)
        bonds.emplace_back(static_cast<std::int32_t>(i), static_cast<std::int32_t>(j));
  return bonds;
}

std::vector<int> degrees(const AggregateFill& f) {
  std::vector<int> degree(f.size(), 0);
  for (const auto& [i, j] : f.bonds) {
    ++degree[static_cast<std::size_t>(i)];
    ++degree[static_cast<std::size_t>(j)];
  }
  return degree;
}

// The FCC estimate: sites of density sqrt(2)/d_p^3 within the sphere of radius R - d_p/2.
double fcc_estimate(double R, double dp) {
  const double r_eff = R - 0.5 * dp;
  return std::numbers::pi / (3.0 * std::numbers::sqrt2) * std::pow(r_eff / (0.5 * dp), 3);
}

TEST(AggregateGrains, ParticlesInsideDisjointAndBondsMatchBruteForce) {
  const double dp = 1e-3;
  // Grains of a few sizes, one too small for any particle, one far from the origin.
  const std::vector<Vec3> centres{{0, 0, 0},        {0.02, 0.001, -0.003}, {0.5, 0.5, 0.5},
                                  {-0.01, 0.03, 0}, {1000.0, -2000.0, 3.0}};
  const std::vector<double> radii{3.2 * dp, 4.1 * dp, 0.4 * dp, 2.7 * dp, 3.0 * dp};
  for (const double spread : {0.0, 0.2, 0.5}) {
    AggregateOptions options{.particle_diameter_m = dp, .diameter_spread = spread, .seed = 7};
    options.bond_gap_fraction = spread == 0.5 ? 0.3 : 0.125;
    const AggregateFill f = fill_spherical_grains(centres, radii, options);
    ASSERT_EQ(f.radius_m.size(), f.size());
    ASSERT_EQ(f.grain.size(), f.size());
    ASSERT_GT(f.size(), 300u);
    double min_gap = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < f.size(); ++i) {
      const auto g = static_cast<std::size_t>(f.grain[i]);
      ASSERT_LT(g, centres.size());
      if (i > 0) {
        EXPECT_GE(f.grain[i], f.grain[i - 1]) << "grain by grain";
      }
      EXPECT_LE(norm(f.position_m[i] - centres[g]) + f.radius_m[i], radii[g]) << i;
      EXPECT_LE(f.radius_m[i], 0.5 * dp);
      // (the grain 2000 m from the origin shrinks its radii by a few ulp of its coordinates)
      EXPECT_GE(f.radius_m[i], 0.5 * dp * (1.0 - 0.5 * spread) * (1.0 - 1e-6));
      for (std::size_t j = i + 1; j < f.size(); ++j) min_gap = std::min(min_gap, gap(f, i, j));
    }
    EXPECT_GE(min_gap, 0.0) << "spread " << spread;
    EXPECT_EQ(std::count(f.grain.begin(), f.grain.end(), 2), 0);

    const double tolerance = options.bond_gap_fraction * dp;
    for (const auto& [i, j] : f.bonds) {
      ASSERT_LT(i, j);
      EXPECT_EQ(f.grain[static_cast<std::size_t>(i)], f.grain[static_cast<std::size_t>(j)]);
      EXPECT_LE(gap(f, static_cast<std::size_t>(i), static_cast<std::size_t>(j)), tolerance);
    }
    EXPECT_TRUE(std::is_sorted(f.bonds.begin(), f.bonds.end()));
    EXPECT_EQ(f.bonds, brute_force_bonds(f, tolerance)) << "spread " << spread;
  }
}

TEST(AggregateGrains, CountsFollowTheFccEstimate) {
  const double dp = 2e-4;
  for (const double ratio : {4.0, 6.0, 9.0}) {
    const double R = ratio * dp;
    const double estimate = fcc_estimate(R, dp);
    const int grains = 30;
    std::vector<Vec3> centres;
    for (int g = 0; g < grains; ++g) centres.push_back({3.0 * R * g, 0.0, 0.0});
    const std::vector<double> radii(grains, R);
    const AggregateFill f = fill_spherical_grains(centres, radii, {.particle_diameter_m = dp});
    std::vector<int> count(grains, 0);
    for (const auto g : f.grain) ++count[static_cast<std::size_t>(g)];
    for (int g = 0; g < grains; ++g)
      EXPECT_NEAR(count[g], estimate, 0.1 * estimate) << "R/d_p " << ratio << " grain " << g;
    // The estimate is exact on average over the random offset.
    const double mean = static_cast<double>(f.size()) / grains;
    EXPECT_NEAR(mean, estimate, 0.03 * estimate) << "R/d_p " << ratio;
    std::printf("R/d_p %.0f: estimate %.1f, mean %.1f, min %d, max %d\n", ratio, estimate, mean,
                *std::min_element(count.begin(), count.end()),
                *std::max_element(count.begin(), count.end()));
  }
}

TEST(AggregateGrains, InteriorParticlesHaveTwelveBonds) {
  const double dp = 1.0;
  const std::vector<Vec3> centres{{0, 0, 0}, {20, 0, 0}};
  const std::vector<double> radii{6.0, 5.0};
  struct Case {
    double spread, gap_fraction;
  };
  for (const Case c : {Case{0.0, 1e-6}, Case{0.2, 0.125}}) {
    const AggregateFill f = fill_spherical_grains(
        centres, radii,
        {.particle_diameter_m = dp,
         .diameter_spread = c.spread,
         .bond_gap_fraction = c.gap_fraction});
    const std::vector<int> degree = degrees(f);
    int interior = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      const auto g = static_cast<std::size_t>(f.grain[i]);
      EXPECT_LE(degree[i], 12);
      // All 12 neighbour sites (at d_p) lie inside the grain.
      if (norm(f.position_m[i] - centres[g]) + 1.5 * dp <= radii[g] - 1e-9) {
        ++interior;
        EXPECT_EQ(degree[i], 12) << "particle " << i << " spread " << c.spread;
      }
    }
    EXPECT_GT(interior, 300);

    const AggregateStats stats = aggregate_stats(f, radii);
    long sum = 0;
    for (const int d : degree) sum += d;
    EXPECT_DOUBLE_EQ(stats.bonded_coordination,
                     static_cast<double>(sum) / static_cast<double>(f.size()));
    EXPECT_DOUBLE_EQ(stats.bonded_coordination, 2.0 * f.bonds.size() / f.size());
    const auto first = std::count(f.grain.begin(), f.grain.end(), 0);
    const auto second = static_cast<std::int64_t>(f.size()) - first;
    EXPECT_EQ(stats.grain_count, 2);
    EXPECT_EQ(stats.min_per_grain, std::min<std::int64_t>(first, second));
    EXPECT_EQ(stats.max_per_grain, std::max<std::int64_t>(first, second));
    EXPECT_DOUBLE_EQ(stats.particles_per_grain_mean, f.size() / 2.0);
    double particles = 0.0;
    for (const double r : f.radius_m) particles += 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const double spheres = 4.0 / 3.0 * std::numbers::pi * (6.0 * 6.0 * 6.0 + 5.0 * 5.0 * 5.0);
    EXPECT_NEAR(stats.solid_fraction_in_grains, particles / spheres, 1e-12);
    // Below FCC's 0.74: the shell of width d_p/2 at the surface is empty, radii shrink.
    EXPECT_GT(stats.solid_fraction_in_grains, 0.3);
    EXPECT_LT(stats.solid_fraction_in_grains, 0.7405);
  }
}

// The unit directions of the bonds (up to sign) of grain 0.
std::vector<Vec3> bond_directions(const AggregateFill& f) {
  std::vector<Vec3> out;
  for (const auto& [i, j] : f.bonds) {
    if (f.grain[static_cast<std::size_t>(i)] != 0) continue;
    const Vec3 d =
        f.position_m[static_cast<std::size_t>(j)] - f.position_m[static_cast<std::size_t>(i)];
    out.push_back(d / norm(d));
  }
  return out;
}

TEST(AggregateGrains, DeterministicBySeed) {
  const std::vector<Vec3> centres{{0, 0, 0}, {10, 0, 0}, {0, 10, 0}};
  const std::vector<double> radii{4.0, 3.0, 3.5};
  const AggregateOptions options{.particle_diameter_m = 1.0, .seed = 42};
  const AggregateFill a = fill_spherical_grains(centres, radii, options);
  const AggregateFill b = fill_spherical_grains(centres, radii, options);
  EXPECT_EQ(a.position_m, b.position_m);
  EXPECT_EQ(a.radius_m, b.radius_m);
  EXPECT_EQ(a.grain, b.grain);
  EXPECT_EQ(a.bonds, b.bonds);

  AggregateOptions other = options;
  other.seed = 43;
  const AggregateFill c = fill_spherical_grains(centres, radii, other);
  EXPECT_NE(a.position_m, c.position_m);
  EXPECT_NE(a.radius_m, c.radius_m);
  // A different rotation: no bond direction of one is a lattice direction of the other.
  const std::vector<Vec3> da = bond_directions(a), dc = bond_directions(c);
  ASSERT_FALSE(da.empty());
  ASSERT_FALSE(dc.empty());
  double closest = 1.0;
  for (const Vec3& u : da) closest = std::min(closest, 1.0 - std::abs(dot(u, dc.front())));
  EXPECT_GT(closest, 1e-6);
  // Each grain draws on its own: changing grain 0 leaves grain 1 as it was.
  std::vector<double> changed = radii;
  changed[0] = 2.0;
  const AggregateFill d = fill_spherical_grains(centres, changed, options);
  auto grain_positions = [](const AggregateFill& f, std::int32_t g) {
    std::vector<Vec3> out;
    for (std::size_t i = 0; i < f.size(); ++i)
      if (f.grain[i] == g) out.push_back(f.position_m[i]);
    return out;
  };
  EXPECT_EQ(grain_positions(a, 1), grain_positions(d, 1));
  EXPECT_NE(grain_positions(a, 0), grain_positions(d, 0));
}

TEST(AggregateGrains, RejectsBadInput) {
  const std::vector<Vec3> centres{{0, 0, 0}};
  const std::vector<double> radii{3.0};
  EXPECT_THROW(fill_spherical_grains(centres, radii, {.particle_diameter_m = 0.0}), Error);
  EXPECT_THROW(fill_spherical_grains(centres, radii,
                                     {.particle_diameter_m = 1.0, .diameter_spread = 1.0}),
               Error);
  EXPECT_THROW(fill_spherical_grains(centres, radii,
                                     {.particle_diameter_m = 1.0, .bond_gap_fraction = -0.1}),
               Error);
  EXPECT_THROW(fill_spherical_grains(centres, {3.0, 2.0}, {.particle_diameter_m = 1.0}), Error);
  EXPECT_THROW(fill_spherical_grains(centres, {-1.0}, {.particle_diameter_m = 1.0}), Error);
  EXPECT_THROW(cluster_grains({{0, 0, 0}}, {0.5}, {}, 0.0, 0.01), Error);
  EXPECT_THROW(cluster_grains({{0, 0, 0}}, {0.5, 0.5}, {{0, 0, 0}}, 0.0, 0.01), Error);
  EXPECT_THROW(cluster_grains({{0, 0, 0}}, {0.5}, {{0, 0, 0}}, 0.0, -0.01), Error);
  const AggregateFill empty = cluster_grains({}, {}, {}, 0.0, 0.01);
  EXPECT_EQ(empty.size(), 0u);
}

// A dense packing: a jittered cubic lattice of spacing 1, radii touching or nearly.
struct Packing {
  std::vector<Vec3> position;
  std::vector<double> radius;
};
Packing jittered_lattice(int nx, int ny, int nz, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02), shrink(0.46, 0.48);
  Packing p;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) {
        p.position.push_back({i + 0.5 + jitter(rng), j + 0.5 + jitter(rng), k + 0.5 + jitter(rng)});
        p.radius.push_back(shrink(rng));
      }
  return p;
}

Vec3 min_image(const Vec3& a, const Vec3& b, double period) {
  Vec3 d = a - b;
  if (period > 0.0) d.x -= period * std::round(d.x / period);
  return d;
}

void check_clusters(const Packing& p, const std::vector<Vec3>& seeds, double period,
                    double bond_gap) {
  const AggregateFill f = cluster_grains(p.position, p.radius, seeds, period, bond_gap);
  ASSERT_EQ(f.size(), p.position.size());
  EXPECT_EQ(f.position_m, p.position);
  EXPECT_EQ(f.radius_m, p.radius);
  for (std::size_t i = 0; i < f.size(); ++i) {
    std::size_t best = 0;
    double best_d2 = std::numeric_limits<double>::infinity();
    for (std::size_t s = 0; s < seeds.size(); ++s) {
      const double d2 = norm2(min_image(p.position[i], seeds[s], period));
      if (d2 < best_d2) {
        best_d2 = d2;
        best = s;
      }
    }
    ASSERT_EQ(f.grain[i], static_cast<std::int32_t>(best)) << "particle " << i;
  }
  Bonds expected;
  for (std::size_t i = 0; i < f.size(); ++i)
    for (std::size_t j = i + 1; j < f.size(); ++j)
      if (f.grain[i] == f.grain[j] &&
          norm(min_image(p.position[i], p.position[j], period)) - p.radius[i] - p.radius[j] <=
              bond_gap)
        expected.emplace_back(static_cast<std::int32_t>(i), static_cast<std::int32_t>(j));
  EXPECT_EQ(f.bonds, expected);
  EXPECT_FALSE(f.bonds.empty());
}

TEST(ClusterGrains, NearestSeedAndBondsWithinClusters) {
  const Packing p = jittered_lattice(12, 8, 6, 3);
  const double period = 12.0;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ux(0.0, period), uy(0.0, 8.0), uz(0.0, 6.0);
  std::vector<Vec3> seeds;
  for (int s = 0; s < 9; ++s) seeds.push_back({ux(rng), uy(rng), uz(rng)});
  seeds.push_back({0.1, 4.0, 3.0});   // by the seam
  seeds.push_back({11.9, 1.0, 1.0});  // across it
  const double bond_gap = 0.1;
  check_clusters(p, seeds, period, bond_gap);
  check_clusters(p, seeds, 0.0, bond_gap);

  // Some bond crosses the seam, and particles on both sides of it share a cluster.
  const AggregateFill f = cluster_grains(p.position, p.radius, seeds, period, bond_gap);
  const auto across = std::count_if(f.bonds.begin(), f.bonds.end(), [&](const auto& b) {
    return std::abs(p.position[static_cast<std::size_t>(b.first)].x -
                    p.position[static_cast<std::size_t>(b.second)].x) > 0.5 * period;
  });
  EXPECT_GT(across, 0);
  const AggregateFill open = cluster_grains(p.position, p.radius, seeds, 0.0, bond_gap);
  EXPECT_NE(f.bonds, open.bonds);
  // Bonds only where the lattice touches: first neighbours (gaps <= 0.12), not diagonals.
  for (const auto& [i, j] : f.bonds)
    EXPECT_LT(norm(min_image(p.position[static_cast<std::size_t>(i)],
                             p.position[static_cast<std::size_t>(j)], period)),
              1.1);
}

TEST(ClusterGrains, ManySeedsAndDegenerateSeedBoxes) {
  const Packing p = jittered_lattice(20, 10, 10, 5);
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> ux(-2.0, 22.0), uy(0.0, 10.0), uz(0.0, 10.0);
  std::vector<Vec3> many;
  for (int s = 0; s < 300; ++s) many.push_back({ux(rng), uy(rng), uz(rng)});
  check_clusters(p, many, 20.0, 0.1);
  check_clusters(p, many, 0.0, 0.1);
  // Seeds in one plane (z = 5), and on one line: grids of one cell across.
  std::vector<Vec3> plane, line;
  for (int s = 0; s < 40; ++s) plane.push_back({ux(rng), uy(rng), 5.0});
  for (int s = 0; s < 15; ++s) line.push_back({ux(rng), 5.0, 5.0});
  check_clusters(p, plane, 20.0, 0.1);
  check_clusters(p, line, 0.0, 0.1);
  check_clusters(p, {{3.0, 3.0, 3.0}}, 20.0, 0.1);
  // A period of one or two cells: the pair stencil repeats cells.
  const Packing thin = jittered_lattice(2, 6, 6, 9);
  check_clusters(thin, {{0.5, 1.0, 1.0}, {1.5, 5.0, 5.0}, {0.2, 4.0, 1.0}}, 2.0, 0.1);

  const AggregateFill f = cluster_grains(p.position, p.radius, many, 20.0, 0.1);
  const AggregateStats stats = aggregate_stats(f, {});
  EXPECT_EQ(stats.grain_count, *std::max_element(f.grain.begin(), f.grain.end()) + 1);
  EXPECT_EQ(stats.solid_fraction_in_grains, 0.0);
  EXPECT_GT(stats.bonded_coordination, 2.0);
  EXPECT_LT(stats.bonded_coordination, 6.0);
}

// 100 grains of about 1000 particles each (speed: no assertion on the time).
TEST(AggregateGrains, HundredGrainsOfAThousand) {
  const double dp = 1.0;
  const double R = std::cbrt(1000.0 / (std::numbers::pi / (3.0 * std::numbers::sqrt2))) * 0.5 * dp +
                   0.5 * dp;
  std::vector<Vec3> centres;
  for (int g = 0; g < 100; ++g) centres.push_back({2.1 * R * (g % 10), 2.1 * R * (g / 10), 0.0});
  const std::vector<double> radii(centres.size(), R);
  const auto start = std::chrono::steady_clock::now();
  const AggregateFill f = fill_spherical_grains(centres, radii, {.particle_diameter_m = dp});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const AggregateStats stats = aggregate_stats(f, radii);
  std::printf("100 grains, R = %.3f d_p: %zu particles, %zu bonds, per grain %.1f [%lld, %lld], "
              "Z = %.3f, solid fraction %.3f, %.1f ms\n",
              R, f.size(), f.bonds.size(), stats.particles_per_grain_mean,
              static_cast<long long>(stats.min_per_grain),
              static_cast<long long>(stats.max_per_grain), stats.bonded_coordination,
              stats.solid_fraction_in_grains, 1e3 * seconds);
  EXPECT_NEAR(stats.particles_per_grain_mean, 1000.0, 30.0);
  EXPECT_GT(stats.bonded_coordination, 9.0);
  EXPECT_LT(stats.bonded_coordination, 12.0);
}

}  // namespace
}  // namespace gouge
