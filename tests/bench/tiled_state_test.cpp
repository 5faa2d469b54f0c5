// gouge bench --sizes: a sheared state tiled k times along x is k copies of the same layer.
// Checked against the original run itself: particle and contact counts, the plate forces,
// and every particle a few steps on, each against the original's particle moved by c Lx.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "../engine/small_run.h"
#include "bench/tiled_state.h"
#include "core/atomic_file.h"
#include "engine/checkpoint.h"
#include "engine/shear_cell_run.h"
#include "engine/simulation.h"
#include "engine/slots_by_id.h"
#include "io/config_toml.h"

namespace gouge::bench {
namespace {

namespace fs = std::filesystem;

// The run in `dir` as a Simulation, as a resume reads it.
struct Restored {
  explicit Restored(const fs::path& dir)
      : config(parse_config_toml(dir / "config.toml")), sim(config, read_checkpoint_cell(dir / "checkpoint.h5")) {
    read_checkpoint(dir / "checkpoint.h5", sim, progress);
  }
  SimulationConfig config;
  Simulation sim;
  RunProgress progress;
};

void resume_for(const fs::path& dir, std::int64_t steps) {
  RunControl c;
  c.progress = false;
  c.stop_after_steps = steps;
  ASSERT_EQ(resume_run(parse_config_toml(dir / "config.toml"), dir, c).state, "stopped");
}

double relative_difference(const Vec3& a, const Vec3& b) { return norm(a - b) / norm(b); }

class TiledState : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    // A small cell in shear (the default cell's physics, 400 grains), stopped there.
    dir_ = new fs::path(testing::fresh_folder("tiling"));
    const SimulationConfig config = testing::small_cell_config(100.0);
    RunControl c;
    c.progress = false;
    c.stop_after_steps = 2000;
    RunSummary s = start_run(config, *dir_ / "original", c);
    for (int chunk = 0; chunk < 40 && s.shear_strain < 0.002; ++chunk) s = resume_run(config, *dir_ / "original", c);
    ASSERT_GT(s.shear_strain, 0.002) << "the small cell did not reach shear";
    write_text_atomically(*dir_ / "original" / "bench_prepared.json", "{\"target_shear_strain\": 0.002}\n");
    make_tiled_state(*dir_ / "original", *dir_ / "tiled", kCopies);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  static constexpr int kCopies = 3;
  static fs::path* dir_;
};

fs::path* TiledState::dir_ = nullptr;

TEST_F(TiledState, HasThreeTimesTheParticlesPairsContactsAndPlateForce) {
  const Restored original(*dir_ / "original"), tiled(*dir_ / "tiled");
  const Simulation &a = original.sim, &b = tiled.sim;
  EXPECT_EQ(b.particle_count(), 3 * a.particle_count());
  EXPECT_EQ(b.gouge_count(), 3 * a.gouge_count());
  EXPECT_EQ(b.cell().top_end - b.cell().top_begin, 3 * (a.cell().top_end - a.cell().top_begin));
  EXPECT_EQ(b.pairs().size(), 3 * a.pairs().size());
  ASSERT_GT(a.measure().contacts, 100);
  EXPECT_EQ(b.measure().contacts, 3 * a.measure().contacts);
  EXPECT_DOUBLE_EQ(b.cell().box.length().x, 3 * a.cell().box.length().x);
  EXPECT_EQ(b.step_count(), a.step_count());
  EXPECT_EQ(b.top_plate_displacement_x_m(), a.top_plate_displacement_x_m());
  EXPECT_EQ(tiled.progress.stage, Stage::shear);
  // The plate forces before the first step: sums of three copies of the same forces.
  EXPECT_LT(relative_difference(b.plate_forces().top_n, 3.0 * a.plate_forces().top_n), 1e-12);
  EXPECT_LT(relative_difference(b.plate_forces().bottom_n, 3.0 * a.plate_forces().bottom_n), 1e-12);
  EXPECT_EQ(tiled.config.cell.particles, 3 * original.config.cell.particles);
}

TEST_F(TiledState, EveryCopyMovesAsTheOriginalForAFewSteps) {
  // Resumed copies of both, so that the other test sees the states as made.
  for (const char* name : {"original", "tiled"})
    fs::copy(*dir_ / name, *dir_ / (std::string(name) + "_run"), fs::copy_options::recursive);
  resume_for(*dir_ / "original_run", 5);
  resume_for(*dir_ / "tiled_run", 5);
  const Restored original(*dir_ / "original_run"), tiled(*dir_ / "tiled_run");
  const Simulation &a = original.sim, &b = tiled.sim;
  ASSERT_EQ(b.step_count(), a.step_count());
  // A pair joined to the wrong copy would lose a contact force of a few N on a grain of
  // ~1e-7 kg: micrometres in 5 steps, where rounding gives less than 1e-12 m.
  const SlotsById slot_in_a(a.cell().particles.id);
  const double lx = a.cell().box.length().x;
  std::size_t checked = 0;
  for (std::size_t s = 0; s < b.cell().particles.size(); ++s) {
    const std::int64_t id = b.cell().particles.id[s];
    const std::int32_t p = slot_in_a.find(id / 3);
    ASSERT_GE(p, 0) << "tiled id " << id << " has no original";
    const Vec3 expected = a.cell().particles.position_m[p] + Vec3{static_cast<double>(id % 3) * lx, 0.0, 0.0};
    ASSERT_LT(norm(minimum_image(b.cell().box, expected, b.cell().particles.position_m[s])), 1e-12) << "id " << id;
    ASSERT_LT(norm(b.cell().particles.velocity_m_per_s[s] - a.cell().particles.velocity_m_per_s[p]), 1e-9) << "id " << id;
    ++checked;
  }
  EXPECT_EQ(checked, 3 * a.particle_count());
  EXPECT_LT(relative_difference(b.plate_forces().top_n, 3.0 * a.plate_forces().top_n), 1e-9);
  EXPECT_NEAR(b.thickness_m(), a.thickness_m(), 1e-12);
}

TEST(TileAlongX, APairAcrossThePeriodicBoundaryJoinsNeighbouringCopies) {
  // Box [0, 1) in x; grain 0 at x = 0.95 touches grain 1 at x = 0.05 across the boundary.
  // Two copies, copy by copy in the slots: ids 0, 2 (copy 0: 0.95, 0.05), 1, 3 (copy 1:
  // 1.95, 1.05). Copy 0's grain 0 (0.95) touches grain 1 at 1.05 (id 3); copy 1's (1.95)
  // touches the one at 0.05 (id 2, through the boundary of the 2-long box).
  WholeState w;
  w.cell.box.lo = {0.0, 0.0, 0.0};
  w.cell.box.hi = {1.0, 1.0, 1.0};
  w.cell.particles.add(0, Role::gouge, 0.06, 1000.0, {0.95, 0.5, 0.5});
  w.cell.particles.add(1, Role::gouge, 0.06, 1000.0, {0.05, 0.5, 0.5});
  w.cell.particles.force_n = {{1.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}};
  w.cell.particles.torque_n_m.assign(2, Vec3{});
  w.cell.gouge_count = w.cell.bottom_begin = w.cell.bottom_end = w.cell.top_begin = w.cell.top_end = 2;
  w.pairs.i = {0};
  w.pairs.j = {1};
  w.pairs.spring_m = {{0.0, 0.25, 0.0}};
  w.pairs.force_on_i_n = {{-1.0, 0.0, 0.0}};
  w.pairs.torque_on_i_n_m = w.pairs.torque_on_j_n_m = {Vec3{}};
  const WholeState t = tile_along_x(w, 2);
  const auto& ps = t.cell.particles;
  ASSERT_EQ(ps.size(), 4u);
  EXPECT_EQ(ps.id, (std::vector<std::int64_t>{0, 2, 1, 3}));
  EXPECT_EQ(ps.position_m[2].x, 1.95);
  EXPECT_EQ(ps.position_m[3].x, 1.05);
  EXPECT_EQ(t.cell.box.hi.x, 2.0);
  EXPECT_EQ(t.cell.gouge_count, 4u);
  ASSERT_EQ(t.pairs.size(), 2u);
  EXPECT_EQ(ps.id[t.pairs.i[0]], 0);
  EXPECT_EQ(ps.id[t.pairs.j[0]], 3);
  EXPECT_EQ(ps.id[t.pairs.i[1]], 1);
  EXPECT_EQ(ps.id[t.pairs.j[1]], 2);
  EXPECT_EQ(t.pairs.spring_m[1], (Vec3{0.0, 0.25, 0.0}));
  EXPECT_EQ(t.pairs.force_on_i_n[1], (Vec3{-1.0, 0.0, 0.0}));
  EXPECT_EQ(ps.force_n[3], (Vec3{-1.0, 0.0, 0.0}));
}

}  // namespace
}  // namespace gouge::bench
