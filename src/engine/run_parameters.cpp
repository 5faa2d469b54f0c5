#include "engine/run_parameters.h"

#include <algorithm>
#include <limits>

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
  p.rayleigh_time_s = physics::rayleigh_time_s(r_min, config.material.density_kg_m3,
                                               config.material.shear_modulus_pa, config.material.poisson_ratio);
  p.law = make_law(config, config.material.friction, r_mean, Counterpart::particle);
  p.wall_law = make_law(config, config.material.wall_friction, r_mean, Counterpart::rigid_wall);
  p.max_overlap_fraction_limit = config.run.max_overlap_fraction;
  p.balance_bricks = config.run.balance_bricks;
  p.neighbour_skin_m = config.run.neighbour_skin_diameters * cell.mean_diameter_m;
  double r_max = 0.0;
  for (double r : ps.radius_m) r_max = std::max(r_max, r);
  p.sort_cell_size_m = 2.0 * r_max + p.neighbour_skin_m;
  p.ghost_reach_m = 2.0 * r_max + p.neighbour_skin_m;

  const double area = cell.box.length().x * cell.box.length().y;
  p.servo_layer_modulus_pa = servo_layer_modulus_pa(config.loading);
  p.servo.target_force_n = config.loading.normal_stress_pa * area;
  p.servo.layer_modulus_times_area_n = p.servo_layer_modulus_pa * area;
  p.servo.time_constant_s = config.loading.servo_time_constant_steps * p.dt_s;
  p.servo.max_velocity_m_per_s = config.loading.servo_max_velocity_m_per_s;
  return p;
}

}  // namespace gouge
