// The force pass (compute_contact_forces) goes a block of particles at a time and sums each
// particle as soon as its pairs are done, or at the end when they lie far away in memory or on
// another thread's blocks. Whatever the schedule, every particle must get the sum of exactly its
// own pairs, in the order of its partners' ids, plus its side walls: checked here bit for bit
// against the whole pair pass followed by a plain sum written in the test, on 1, 2 and 3
// threads (split evenly, and unevenly as the threads' balance may split them), with partners
// near and far in slot order, ghosts, plates and both walls.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>
#include <vector>

#include "engine/contact_forces.h"
#include "engine/lane_kernels.h"
#include "engine/neighbour_list.h"
#include "physics/material.h"
#include "physics/restitution.h"

namespace gouge {
namespace {

constexpr std::size_t kGouge = 3000, kPlate = 200, kGhosts = 300;
constexpr std::size_t kLocal = kGouge + kPlate;
constexpr double kLx = 0.02, kLy = 0.005, kLz = 0.01;

HertzMindlinLaw hertz(double friction) {
  const double g = 22e9, nu = 0.25, y = physics::youngs_modulus_pa(g, nu);
  HertzMindlinLaw law;
  law.params = {physics::effective_youngs_modulus_pa(y, nu), physics::effective_shear_modulus_pa(y, nu), friction,
                physics::exact_hertz_damping_factor(0.5)};
  return law;
}

struct Cell {
  Box box;
  ParticleStore particles;
  PairList pairs;
  SideWalls walls;
};

// Gouge, then plate particles (local), then ghosts; ids shuffled against the slots. Each local
// particle gets partners a few slots away (the common case after the spatial sort), and some
// anywhere in the cell or among the ghosts, except a run of slots that only gets partners; half
// of the pairs touch, some grains touch a wall.
Cell make_cell(unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Cell c;
  c.box.lo = {0, 0, 0};
  c.box.hi = {kLx, kLy, kLz};
  c.box.periodic = {true, false, false};
  const std::size_t total = kLocal + kGhosts;
  // (the run of slots without pairs of their own has the largest ids: it is always the j)
  constexpr std::size_t kRunFirst = 1000, kRunEnd = 1800;
  std::vector<std::int64_t> ids(total), run_ids(kRunEnd - kRunFirst);
  std::iota(ids.begin(), ids.end(), 0);
  std::shuffle(ids.begin(), ids.end() - static_cast<std::ptrdiff_t>(run_ids.size()), rng);
  std::copy(ids.end() - static_cast<std::ptrdiff_t>(run_ids.size()), ids.end(), run_ids.begin());
  std::shuffle(run_ids.begin(), run_ids.end(), rng);
  ids.erase(ids.end() - static_cast<std::ptrdiff_t>(run_ids.size()), ids.end());
  ids.insert(ids.begin() + kRunFirst, run_ids.begin(), run_ids.end());
  auto& ps = c.particles;
  for (std::size_t p = 0; p < total; ++p) {
    const Role role = p < kGouge || p >= kLocal ? Role::gouge : Role::bottom;
    ps.add(ids[p], role, 2.5e-4 * (0.9 + 0.2 * u(rng)), 2650.0, {u(rng) * kLx, u(rng) * kLy, u(rng) * kLz});
    ps.velocity_m_per_s.back() = {u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5};
    ps.angular_velocity_rad_per_s.back() = {1e3 * (u(rng) - 0.5), 1e3 * (u(rng) - 0.5), 1e3 * (u(rng) - 0.5)};
  }
  std::set<std::pair<std::int32_t, std::int32_t>> listed;
  for (std::size_t a = 0; a < kLocal; ++a) {
    // a long run of slots with no pairs of their own (partners only: as plate particles often
    // are): many blocks of the pass with hardly a pair
    if (a >= kRunFirst && a < kRunEnd) continue;
    for (int m = 0; m < 3; ++m) {
      const double kind = u(rng);
      std::int64_t b = kind < 0.8 ? static_cast<std::int64_t>(a) + static_cast<std::int64_t>(rng() % 400) - 200
                       : kind < 0.93 ? static_cast<std::int64_t>(rng() % kLocal)
                                     : static_cast<std::int64_t>(kLocal + rng() % kGhosts);
      if (b < 0 || b >= static_cast<std::int64_t>(total) || b == static_cast<std::int64_t>(a)) continue;
      std::int32_t i = static_cast<std::int32_t>(a), j = static_cast<std::int32_t>(b);
      if (ps.id[i] > ps.id[j]) std::swap(i, j);
      if (!listed.insert({i, j}).second) continue;
      // place the later of the two next to the other: touching (overlap up to 1 %) or not
      const double rsum = ps.radius_m[i] + ps.radius_m[j];
      const double gap = u(rng) < 0.5 ? -0.01 * rsum * u(rng) : 0.05 * rsum * u(rng);
      Vec3 dir{u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5};
      dir = dir * (1.0 / norm(dir));
      Vec3 x = ps.position_m[a] + dir * (rsum + gap);
      x.x = std::fmod(x.x + kLx, kLx);
      x.y = std::clamp(x.y, 0.0, kLy);
      ps.position_m[static_cast<std::size_t>(b)] = x;
      c.pairs.i.push_back(i);
      c.pairs.j.push_back(j);
      c.pairs.spring_m.push_back(u(rng) < 0.5 ? Vec3{} : Vec3{1e-7 * u(rng), -1e-7 * u(rng), 2e-7 * u(rng)});
    }
  }
  index_pairs(c.pairs, ps, kLocal);
  // what the last pass left: a sum that read a pair before this pass computed it would show it
  c.pairs.force_on_i_n.assign(c.pairs.size(), Vec3{9, 9, 9});
  c.pairs.torque_on_i_n_m.assign(c.pairs.size(), Vec3{9, 9, 9});
  c.pairs.torque_on_j_n_m.assign(c.pairs.size(), Vec3{9, 9, 9});
  c.walls.present = true;
  c.walls.y_lo_m = 0.0;
  c.walls.y_hi_m = kLy;
  c.walls.skin_m = 5e-5;
  c.walls.law = hertz(0.0);  // frictionless: the walls add to the force only
  return c;
}

struct Sums {
  std::vector<Vec3> force, torque;
  PairList pairs;  // with the whole pass's results
};

// The whole pair pass, then each local particle's pairs in the order of its partners' ids.
Sums plain_sums(const ContactLaw& law, double dt, Cell c) {
  evaluate_pair_forces(law, dt, c.box, c.particles, c.pairs);
  const auto& id = c.particles.id;
  Sums s{std::vector<Vec3>(kLocal), std::vector<Vec3>(kLocal), {}};
  for (std::size_t p = 0; p < kLocal; ++p) {
    std::vector<std::pair<std::int64_t, std::size_t>> partners;  // (partner id, pair)
    for (std::size_t k = 0; k < c.pairs.size(); ++k) {
      if (static_cast<std::size_t>(c.pairs.i[k]) == p) partners.push_back({id[c.pairs.j[k]], k});
      if (static_cast<std::size_t>(c.pairs.j[k]) == p) partners.push_back({id[c.pairs.i[k]], k});
    }
    std::sort(partners.begin(), partners.end());
    for (const auto& [partner, k] : partners) {
      if (static_cast<std::size_t>(c.pairs.i[k]) == p) {
        s.force[p] += c.pairs.force_on_i_n[k];
        s.torque[p] += c.pairs.torque_on_i_n_m[k];
      } else {
        s.force[p] -= c.pairs.force_on_i_n[k];
        s.torque[p] += c.pairs.torque_on_j_n_m[k];
      }
    }
  }
  s.pairs = c.pairs;
  return s;
}

// One pass on a copy of `start`, checked against the plain sums, and its pairs' results (which
// the files and the contact count read) against the whole pass's.
void check_pass(const ContactLaw& law, double dt, const Cell& start, const Sums& expected, ThreadShares* shares) {
  Cell c = start;
  compute_contact_forces(law, dt, c.box, c.particles, kLocal, c.pairs, c.walls, shares);
  ASSERT_EQ(c.pairs.force_on_i_n, expected.pairs.force_on_i_n);
  ASSERT_EQ(c.pairs.torque_on_i_n_m, expected.pairs.torque_on_i_n_m);
  ASSERT_EQ(c.pairs.torque_on_j_n_m, expected.pairs.torque_on_j_n_m);
  ASSERT_EQ(c.pairs.spring_m, expected.pairs.spring_m);
  int touching_walls = 0;
  for (std::size_t p = 0; p < kLocal; ++p) {
    if (c.walls.force_lo_n[p] + c.walls.force_hi_n[p] != Vec3{}) ++touching_walls;
    // (the walls after the pairs, low then high)
    const Vec3 want = expected.force[p] + c.walls.force_lo_n[p] + c.walls.force_hi_n[p];
    ASSERT_EQ(c.particles.force_n[p], want) << "particle " << p;
    ASSERT_EQ(c.particles.torque_n_m[p], expected.torque[p]) << "particle " << p;
  }
  // a wall pushes only the grains that reach it, away from it
  for (std::size_t p = 0; p < kGouge; ++p) {
    const double y = c.particles.position_m[p].y, r = c.particles.radius_m[p];
    EXPECT_EQ(c.walls.force_lo_n[p].y > 0.0, y < r) << p;
    EXPECT_EQ(c.walls.force_hi_n[p].y < 0.0, kLy - y < r) << p;
  }
  EXPECT_GT(touching_walls, 20);
  for (std::size_t p = kLocal; p < c.particles.size(); ++p) EXPECT_EQ(c.particles.force_n[p], Vec3{}) << "ghost " << p;
}

TEST(ForcePass, every_particle_gets_its_own_pairs_in_id_order_on_any_thread_count) {
  const ContactLaw law = hertz(0.5);
  const double dt = 2e-8;
  const Cell start = make_cell(7);
  const Sums expected = plain_sums(law, dt, start);
  const int threads_before = omp_get_max_threads();
  for (int threads : {1, 2, 3}) {
    SCOPED_TRACE(threads);
    omp_set_num_threads(threads);
    check_pass(law, dt, start, expected, nullptr);  // the even split
    if (threads == 1) continue;
    // the blocks split far towards the first thread, as the threads' balance may split them
    ThreadShares shares;
    shares.cuts.assign(static_cast<std::size_t>(threads) + 1, 1.0);
    shares.cuts[0] = 0.0;
    for (int t = 1; t < threads; ++t) shares.cuts[static_cast<std::size_t>(t)] = 0.8 + 0.05 * t;
    check_pass(law, dt, start, expected, &shares);
    // the pass leaves a split for the next one: the threads' cuts, in order, from 0 to 1
    ASSERT_EQ(shares.cuts.size(), static_cast<std::size_t>(threads) + 1);
    EXPECT_EQ(shares.cuts.front(), 0.0);
    EXPECT_EQ(shares.cuts.back(), 1.0);
    EXPECT_TRUE(std::is_sorted(shares.cuts.begin(), shares.cuts.end()));
  }
  omp_set_num_threads(threads_before);
}

// An interaction added after the contacts and the walls (as the bonds will be): a term of its
// own on each local particle, from the particle's id so that no slot or thread enters it.
struct IdTerm : Interaction {
  std::vector<int> calls;  // per slot: how often add_to saw it (threads get disjoint lists)
  static Vec3 term(std::int64_t id) { return Vec3{1e-3 * static_cast<double>(id % 17), -0.5, 1.0 / (1.0 + id)}; }
  void prepare(const ParticleStore&, std::size_t local_count, std::uint64_t) override { calls.assign(local_count, 0); }
  double add_to(const ForcePass& pass, const std::int32_t* list, std::size_t count) override {
    for (std::size_t q = 0; q < count; ++q) {
      const auto p = static_cast<std::size_t>(list[q]);
      ++calls[p];
      pass.particles.force_n[p] += term(pass.particles.id[p]);
      pass.particles.torque_n_m[p] += term(pass.particles.id[p]) * 2.0;
    }
    return 0.0;
  }
};

TEST(ForcePass, added_interactions_come_after_the_contacts_in_their_order_once_a_particle) {
  const ContactLaw law = hertz(0.5);
  const double dt = 2e-8;
  const Cell start = make_cell(11);
  const Sums expected = plain_sums(law, dt, start);
  const int threads_before = omp_get_max_threads();
  for (int threads : {1, 2, 3}) {
    SCOPED_TRACE(threads);
    omp_set_num_threads(threads);
    Cell c = start;
    IdTerm extra;
    Interaction* const added[2] = {&c.walls, &extra};
    compute_forces(law, dt, c.box, c.particles, kLocal, c.pairs, added);
    for (std::size_t p = 0; p < kLocal; ++p) {
      ASSERT_EQ(extra.calls[p], 1) << "particle " << p;
      const Vec3 t = IdTerm::term(c.particles.id[p]);
      // one fixed sequence of additions: contacts, lower wall, upper wall, the added term
      const Vec3 want = expected.force[p] + c.walls.force_lo_n[p] + c.walls.force_hi_n[p] + t;
      ASSERT_EQ(c.particles.force_n[p], want) << "particle " << p;
    }
    // in the other order the term comes before the walls: other sums where a wall touches
    Cell d = start;
    IdTerm first;
    Interaction* const reversed[2] = {&first, &d.walls};
    compute_forces(law, dt, d.box, d.particles, kLocal, d.pairs, reversed);
    for (std::size_t p = 0; p < kLocal; ++p) {
      const Vec3 want = expected.force[p] + IdTerm::term(d.particles.id[p]) + d.walls.force_lo_n[p] + d.walls.force_hi_n[p];
      ASSERT_EQ(d.particles.force_n[p], want) << "particle " << p;
    }
  }
  omp_set_num_threads(threads_before);
}

}  // namespace
}  // namespace gouge
