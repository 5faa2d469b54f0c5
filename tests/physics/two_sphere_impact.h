#pragma once
// A head-on impact of two equal spheres, measured the way the impact tests compare with theory.
#include <algorithm>

#include "test_cells.h"

namespace gouge::testing {

struct ImpactResult {
  double contact_time_s = 0.0, max_overlap_m = 0.0, rebound_speed_m_per_s = 0.0;
  double dt_s = 0.0;  // the time step the simulation used
};

// Head-on impact of two equal spheres at relative speed v0 along x, from a gap (which sets
// where in a step the contact begins).
inline ImpactResult run_impact(SimulationConfig config, double radius, double v0, double gap = 1e-6) {
  std::vector<Sphere> s = {
      {radius, {0.01 - radius - gap, 0.005, 0.0}, {0.5 * v0, 0, 0}},
      {radius, {0.01 + radius + gap, 0.005, 0.0}, {-0.5 * v0, 0, 0}}};
  Simulation sim = make_simulation(config, s, {0.02, 0.01, 0.01});
  ImpactResult out;
  out.dt_s = sim.dt_s();
  bool touching = false, done = false;
  double t_start = 0.0;
  double prev_overlap = -gap;
  for (int i = 0; i < 2'000'000 && !done; ++i) {
    sim.step();
    const auto& x = sim.cell().particles.position_m;
    const double overlap = 2 * radius - (x[1].x - x[0].x);
    if (!touching && overlap > 0) {
      touching = true;
      t_start = sim.time_s() - sim.dt_s() * overlap / (overlap - prev_overlap);  // interpolated
    }
    if (touching) out.max_overlap_m = std::max(out.max_overlap_m, overlap);
    if (touching && overlap <= 0) {
      const double t_end = sim.time_s() - sim.dt_s() * overlap / (overlap - prev_overlap);
      out.contact_time_s = t_end - t_start;
      done = true;
    }
    prev_overlap = overlap;
  }
  const auto& v = sim.cell().particles.velocity_m_per_s;
  out.rebound_speed_m_per_s = v[1].x - v[0].x;
  return out;
}

}  // namespace gouge::testing
