#pragma once
// Viscous damping of every free particle against the space frame, F = -c m v and
// T = -c_r I omega: ESyS-Particle's LinDampingPrms and RotDampingPrms (Model/Damping.hpp),
// which make a quasi-static loading of a bonded block lose its ringing. An added interaction of
// the force pass (engine/interaction.h), after the contacts, walls and bonds of each particle.
//
// ESyS solves v_rel = v + dt (F - c m v_rel) / m by fixed-point iteration (the velocity at the
// end of the step with the damping force in it) and applies -c m v_rel; here v is the
// half-kicked velocity the force pass sees. The two differ by O(c dt) relative, 2e-9 for
// rot_compress's c = 0.002 and dt = 1e-6.
#include <cstdint>

#include "engine/interaction.h"

namespace gouge {

class ViscousDamping : public Interaction {
 public:
  ViscousDamping() = default;
  ViscousDamping(double linear_per_s, double rotational_per_s)
      : m_linear_per_s(linear_per_s), m_rotational_per_s(rotational_per_s) {}
  bool active() const { return m_linear_per_s > 0.0 || m_rotational_per_s > 0.0; }

  // (Interaction) nothing to prepare
  void prepare(const ParticleStore&, std::size_t, std::uint64_t) override {}
  // (Interaction) -c m v and -c_r I omega on each listed free particle
  double add_to(const ForcePass& pass, const std::int32_t* particles, std::size_t count) override;

 private:
  double m_linear_per_s = 0.0, m_rotational_per_s = 0.0;
};

}  // namespace gouge
