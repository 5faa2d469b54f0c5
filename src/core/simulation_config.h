#pragma once
// Everything a shear-cell run is built from. Parsed from TOML by io/config_toml (which also
// documents every key, fills defaults, validates and writes the resolved configuration back).
// A value of 0 for an "auto" quantity means "derive it" (the resolved config holds the result).
#include <cstdint>
#include <string>
#include <vector>

namespace gouge {

enum class ContactModel { hertz_mindlin, linear };
// How the damping coefficient follows from the restitution coefficient.
//   exact:    calibrated at start-up so that a two-sphere impact rebounds at exactly e
//   liggghts: the closed formula of LIGGGHTS/LAMMPS (beta from ln e); e is only approximate
enum class DampingCalibration { exact, liggghts };
enum class PsdKind { gaussian, power_law, file };

struct MaterialConfig {
  double density_kg_m3 = 2650.0;
  double shear_modulus_pa = 22e9;
  double poisson_ratio = 0.25;
  double friction = 0.5;           // particle-particle and particle-plate
  double wall_friction = 0.0;      // against the frictionless side walls (y)
  double restitution = 0.5;
};

struct ContactConfig {
  ContactModel model = ContactModel::hertz_mindlin;
  DampingCalibration damping = DampingCalibration::exact;
  // linear model only; 0 = the Hertz stiffness of two mean particles at 1 % overlap
  double normal_stiffness_n_per_m = 0.0;
  double tangential_to_normal_stiffness = 2.0 / 7.0;  // linear model only
  // linear model only: > 0 gives each pair k_n = this x (r_i + r_j) / 4 (ESyS-Particle's scaling)
  double normal_stiffness_modulus_pa = 0.0;
};

struct PsdConfig {
  PsdKind kind = PsdKind::gaussian;
  double mean_diameter_m = 500e-6;       // gaussian
  double std_diameter_m = 44e-6;         // gaussian
  double truncation_sigmas = 2.0;        // gaussian: drawn values outside mean +- k std redrawn
  double min_diameter_m = 100e-6;        // power law
  double max_diameter_m = 1000e-6;       // power law
  double fractal_dimension = 2.6;        // power law: N(>d) ~ d^-D
  std::string file;                      // file: one diameter in metres per line (# comments)
};

struct CellConfig {
  std::int64_t particles = 4800;         // gouge particles
  double length_x_diameters = 24.0;      // Lx in mean gouge diameters (periodic)
  double width_y_diameters = 10.0;       // Ly in mean gouge diameters
  bool periodic_y = false;               // false: frictionless walls at y = 0 and y = Ly
  double initial_solid_fraction = 0.30;  // of the loose random packing before compaction
};

struct PlatesConfig {
  double particle_diameter_m = 0.0;      // 0 = the mean gouge diameter
  double jitter_xy_fraction = 0.1;       // random offsets, in plate-particle diameters
  double jitter_z_fraction = 0.2;
};

struct LoadingConfig {
  double normal_stress_pa = 15e6;
  double inertial_number = 1e-3;         // sets the shear velocity unless one is given
  double shear_velocity_m_per_s = 0.0;   // 0 = from inertial_number and the compacted thickness
  double approach_velocity_m_per_s = 5.0;
  double servo_layer_modulus_pa = 0.0;   // 0 = 2 GPa (sigma/15 MPa)^(1/3)
  double servo_time_constant_steps = 1000.0;
  double servo_max_velocity_m_per_s = 2.0;
  double compaction_tolerance = 0.02;    // top and bottom stress within this of the target
  std::int64_t compaction_chunk_steps = 2000;
  std::int64_t compaction_max_steps = 400000;
};

// What a run is: the shear cell (the paper), or a bonded block read from files and pressed
// between two planar walls that approach each other (ESyS-Particle's rot_compress:
// engine/wall_compression_run, the [compression] keys).
enum class RunKind { shear_cell, wall_compression };

struct RunConfig {
  double shear_strain = 0.5;             // stop at this engineering shear strain
  double timestep_s = 0.0;               // 0 = timestep_safety x Rayleigh time of smallest
                                         // (linear law: or x sqrt(m_min / k_n), if smaller)
  double timestep_safety = 0.2;
  double neighbour_skin_diameters = 0.1; // Verlet skin, in mean diameters
  int threads = 0;                       // 0 = OpenMP default
  double max_overlap_fraction = 0.25;    // stop if an overlap exceeds this x the smaller radius
  bool balance_bricks = true;            // several ranks: move the cuts by the measured times
  RunKind kind = RunKind::shear_cell;    // (last: the aggregate initialisers of older code stay right)
};

struct OutputConfig {
  std::int64_t timeseries_every_steps = 200;
  std::int64_t snapshot_every_steps = 10000;   // during shear; 0 = none
  double snapshot_every_strain = 0.0;          // > 0: at each multiple of it, replaces the above
  double snapshot_from_strain = 0.0;           // no snapshots before this strain
  bool snapshot_after_compaction = true;
  std::int64_t checkpoint_every_steps = 20000; // 0 = only at the end
  bool vtk = false;                            // also write RUN_DIR/vtk/ at every snapshot
  bool progress = true;
  // Snapshots at friction drops (engine/snapshot_trigger): when the friction falls by at least
  // this much from one timeseries.csv row to the next, the snapshot at the drop and the one this
  // many steps before it; 0 = off.
  double snapshot_on_friction_drop = 0.0;
  std::int64_t snapshot_before_drop_steps = 1000;
};

// The per-snapshot analysis during the run (RUN_DIR/analysis_series.csv).
struct AnalysisConfig {
  std::int64_t every_steps = 0;  // a multiple of output.timeseries_every_steps; 0 = off
};

// What a grain is: one unbreakable sphere (the paper), or a breakable aggregate of small
// bonded spheres filling the sphere the PSD drew (ESyS-Particle's SphAggGougeBlock, Abe & Mair).
enum class GrainKind { sphere, aggregate };

struct GrainsConfig {
  GrainKind kind = GrainKind::sphere;
  double particle_diameter_fraction = 0.25;  // aggregate: small particle diameter / mean grain diameter
  double particle_diameter_spread = 0.2;     // small radii uniform in [1 - spread/2, 1] x nominal
};

// The brittle-beam bonds within a grain (physics/brittle_beam_bond.h; ESyS-Particle's
// BrittleBeamPrms): beam stiffness from E and nu, Mohr-Coulomb strength from C and tan phi.
struct BondsConfig {
  double youngs_modulus_pa = 5.5e10;  // E = 2 G (1 + nu) of the paper's grains (G 22 GPa, nu 0.25)
  double poisson_ratio = 0.25;
  double cohesion_pa = 1e8;
  double tan_friction_angle = 1.0;
  double beta_bending = 1.0;     // beta1: weight of the bending moment in the normal term
  double beta_twisting = 1.0;    // beta2: weight of the twisting moment in the shear term
  double tension_cutoff = 1.0;   // T
  bool smoothing = false;        // LAMMPS bpm: forces x (1 - B^4)
  bool esys_conventions = false; // ESyS-Particle 2.3.5's half bending moment, r_i + r_j rest length, shear point
};

// A run of kind wall_compression: the particles and bonds of a block from two text files,
// between planar walls at y = wall_lo_y_m and y = wall_hi_y_m (normal along y), each moving
// toward the other at a speed ramped linearly from 0 to wall_speed_m_per_s over
// wall_ramp_steps steps. The walls are elastic and frictionless: per particle k = pi r K, K =
// wall_stiffness_modulus_pa (ESyS-Particle's elastic wall, NRotElasticWallPrms normalK = K).
enum class CompressionBlock { files, aggregate_grain };

struct CompressionConfig {
  // files: particles_file and bonds_file; aggregate_grain: one grain sphere of grain_diameter_m
  // filled with bonded particles ([grains] sizes, [bonds], the seed), centred between the walls.
  CompressionBlock block = CompressionBlock::files;
  double grain_diameter_m = 0.0;            // aggregate_grain: the grain sphere's diameter
  std::string particles_file;               // "id x y z radius tag" a line (# comments)
  std::string bonds_file;                   // "id1 id2 tag" a line; may be empty (no bonds)
  double wall_lo_y_m = 0.0, wall_hi_y_m = 0.0;
  double wall_speed_m_per_s = 0.01;         // each wall's, after the ramp
  std::int64_t wall_ramp_steps = 0;
  double wall_stiffness_modulus_pa = 1e10;  // K
  std::int64_t steps = 100000;
  double section_area_m2 = 0.0;             // for the axial stress; 0 = the block's x-z extent (a grain: d^2)
  // Viscous damping of every particle, F = -c m v and T = -c I omega (ESyS-Particle's
  // LinDampingPrms and RotDampingPrms viscosity); 0 = none.
  double linear_viscosity_per_s = 0.0;
  double rotational_viscosity_per_s = 0.0;
};

struct SimulationConfig {
  std::uint64_t seed = 42;
  MaterialConfig material;
  ContactConfig contact;
  PsdConfig psd;
  CellConfig cell;
  PlatesConfig plates;
  LoadingConfig loading;
  RunConfig run;
  OutputConfig output;
  AnalysisConfig analysis;
  GrainsConfig grains;
  BondsConfig bonds;
  CompressionConfig compression;
};

}  // namespace gouge
