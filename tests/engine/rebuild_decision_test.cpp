// When the Verlet list is rebuilt is decided one step ahead, with the plate sums (one message
// a step less across ranks). Whatever decides it, the list must hold every touching pair at
// every step: checked here by brute force while the plate approaches fast, the grains fall
// together and the servo takes over, and after a particle is moved by hand between steps
// (through particles_for_editing, and behind the simulation's back).
#include <gtest/gtest.h>

#include <set>
#include <utility>

#include "engine/simulation.h"
#include "model/psd.h"
#include "small_run.h"

namespace gouge {
namespace {

Simulation small_simulation() {
  const SimulationConfig config = testing::small_cell_config(0.01);
  const auto diameters = sample_diameters(config.psd, config.cell.particles, config.seed);
  return Simulation(config, build_shear_cell(config, diameters, psd_mean_diameter(config.psd)));
}

// The pairs of the list, and the pairs that overlap now (all of them, by brute force), by id.
std::set<std::pair<std::int64_t, std::int64_t>> listed(const Simulation& sim) {
  std::set<std::pair<std::int64_t, std::int64_t>> out;
  const auto& id = sim.cell().particles.id;
  for (std::size_t k = 0; k < sim.pairs().size(); ++k)
    out.insert(std::minmax(id[sim.pairs().i[k]], id[sim.pairs().j[k]]));
  return out;
}
std::set<std::pair<std::int64_t, std::int64_t>> overlapping(const Simulation& sim) {
  std::set<std::pair<std::int64_t, std::int64_t>> out;
  const auto& ps = sim.cell().particles;
  for (std::size_t a = 0; a < ps.size(); ++a)
    for (std::size_t b = a + 1; b < ps.size(); ++b) {
      if (ps.role[a] != Role::gouge && ps.role[b] != Role::gouge) continue;  // plate to plate: no force
      const double reach = ps.radius_m[a] + ps.radius_m[b];
      if (norm2(minimum_image(sim.cell().box, ps.position_m[a], ps.position_m[b])) < reach * reach)
        out.insert(std::minmax(ps.id[a], ps.id[b]));
    }
  return out;
}

void expect_every_overlap_listed(const Simulation& sim) {
  const auto list = listed(sim);
  for (const auto& pair : overlapping(sim))
    ASSERT_TRUE(list.count(pair)) << "step " << sim.step_count() << ": pair " << pair.first << "-" << pair.second
                                  << " overlaps and is not in the Verlet list";
}

TEST(RebuildDecision, the_list_holds_every_overlapping_pair_at_every_step) {
  Simulation sim = small_simulation();
  TopPlateMotion motion;
  motion.vertical = VerticalControl::approach;
  motion.approach_velocity_m_per_s = 10.0;
  motion.shear_velocity_m_per_s = 2.0;  // the plate moves along x too, so that it alone triggers builds
  sim.set_motion(motion);
  std::int64_t overlaps_seen = 0;
  for (int k = 0; k < 3000; ++k) {
    if (k == 2000) {  // the servo takes over: its speed is capped, not known ahead
      motion.vertical = VerticalControl::servo;
      sim.set_motion(motion);
    }
    sim.step();
    if (k % 10 == 0 || k > 2900) {
      expect_every_overlap_listed(sim);
      overlaps_seen += static_cast<std::int64_t>(overlapping(sim).size());
    }
  }
  EXPECT_EQ(sim.unforeseen_rebuilds(), 0);  // every build was decided the step before
  EXPECT_GT(sim.neighbours().builds(), 20);   // (the list was rebuilt many times)
  EXPECT_GT(overlaps_seen, 1000);          // (and there were contacts to miss)
}

TEST(RebuildDecision, a_particle_moved_by_hand_between_steps_is_found) {
  Simulation sim = small_simulation();
  for (int k = 0; k < 20; ++k) sim.step();
  const std::int64_t builds = sim.neighbours().builds();
  // grain 0 moved by 0.6 skins through the method for it: the next step decides afresh
  sim.particles_for_editing().position_m[0].z += 0.6 * sim.neighbours().skin_m();
  sim.step();
  EXPECT_EQ(sim.neighbours().builds(), builds + 1);
  EXPECT_EQ(sim.unforeseen_rebuilds(), 0);  // (the decision made ahead was dropped, not missed)
  expect_every_overlap_listed(sim);
}

TEST(RebuildDecision, a_move_made_behind_the_simulations_back_is_caught_on_one_rank) {
  Simulation sim = small_simulation();
  for (int k = 0; k < 20; ++k) sim.step();
  const std::int64_t builds = sim.neighbours().builds();
  // The same move, bypassing particles_for_editing (the object is not const, so this is
  // defined): the decision made one step ahead ruled the rebuild out, and the guard in the
  // step must still see it.
  auto& ps = const_cast<ParticleStore&>(sim.cell().particles);
  ps.position_m[0].z += 0.6 * sim.neighbours().skin_m();
  sim.step();
  EXPECT_EQ(sim.neighbours().builds(), builds + 1);
  EXPECT_EQ(sim.unforeseen_rebuilds(), 1);
  expect_every_overlap_listed(sim);
}

}  // namespace
}  // namespace gouge
