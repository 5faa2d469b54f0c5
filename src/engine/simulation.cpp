#include "engine/parallel.h"
#include "engine/simulation.h"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/error.h"
#include "physics/material.h"
#include "engine/spatial_sort.h"
#include "engine/timestep.h"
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

Simulation::Simulation(const SimulationConfig& config, ShearCell shear_cell)
    : cell(std::move(shear_cell)),
      neighbours(config.run.neighbour_skin_diameters * cell.mean_diameter_m) {
  double r_min = std::numeric_limits<double>::max(), m_min = r_min, r_mean = 0.0;
  for (std::size_t p = 0; p < cell.gouge_count; ++p) {
    r_min = std::min(r_min, cell.particles.radius_m[p]);
    m_min = std::min(m_min, cell.particles.mass_kg[p]);
    r_mean += cell.particles.radius_m[p];
  }
  r_mean /= std::max<std::size_t>(1, cell.gouge_count);
  dt_s = default_timestep_s(config, r_min, m_min, r_mean);
  rayleigh_time_s = physics::rayleigh_time_s(r_min, config.material.density_kg_m3,
                                             config.material.shear_modulus_pa,
                                             config.material.poisson_ratio);
  law = make_law(config, config.material.friction, r_mean, Counterpart::particle);
  walls.present = !cell.box.periodic[1];
  walls.y_lo_m = cell.box.lo.y;
  walls.y_hi_m = cell.box.hi.y;
  walls.law = make_law(config, config.material.wall_friction, r_mean, Counterpart::rigid_wall);
  max_overlap_fraction_limit = config.run.max_overlap_fraction;
  {
    double r_max = 0.0;
    for (double r : cell.particles.radius_m) r_max = std::max(r_max, r);
    sort_cell_size_m = 2.0 * r_max + neighbours.skin_m();
  }

  const double area = area_m2();
  servo.target_force_n = config.loading.normal_stress_pa * area;
  const double modulus = servo_layer_modulus_pa(config.loading);
  servo.layer_modulus_times_area_n = modulus * area;
  servo.time_constant_s = config.loading.servo_time_constant_steps * dt_s;
  servo.max_velocity_m_per_s = config.loading.servo_max_velocity_m_per_s;

  const Vec3 len = cell.box.length();
  const double min_box = cell.box.periodic[1] ? std::min(len.x, len.y) : len.x;
  double r_max = 0.0;
  for (double r : cell.particles.radius_m) r_max = std::max(r_max, r);
  if (min_box < 2.0 * (2.0 * r_max + neighbours.skin_m()))
    throw Error("the periodic box (" + std::to_string(min_box) +
                " m) must be at least twice the neighbour cutoff: make cell.length_x_diameters "
                "(and width_y_diameters when periodic) larger");
  refresh_forces();
}

void Simulation::refresh_forces() {
  if (neighbours.needs_rebuild(cell.particles, cell.box))
    neighbours.build(cell.particles, cell.box, pairs);
  // Evaluate on copies of the springs: a refresh must not advance the contact history.
  const auto springs = pairs.spring_m;
  const auto wall_lo = walls.spring_lo_m, wall_hi = walls.spring_hi_m;
  const ForcePassResult r = compute_contact_forces(law, 0.0, cell.box, cell.particles, pairs, walls);
  pairs.spring_m = springs;
  if (!wall_lo.empty()) {
    walls.spring_lo_m = wall_lo;
    walls.spring_hi_m = wall_hi;
  }
  last_max_overlap_fraction = r.max_overlap_fraction;
  sum_plate_forces();
}

double Simulation::thickness_m() const {
  const auto& x = cell.particles.position_m;
  double top = 0.0, bottom = 0.0;
  for (std::size_t p = cell.top_begin; p < cell.top_end; ++p) top += x[p].z;
  for (std::size_t p = cell.bottom_begin; p < cell.bottom_end; ++p) bottom += x[p].z;
  top /= std::max<std::size_t>(1, cell.top_end - cell.top_begin);
  bottom /= std::max<std::size_t>(1, cell.bottom_end - cell.bottom_begin);
  return top - bottom - cell.plate_diameter_m;
}

void Simulation::sum_plate_forces() {
  PlateForces pf;
  const auto& f = cell.particles.force_n;
  for (std::size_t p = cell.top_begin; p < cell.top_end; ++p) pf.top_n += f[p];
  for (std::size_t p = cell.bottom_begin; p < cell.bottom_end; ++p) pf.bottom_n += f[p];
  plate_forces = pf;
}

void Simulation::check_overlap(const ForcePassResult& result) const {
  if (result.max_overlap_fraction <= max_overlap_fraction_limit) return;
  std::ostringstream msg;
  msg << "the run went unstable at step " << step_count << " (t = " << time_s
      << " s): a contact overlap reached " << result.max_overlap_fraction * 100.0
      << " % of the smaller radius (limit run.max_overlap_fraction = "
      << max_overlap_fraction_limit * 100.0 << " %). The time step (" << dt_s << " s, "
      << dt_s / rayleigh_time_s << " x the Rayleigh time of the smallest particle; the default is 0.2 of it, or less for a "
         "stiff linear spring)"
      << " is too large for the stiffness or the plates move too fast: lower "
         "run.timestep_safety (or run.timestep_s), loading.approach_velocity_m_per_s, "
         "loading.servo_max_velocity_m_per_s or the shear rate";
  throw Error(msg.str());
}

void Simulation::step() {
  auto& ps = cell.particles;
  const std::size_t ng = cell.gouge_count;
  const double half = 0.5 * dt_s;
  const Vec3 len = cell.box.length();
  const bool periodic_y = cell.box.periodic[1];
  Vec3* x = ps.position_m.data();
  Vec3* v = ps.velocity_m_per_s.data();
  Vec3* w = ps.angular_velocity_rad_per_s.data();
  const Vec3* f = ps.force_n.data();
  const Vec3* t = ps.torque_n_m.data();
  const double* im = ps.inverse_mass.data();
  const double* ii = ps.inverse_inertia.data();

  const Vec3 g_half = body_acceleration_m_per_s2 * half;
#pragma omp parallel for schedule(static) if (ng > kParallelMinimum)
  for (std::size_t p = 0; p < ng; ++p) {
    v[p] += f[p] * (half * im[p]) + g_half;
    w[p] += t[p] * (half * ii[p]);
    x[p] += v[p] * dt_s;
    if (x[p].x >= len.x) x[p].x -= len.x; else if (x[p].x < 0.0) x[p].x += len.x;
    if (periodic_y) { if (x[p].y >= len.y) x[p].y -= len.y; else if (x[p].y < 0.0) x[p].y += len.y; }
  }

  // The top plate: velocity decided from the forces of the previous step.
  Vec3 vt{motion.shear_velocity_m_per_s, 0.0, 0.0};
  switch (motion.vertical) {
    case VerticalControl::hold: break;
    case VerticalControl::approach: vt.z = -motion.approach_velocity_m_per_s; break;
    case VerticalControl::servo:
      vt.z = servo_velocity(servo, plate_forces.top_n.z, thickness_m());
      break;
  }
  top_plate_velocity_m_per_s = vt;
  for (std::size_t p = cell.top_begin; p < cell.top_end; ++p) {
    v[p] = vt;
    x[p] += vt * dt_s;
    if (x[p].x >= len.x) x[p].x -= len.x; else if (x[p].x < 0.0) x[p].x += len.x;
  }
  top_plate_displacement_x_m += vt.x * dt_s;

  if (neighbours.needs_rebuild(ps, cell.box)) {
    // Every so many builds the particles are put back in spatial order (cheap next to the
    // build, and what keeps two threads from fighting over cache lines).
    if (neighbours.builds() % kSortEveryBuilds == 0) {
      sort_spatially(cell, pairs, walls, sort_cell_size_m);
      x = ps.position_m.data();
      v = ps.velocity_m_per_s.data();
      w = ps.angular_velocity_rad_per_s.data();
      f = ps.force_n.data();
      t = ps.torque_n_m.data();
      im = ps.inverse_mass.data();
      ii = ps.inverse_inertia.data();
    }
    neighbours.build(ps, cell.box, pairs);
  }
  const ForcePassResult r = compute_contact_forces(law, dt_s, cell.box, ps, pairs, walls);
  last_max_overlap_fraction = r.max_overlap_fraction;

#pragma omp parallel for schedule(static) if (ng > kParallelMinimum)
  for (std::size_t p = 0; p < ng; ++p) {
    v[p] += f[p] * (half * im[p]) + g_half;
    w[p] += t[p] * (half * ii[p]);
  }
  sum_plate_forces();
  ++step_count;
  time_s += dt_s;
  check_overlap(r);
}

Measurement Simulation::measure_plates_only() const {
  Measurement m{};
  const double area = area_m2();
  m.normal_stress_top_pa = plate_forces.top_n.z / area;
  m.normal_stress_bottom_pa = -plate_forces.bottom_n.z / area;
  m.shear_stress_top_pa = -plate_forces.top_n.x / area;
  m.shear_stress_bottom_pa = plate_forces.bottom_n.x / area;
  return m;
}

Measurement Simulation::measure() const {
  Measurement m = measure_plates_only();
  m.thickness_m = thickness_m();
  const auto& ps = cell.particles;
  double ke = 0.0, vmax2 = 0.0;
  for (std::size_t p = 0; p < cell.gouge_count; ++p) {
    const double v2 = norm2(ps.velocity_m_per_s[p]);
    ke += 0.5 * ps.mass_kg[p] * v2 +
          0.5 / ps.inverse_inertia[p] * norm2(ps.angular_velocity_rad_per_s[p]);
    vmax2 = std::max(vmax2, v2);
  }
  m.kinetic_energy_j = ke;
  m.max_speed_m_per_s = std::sqrt(vmax2);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (norm2(pairs.force_on_i_n[k]) > 0.0) {
      ++m.contacts;
      if (ps.role[pairs.i[k]] == Role::gouge && ps.role[pairs.j[k]] == Role::gouge) ++m.gouge_contacts;
    }
  }
  return m;
}

}  // namespace gouge
