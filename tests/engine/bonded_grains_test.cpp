// Breakable grains in the engine: aggregates of small particles joined by brittle-beam bonds
// (grains.kind = "aggregate"). Checked here: the bonds join particles of one grain and never
// meet as contacts; an aggregate in free flight keeps its energy (kinetic + the bonds' elastic
// energy), which a wrong sign in a bond's force or torque sum, or a wrong orientation update,
// breaks at once; bonds break, each recorded once, and the pair becomes a contact; the same
// bits at 1 and 2 threads; a checkpoint in the middle of the breaking resumes with the bits and
// the breaks of the run left alone.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <map>
#include <random>
#include <set>

#include "core/error.h"
#include "engine/checkpoint.h"
#include "engine/simulation.h"
#include "engine/state_snapshot.h"
#include "io/snapshot_hdf5.h"
#include "io/config_toml.h"
#include "model/psd.h"
#include "../restamp_checksum.h"
#include "small_run.h"

namespace gouge {
namespace {

SimulationConfig aggregate_config(int grains, std::vector<std::string> extra = {}) {
  std::vector<std::string> set = {"grains.kind=aggregate", "cell.particles=" + std::to_string(grains),
                                  "cell.length_x_diameters=5", "cell.width_y_diameters=4",
                                  "cell.periodic_y=true"};
  set.insert(set.end(), extra.begin(), extra.end());
  return parse_config_text("", "<test>", set);
}

ShearCell cell_of(const SimulationConfig& config) {
  return build_shear_cell(config, sample_diameters(config.psd, config.cell.particles, config.seed),
                          psd_mean_diameter(config.psd));
}

// Random velocities and spins for the gouge (the same for the same seed).
void shake(Simulation& sim, double speed_m_per_s, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  ParticleStore& ps = sim.particles_for_editing();
  for (std::size_t p = 0; p < sim.cell().gouge_count; ++p) {
    ps.velocity_m_per_s[p] = Vec3{n(rng), n(rng), n(rng)} * speed_m_per_s;
    ps.angular_velocity_rad_per_s[p] = Vec3{n(rng), n(rng), n(rng)} * (speed_m_per_s / ps.radius_m[p]);
  }
}

double bond_energy_j(const Simulation& sim) {
  double e = 0.0;
  for (const auto& f : sim.bonds().last_forces()) e += f.elastic_energy_j;
  return e;
}

std::map<std::int64_t, std::int64_t> grain_by_id(const ParticleStore& ps) {
  std::map<std::int64_t, std::int64_t> g;
  for (std::size_t p = 0; p < ps.size(); ++p) g[ps.id[p]] = ps.grain[p];
  return g;
}

TEST(BondedGrains, bonds_join_one_grain_and_bonded_pairs_are_no_contacts) {
  const SimulationConfig config = aggregate_config(10);
  const ShearCell cell = cell_of(config);
  ASSERT_GT(cell.bonds.size(), 0u);
  const auto grain = grain_by_id(cell.particles);
  std::set<std::int64_t> grains;
  for (std::size_t k = 0; k < cell.bonds.size(); ++k) {
    ASSERT_LT(cell.bonds.id_i[k], cell.bonds.id_j[k]);
    EXPECT_EQ(grain.at(cell.bonds.id_i[k]), grain.at(cell.bonds.id_j[k]));
    EXPECT_EQ(cell.bonds.grain[k], grain.at(cell.bonds.id_i[k]));
    grains.insert(cell.bonds.grain[k]);
  }
  EXPECT_EQ(grains.size(), 10u);  // every grain holds bonds
  Simulation sim(config, cell);
  const auto& pairs = sim.pairs();
  const auto& ps = sim.cell().particles;
  std::set<std::pair<std::int64_t, std::int64_t>> bonded;
  for (std::size_t k = 0; k < cell.bonds.size(); ++k) bonded.insert({cell.bonds.id_i[k], cell.bonds.id_j[k]});
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const std::int64_t a = ps.id[pairs.i[k]], b = ps.id[pairs.j[k]];
    EXPECT_EQ(bonded.count({std::min(a, b), std::max(a, b)}), 0u) << a << " " << b;
  }
  // the bonds bound the time step: at most the safety factor times sqrt(m* / k_r) of every bond
  EXPECT_GT(sim.parameters().bond_timestep_s, 0.0);
  EXPECT_LE(sim.dt_s(), sim.parameters().bond_timestep_s);
}

// Velocity Verlet keeps energy up to a fluctuation of order (omega dt)^2 that does not grow:
// over the same time, a quarter of the time step gives a sixteenth of the error. A wrong sign
// in a force or torque sum, or an orientation that lags the angular velocity, gives a drift
// that does not shrink so.
double free_aggregate_energy_error(double dt_fraction) {
  const SimulationConfig probe = aggregate_config(1, {"cell.initial_solid_fraction=0.05", "bonds.cohesion_pa=1e11"});
  const double dt = Simulation(probe, cell_of(probe)).dt_s() * dt_fraction;
  SimulationConfig config = probe;
  config.run.timestep_s = dt;
  Simulation sim(config, cell_of(config));
  shake(sim, 0.02, 3);
  sim.refresh_forces();
  const auto total = [&] { return sim.measure().kinetic_energy_j + bond_energy_j(sim); };
  const double e0 = total();
  double worst = 0.0;
  const int steps = static_cast<int>(std::lround(2000 / dt_fraction));
  for (int s = 0; s < steps; ++s) {
    sim.step();
    if (s % 50 == 49) worst = std::max(worst, std::abs(total() - e0) / e0);
  }
  EXPECT_EQ(sim.bonds().intact_count(), static_cast<std::int64_t>(sim.bonds().list().size()));
  EXPECT_EQ(sim.measure().contacts, 0);
  EXPECT_GT(bond_energy_j(sim), 1e-3 * e0);  // the bonds work
  return worst;
}

TEST(BondedGrains, a_free_aggregate_keeps_its_energy) {
  // one grain alone, strong bonds, spinning and vibrating: no contact, no break
  const double coarse = free_aggregate_energy_error(1.0), fine = free_aggregate_energy_error(0.25);
  EXPECT_LT(fine, 2e-3);
  EXPECT_GT(coarse / fine, 8.0);
  EXPECT_LT(coarse / fine, 32.0);
  std::printf("energy error of a free aggregate over the same time: %.3g at the default time step, %.3g at a quarter of it\n", coarse, fine);
}

struct Outcome {
  std::vector<Vec3> position, velocity;
  std::vector<physics::Quaternion> orientation;
  std::vector<BondBreakRecord> breaks;
};

Outcome state_of(const Simulation& sim, std::vector<BondBreakRecord> breaks) {
  const auto& ps = sim.cell().particles;
  // by id, whatever the slots
  std::vector<std::size_t> order(ps.size());
  for (std::size_t p = 0; p < order.size(); ++p) order[p] = p;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ps.id[a] < ps.id[b]; });
  Outcome o;
  for (std::size_t p : order) {
    o.position.push_back(ps.position_m[p]);
    o.velocity.push_back(ps.velocity_m_per_s[p]);
    o.orientation.push_back(ps.orientation[p]);
  }
  o.breaks = std::move(breaks);
  return o;
}

void expect_same(const Outcome& a, const Outcome& b) {
  ASSERT_EQ(a.position.size(), b.position.size());
  EXPECT_EQ(0, std::memcmp(a.position.data(), b.position.data(), a.position.size() * sizeof(Vec3)));
  EXPECT_EQ(0, std::memcmp(a.velocity.data(), b.velocity.data(), a.velocity.size() * sizeof(Vec3)));
  EXPECT_EQ(0, std::memcmp(a.orientation.data(), b.orientation.data(), a.orientation.size() * sizeof(physics::Quaternion)));
  ASSERT_EQ(a.breaks.size(), b.breaks.size());
  for (std::size_t k = 0; k < a.breaks.size(); ++k) {
    EXPECT_EQ(a.breaks[k].step, b.breaks[k].step) << k;
    EXPECT_EQ(a.breaks[k].id_i, b.breaks[k].id_i) << k;
    EXPECT_EQ(a.breaks[k].id_j, b.breaks[k].id_j) << k;
    EXPECT_EQ(a.breaks[k].normal_force_n, b.breaks[k].normal_force_n) << k;
  }
}

// Weak bonds, shaken grains: bonds break from the first hundred steps on.
SimulationConfig breaking_config(int grains) { return aggregate_config(grains, {"bonds.cohesion_pa=1e7"}); }

Outcome run_breaking(const SimulationConfig& config, int steps) {
  Simulation sim(config, cell_of(config));
  shake(sim, 0.5, 11);
  std::vector<BondBreakRecord> breaks;
  for (int s = 0; s < steps; ++s) {
    sim.step();
    for (auto& r : sim.take_bond_breaks()) breaks.push_back(r);
  }
  return state_of(sim, breaks);
}

TEST(BondedGrains, bonds_break_once_each_and_their_pairs_become_contacts) {
  const SimulationConfig config = breaking_config(12);
  Simulation sim(config, cell_of(config));
  const std::size_t bonds_at_start = sim.bonds().list().size();
  shake(sim, 0.5, 11);
  std::vector<BondBreakRecord> breaks;
  std::set<std::pair<std::int64_t, std::int64_t>> broken;
  for (int s = 0; s < 600; ++s) {
    sim.step();
    for (auto& r : sim.take_bond_breaks()) {
      EXPECT_EQ(r.step, sim.step_count());
      EXPECT_TRUE(r.mode == 1 || r.mode == 2);
      // the criterion held: N > T (tension) or S > 1 - N (shear)
      if (r.mode == 1) {
        EXPECT_GT(r.normal_term, config.bonds.tension_cutoff);
      } else {
        EXPECT_GT(r.shear_term, 1.0 - r.normal_term);
      }
      EXPECT_GT(r.elastic_energy_j, 0.0);
      EXPECT_TRUE(broken.insert({r.id_i, r.id_j}).second) << "bond broken twice";
      breaks.push_back(r);
    }
  }
  ASSERT_GT(breaks.size(), 10u);
  EXPECT_LT(breaks.size(), bonds_at_start);
  sim.step();  // (its list build drops the broken bonds from the bond list)
  const std::size_t last_breaks = sim.take_bond_breaks().size();
  EXPECT_EQ(static_cast<std::size_t>(sim.bonds().intact_count()) + breaks.size() + last_breaks, bonds_at_start);
  // a broken bond whose particles are still near is an ordinary pair of the list now
  const auto& ps = sim.cell().particles;
  std::set<std::pair<std::int64_t, std::int64_t>> listed;
  for (std::size_t k = 0; k < sim.pairs().size(); ++k) {
    const std::int64_t a = ps.id[sim.pairs().i[k]], b = ps.id[sim.pairs().j[k]];
    listed.insert({std::min(a, b), std::max(a, b)});
  }
  std::size_t broken_listed = 0;
  for (const auto& b : broken) broken_listed += listed.count(b);
  EXPECT_GT(broken_listed, 0u);
  for (std::size_t k = 0; k < sim.bonds().list().size(); ++k)
    EXPECT_EQ(listed.count({sim.bonds().list().id_i[k], sim.bonds().list().id_j[k]}), 0u);
}

TEST(BondedGrains, same_bits_and_breaks_at_one_and_two_threads) {
  // enough particles for the threads to split the passes (engine/parallel.h)
  const SimulationConfig config = breaking_config(90);
  const int before = omp_get_max_threads();
  omp_set_num_threads(1);
  const Outcome one = run_breaking(config, 300);
  omp_set_num_threads(2);
  const Outcome two = run_breaking(config, 300);
  omp_set_num_threads(before);
  ASSERT_GT(one.breaks.size(), 0u);
  expect_same(one, two);
}

TEST(BondedGrains, a_checkpoint_while_bonds_break_resumes_with_the_same_bits) {
  const SimulationConfig config = breaking_config(12);
  const Outcome straight = run_breaking(config, 500);
  // bonds break on both sides of the checkpoint at step 237
  ASSERT_TRUE(std::any_of(straight.breaks.begin(), straight.breaks.end(), [](const auto& r) { return r.step <= 237; }));
  ASSERT_TRUE(std::any_of(straight.breaks.begin(), straight.breaks.end(), [](const auto& r) { return r.step > 237; }));
  const auto folder = testing::fresh_folder("bonded_restart");
  std::filesystem::create_directories(folder);
  std::vector<BondBreakRecord> breaks;
  // (a resume reads the run's config.toml, which holds the time step derived at the start: the
  // bonds left at the checkpoint would bound it differently)
  SimulationConfig resolved = config;
  {
    Simulation first(config, cell_of(config));
    resolved.run.timestep_s = first.dt_s();
    shake(first, 0.5, 11);
    for (int s = 0; s < 237; ++s) {
      first.step();
      for (auto& r : first.take_bond_breaks()) breaks.push_back(r);
    }
    write_checkpoint(folder / "checkpoint.h5", first, RunProgress{});
  }
  Simulation second(resolved, read_checkpoint_cell(folder / "checkpoint.h5"));
  RunProgress progress;
  read_checkpoint(folder / "checkpoint.h5", second, progress);
  EXPECT_EQ(second.step_count(), 237);
  for (int s = 237; s < 500; ++s) {
    second.step();
    for (auto& r : second.take_bond_breaks()) breaks.push_back(r);
  }
  expect_same(straight, state_of(second, breaks));
  std::filesystem::remove_all(folder);
}

// A snapshot holds the intact bonds with their loads, and reads back from its file as written.
TEST(BondedGrains, snapshots_hold_the_intact_bonds_and_their_loads) {
  const SimulationConfig config = breaking_config(12);
  Simulation sim(config, cell_of(config));
  shake(sim, 0.5, 11);
  for (int s = 0; s < 300; ++s) sim.step();
  const Snapshot s = snapshot_of(sim, 0.0);
  ASSERT_GT(s.bonds.size(), 0u);
  EXPECT_EQ(static_cast<std::int64_t>(s.bonds.size()), sim.bonds().intact_count());
  EXPECT_LT(s.bonds.size(), sim.bonds().list().size() + 1);
  for (std::size_t k = 0; k < s.bonds.size(); ++k) {
    EXPECT_LT(s.bonds.id_i[k], s.bonds.id_j[k]);
    // the force is its axial and its shear part, at right angles
    const double f2 = norm2(s.bonds.force_on_i_n[k]);
    const double parts = s.bonds.normal_force_n[k] * s.bonds.normal_force_n[k] + s.bonds.shear_force_n[k] * s.bonds.shear_force_n[k];
    EXPECT_NEAR(f2, parts, 1e-9 * std::max(parts, 1e-30)) << k;
    EXPECT_LE(s.bonds.normal_term[k], config.bonds.tension_cutoff);  // (intact)
  }
  const auto folder = testing::fresh_folder("bonded_snapshot");
  std::filesystem::create_directories(folder);
  write_snapshot_hdf5(folder / "s.h5", s);
  const Snapshot back = read_snapshot_hdf5(folder / "s.h5", SnapshotContent::everything);
  EXPECT_EQ(back.bonds.id_i, s.bonds.id_i);
  EXPECT_EQ(back.bonds.grain, s.bonds.grain);
  EXPECT_EQ(back.bonds.force_on_i_n, s.bonds.force_on_i_n);
  EXPECT_EQ(back.bonds.shear_term, s.bonds.shear_term);
  std::filesystem::remove_all(folder);
}

// A checkpoint whose arrays of one group disagree in length is refused naming the dataset,
// before anything indexes past an end.
TEST(BondedGrains, a_checkpoint_with_arrays_of_unequal_length_is_refused) {
  const SimulationConfig config = aggregate_config(3);
  const auto folder = testing::fresh_folder("bonded_damaged");
  std::filesystem::create_directories(folder);
  const auto path = folder / "checkpoint.h5";
  write_checkpoint(path, Simulation(config, cell_of(config)), RunProgress{});
  {  // one row of 'grain' instead of one a particle
    const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    ASSERT_GE(f, 0);
    H5Ldelete(f, "particles/grain", H5P_DEFAULT);
    const hsize_t one = 1;
    const hid_t space = H5Screate_simple(1, &one, nullptr);
    const hid_t d = H5Dcreate2(f, "particles/grain", H5T_NATIVE_INT64, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    const std::int64_t value = 0;
    H5Dwrite(d, H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, &value);
    H5Dclose(d);
    H5Sclose(space);
    H5Fclose(f);
    testing::restamp_checksum(path);  // (as if gouge wrote it so: the length check is tested)
  }
  try {
    (void)read_checkpoint_cell(path);
    ADD_FAILURE() << "a damaged checkpoint was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("'grain' has 1 rows"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(folder);
}

}  // namespace
}  // namespace gouge
