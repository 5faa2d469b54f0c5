// The normal-stress servo relaxes a force error in loading.servo_time_constant_steps when the
// layer is the spring it assumes (modulus M over the layer's thickness H), for a thin and a
// thick layer. The layer here is a column of n grains between two plate particles with a
// linear contact spring k: n + 1 springs in series, K = k / (n + 1), so the servo's model is
// exact with M = K H / A. The plate force error then decays as exp(-t / tau) (the grains are
// light: their slowest mode is 20 x faster than tau).
#include <gtest/gtest.h>

#include <cmath>

#include "engine/simulation.h"

namespace gouge {
namespace {

constexpr double kDiameter = 500e-6, kSpring = 2e5, kTargetForce = 0.1, kSide = 0.004;

// Steps until the plate force error first falls below exp(-1) and exp(-2) of its start.
std::pair<double, double> relaxation_steps(int grains, double time_constant_steps) {
  SimulationConfig c;
  c.contact.model = ContactModel::linear;
  c.contact.normal_stiffness_n_per_m = kSpring;
  c.material.friction = 0.0;
  c.run.timestep_s = 1e-8;
  c.loading.normal_stress_pa = kTargetForce / (kSide * kSide);
  c.loading.servo_time_constant_steps = time_constant_steps;
  // each of the n + 1 contacts carries the start force, 1.5 x the target
  const double overlap = 1.5 * kTargetForce / kSpring;
  const double pitch = kDiameter - overlap;
  const double thickness = grains * kDiameter - (grains + 1) * overlap;
  const double layer_stiffness = kSpring / (grains + 1);
  c.loading.servo_layer_modulus_pa = layer_stiffness * thickness / (kSide * kSide);

  ShearCell cell;
  cell.box.lo = {0, 0, -kDiameter};
  cell.box.hi = {kSide, kSide, (grains + 2) * kDiameter};
  cell.box.periodic = {true, true, false};
  const double r = 0.5 * kDiameter, x = 0.5 * kSide, rho = c.material.density_kg_m3;
  std::int64_t id = 1;
  for (int k = 1; k <= grains; ++k)
    cell.particles.add(id++, Role::gouge, r, rho, {x, x, k * pitch});
  cell.gouge_count = cell.particles.size();
  cell.bottom_begin = cell.particles.size();
  cell.particles.add(id++, Role::bottom, r, rho, {x, x, 0.0});
  cell.bottom_end = cell.top_begin = cell.particles.size();
  cell.particles.add(id++, Role::top, r, rho, {x, x, (grains + 1) * pitch});
  cell.top_end = cell.particles.size();
  cell.mean_diameter_m = cell.plate_diameter_m = kDiameter;

  Simulation sim(c, std::move(cell));
  EXPECT_NEAR(sim.thickness_m() / thickness, 1.0, 1e-9);
  TopPlateMotion servo;
  servo.vertical = VerticalControl::servo;
  sim.set_motion(servo);
  const double start_error = sim.plate_forces().top_n.z - kTargetForce;
  EXPECT_NEAR(start_error / (0.5 * kTargetForce), 1.0, 1e-6);
  double one = -1, two = -1;
  for (int step = 1; step <= 4 * time_constant_steps && two < 0; ++step) {
    sim.step();
    const double error = (sim.plate_forces().top_n.z - kTargetForce) / start_error;
    if (one < 0 && error < std::exp(-1.0)) one = step;
    if (two < 0 && error < std::exp(-2.0)) two = step;
  }
  return {one, two};
}

TEST(Servo, relaxes_in_its_time_constant_for_a_thin_and_a_thick_layer) {
  const double tau = 20000;
  for (int grains : {1, 4}) {
    SCOPED_TRACE(grains);
    const auto [one, two] = relaxation_steps(grains, tau);
    EXPECT_NEAR(one / tau, 1.0, 0.01);
    EXPECT_NEAR(two / (2 * tau), 1.0, 0.01);
  }
}

}  // namespace
}  // namespace gouge
