// Fragments of breakable grains: hand-built aggregates with known components, centres and
// shapes (also across the periodic seam), the parent grain, splitting against abrasion, and the
// union-find components against a brute-force search on random graphs.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "analysis/fragments.h"
#include "analysis/grain_breakage.h"
#include "bonded_lattice.h"
#include "core/error.h"
#include "network_builder.h"

namespace gouge::analysis {
namespace {

using testing::NetworkBuilder;

void bond(Snapshot& s, std::int64_t i, std::int64_t j, std::int64_t grain) {
  s.bonds.id_i.push_back(std::min(i, j));
  s.bonds.id_j.push_back(std::max(i, j));
  s.bonds.grain.push_back(grain);
}

double sphere(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

const Fragment& fragment_of(const FragmentSet& set, const Snapshot& s, std::int64_t id) {
  for (std::size_t k = 0; k < s.particles.size(); ++k)
    if (s.particles.id[k] == id) return set.fragments.at(set.fragment_of_particle[k]);
  throw std::runtime_error("no such id");
}

TEST(Fragments, ComponentsOfHandBuiltAggregates) {
  NetworkBuilder b;
  const auto a0 = b.particle({2, 5, 5}), a1 = b.particle({3, 5, 5}), a2 = b.particle({4, 5, 5});
  const auto c0 = b.particle({6, 2, 2}), c1 = b.particle({6, 3, 2});
  const auto loose = b.particle({8, 8, 8}, Role::gouge, 0.25);
  const auto plate = b.particle({6, 2, 0.5}, Role::bottom);
  bond(b.snapshot, a0, a1, 0);
  bond(b.snapshot, a1, a2, 0);
  bond(b.snapshot, c0, c1, 1);
  bond(b.snapshot, c0, plate, 1);  // to a plate particle: joins nothing
  const FragmentSet set = find_fragments(b.snapshot);
  ASSERT_EQ(set.fragments.size(), 3u);
  EXPECT_EQ(set.intact_bonds, 3u);
  EXPECT_EQ(set.fragments[0].particles, 3u);
  EXPECT_EQ(set.fragments[1].particles, 2u);
  EXPECT_EQ(set.fragments[2].particles, 1u);
  EXPECT_EQ(set.fragments[0].grain, 0);
  EXPECT_EQ(set.fragments[1].grain, 1);
  EXPECT_EQ(set.fragments[2].grain, -1);  // never bonded: no grain known
  EXPECT_EQ(set.fragments[0].first_id, a0);
  EXPECT_EQ(set.fragments[2].first_id, loose);
  EXPECT_DOUBLE_EQ(set.fragments[0].volume_m3, 3 * sphere(0.5));
  EXPECT_NEAR(set.fragments[0].diameter_m, 2 * std::cbrt(3 * 3 * sphere(0.5) / (4 * std::numbers::pi)), 1e-12);
  EXPECT_NEAR(set.fragments[2].diameter_m, 0.5, 1e-12);
  EXPECT_NEAR(set.fragments[0].centre_m.x, 3.0, 1e-12);
  EXPECT_EQ(set.fragment_of_particle[6], no_fragment);  // the plate particle
  // A chain of three, spacing 1: l1 = 2/3.
  EXPECT_NEAR(set.fragments[0].gyration_m2[0], 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(set.fragments[0].gyration_m2[1], 0.0, 1e-12);
  EXPECT_EQ(set.fragments[2].gyration_m2, (std::array<double, 3>{0, 0, 0}));
}

TEST(Fragments, UnwrapsAcrossThePeriodicSeam) {
  NetworkBuilder b({10, 10, 10}, {true, true, false});
  // A chain 9.6 -> 10.4 (0.4) -> 11.2 (1.2) in x, and the same in y near its seam.
  const auto p0 = b.particle({9.6, 5, 5}), p1 = b.particle({0.4, 5, 5}), p2 = b.particle({1.2, 5, 5});
  const auto q0 = b.particle({5, 9.9, 2}), q1 = b.particle({5, 0.7, 2});
  bond(b.snapshot, p1, p0, 3);  // listed from the far side: the order must not matter
  bond(b.snapshot, p1, p2, 3);
  bond(b.snapshot, q0, q1, 4);
  const FragmentSet set = find_fragments(b.snapshot);
  ASSERT_EQ(set.fragments.size(), 2u);
  const Fragment& p = fragment_of(set, b.snapshot, p0);
  EXPECT_EQ(p.particles, 3u);
  EXPECT_NEAR(p.centre_m.x, 0.4, 1e-12);  // 10.4, back inside the box
  EXPECT_NEAR(p.gyration_m2[0], 2 * 0.64 / 3, 1e-12);
  EXPECT_NEAR(p.gyration_m2[1], 0.0, 1e-12);
  const Fragment& q = fragment_of(set, b.snapshot, q1);
  EXPECT_NEAR(q.centre_m.y, 0.3, 1e-12);  // (9.9 + 10.7) / 2
  EXPECT_NEAR(q.gyration_m2[0], 0.16, 1e-12);  // two points 0.8 apart: (0.4)^2
}

TEST(Fragments, GyrationOfKnownShapes) {
  // A square of side a (4 equal particles, a cycle of bonds): l = a^2/4, a^2/4, 0.
  NetworkBuilder b;
  const double a = 1.2;
  const auto s0 = b.particle({1, 1, 5}), s1 = b.particle({1 + a, 1, 5}),
             s2 = b.particle({1 + a, 1 + a, 5}), s3 = b.particle({1, 1 + a, 5});
  bond(b.snapshot, s0, s1, 0);
  bond(b.snapshot, s1, s2, 0);
  bond(b.snapshot, s2, s3, 0);
  bond(b.snapshot, s3, s0, 0);
  // Two unequal spheres L apart: weighted by volume, l1 = m1 m2 L^2 / (m1 + m2)^2.
  const double r1 = 0.5, r2 = 0.25, L = 0.75;
  const auto t0 = b.particle({5, 5, 5}, Role::gouge, r1), t1 = b.particle({5, 5, 5 + L}, Role::gouge, r2);
  bond(b.snapshot, t0, t1, 1);
  const FragmentSet set = find_fragments(b.snapshot);
  const Fragment& sq = fragment_of(set, b.snapshot, s0);
  EXPECT_NEAR(sq.gyration_m2[0], a * a / 4, 1e-12);
  EXPECT_NEAR(sq.gyration_m2[1], a * a / 4, 1e-12);
  EXPECT_NEAR(sq.gyration_m2[2], 0.0, 1e-12);
  EXPECT_NEAR(sq.centre_m.x, 1 + a / 2, 1e-12);
  const Fragment& two = fragment_of(set, b.snapshot, t1);
  const double m1 = sphere(r1), m2 = sphere(r2);
  EXPECT_NEAR(two.gyration_m2[0], m1 * m2 * L * L / ((m1 + m2) * (m1 + m2)), 1e-12);
  EXPECT_NEAR(two.centre_m.z, 5 + L * m2 / (m1 + m2), 1e-12);
}

TEST(Fragments, ParentGrainIsTheMajorityAndBreaksNameDetachedParticles) {
  NetworkBuilder b;
  std::vector<std::int64_t> ids;
  for (int k = 0; k < 5; ++k) ids.push_back(b.particle({1.0 + k, 5, 5}));
  const auto detached = b.particle({5, 8, 8});
  bond(b.snapshot, ids[0], ids[1], 3);
  bond(b.snapshot, ids[1], ids[2], 3);
  bond(b.snapshot, ids[2], ids[3], 3);
  bond(b.snapshot, ids[3], ids[4], 5);  // a mislabelled bond: 3 particles of grain 3, 2 of 5
  BondBreakRecord broke;
  broke.id_i = ids[4];
  broke.id_j = detached;
  broke.grain = 5;
  const BreakGrains breaks({broke});
  const FragmentSet set = find_fragments(b.snapshot, &breaks);
  ASSERT_EQ(set.fragments.size(), 2u);
  EXPECT_EQ(set.fragments[0].grain, 3);
  EXPECT_EQ(set.fragments[1].grain, 5);  // from the break: no intact bond names it
  EXPECT_EQ(find_fragments(b.snapshot).fragments[1].grain, -1);
}

TEST(Fragments, SplittingAgainstAbrasion) {
  NetworkBuilder b({40, 10, 10});
  // Grain 1: 10 particles split 5 + 5 (largest 0.5 <= 0.5: splitting); grain 2: 9 + 1
  // (abrasion); grain 3: whole.
  const auto row = [&](double y, int count, std::int64_t grain, int cut) {
    std::int64_t prev = -1;
    for (int k = 0; k < count; ++k) {
      const auto id = b.particle({1.0 + k, y, 5});
      if (prev >= 0 && k != cut) bond(b.snapshot, prev, id, grain);
      prev = id;
    }
  };
  row(2, 10, 1, 5);
  row(4, 10, 2, 9);
  row(6, 4, 3, -1);
  b.snapshot.step = 1000;
  const auto& id = b.snapshot.particles.id;
  const auto broke = [](std::int64_t step, std::int64_t i, std::int64_t j, std::int64_t grain) {
    BondBreakRecord r;
    r.step = step;
    r.id_i = i;
    r.id_j = j;
    r.grain = grain;
    return r;
  };
  // The lone particle of grain 2 keeps its grain through the breaks. New surface: two breaks
  // in grain 1 (split), one in grain 2 (abraded) up to the snapshot's step; one in the whole
  // grain 3 and one after the snapshot do not count.
  const BreakGrains breaks({broke(500, id[4], id[5], 1), broke(600, id[1], id[11], 1),
                            broke(800, id[20], id[21], 3), broke(900, id[18], id[19], 2),
                            broke(2000, id[2], id[3], 1)});
  const FragmentSet set = find_fragments(b.snapshot, &breaks);
  EXPECT_EQ(set.fragments.size(), 5u);
  const GrainBreakage g = grain_breakage(set, 0.5);
  EXPECT_EQ(g.grains, 3u);
  EXPECT_EQ(g.broken_grains, 2u);
  EXPECT_EQ(g.splitting, 1u);
  EXPECT_EQ(g.abrasion, 1u);
  EXPECT_DOUBLE_EQ(g.splitting_share, 0.5);
  EXPECT_TRUE(std::isnan(g.splitting_area_share));  // no breaks given
  EXPECT_NEAR(grain_breakage(set, 0.5, &b.snapshot, &breaks).splitting_area_share, 2.0 / 3.0, 1e-12);
  const GrainBreakage strict = grain_breakage(set, 0.95);  // 0.9 is then splitting too
  EXPECT_EQ(strict.splitting, 2u);
}

TEST(Fragments, UnknownBondParticleIsAnError) {
  NetworkBuilder b;
  const auto a = b.particle({1, 1, 1});
  bond(b.snapshot, a, 999, 0);
  EXPECT_THROW(find_fragments(b.snapshot), Error);
}

// Components by a plain breadth-first search over an adjacency list.
std::vector<int> brute_force_components(std::size_t n, const Snapshot& s, int& count) {
  std::vector<std::vector<std::size_t>> adj(n);
  for (std::size_t k = 0; k < s.bonds.size(); ++k) {
    const auto i = std::size_t(s.bonds.id_i[k]), j = std::size_t(s.bonds.id_j[k]);
    adj[i].push_back(j);
    adj[j].push_back(i);
  }
  std::vector<int> label(n, -1);
  count = 0;
  for (std::size_t r = 0; r < n; ++r) {
    if (label[r] >= 0) continue;
    std::vector<std::size_t> stack{r};
    label[r] = count;
    while (!stack.empty()) {
      const std::size_t u = stack.back();
      stack.pop_back();
      for (std::size_t v : adj[u])
        if (label[v] < 0) {
          label[v] = count;
          stack.push_back(v);
        }
    }
    ++count;
  }
  return label;
}

TEST(Fragments, UnionFindMatchesBruteForceOnRandomGraphs) {
  std::mt19937_64 rng(2024);
  for (const double mean_degree : {0.3, 0.8, 1.0, 1.5, 3.0}) {
    for (int trial = 0; trial < 4; ++trial) {
      const std::size_t n = 400;
      Snapshot s;
      s.box.lo = {0, 0, 0};
      s.box.hi = {10, 10, 10};
      std::uniform_real_distribution<double> u(0.0, 10.0);
      std::uniform_real_distribution<double> r(0.2, 0.6);
      for (std::size_t k = 0; k < n; ++k) {
        s.particles.id.push_back(std::int64_t(k));
        s.particles.radius_m.push_back(r(rng));
        s.particles.position_m.push_back({u(rng), u(rng), u(rng)});
        s.particles.role.push_back(Role::gouge);
      }
      std::uniform_int_distribution<std::int64_t> pick(0, std::int64_t(n) - 1);
      const auto bonds = std::size_t(mean_degree * double(n) / 2);
      for (std::size_t k = 0; k < bonds; ++k) {
        const auto i = pick(rng), j = pick(rng);
        if (i != j) bond(s, i, j, 0);
      }
      int count = 0;
      const std::vector<int> brute = brute_force_components(n, s, count);
      const FragmentSet set = find_fragments(s);
      ASSERT_EQ(set.fragments.size(), std::size_t(count)) << "degree " << mean_degree;
      // The same partition: labels map one to one, and the sizes and volumes agree.
      std::vector<std::uint32_t> fragment_of_label(std::size_t(count), no_fragment);
      std::vector<std::uint32_t> particles(std::size_t(count), 0);
      std::vector<double> volume(std::size_t(count), 0.0);
      for (std::size_t k = 0; k < n; ++k) {
        auto& f = fragment_of_label[std::size_t(brute[k])];
        if (f == no_fragment) f = set.fragment_of_particle[k];
        EXPECT_EQ(f, set.fragment_of_particle[k]);
        ++particles[std::size_t(brute[k])];
        volume[std::size_t(brute[k])] += sphere(s.particles.radius_m[k]);
      }
      for (int c = 0; c < count; ++c) {
        const Fragment& f = set.fragments[fragment_of_label[std::size_t(c)]];
        EXPECT_EQ(f.particles, particles[std::size_t(c)]);
        EXPECT_NEAR(f.volume_m3, volume[std::size_t(c)], 1e-12);
      }
      for (std::size_t k = 1; k < set.fragments.size(); ++k)
        EXPECT_GE(set.fragments[k - 1].volume_m3, set.fragments[k].volume_m3);
    }
  }
}

TEST(Fragments, BondedLatticeGrainsAcrossTheSeamStayWhole) {
  // Every bond intact: one fragment per grain, each of g^3 particles, its centre at the
  // grain's centre although half the seam grains lie on each side.
  const std::uint32_t L = 12, g = 4;
  const Snapshot s = testing::bonded_lattice(L, g, 1.0);
  const FragmentSet set = find_fragments(s);
  ASSERT_EQ(set.fragments.size(), std::size_t((L / g) * (L / g) * (L / g)));
  for (const Fragment& f : set.fragments) {
    EXPECT_EQ(f.particles, g * g * g);
    // A cube of g^3 points at spacing 1: l = (g^2 - 1) / 12 on every axis.
    for (double l : f.gyration_m2) EXPECT_NEAR(l, (g * g - 1) / 12.0, 1e-9);
    const double x = std::fmod(f.centre_m.x - g / 2.0 + L, double(g));  // grains start at g/2
    EXPECT_NEAR(std::min(x, g - x), g / 2.0, 1e-9);
  }
  EXPECT_EQ(grain_breakage(set, 0.5).broken_grains, 0u);
}

}  // namespace
}  // namespace gouge::analysis
