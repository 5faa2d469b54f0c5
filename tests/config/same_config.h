#pragma once
// Field-by-field comparison of two configurations, written out by hand (independent of the
// schema table under test), so that a failure names the field that differs.
#include <gtest/gtest.h>

#include "core/simulation_config.h"

namespace gouge::test {

inline void expect_same_config(const SimulationConfig& a, const SimulationConfig& b) {
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.material.density_kg_m3, b.material.density_kg_m3);
  EXPECT_EQ(a.material.shear_modulus_pa, b.material.shear_modulus_pa);
  EXPECT_EQ(a.material.poisson_ratio, b.material.poisson_ratio);
  EXPECT_EQ(a.material.friction, b.material.friction);
  EXPECT_EQ(a.material.wall_friction, b.material.wall_friction);
  EXPECT_EQ(a.material.restitution, b.material.restitution);
  EXPECT_EQ(a.contact.model, b.contact.model);
  EXPECT_EQ(a.contact.damping, b.contact.damping);
  EXPECT_EQ(a.contact.normal_stiffness_n_per_m, b.contact.normal_stiffness_n_per_m);
  EXPECT_EQ(a.contact.tangential_to_normal_stiffness, b.contact.tangential_to_normal_stiffness);
  EXPECT_EQ(a.contact.normal_stiffness_modulus_pa, b.contact.normal_stiffness_modulus_pa);
  EXPECT_EQ(a.psd.kind, b.psd.kind);
  EXPECT_EQ(a.psd.mean_diameter_m, b.psd.mean_diameter_m);
  EXPECT_EQ(a.psd.std_diameter_m, b.psd.std_diameter_m);
  EXPECT_EQ(a.psd.truncation_sigmas, b.psd.truncation_sigmas);
  EXPECT_EQ(a.psd.min_diameter_m, b.psd.min_diameter_m);
  EXPECT_EQ(a.psd.max_diameter_m, b.psd.max_diameter_m);
  EXPECT_EQ(a.psd.fractal_dimension, b.psd.fractal_dimension);
  EXPECT_EQ(a.psd.file, b.psd.file);
  EXPECT_EQ(a.cell.particles, b.cell.particles);
  EXPECT_EQ(a.cell.length_x_diameters, b.cell.length_x_diameters);
  EXPECT_EQ(a.cell.width_y_diameters, b.cell.width_y_diameters);
  EXPECT_EQ(a.cell.periodic_y, b.cell.periodic_y);
  EXPECT_EQ(a.cell.initial_solid_fraction, b.cell.initial_solid_fraction);
  EXPECT_EQ(a.plates.particle_diameter_m, b.plates.particle_diameter_m);
  EXPECT_EQ(a.plates.jitter_xy_fraction, b.plates.jitter_xy_fraction);
  EXPECT_EQ(a.plates.jitter_z_fraction, b.plates.jitter_z_fraction);
  EXPECT_EQ(a.loading.normal_stress_pa, b.loading.normal_stress_pa);
  EXPECT_EQ(a.loading.inertial_number, b.loading.inertial_number);
  EXPECT_EQ(a.loading.shear_velocity_m_per_s, b.loading.shear_velocity_m_per_s);
  EXPECT_EQ(a.loading.approach_velocity_m_per_s, b.loading.approach_velocity_m_per_s);
  EXPECT_EQ(a.loading.servo_layer_modulus_pa, b.loading.servo_layer_modulus_pa);
  EXPECT_EQ(a.loading.servo_time_constant_steps, b.loading.servo_time_constant_steps);
  EXPECT_EQ(a.loading.servo_max_velocity_m_per_s, b.loading.servo_max_velocity_m_per_s);
  EXPECT_EQ(a.loading.compaction_tolerance, b.loading.compaction_tolerance);
  EXPECT_EQ(a.loading.compaction_chunk_steps, b.loading.compaction_chunk_steps);
  EXPECT_EQ(a.loading.compaction_max_steps, b.loading.compaction_max_steps);
  EXPECT_EQ(a.run.shear_strain, b.run.shear_strain);
  EXPECT_EQ(a.run.timestep_s, b.run.timestep_s);
  EXPECT_EQ(a.run.timestep_safety, b.run.timestep_safety);
  EXPECT_EQ(a.run.neighbour_skin_diameters, b.run.neighbour_skin_diameters);
  EXPECT_EQ(a.run.threads, b.run.threads);
  EXPECT_EQ(a.run.max_overlap_fraction, b.run.max_overlap_fraction);
  EXPECT_EQ(a.run.balance_bricks, b.run.balance_bricks);
  EXPECT_EQ(a.output.timeseries_every_steps, b.output.timeseries_every_steps);
  EXPECT_EQ(a.output.snapshot_every_steps, b.output.snapshot_every_steps);
  EXPECT_EQ(a.output.snapshot_every_strain, b.output.snapshot_every_strain);
  EXPECT_EQ(a.output.snapshot_from_strain, b.output.snapshot_from_strain);
  EXPECT_EQ(a.output.snapshot_after_compaction, b.output.snapshot_after_compaction);
  EXPECT_EQ(a.output.checkpoint_every_steps, b.output.checkpoint_every_steps);
  EXPECT_EQ(a.output.vtk, b.output.vtk);
  EXPECT_EQ(a.output.progress, b.output.progress);
  EXPECT_EQ(a.output.snapshot_on_friction_drop, b.output.snapshot_on_friction_drop);
  EXPECT_EQ(a.output.snapshot_before_drop_steps, b.output.snapshot_before_drop_steps);
  EXPECT_EQ(a.analysis.every_steps, b.analysis.every_steps);
  EXPECT_EQ(a.grains.kind, b.grains.kind);
  EXPECT_EQ(a.grains.particle_diameter_fraction, b.grains.particle_diameter_fraction);
  EXPECT_EQ(a.grains.particle_diameter_spread, b.grains.particle_diameter_spread);
  EXPECT_EQ(a.bonds.youngs_modulus_pa, b.bonds.youngs_modulus_pa);
  EXPECT_EQ(a.bonds.poisson_ratio, b.bonds.poisson_ratio);
  EXPECT_EQ(a.bonds.cohesion_pa, b.bonds.cohesion_pa);
  EXPECT_EQ(a.bonds.tan_friction_angle, b.bonds.tan_friction_angle);
  EXPECT_EQ(a.bonds.beta_bending, b.bonds.beta_bending);
  EXPECT_EQ(a.bonds.beta_twisting, b.bonds.beta_twisting);
  EXPECT_EQ(a.bonds.tension_cutoff, b.bonds.tension_cutoff);
  EXPECT_EQ(a.bonds.smoothing, b.bonds.smoothing);
  EXPECT_EQ(a.bonds.esys_conventions, b.bonds.esys_conventions);
  EXPECT_EQ(a.run.kind, b.run.kind);
  EXPECT_EQ(a.compression.block, b.compression.block);
  EXPECT_EQ(a.compression.grain_diameter_m, b.compression.grain_diameter_m);
  EXPECT_EQ(a.compression.particles_file, b.compression.particles_file);
  EXPECT_EQ(a.compression.bonds_file, b.compression.bonds_file);
  EXPECT_EQ(a.compression.wall_lo_y_m, b.compression.wall_lo_y_m);
  EXPECT_EQ(a.compression.wall_hi_y_m, b.compression.wall_hi_y_m);
  EXPECT_EQ(a.compression.wall_speed_m_per_s, b.compression.wall_speed_m_per_s);
  EXPECT_EQ(a.compression.wall_ramp_steps, b.compression.wall_ramp_steps);
  EXPECT_EQ(a.compression.wall_stiffness_modulus_pa, b.compression.wall_stiffness_modulus_pa);
  EXPECT_EQ(a.compression.steps, b.compression.steps);
  EXPECT_EQ(a.compression.section_area_m2, b.compression.section_area_m2);
  EXPECT_EQ(a.compression.linear_viscosity_per_s, b.compression.linear_viscosity_per_s);
  EXPECT_EQ(a.compression.rotational_viscosity_per_s, b.compression.rotational_viscosity_per_s);
}

}  // namespace gouge::test
