#pragma once
// A tiny test-only integrator for spheres joined by brittle-beam bonds (no contacts, no box):
// velocity Verlet for the positions, the same kick-drift-kick for the angular velocities with
// the orientation turned exactly by the half-step angular velocity, sphere inertia 2/5 m r^2.
// Optional viscous damping (velocities decay as exp(-rate t)) for dynamic relaxation; clamped
// bodies keep their position and orientation. Bonds never break here: the tests read the flags.
#include <cmath>
#include <vector>

#include "core/vec3.h"
#include "physics/brittle_beam_bond.h"
#include "physics/quaternion.h"

namespace gouge::testing {

struct BondedBody {
  double radius_m = 0.0, mass_kg = 0.0;
  Vec3 position_m, velocity_m_per_s, angular_velocity_rad_per_s;
  physics::Quaternion orientation;
  Vec3 external_force_n, external_torque_nm;
  bool clamped = false;
  double inertia_kg_m2() const { return 0.4 * mass_kg * radius_m * radius_m; }
};

struct BondLink {
  int i = 0, j = 0;
  physics::BondReference reference;
};

class BondedSystem {
 public:
  explicit BondedSystem(const physics::BrittleBeamParams& params) : m_params(params) {}

  int add(const BondedBody& body) {
    m_bodies.push_back(body);
    return static_cast<int>(m_bodies.size()) - 1;
  }
  // A bond in the bodies' present state (i < j: the canonical order).
  void bond(int i, int j) {
    m_bonds.push_back({i, j, physics::make_bond_reference(branch(i, j), m_bodies[i].orientation, m_bodies[j].orientation)});
  }
  std::vector<BondedBody>& bodies() { return m_bodies; }
  const std::vector<BondedBody>& bodies() const { return m_bodies; }
  void set_damping_rate(double per_s) { m_damping_rate = per_s; }

  void step(double dt) {
    if (m_force.size() != m_bodies.size()) compute_forces();
    const double decay = std::exp(-0.5 * m_damping_rate * dt);
    kick(0.5 * dt, decay);
    for (BondedBody& b : m_bodies) {
      if (b.clamped) continue;
      b.position_m += b.velocity_m_per_s * dt;
      b.orientation = physics::integrate_orientation(b.orientation, b.angular_velocity_rad_per_s, dt);
    }
    compute_forces();
    kick(0.5 * dt, decay);
  }

  double kinetic_energy_j() const {
    double e = 0.0;
    for (const BondedBody& b : m_bodies)
      e += 0.5 * b.mass_kg * norm2(b.velocity_m_per_s) + 0.5 * b.inertia_kg_m2() * norm2(b.angular_velocity_rad_per_s);
    return e;
  }
  double elastic_energy_j() const {
    double e = 0.0;
    for (const BondLink& l : m_bonds) e += evaluate(l).elastic_energy_j;
    return e;
  }
  physics::BondForce evaluate(const BondLink& l) const {
    const BondedBody &a = m_bodies[l.i], &b = m_bodies[l.j];
    return physics::brittle_beam_bond_force(m_params, l.reference,
                                            physics::BondState{branch(l.i, l.j), a.orientation, b.orientation, a.radius_m, b.radius_m});
  }
  const std::vector<BondLink>& bonds() const { return m_bonds; }

 private:
  Vec3 branch(int i, int j) const { return m_bodies[j].position_m - m_bodies[i].position_m; }

  void compute_forces() {
    m_force.assign(m_bodies.size(), Vec3{});
    m_torque.assign(m_bodies.size(), Vec3{});
    for (std::size_t k = 0; k < m_bodies.size(); ++k) {
      m_force[k] = m_bodies[k].external_force_n;
      m_torque[k] = m_bodies[k].external_torque_nm;
    }
    for (const BondLink& l : m_bonds) {
      const physics::BondForce f = evaluate(l);
      m_force[l.i] += f.force_i;
      m_force[l.j] -= f.force_i;
      m_torque[l.i] += f.torque_i;
      m_torque[l.j] += f.torque_j;
    }
  }

  void kick(double h, double decay) {
    for (std::size_t k = 0; k < m_bodies.size(); ++k) {
      BondedBody& b = m_bodies[k];
      if (b.clamped) continue;
      b.velocity_m_per_s = b.velocity_m_per_s * decay + m_force[k] * (h / b.mass_kg);
      b.angular_velocity_rad_per_s = b.angular_velocity_rad_per_s * decay + m_torque[k] * (h / b.inertia_kg_m2());
    }
  }

  physics::BrittleBeamParams m_params;
  std::vector<BondedBody> m_bodies;
  std::vector<BondLink> m_bonds;
  std::vector<Vec3> m_force, m_torque;
  double m_damping_rate = 0.0;
};

}  // namespace gouge::testing
