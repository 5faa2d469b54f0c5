// snapshot_of on one rank (read from the state) gives the snapshot of gather_whole_state's path
// (what several ranks take), field by field, side walls included.
#include <gtest/gtest.h>

#include "engine/checkpoint.h"
#include "engine/communicator.h"
#include "engine/run_progress.h"
#include "engine/shear_cell_run.h"
#include "engine/simulation.h"
#include "engine/state_snapshot.h"
#include "small_run.h"

namespace gouge {
namespace {

template <class T>
void expect_same(const std::vector<T>& a, const std::vector<T>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k], b[k]) << what << " " << k;
}

TEST(StateSnapshot, one_rank_path_equals_the_gathered_one) {
  const SimulationConfig config = testing::small_cell_config(0.01);
  ASSERT_TRUE(config.cell.periodic_y == false);  // (side walls: their contacts are compared too)
  const auto dir = testing::fresh_folder("state_snapshot");
  RunControl until_shear;
  until_shear.progress = false;
  until_shear.on_progress = [](const RunProgressReport& r) { return r.stage != "shear" || r.shear_strain < 0.002; };
  ASSERT_EQ(start_run(config, dir, until_shear).state, "stopped");
  Simulation sim(config, read_checkpoint_cell(dir / "checkpoint.h5"), serial_communicator());
  RunProgress progress;
  read_checkpoint(dir / "checkpoint.h5", sim, progress);
  for (int steps = 0; steps < 3; ++steps) {
    sim.step();
    const Snapshot fast = snapshot_of(sim, 0.5), gathered = snapshot_of_gathered(sim, 0.5);
    EXPECT_EQ(fast.step, gathered.step);
    EXPECT_EQ(fast.time_s, gathered.time_s);
    expect_same(fast.particles.id, gathered.particles.id, "id");
    expect_same(fast.particles.radius_m, gathered.particles.radius_m, "radius");
    expect_same(fast.particles.position_m, gathered.particles.position_m, "position");
    expect_same(fast.particles.velocity_m_per_s, gathered.particles.velocity_m_per_s, "velocity");
    expect_same(fast.particles.angular_velocity_rad_per_s, gathered.particles.angular_velocity_rad_per_s, "omega");
    expect_same(fast.particles.role, gathered.particles.role, "role");
    expect_same(fast.contacts.id_i, gathered.contacts.id_i, "contact id_i");
    expect_same(fast.contacts.id_j, gathered.contacts.id_j, "contact id_j");
    expect_same(fast.contacts.force_normal_n, gathered.contacts.force_normal_n, "force_normal");
    expect_same(fast.contacts.force_tangential_n, gathered.contacts.force_tangential_n, "force_tangential");
    expect_same(fast.contacts.contact_point_m, gathered.contacts.contact_point_m, "contact_point");
    expect_same(fast.contacts.branch_m, gathered.contacts.branch_m, "branch");
    expect_same(fast.contacts.overlap_m, gathered.contacts.overlap_m, "overlap");
    std::size_t walls = 0;
    for (auto id : fast.contacts.id_j) walls += id == wall_id::side_lo || id == wall_id::side_hi;
    EXPECT_GT(walls, 0u) << "no side-wall contact: the walls' part is not compared";
    EXPECT_GT(fast.contacts.id_i.size(), 500u);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gouge
