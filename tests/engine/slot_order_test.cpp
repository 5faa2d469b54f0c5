// The same cell with its particles in other slots (as another rank count, the spatial sort or
// a resume numbers them) moves with the same bits: pairs are oriented and forces summed by
// global id, plate sums are exact. This is what makes a run independent of the rank count.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>

#include "engine/simulation.h"
#include "io/config_toml.h"
#include "model/psd.h"
#include "small_run.h"

namespace gouge {
namespace {

// positions and angular velocities by id after `steps` steps
std::map<std::int64_t, std::pair<Vec3, Vec3>> state_after(ShearCell cell, const SimulationConfig& config, int steps) {
  Simulation sim(config, std::move(cell));
  TopPlateMotion approach;
  approach.vertical = VerticalControl::approach;
  approach.approach_velocity_m_per_s = 10.0;
  sim.set_motion(approach);
  for (int k = 0; k < steps; ++k) sim.step();
  std::map<std::int64_t, std::pair<Vec3, Vec3>> out;
  const auto& ps = sim.cell().particles;
  for (std::size_t p = 0; p < ps.size(); ++p)
    out[ps.id[p]] = {ps.position_m[p], ps.angular_velocity_rad_per_s[p]};
  return out;
}

TEST(SlotOrder, does_not_change_a_single_bit) {
  const SimulationConfig config = testing::small_cell_config(0.01);
  const auto diameters = sample_diameters(config.psd, config.cell.particles, config.seed);
  const ShearCell cell = build_shear_cell(config, diameters, psd_mean_diameter(config.psd));
  // the gouge in reverse, the plates shuffled within their ranges
  ShearCell other = cell;
  std::vector<std::size_t> order(cell.particles.size());
  for (std::size_t p = 0; p < order.size(); ++p) order[p] = p;
  std::reverse(order.begin(), order.begin() + cell.gouge_count);
  std::mt19937_64 rng(3);
  std::shuffle(order.begin() + cell.bottom_begin, order.begin() + cell.bottom_end, rng);
  std::shuffle(order.begin() + cell.top_begin, order.begin() + cell.top_end, rng);
  auto& o = other.particles;
  const auto& c = cell.particles;
  for (std::size_t p = 0; p < order.size(); ++p) {
    o.id[p] = c.id[order[p]];
    o.role[p] = c.role[order[p]];
    o.radius_m[p] = c.radius_m[order[p]];
    o.mass_kg[p] = c.mass_kg[order[p]];
    o.inverse_mass[p] = c.inverse_mass[order[p]];
    o.inverse_inertia[p] = c.inverse_inertia[order[p]];
    o.position_m[p] = c.position_m[order[p]];
  }
  // 3000 steps: the plate reaches the grains and every particle has contacts
  const auto a = state_after(cell, config, 3000), b = state_after(other, config, 3000);
  ASSERT_EQ(a.size(), b.size());
  std::size_t moved = 0;
  for (const auto& [id, s] : a) {
    ASSERT_EQ(s.first, b.at(id).first) << "particle " << id;
    ASSERT_EQ(s.second, b.at(id).second) << "particle " << id;
    if (norm2(s.second) > 0) ++moved;
  }
  EXPECT_GT(moved, 100u);  // (of 400 grains: the comparison covers grains in contact)
}

}  // namespace
}  // namespace gouge
