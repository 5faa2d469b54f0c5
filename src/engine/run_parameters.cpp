#include "engine/run_parameters.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "engine/slots_by_id.h"
#include "engine/timestep.h"
#include "physics/material.h"
#include "physics/restitution.h"

namespace gouge {

namespace {

// What a particle touches: another particle of the same material (a grain or a plate grain),
// or a side wall, which is rigid and flat.
enum class Counterpart { particle, rigid_wall };

ContactLaw make_law(const SimulationConfig& config, double friction, double mean_radius_m,
                    Counterpart counterpart) {
  const auto& m = config.material;
  const double youngs = physics::youngs_modulus_pa(m.shear_modulus_pa, m.poisson_ratio);
  if (config.contact.model == ContactModel::hertz_mindlin) {
    HertzMindlinLaw law;
    const bool wall = counterpart == Counterpart::rigid_wall;
    law.params.effective_youngs_pa =
        wall ? physics::wall_effective_youngs_modulus_pa(youngs, m.poisson_ratio)
             : physics::effective_youngs_modulus_pa(youngs, m.poisson_ratio);
    law.params.effective_shear_pa =
        wall ? physics::wall_effective_shear_modulus_pa(youngs, m.poisson_ratio)
             : physics::effective_shear_modulus_pa(youngs, m.poisson_ratio);
    law.params.friction = friction;
    law.params.damping_factor = config.contact.damping == DampingCalibration::exact
                                    ? physics::exact_hertz_damping_factor(m.restitution)
                                    : physics::liggghts_hertz_damping_factor(m.restitution);
    return law;
  }
  // The linear spring is a parameter of the contact, not of the bodies: walls use it as is.
  LinearSpringDashpotLaw law;
  const double kn = linear_normal_stiffness_n_per_m(config, mean_radius_m);
  law.params.normal_stiffness_n_per_m = kn;
  law.params.tangential_stiffness_n_per_m = kn * config.contact.tangential_to_normal_stiffness;
  law.params.stiffness_modulus_pa = config.contact.normal_stiffness_modulus_pa;
  law.params.tangential_to_normal = config.contact.tangential_to_normal_stiffness;
  law.params.friction = friction;
  law.params.damping_ratio = physics::linear_damping_ratio_for_restitution(m.restitution);
  return law;
}

// The walls of a wall_compression run: ESyS-Particle's elastic wall (Model/EWallInteraction),
// a frictionless undamped spring k = pi r K per particle. The side-wall contact gives the law
// r_i + r_j = 2 r, and radius-scaled springs are k = modulus (r_i + r_j) / 4: modulus 2 pi K.
ContactLaw elastic_wall_law(double stiffness_modulus_pa) {
  LinearSpringDashpotLaw law;
  law.params.normal_stiffness_n_per_m = 0.0;
  law.params.tangential_stiffness_n_per_m = 0.0;
  law.params.stiffness_modulus_pa = 2.0 * std::numbers::pi * stiffness_modulus_pa;
  law.params.tangential_to_normal = 0.0;
  law.params.friction = 0.0;
  law.params.damping_ratio = 0.0;
  return law;
}

physics::BrittleBeamParams bond_law(const BondsConfig& b) {
  physics::BrittleBeamParams p;
  p.youngs_modulus_pa = b.youngs_modulus_pa;
  p.poisson_ratio = b.poisson_ratio;
  p.cohesion_pa = b.cohesion_pa;
  p.tan_friction_angle = b.tan_friction_angle;
  p.beta1 = b.beta_bending;
  p.beta2 = b.beta_twisting;
  p.tension_cutoff = b.tension_cutoff;
  p.smoothing = b.smoothing;
  p.esys_half_bending_moment = p.esys_rest_length_is_radius_sum = p.esys_shear_at_radius_ratio_point =
      b.esys_conventions;
  return p;
}

// The bonds' bound on dt: the axial oscillation of each bond, sqrt(m* / k_r) (the bending and
// twisting modes of a sphere pair are slower: k_b / I and k_t / I are below k_r / m).
double bond_timestep_s(const SimulationConfig& config, const ShearCell& cell, const physics::BrittleBeamParams& law) {
  const auto& b = cell.bonds;
  if (b.size() == 0) return 0.0;
  const SlotsById slots(cell.particles.id);
  const auto slot = [&](std::int64_t id) { return static_cast<std::size_t>(slots.find(id)); };
  double shortest = std::numeric_limits<double>::max();
  for (std::size_t k = 0; k < b.size(); ++k) {
    const std::size_t i = slot(b.id_i[k]), j = slot(b.id_j[k]);
    const double mi = cell.particles.mass_kg[i], mj = cell.particles.mass_kg[j];
    const double reduced = mi * mj / (mi + mj);
    const auto c = physics::beam_constants(law, b.rest_length_m[k], cell.particles.radius_m[i], cell.particles.radius_m[j]);
    shortest = std::min(shortest, std::sqrt(reduced / c.normal_stiffness_n_per_m));
  }
  return config.run.timestep_safety * shortest;
}

}  // namespace

RunParameters derive_run_parameters(const SimulationConfig& config, const ShearCell& cell) {
  RunParameters p;
  const auto& ps = cell.particles;
  double r_min = std::numeric_limits<double>::max(), m_min = r_min, r_mean = 0.0;
  for (std::size_t k = 0; k < cell.gouge_count; ++k) {
    r_min = std::min(r_min, ps.radius_m[k]);
    m_min = std::min(m_min, ps.mass_kg[k]);
    r_mean += ps.radius_m[k];
  }
  r_mean /= std::max<std::size_t>(1, cell.gouge_count);
  p.dt_s = default_timestep_s(config, r_min, m_min, r_mean);
  p.bond_law = bond_law(config.bonds);
  p.bond_timestep_s = bond_timestep_s(config, cell, p.bond_law);
  if (config.run.timestep_s <= 0.0 && p.bond_timestep_s > 0.0) p.dt_s = std::min(p.dt_s, p.bond_timestep_s);
  p.rayleigh_time_s = physics::rayleigh_time_s(r_min, config.material.density_kg_m3,
                                               config.material.shear_modulus_pa, config.material.poisson_ratio);
  p.law = make_law(config, config.material.friction, r_mean, Counterpart::particle);
  p.wall_law = config.run.kind == RunKind::wall_compression
                   ? elastic_wall_law(config.compression.wall_stiffness_modulus_pa)
                   : make_law(config, config.material.wall_friction, r_mean, Counterpart::rigid_wall);
  p.max_overlap_fraction_limit = config.run.max_overlap_fraction;
  p.balance_bricks = config.run.balance_bricks;
  p.neighbour_skin_m = config.run.neighbour_skin_diameters * cell.mean_diameter_m;
  double r_max = 0.0;
  for (double r : ps.radius_m) r_max = std::max(r_max, r);
  p.sort_cell_size_m = 2.0 * r_max + p.neighbour_skin_m;
  p.ghost_reach_m = 2.0 * r_max + p.neighbour_skin_m;
  // On several ranks a bond's far end must be a ghost wherever its near end is local: the reach
  // covers the longest bond stretched by half (an intact bond is stretched far less: it breaks in
  // tension at F_n,max / k_r; a longer one stops the run with a message, Bonds::remap).
  for (double rest : cell.bonds.rest_length_m) p.ghost_reach_m = std::max(p.ghost_reach_m, 1.5 * rest);

  const double area = cell.box.length().x * cell.box.length().y;
  p.servo_layer_modulus_pa = servo_layer_modulus_pa(config.loading);
  p.servo.target_force_n = config.loading.normal_stress_pa * area;
  p.servo.layer_modulus_times_area_n = p.servo_layer_modulus_pa * area;
  p.servo.time_constant_s = config.loading.servo_time_constant_steps * p.dt_s;
  p.servo.max_velocity_m_per_s = config.loading.servo_max_velocity_m_per_s;
  return p;
}

}  // namespace gouge
