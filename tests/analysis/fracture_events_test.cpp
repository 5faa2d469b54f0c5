// Fracture events: which breaks split a fragment (hand-built chains and rings, and against a
// forward brute force on random bonded graphs), the grouping of breaks in space and time
// (single linkage, the periodic seam, against an all-pairs grouping), the events' numbers, and
// the events set against the friction (an exact binomial test).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <sstream>

#include "analysis/fracture_events.h"
#include "analysis/fracture_networks.h"
#include "analysis/friction_drops.h"
#include "core/error.h"
#include "io/timeseries_table.h"
#include "network_builder.h"

namespace gouge::analysis {
namespace {

using testing::NetworkBuilder;

void bond(Snapshot& s, std::int64_t i, std::int64_t j, std::int64_t grain = 0) {
  s.bonds.id_i.push_back(i);
  s.bonds.id_j.push_back(j);
  s.bonds.grain.push_back(grain);
}

BondBreakRecord broke(std::int64_t step, std::int64_t i, std::int64_t j, Vec3 midpoint = {},
                      int mode = 1, double energy = 0.0, std::int64_t grain = 0) {
  BondBreakRecord r;
  r.step = step;
  r.time_s = double(step) * 1e-9;
  r.id_i = i;
  r.id_j = j;
  r.grain = grain;
  r.midpoint_m = midpoint;
  r.bond_vector_m = {1, 0, 0};
  r.mode = mode;
  r.elastic_energy_j = energy;
  return r;
}

TEST(ReplayBreaks, ChainAndRingOfHandBuiltBonds) {
  NetworkBuilder b;
  const auto a = b.particle({1, 5, 5}), bb = b.particle({2, 5, 5}), c = b.particle({3, 5, 5}),
             d = b.particle({4, 5, 5});
  const auto e = b.particle({6, 5, 5}), f = b.particle({7, 5, 5}), g = b.particle({6.5, 6, 5});
  const auto plate = b.particle({6, 5, 0.5}, Role::bottom);
  b.snapshot.step = 100;
  bond(b.snapshot, a, bb);  // the chain a-b-c-d lost b-c then c-d
  bond(b.snapshot, e, g);   // the ring e-f-g lost e-f (no split) then f-g (f split off)
  bond(b.snapshot, d, c);   // still intact, yet a break names it below: not known
  const std::vector<BondBreakRecord> breaks = {
      broke(5, e, f),  broke(10, bb, c), broke(12, plate, e), broke(15, f, g),
      broke(20, c, d), broke(30, d, c),  broke(150, a, bb)};
  // The reference without c-d: the state after every break up to its step.
  Snapshot reference = b.snapshot;
  reference.bonds = {};
  bond(reference, a, bb);
  bond(reference, e, g);
  const std::vector<BreakSplit> s = replay_breaks(breaks, reference);
  ASSERT_EQ(s.size(), breaks.size());
  EXPECT_TRUE(s[0].known);
  EXPECT_FALSE(s[0].split);  // e-f inside the ring: e and f still joined through g
  EXPECT_TRUE(s[1].split);   // b-c: {a,b} and {c,d}
  EXPECT_EQ(s[1].larger_particles, 2u);
  EXPECT_EQ(s[1].smaller_particles, 2u);
  EXPECT_TRUE(s[2].known);   // to a plate particle: holds no fragment together
  EXPECT_FALSE(s[2].split);
  EXPECT_TRUE(s[3].split);   // f-g: f alone, {e,g}
  EXPECT_EQ(s[3].larger_particles, 2u);
  EXPECT_EQ(s[3].smaller_particles, 1u);
  // c-d at 20 and again at 30: the later one (latest first) splits c from d, the earlier one
  // then finds them joined. A bond breaks once in a real run; the replay stays exact anyway.
  EXPECT_TRUE(s[5].split);
  EXPECT_FALSE(s[4].split);
  EXPECT_FALSE(s[6].known);  // after the reference's step

  const std::vector<BreakSplit> inconsistent = replay_breaks(breaks, b.snapshot);
  EXPECT_FALSE(inconsistent[4].known);  // its bond is still in the reference
  EXPECT_FALSE(inconsistent[5].known);

  std::vector<BondBreakRecord> unknown = {broke(1, a, 9999)};
  EXPECT_THROW(replay_breaks(unknown, reference), Error);
}

// Forward, by brute force: the number of components (BFS) before and after each break.
std::size_t components(std::size_t n, const std::set<std::pair<int, int>>& bonds) {
  std::vector<std::vector<int>> adjacent(n);
  for (auto [i, j] : bonds) {
    adjacent[std::size_t(i)].push_back(j);
    adjacent[std::size_t(j)].push_back(i);
  }
  std::vector<bool> seen(n, false);
  std::size_t count = 0;
  for (std::size_t s = 0; s < n; ++s) {
    if (seen[s]) continue;
    ++count;
    std::vector<int> stack{int(s)};
    seen[s] = true;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      for (int w : adjacent[std::size_t(v)])
        if (!seen[std::size_t(w)]) seen[std::size_t(w)] = true, stack.push_back(w);
    }
  }
  return count;
}

TEST(ReplayBreaks, AgreesWithForwardBruteForceOnRandomGraphs) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 + int(rng() % 11);
    NetworkBuilder b;
    std::vector<std::int64_t> ids;
    for (int k = 0; k < n; ++k) ids.push_back(b.particle({double(k % 5), double(k / 5), 5}));
    std::set<std::pair<int, int>> bonds;
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j)
        if (rng() % 3 == 0) bonds.insert({i, j});
    std::vector<std::pair<int, int>> order(bonds.begin(), bonds.end());
    std::shuffle(order.begin(), order.end(), rng);
    order.resize(std::min(order.size(), order.size() * std::size_t(rng() % 4) / 3));  // some stay
    std::vector<BondBreakRecord> breaks;
    std::vector<bool> expect_split;
    std::set<std::pair<int, int>> alive = bonds;
    for (std::size_t k = 0; k < order.size(); ++k) {
      const std::size_t before = components(std::size_t(n), alive);
      alive.erase(order[k]);
      expect_split.push_back(components(std::size_t(n), alive) == before + 1);
      breaks.push_back(broke(std::int64_t(k), ids[std::size_t(order[k].first)], ids[std::size_t(order[k].second)]));
    }
    b.snapshot.step = std::int64_t(order.size());
    for (auto [i, j] : alive) bond(b.snapshot, ids[std::size_t(i)], ids[std::size_t(j)]);
    const auto s = replay_breaks(breaks, b.snapshot);
    for (std::size_t k = 0; k < breaks.size(); ++k) {
      ASSERT_TRUE(s[k].known);
      ASSERT_EQ(s[k].split, expect_split[k]) << "trial " << trial << " break " << k;
    }
  }
}

Box box10(std::array<bool, 3> periodic = {true, false, false}) {
  Box box;
  box.lo = {0, 0, 0};
  box.hi = {10, 10, 10};
  box.periodic = periodic;
  return box;
}

TEST(FractureEvents, SingleLinkageInSpaceAndTime) {
  FractureEventOptions o;
  o.max_gap_steps = 10;
  o.max_distance_m = 1.0;
  const std::vector<BondBreakRecord> breaks = {
      broke(0, 1, 2, {2, 5, 5}, 1, 1.0, 3),
      broke(0, 3, 4, {8, 5, 5}, 2, 2.0, 4),    // far away: its own event
      broke(5, 5, 6, {2.9, 5, 5}, 2, 4.0, 3),  // 0.9 from the first: same event
      broke(12, 7, 8, {3.8, 5, 5}, 2, 8.0, 5), // 0.9 from the third, 1.8 from the first: chained
      broke(30, 9, 10, {3.8, 5, 5}, 1, 16.0),  // same place, 18 steps later: new event
  };
  const FractureEvents ev = group_fracture_events(breaks, box10(), {}, o);
  ASSERT_EQ(ev.events.size(), 3u);
  EXPECT_EQ(ev.event_of_break, (std::vector<std::uint32_t>{0, 1, 0, 0, 2}));
  const FractureEvent& e = ev.events[0];
  EXPECT_EQ(e.first_step, 0);
  EXPECT_EQ(e.last_step, 12);
  EXPECT_EQ(e.breaks, 3u);
  EXPECT_EQ(e.tension_breaks, 1u);
  EXPECT_EQ(e.shear_breaks, 2u);
  EXPECT_EQ(e.dominant_mode, "shear");
  EXPECT_EQ(e.grains, 2u);
  EXPECT_DOUBLE_EQ(e.energy_released_j, 13.0);
  EXPECT_NEAR(e.centre_m.x, (2 + 2.9 + 3.8) / 3, 1e-12);
  EXPECT_NEAR(e.extent_m, 2.9 - 2.0, 1e-12);  // the centre is at 2.9
  EXPECT_EQ(e.splits, -1);  // no replay given
  EXPECT_EQ(ev.events[1].dominant_mode, "shear");
  EXPECT_EQ(ev.events[2].dominant_mode, "tension");
  EXPECT_DOUBLE_EQ(ev.events[2].energy_released_j, 16.0);

  // The default distance: twice the median bond length (1 m here).
  EXPECT_DOUBLE_EQ(group_fracture_events(breaks, box10(), {}, {}).max_distance_m, 2.0);
  // Out of step order is refused.
  std::vector<BondBreakRecord> shuffled = breaks;
  std::swap(shuffled[0], shuffled[4]);
  EXPECT_THROW(group_fracture_events(shuffled, box10(), {}, o), Error);
}

TEST(FractureEvents, AcrossThePeriodicSeam) {
  FractureEventOptions o;
  o.max_distance_m = 1.0;
  const std::vector<BondBreakRecord> breaks = {broke(0, 1, 2, {9.8, 5, 5}), broke(1, 3, 4, {0.4, 5, 5})};
  const FractureEvents ev = group_fracture_events(breaks, box10(), {}, o);
  ASSERT_EQ(ev.events.size(), 1u);
  EXPECT_NEAR(ev.events[0].centre_m.x, 0.1, 1e-12);  // (9.8 + 10.4) / 2 = 10.1, back in the box
  EXPECT_NEAR(ev.events[0].extent_m, 0.3, 1e-12);
  // Not periodic: two events.
  EXPECT_EQ(group_fracture_events(breaks, box10({false, false, false}), {}, o).events.size(), 2u);
}

TEST(FractureEvents, GroupingAgreesWithAllPairs) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  for (int trial = 0; trial < 40; ++trial) {
    std::vector<BondBreakRecord> breaks;
    std::int64_t step = 0;
    for (int k = 0; k < 150; ++k) {
      step += std::int64_t(rng() % 4);
      breaks.push_back(broke(step, 2 * k, 2 * k + 1, {u(rng), u(rng), u(rng)}));
    }
    FractureEventOptions o;
    o.max_gap_steps = 1 + std::int64_t(rng() % 20);
    o.max_distance_m = 0.5 + double(rng() % 30) / 10.0;
    const Box box = box10({true, trial % 2 == 0, false});
    const FractureEvents ev = group_fracture_events(breaks, box, {}, o);
    // All pairs, transitive closure by repeated relabelling.
    std::vector<std::size_t> label(breaks.size());
    for (std::size_t k = 0; k < label.size(); ++k) label[k] = k;
    for (bool changed = true; changed;) {
      changed = false;
      for (std::size_t a = 0; a < breaks.size(); ++a)
        for (std::size_t b = 0; b < breaks.size(); ++b) {
          if (std::llabs(breaks[a].step - breaks[b].step) > o.max_gap_steps) continue;
          if (norm(minimum_image(box, breaks[a].midpoint_m, breaks[b].midpoint_m)) > o.max_distance_m) continue;
          const std::size_t m = std::min(label[a], label[b]);
          if (label[a] != m || label[b] != m) changed = true, label[a] = label[b] = m;
        }
    }
    for (std::size_t a = 0; a < breaks.size(); ++a)
      for (std::size_t b = a + 1; b < breaks.size(); ++b)
        ASSERT_EQ(label[a] == label[b], ev.event_of_break[a] == ev.event_of_break[b])
            << "trial " << trial << " breaks " << a << ", " << b;
  }
}

TEST(FractureEvents, SplitsFromTheReplay) {
  NetworkBuilder b;
  const auto p0 = b.particle({1, 5, 5}), p1 = b.particle({2, 5, 5}), p2 = b.particle({3, 5, 5});
  b.snapshot.step = 50;  // all bonds broken by then
  const std::vector<BondBreakRecord> breaks = {broke(1, p0, p1, {1.5, 5, 5}), broke(2, p1, p2, {2.5, 5, 5})};
  const auto splits = replay_breaks(breaks, b.snapshot);
  FractureEventOptions o;
  o.max_distance_m = 1.5;
  const FractureEvents ev = group_fracture_events(breaks, b.snapshot.box, splits, o);
  ASSERT_EQ(ev.events.size(), 1u);
  EXPECT_EQ(ev.events[0].splits, 2);  // {p0 p1 p2} -> {p0} {p1 p2} -> three
  EXPECT_EQ(ev.events[0].largest_piece_split_off, 1u);
  const std::string csv = fracture_events_csv(ev);
  EXPECT_NE(csv.find("\n0,1,2,"), std::string::npos);
  EXPECT_NE(csv.find(",tension,1,0,2,1,,,\n"), std::string::npos) << csv;  // no friction: empty
}

TEST(BinomialTest, ExactTwoSided) {
  // p0 = 1/2 is the sign test.
  for (std::size_t k = 0; k <= 10; ++k)
    EXPECT_NEAR(binomial_two_sided_p(k, 10, 0.5), sign_test_two_sided_p(k, 10), 1e-12) << k;
  // n = 10, p0 = 0.2: P(0) = 0.8^10 = 0.1073741824; the outcomes no more likely are 0 and 4..10,
  // P(X >= 4) = 0.1208738816: 0.228248064. At k = 5 (P = 0.0264241152): 5..10, 0.0327934976.
  EXPECT_NEAR(binomial_two_sided_p(0, 10, 0.2), 0.228248064, 1e-12);
  EXPECT_NEAR(binomial_two_sided_p(5, 10, 0.2), 0.0327934976, 1e-12);
  EXPECT_DOUBLE_EQ(binomial_two_sided_p(3, 0, 0.2), 1.0);
  EXPECT_DOUBLE_EQ(binomial_two_sided_p(0, 5, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(binomial_two_sided_p(1, 5, 0.0), 0.0);
}

TEST(FractureEvents, AgainstFriction) {
  // Rows every 100 steps; friction falls over 0-100, 200-300, 400-500, 600-700 and rises in the
  // other six intervals up to 1000.
  std::string text = "step,friction\n";
  const double mu[] = {0.5, 0.4, 0.6, 0.5, 0.7, 0.6, 0.8, 0.7, 0.9, 1.0, 1.1};
  for (int k = 0; k <= 10; ++k) text += std::to_string(100 * k) + "," + std::to_string(mu[k]) + "\n";
  std::istringstream in(text);
  const FrictionSeries series = FrictionSeries::read(in, "test.csv");
  FractureEventOptions o;
  o.max_distance_m = 0.1;
  o.max_gap_steps = 1;
  // Four events in falling intervals (50, 250, 450, 650), one in a rising one (950).
  const std::vector<BondBreakRecord> breaks = {
      broke(50, 1, 2, {1, 1, 1}), broke(250, 3, 4, {2, 2, 2}), broke(450, 5, 6, {3, 3, 3}),
      broke(650, 7, 8, {4, 4, 4}), broke(950, 9, 10, {5, 5, 5})};
  const FractureEvents ev = group_fracture_events(breaks, box10(), {}, o, &series);
  ASSERT_EQ(ev.events.size(), 5u);
  EXPECT_NEAR(ev.events[0].friction_before, 0.5, 1e-12);
  EXPECT_NEAR(ev.events[0].friction_after, 0.4, 1e-12);
  const EventsAgainstFriction r = events_against_friction(ev, series);
  EXPECT_EQ(r.events, 5u);
  EXPECT_EQ(r.in_drops, 4u);
  EXPECT_DOUBLE_EQ(r.drop_share, 0.4);  // 4 of the 10 intervals from 0 to 1000
  EXPECT_NEAR(r.binomial_p, binomial_two_sided_p(4, 5, 0.4), 1e-15);
  EXPECT_LT(r.binomial_p, 0.2);
}

TEST(FractureNetworks, SamplesAroundEachSplitAndTheSignTest) {
  // Series every 10 steps; three splitting events and one that split nothing.
  std::istringstream text(
      "step,time_s,shear_strain,F_c,K_plus_1\n"
      "0,0,0,5,100\n10,0,0,6,110\n20,0,0,4,150\n30,0,0,3,\n40,0,0,7,90\n50,0,0,8,95\n");
  const gouge::TimeseriesTable series = gouge::read_timeseries_csv(text, "analysis_series.csv");
  FractureEvents ev;
  const auto event = [&](std::int64_t first, std::int64_t last, std::int64_t splits) {
    FractureEvent e;
    e.first_step = first;
    e.last_step = last;
    e.splits = splits;
    e.breaks = 1;
    ev.events.push_back(e);
  };
  event(12, 15, 1);   // 10 -> 20: F_c 6 -> 4 falls, K+1 110 -> 150 rises
  event(20, 20, 2);   // a break at a sample's step: 10 -> 30 (both sides strictly outside)
  event(33, 41, 1);   // 30 -> 50: F_c 3 -> 8 rises, K+1 unknown before
  event(42, 43, 0);   // split nothing: left out
  event(55, 56, 1);   // no sample after: left out
  event(-5, 2, 1);    // no sample before: left out
  const FractureNetworks n = networks_around_splits(ev, series);
  EXPECT_EQ(n.metrics, (std::vector<std::string>{"F_c", "K_plus_1"}));
  ASSERT_EQ(n.events.size(), 3u);
  EXPECT_EQ(n.events[0].step_before, 10);
  EXPECT_EQ(n.events[0].step_after, 20);
  EXPECT_EQ(n.events[1].step_before, 10);
  EXPECT_EQ(n.events[1].step_after, 30);
  EXPECT_EQ(n.events[2].step_before, 30);
  EXPECT_EQ(n.events[2].step_after, 50);
  ASSERT_EQ(n.changes.size(), 2u);
  const NetworkChangeAtSplits& fc = n.changes[0];
  EXPECT_EQ(fc.events, 3u);
  EXPECT_EQ(fc.falls, 2u);  // 6 -> 4, 6 -> 3
  EXPECT_EQ(fc.rises, 1u);  // 3 -> 8
  EXPECT_DOUBLE_EQ(fc.sign_test_p, sign_test_two_sided_p(1, 3));
  EXPECT_DOUBLE_EQ(fc.mean_before, 5.0);
  EXPECT_DOUBLE_EQ(fc.mean_after, 5.0);
  const NetworkChangeAtSplits& k = n.changes[1];
  EXPECT_EQ(k.events, 1u);  // 10 -> 20 only: 10 -> 30 and 30 -> 50 have an empty K+1
  EXPECT_EQ(k.rises, 1u);
  const std::string csv = fracture_networks_csv(n, ev);
  EXPECT_NE(csv.find("event,first_step,last_step,stage,splits,breaks,step_before,step_after,F_c_before,"
                     "F_c_after,K_plus_1_before,K_plus_1_after\n0,12,15,,1,1,10,20,6,4,110,150\n"),
            std::string::npos) << csv;
  EXPECT_NE(fracture_network_change_csv(n).find("\nK_plus_1,1,1,0,1,110,150\n"), std::string::npos);
}

}  // namespace
}  // namespace gouge::analysis
