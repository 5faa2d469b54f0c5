#include "io/config_schema.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <charconv>
#include <limits>
#include <type_traits>
#include <utility>
#include <variant>

#include "core/error.h"

namespace gouge {

namespace {

// Ranges, named as they read in the table below.
NumericRange any() { return {}; }
NumericRange above(double low) { return {low, false, std::nullopt, true}; }
NumericRange at_least(double low) { return {low, true, std::nullopt, true}; }
NumericRange interval(double low, bool low_inclusive, double high, bool high_inclusive) {
  return {low, low_inclusive, high, high_inclusive};
}

// Plausible ranges (PlausibleRange), named as they read in the table below. Each key's range
// is what a geoscientist running a DEM shear cell could mean: wide enough for every real
// material, grain size, stress and rate of rock and soil mechanics (and the scaled values DEM
// codes use), narrow enough that a value typed in another unit (15 for 15 MPa, 500 for 500 um,
// 2.65 for 2.65 g/cm^3, 50 for 50 %) falls outside. The comment above each says why.
PlausibleRange between(double low, double high) { return {low, high, false, false}; }
PlausibleRange from(double low) { return {low, std::nullopt, false, false}; }
PlausibleRange up_to(double high) { return {std::nullopt, high, false, false}; }
// 0 is "derive it" or "off", always plausible.
PlausibleRange auto_or(PlausibleRange range) {
  range.zero_means_auto = true;
  return range;
}
// A dimensionless fraction: 50 is suggested as 0.5 (50 %).
PlausibleRange fraction(PlausibleRange range) {
  range.percent = true;
  return range;
}

// Key name = field name, by construction. `auto&` so that one accessor serves const and not.
#define GOUGE_FIELD(section, field) \
  #section, #field, [](auto& config) -> auto& { return config.section.field; }

template <class Access>
ConfigKey real_key(std::string_view table, std::string_view name, Access access,
                   std::string_view unit, NumericRange range, std::string_view doc) {
  return {table, name, ConfigValueType::real, unit, range, {}, doc,
          [access](const SimulationConfig& c) -> ConfigValue { return access(c); },
          [access](SimulationConfig& c, const ConfigValue& v) { access(c) = std::get<double>(v); },
          {}};
}

template <class Access>
ConfigKey integer_key(std::string_view table, std::string_view name, Access access,
                      std::string_view unit, NumericRange range, std::string_view doc) {
  return {table, name, ConfigValueType::integer, unit, range, {}, doc,
          [access](const SimulationConfig& c) -> ConfigValue {
            return static_cast<std::int64_t>(access(c));
          },
          [access](SimulationConfig& c, const ConfigValue& v) {
            using Field = std::remove_reference_t<decltype(access(c))>;
            access(c) = static_cast<Field>(std::get<std::int64_t>(v));
          },
          {}};
}

template <class Access>
ConfigKey boolean_key(std::string_view table, std::string_view name, Access access,
                      std::string_view doc) {
  return {table, name, ConfigValueType::boolean, "", any(), {}, doc,
          [access](const SimulationConfig& c) -> ConfigValue { return access(c); },
          [access](SimulationConfig& c, const ConfigValue& v) { access(c) = std::get<bool>(v); },
          {}};
}

template <class Access>
ConfigKey text_key(std::string_view table, std::string_view name, Access access,
                   std::string_view doc) {
  return {table, name, ConfigValueType::text, "", any(), {}, doc,
          [access](const SimulationConfig& c) -> ConfigValue { return access(c); },
          [access](SimulationConfig& c, const ConfigValue& v) {
            access(c) = std::get<std::string>(v);
          },
          {}};
}

template <class Enum, class Access>
ConfigKey choice_key(std::string_view table, std::string_view name, Access access,
                     std::vector<std::pair<std::string, Enum>> names, std::string_view doc) {
  std::vector<std::string> choices;
  for (const auto& entry : names) choices.push_back(entry.first);
  return {table, name, ConfigValueType::choice, "", any(), choices, doc,
          [access, names](const SimulationConfig& c) -> ConfigValue {
            for (const auto& [text, value] : names)
              if (value == access(c)) return text;
            throw Error("configuration holds an enum value without a name");
          },
          [access, names](SimulationConfig& c, const ConfigValue& v) {
            for (const auto& [text, value] : names)
              if (text == std::get<std::string>(v)) access(c) = value;
          },
          {}};
}

// As a person writes it: "2.2e10", "4.4e-5": the fewest digits that read back exactly.
std::string shortest_scientific(double value) {
  std::string text;
  for (int digits = 0; digits <= 17; ++digits) {
    text = fmt::format("{:.{}e}", value, digits);
    double parsed = 0.0;  // from_chars: independent of the locale, unlike strtod
    std::from_chars(text.data(), text.data() + text.size(), parsed);
    if (parsed == value) break;
  }
  const auto e = text.find('e');
  std::string mantissa = text.substr(0, e);
  std::string exponent = text.substr(e + 1);
  const bool negative = exponent[0] == '-';
  exponent = exponent.substr(1);  // fmt always writes a sign
  exponent.erase(0, std::min(exponent.find_first_not_of('0'), exponent.size() - 1));
  return mantissa + "e" + (negative ? "-" : "") + exponent;
}

std::vector<ConfigKey> make_keys() {
  std::vector<ConfigKey> keys;
  // The seed is uint64 but TOML integers are int64: seeds above 2^63 - 1 cannot be written.
  keys.push_back(
      {"", "seed", ConfigValueType::integer, "", at_least(0), {},
       "random seed of the packing (sizes, positions, plate roughness): the same config, seed "
       "and thread count give the same bits",
       [](const SimulationConfig& c) -> ConfigValue {
         if (c.seed > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
           throw Error(fmt::format("seed {} is above 2^63 - 1 and cannot be written to TOML", c.seed));
         return static_cast<std::int64_t>(c.seed);
       },
       [](SimulationConfig& c, const ConfigValue& v) {
         c.seed = static_cast<std::uint64_t>(std::get<std::int64_t>(v));
       },
       {}});

  keys.push_back(real_key(GOUGE_FIELD(material, density_kg_m3), "kg/m^3", above(0),
                          "particle density (grains and plate particles)"));
  // Plausible: pumice and ice (300 to 900) to native metals and osmium (22 600); 2.65 is
  // g/cm^3.
  keys.back().plausible = between(100, 3e4);
  keys.push_back(real_key(GOUGE_FIELD(material, shear_modulus_pa), "Pa", above(0),
                          "particle shear modulus G (the paper: 22 GPa)"));
  // Plausible: soft rubber or hydrogel beads (0.1 MPa) and the reduced moduli DEM codes use
  // (1e7) to diamond (0.5 TPa); 22 is GPa.
  keys.back().plausible = between(1e5, 1e12);
  keys.push_back(real_key(GOUGE_FIELD(material, poisson_ratio), "", interval(-1, false, 0.5, false),
                          "particle Poisson ratio (the paper: 0.25)"));
  // Plausible: a negative Poisson ratio is an auxetic foam, not a grain.
  keys.back().plausible = from(0);
  keys.push_back(real_key(GOUGE_FIELD(material, friction), "", at_least(0),
                          "Coulomb friction coefficient, particle-particle and particle-plate"));
  // Plausible: measured grain friction is 0.1 to 1; 10 still covers the "no sliding" trick; 50
  // is a percentage.
  keys.back().plausible = fraction(up_to(10));
  keys.push_back(real_key(GOUGE_FIELD(material, wall_friction), "", at_least(0),
                          "friction against the side walls at y = 0 and y = Ly (0: frictionless)"));
  // Plausible: as material.friction.
  keys.back().plausible = fraction(up_to(10));
  keys.push_back(real_key(GOUGE_FIELD(material, restitution), "", interval(0, false, 1, true),
                          "coefficient of restitution of a normal two-particle impact"));
  // Plausible: below 1e-3 a contact is more damped than any impact measured; 50 is a
  // percentage.
  keys.back().plausible = fraction(from(1e-3));

  keys.push_back(choice_key<ContactModel>(
      GOUGE_FIELD(contact, model),
      {{"hertz_mindlin", ContactModel::hertz_mindlin}, {"linear", ContactModel::linear}},
      "hertz_mindlin: Hertz normal, Mindlin tangential stiffness; linear: spring-dashpot "
      "(ESyS-Particle's frictional model)"));
  keys.push_back(choice_key<DampingCalibration>(
      GOUGE_FIELD(contact, damping),
      {{"exact", DampingCalibration::exact}, {"liggghts", DampingCalibration::liggghts}},
      "exact: damping calibrated so that a two-sphere impact rebounds at exactly the "
      "restitution; liggghts: the LIGGGHTS/LAMMPS closed formula (restitution approximate)"));
  keys.push_back(real_key(GOUGE_FIELD(contact, normal_stiffness_n_per_m), "N/m", at_least(0),
                          "linear model only: normal spring stiffness; 0 = the Hertz stiffness "
                          "of two mean particles at 1 % overlap"));
  // Plausible: k_n ~ E d: soft 1 MPa grains of 1 mm (1e3) to stiff 1 m blocks (1e11), a decade
  // more either side; 7 is MN/m.
  keys.back().plausible = auto_or(between(1, 1e12));
  keys.push_back(real_key(GOUGE_FIELD(contact, tangential_to_normal_stiffness), "", above(0),
                          "linear model only: tangential / normal stiffness"));
  // Plausible: codes use 2/7 to 1 (Mindlin: 2 (1 - nu) / (2 - nu), 0.67 to 1); outside 0.01 ..
  // 10 the tangential spring is rigid or absent.
  keys.back().plausible = between(1e-2, 10);
  keys.push_back(real_key(GOUGE_FIELD(contact, normal_stiffness_modulus_pa), "Pa", at_least(0),
                          "linear model only: > 0 gives every pair its own springs, k_n = this x "
                          "(r_i + r_j) / 4 (a side wall: x r_i / 2) and k_t = "
                          "tangential_to_normal_stiffness x k_n, as ESyS-Particle's frictional "
                          "interaction with scaling (normalK = this); normal_stiffness_n_per_m is "
                          "then unused; 0 = one stiffness for all pairs"));
  // Plausible: a modulus, as material.shear_modulus_pa (ESyS-Particle normalK: 1e9 to 1e11).
  keys.back().plausible = auto_or(between(1e5, 1e12));

  keys.push_back(choice_key<PsdKind>(
      GOUGE_FIELD(psd, kind),
      {{"gaussian", PsdKind::gaussian}, {"power_law", PsdKind::power_law}, {"file", PsdKind::file}},
      "particle size distribution: gaussian (mean_diameter_m, std_diameter_m, "
      "truncation_sigmas), power_law (min_diameter_m, max_diameter_m, fractal_dimension) or "
      "file (file); the keys of the other kinds are ignored"));
  keys.push_back(real_key(GOUGE_FIELD(psd, mean_diameter_m), "m", above(0),
                          "gaussian: mean diameter (the paper: 254e-6 and 500e-6)"));
  // Plausible: grains from 1 um (clay, fine gouge) to 1 m (blocks, boulders); 500 is um.
  keys.back().plausible = between(1e-6, 1);
  keys.push_back(real_key(GOUGE_FIELD(psd, std_diameter_m), "m", at_least(0),
                          "gaussian: standard deviation before truncation; must be < "
                          "mean_diameter_m / truncation_sigmas (0: all equal)"));
  // Plausible: at most the largest plausible diameter; 44 is um.
  keys.back().plausible = up_to(1);
  keys.push_back(real_key(GOUGE_FIELD(psd, truncation_sigmas), "", interval(0, false, 10, true),
                          "gaussian: diameters outside mean +- truncation_sigmas x std are "
                          "redrawn"));
  // Plausible: a gaussian cut within half a standard deviation is a uniform distribution: a
  // file says so.
  keys.back().plausible = from(0.5);
  keys.push_back(real_key(GOUGE_FIELD(psd, min_diameter_m), "m", above(0),
                          "power_law: smallest diameter; must be < max_diameter_m"));
  // Plausible: as psd.mean_diameter_m.
  keys.back().plausible = between(1e-6, 1);
  keys.push_back(real_key(GOUGE_FIELD(psd, max_diameter_m), "m", above(0),
                          "power_law: largest diameter"));
  // Plausible: as psd.mean_diameter_m.
  keys.back().plausible = between(1e-6, 1);
  keys.push_back(real_key(GOUGE_FIELD(psd, fractal_dimension), "", above(0),
                          "power_law: D in N(>d) ~ d^-D (the paper: 2.6)"));
  // Plausible: gouges and crushed rock measure D = 1.6 to 3.8 (Sammis et al. 1987; An & Sammis
  // 1994).
  keys.back().plausible = between(1, 4);
  keys.push_back(text_key(GOUGE_FIELD(psd, file),
                          "file: path of a list of diameters, one in metres per line, # comments; "
                          "relative to the config file's folder (to the working directory in "
                          "--set); the resolved config holds the absolute path"));

  keys.push_back(integer_key(GOUGE_FIELD(cell, particles), "", at_least(1),
                             "number of gouge particles"));
  keys.push_back(real_key(GOUGE_FIELD(cell, length_x_diameters), "mean diameters", above(0),
                          "cell length Lx along the shear direction x (periodic)"));
  // Plausible: in mean diameters, not metres: below 2 a grain meets its own periodic image; 1e5
  // x 1e5 diameters is 1e10 grains a layer.
  keys.back().plausible = between(2, 1e5);
  keys.push_back(real_key(GOUGE_FIELD(cell, width_y_diameters), "mean diameters", above(0),
                          "cell width Ly across the shear direction"));
  // Plausible: in mean diameters, not metres: one diameter is a monolayer between the walls.
  keys.back().plausible = between(1, 1e5);
  keys.push_back(boolean_key(GOUGE_FIELD(cell, periodic_y),
                             "true: periodic in y; false: walls at y = 0 and y = Ly"));
  keys.push_back(real_key(GOUGE_FIELD(cell, initial_solid_fraction), "",
                          interval(0, false, 0.74, true),
                          "solid fraction of the loose random packing before compaction"));
  // Plausible: below 0.05 the approach is a long fall through a gas; 30 is a percentage.
  keys.back().plausible = fraction(from(0.05));

  keys.push_back(real_key(GOUGE_FIELD(plates, particle_diameter_m), "m", at_least(0),
                          "diameter of the particles glued to the plates; 0 = the mean gouge "
                          "diameter (with grains.kind = aggregate: the small particles' diameter)"));
  // Plausible: as psd.mean_diameter_m.
  keys.back().plausible = auto_or(between(1e-6, 1));
  keys.push_back(real_key(GOUGE_FIELD(plates, jitter_xy_fraction), "plate-particle diameters",
                          interval(0, true, 1, false),
                          "random in-plane offsets of the plate particles (roughness)"));
  keys.push_back(real_key(GOUGE_FIELD(plates, jitter_z_fraction), "plate-particle diameters",
                          interval(0, true, 1, false),
                          "random offsets of the plate particles normal to the plate"));

  keys.push_back(real_key(GOUGE_FIELD(loading, normal_stress_pa), "Pa", above(0),
                          "normal stress held on the plates (the paper: 5e6, 15e6, 30e6)"));
  // Plausible: 1 kPa (a few cm of sediment, low-stress shear tests) to 10 GPa (diamond anvils,
  // the deep lithosphere); 15 is MPa.
  keys.back().plausible = between(1e3, 1e10);
  keys.push_back(real_key(GOUGE_FIELD(loading, inertial_number), "", above(0),
                          "target inertial number I = shear rate x d_mean x sqrt(rho / sigma); "
                          "sets the shear velocity unless shear_velocity_m_per_s is given"));
  // Plausible: creep far slower than DEM can reach (1e-8) to the collisional limit (about 1, a
  // granular gas); quasi-static shear is below 1e-3.
  keys.back().plausible = between(1e-8, 1);
  keys.push_back(real_key(GOUGE_FIELD(loading, shear_velocity_m_per_s), "m/s", at_least(0),
                          "top-plate velocity along x; 0 = from inertial_number and the compacted "
                          "thickness"));
  // Plausible: tectonic creep (3 mm a year, 1e-10) to 1 km/s, ten times the fastest landslides
  // and seismic slip (DEM cells in scaled time shear at up to about 100 m/s).
  keys.back().plausible = auto_or(between(1e-10, 1e3));
  keys.push_back(real_key(GOUGE_FIELD(loading, approach_velocity_m_per_s), "m/s", above(0),
                          "top-plate speed while it closes the gap to the loose packing"));
  // Plausible: a plate speed of the DEM cell: below 1 um/s the gap never closes; 5000 is mm/s.
  keys.back().plausible = between(1e-6, 1e3);
  keys.push_back(real_key(GOUGE_FIELD(loading, servo_layer_modulus_pa), "Pa", at_least(0),
                          "layer modulus the normal-stress servo assumes; 0 = 2 GPa x (sigma / "
                          "15 MPa)^(1/3)"));
  // Plausible: a modulus, as material.shear_modulus_pa.
  keys.back().plausible = auto_or(between(1e5, 1e12));
  keys.push_back(real_key(GOUGE_FIELD(loading, servo_time_constant_steps), "steps", above(0),
                          "relaxation time of the normal-stress servo"));
  // Plausible: in steps, not seconds: below 1 step the servo is unstable, over 1e7 it never
  // settles.
  keys.back().plausible = between(1, 1e7);
  keys.push_back(real_key(GOUGE_FIELD(loading, servo_max_velocity_m_per_s), "m/s", above(0),
                          "the servo never moves the top plate faster than this"));
  // Plausible: as loading.approach_velocity_m_per_s.
  keys.back().plausible = between(1e-6, 1e3);
  keys.push_back(real_key(GOUGE_FIELD(loading, compaction_tolerance), "",
                          interval(0, false, 1, false),
                          "compaction ends when top and bottom stresses are within this "
                          "fraction of the target"));
  // Plausible: grains never settle to within 1e-6; within 50 % is no compaction; 2 is a
  // percentage.
  keys.back().plausible = fraction(between(1e-6, 0.5));
  keys.push_back(integer_key(GOUGE_FIELD(loading, compaction_chunk_steps), "steps", at_least(1),
                             "steps between checks of the compaction criterion"));
  keys.push_back(integer_key(GOUGE_FIELD(loading, compaction_max_steps), "steps", at_least(1),
                             "the run fails if compaction has not converged after this many "
                             "steps"));

  keys.push_back(choice_key<RunKind>(
      GOUGE_FIELD(run, kind),
      {{"shear_cell", RunKind::shear_cell}, {"wall_compression", RunKind::wall_compression}},
      "shear_cell: the shear cell (packing, compaction, shear); wall_compression: a bonded block "
      "read from files, or one aggregate grain ([compression]), pressed between two approaching planar walls "
      "(docs/engine.md, Wall compression)"));
  keys.push_back(real_key(GOUGE_FIELD(run, shear_strain), "", at_least(0),
                          "the run stops at this engineering shear strain (0: after "
                          "compaction)"));
  // Plausible: ring-shear experiments reach tens to hundreds; 1e3 at 1e5 steps per unit strain
  // is 1e8 steps.
  keys.back().plausible = up_to(1e3);
  keys.push_back(real_key(GOUGE_FIELD(run, timestep_s), "s", at_least(0),
                          "time step; 0 = timestep_safety x the Rayleigh time of the smallest "
                          "particle, for the linear model at most timestep_safety x sqrt(m_min / "
                          "k_n) (m_min the smallest particle's mass)"));
  // Plausible: the Rayleigh time of 1 um stiff grains (1e-11) to that of 1 m soft blocks
  // (1e-3); 2 is not 2e-8.
  keys.back().plausible = auto_or(between(1e-12, 1e-2));
  keys.push_back(real_key(GOUGE_FIELD(run, timestep_safety), "", interval(0, false, 1, true),
                          "fraction of the Rayleigh time (linear model: also of sqrt(m_min / k_n), "
                          "the smaller wins) used as time step when timestep_s = 0"));
  // Plausible: below 1e-3 of the Rayleigh time nothing is gained but steps; 20 is a percentage.
  keys.back().plausible = fraction(from(1e-3));
  keys.push_back(real_key(GOUGE_FIELD(run, neighbour_skin_diameters), "mean diameters", above(0),
                          "Verlet-list skin"));
  // Plausible: in mean diameters: a skin of 1e-3 rebuilds the list at every step, one of 10
  // holds thousands of neighbours per grain.
  keys.back().plausible = between(1e-3, 10);
  keys.push_back(integer_key(GOUGE_FIELD(run, threads), "", interval(0, true, 65536, true),
                             "OpenMP threads; 0 = the OpenMP default (OMP_NUM_THREADS)"));
  keys.push_back(real_key(GOUGE_FIELD(run, max_overlap_fraction), "", interval(0, false, 1, true),
                          "the run stops as unstable if an overlap exceeds this fraction of the "
                          "smaller radius"));
  // Plausible: Hertz overlaps are about 1e-6 of the radius at 1 kPa on stiff grains, 6e-3 at 15
  // MPa on quartz; a limit below 1e-4 stops every run; 25 is a percentage.
  keys.back().plausible = fraction(from(1e-4));
  keys.push_back(boolean_key(GOUGE_FIELD(run, balance_bricks),
                             "on several MPI ranks: move the cuts between the bricks at every neighbour-list "
                             "build so that every rank computes for the same time (slower cores get smaller "
                             "bricks); changes no result, only the speed; false: even cuts"));

  keys.push_back(integer_key(GOUGE_FIELD(output, timeseries_every_steps), "steps", at_least(1),
                             "one row of timeseries.csv every this many steps"));
  keys.push_back(integer_key(GOUGE_FIELD(output, snapshot_every_steps), "steps", at_least(0),
                             "one snapshot every this many steps during shear; 0 = none; "
                             "ignored when snapshot_every_strain > 0"));
  keys.push_back(real_key(GOUGE_FIELD(output, snapshot_every_strain), "", at_least(0),
                          "one snapshot at the first step at or after each multiple of this shear "
                          "strain (multiples counted from the start of shear; none before "
                          "snapshot_from_strain); > 0: replaces snapshot_every_steps, whose "
                          "meaning changes with the time step; 0 = off"));
  // Plausible: as run.shear_strain; one every 1e-6 is a million snapshots per unit strain.
  keys.back().plausible = auto_or(between(1e-6, 1e3));
  keys.push_back(real_key(GOUGE_FIELD(output, snapshot_from_strain), "", at_least(0),
                          "no snapshots before this shear strain"));
  // Plausible: as run.shear_strain.
  keys.back().plausible = up_to(1e3);
  keys.push_back(boolean_key(GOUGE_FIELD(output, snapshot_after_compaction),
                             "write a snapshot when compaction ends"));
  keys.push_back(boolean_key(GOUGE_FIELD(output, vtk),
                             "also write VTK files for ParaView (RUN_DIR/vtk/*.vtp, *.pvd) at every "
                             "snapshot, so the run can be watched while it goes"));
  keys.push_back(integer_key(GOUGE_FIELD(output, checkpoint_every_steps), "steps", at_least(0),
                             "one checkpoint every this many steps; 0 = only at the end"));
  keys.push_back(boolean_key(GOUGE_FIELD(output, progress),
                             "print progress (strain, friction, steps per second, time left)"));
  keys.push_back(real_key(GOUGE_FIELD(output, snapshot_on_friction_drop), "", at_least(0),
                          "a snapshot where the friction falls by at least this much from one "
                          "timeseries.csv row to the next (a drop as the analysis' friction_drops "
                          "counts one), and one snapshot_before_drop_steps before it; during shear; "
                          "0 = off"));
  // Plausible: friction is of order 0.1 to 1; a drop of 1 or more is a percentage slip.
  keys.back().plausible = auto_or(up_to(1));
  keys.push_back(integer_key(GOUGE_FIELD(output, snapshot_before_drop_steps), "steps", at_least(1),
                             "with snapshot_on_friction_drop: how many steps before a drop the "
                             "earlier snapshot is (a multiple of timeseries_every_steps)"));
  keys.push_back(integer_key(GOUGE_FIELD(analysis, every_steps), "steps", at_least(0),
                             "the per-snapshot measures of gouge analyze (F_c, K+1, ...) from the "
                             "forces in memory every this many steps, one row each in "
                             "RUN_DIR/analysis_series.csv; a multiple of "
                             "output.timeseries_every_steps; 0 = off"));

  keys.push_back(choice_key<GrainKind>(
      GOUGE_FIELD(grains, kind), {{"sphere", GrainKind::sphere}, {"aggregate", GrainKind::aggregate}},
      "sphere: every grain one unbreakable sphere (the paper); aggregate: every grain the sphere "
      "the PSD drew, filled with small particles bonded by breakable brittle-beam bonds "
      "([bonds]; docs/engine.md, Breakable grains)"));
  keys.push_back(real_key(GOUGE_FIELD(grains, particle_diameter_fraction), "", interval(0, false, 1, true),
                          "aggregate: the small particles' diameter / the mean grain diameter"));
  // Plausible: below 0.02 a grain holds over 50 000 particles; 25 is a percentage.
  keys.back().plausible = fraction(from(0.02));
  keys.push_back(real_key(GOUGE_FIELD(grains, particle_diameter_spread), "", interval(0, true, 1, false),
                          "aggregate: the small radii are uniform in [1 - spread/2, 1] x the nominal one"));
  // Plausible: beyond 0.5 the small radii differ by more than a factor 1.3 inside a grain and
  // neighbours of the lattice no longer touch; 20 is a percentage.
  keys.back().plausible = fraction(up_to(0.5));
  keys.push_back(real_key(GOUGE_FIELD(bonds, youngs_modulus_pa), "Pa", above(0),
                          "Young's modulus E of the bonds' beams (k_r = E A / L, k_b = E I / L)"));
  // Plausible: as material.shear_modulus_pa.
  keys.back().plausible = between(1e5, 1e12);
  keys.push_back(real_key(GOUGE_FIELD(bonds, poisson_ratio), "", interval(-1, false, 0.5, false),
                          "Poisson ratio of the beams (G = E / (2 (1 + nu)): k_s, k_t)"));
  // Plausible: as material.poisson_ratio.
  keys.back().plausible = from(0);
  keys.push_back(real_key(GOUGE_FIELD(bonds, cohesion_pa), "Pa", above(0),
                          "cohesion C of the bonds: F_s,max = A C, M_t,max = C J / R, tensile "
                          "strength C / tan(phi)"));
  // Plausible: rock cohesion is 1 to 100 MPa; models go a decade further either way.
  keys.back().plausible = between(1e3, 1e11);
  keys.push_back(real_key(GOUGE_FIELD(bonds, tan_friction_angle), "", above(0),
                          "tan(phi) of the bonds' Mohr-Coulomb criterion"));
  keys.back().plausible = between(1e-2, 100);
  keys.push_back(real_key(GOUGE_FIELD(bonds, beta_bending), "", at_least(0),
                          "beta1: weight of the bending moment in the normal term N"));
  // Plausible: ESyS-Particle and LAMMPS use 1; beyond 10 the moment alone decides.
  keys.back().plausible = up_to(10);
  keys.push_back(real_key(GOUGE_FIELD(bonds, beta_twisting), "", at_least(0),
                          "beta2: weight of the twisting moment in the shear term S"));
  // Plausible: as bonds.beta_bending.
  keys.back().plausible = up_to(10);
  keys.push_back(real_key(GOUGE_FIELD(bonds, tension_cutoff), "", above(0),
                          "T: a bond breaks in tension when N > T, in shear when S > 1 - N"));
  // Plausible: 1 is exact Mohr-Coulomb with a tension cut-off; above 10 there is no cut-off.
  keys.back().plausible = between(1e-2, 10);
  keys.push_back(boolean_key(GOUGE_FIELD(bonds, smoothing),
                             "LAMMPS bpm's smoothing: all bond forces x (1 - B^4), B = N + S"));
  keys.push_back(boolean_key(GOUGE_FIELD(bonds, esys_conventions),
                             "ESyS-Particle 2.3.5's conventions: half the bending moment, the rest "
                             "length r_i + r_j, the shear force at the radius-ratio point; in a "
                             "wall_compression run also the particle mass density x r^3 (no 4 pi / 3)"));

  keys.push_back(choice_key<CompressionBlock>(
      GOUGE_FIELD(compression, block),
      {{"files", CompressionBlock::files}, {"aggregate_grain", CompressionBlock::aggregate_grain}},
      "wall_compression: files: the block of particles_file and bonds_file; aggregate_grain: one "
      "grain sphere of compression.grain_diameter_m filled with bonded particles (grains."
      "particle_diameter_fraction and spread, [bonds], the seed), centred between the walls "
      "(single-grain crushing)"));
  keys.push_back(real_key(GOUGE_FIELD(compression, grain_diameter_m), "m", at_least(0),
                          "wall_compression with block = \"aggregate_grain\": the grain sphere's "
                          "diameter d (at most the walls' gap); the axial stress is then F / d^2 "
                          "unless section_area_m2 is set"));
  // Plausible: as compression.wall_lo_y_m (a grain in any DEM units, sand's 1e-5 to 1e-2 m included).
  keys.back().plausible = auto_or(between(1e-9, 1e4));
  keys.push_back(text_key(GOUGE_FIELD(compression, particles_file),
                          "wall_compression: the block's particles, one \"id x y z radius tag\" a line "
                          "(# comments; relative to the configuration file's folder)"));
  keys.push_back(text_key(GOUGE_FIELD(compression, bonds_file),
                          "wall_compression: the block's bonds, one \"id1 id2 tag\" a line (ids of "
                          "particles_file; \"\" = none); each a brittle-beam bond ([bonds]) made at the "
                          "positions read"));
  keys.push_back(real_key(GOUGE_FIELD(compression, wall_lo_y_m), "m", any(),
                          "wall_compression: the lower wall's plane y at the start (normal +y)"));
  // Plausible: a wall within 10 km of the origin (a block's coordinates, in any DEM units).
  keys.back().plausible = between(-1e4, 1e4);
  keys.push_back(real_key(GOUGE_FIELD(compression, wall_hi_y_m), "m", any(),
                          "wall_compression: the upper wall's plane y at the start (normal -y); above "
                          "wall_lo_y_m"));
  // Plausible: as compression.wall_lo_y_m.
  keys.back().plausible = between(-1e4, 1e4);
  keys.push_back(real_key(GOUGE_FIELD(compression, wall_speed_m_per_s), "m/s", above(0),
                          "wall_compression: each wall's speed toward the other after the ramp"));
  // Plausible: a laboratory press (1e-8 m/s) to ESyS-Particle's scaled loading (0.1 to 10 in
  // its units); 1e3 is an impact.
  keys.back().plausible = between(1e-9, 1e2);
  keys.push_back(integer_key(GOUGE_FIELD(compression, wall_ramp_steps), "steps", at_least(0),
                             "wall_compression: the walls' speed grows linearly from 0 over this many "
                             "steps (speed x step / ramp at step n < ramp)"));
  keys.push_back(real_key(GOUGE_FIELD(compression, wall_stiffness_modulus_pa), "Pa", above(0),
                          "wall_compression: K of the elastic frictionless walls, k = pi r K per "
                          "particle (ESyS-Particle's elastic wall, normalK = K)"));
  // Plausible: as bonds.youngs_modulus_pa (the wall as stiff as the grains).
  keys.back().plausible = between(1e5, 1e12);
  keys.push_back(integer_key(GOUGE_FIELD(compression, steps), "steps", at_least(1),
                             "wall_compression: the run stops after this many steps"));
  keys.push_back(real_key(GOUGE_FIELD(compression, section_area_m2), "m^2", at_least(0),
                          "wall_compression: the section for the axial stress (mean wall force / "
                          "this); 0 = the block's extent in x times its extent in z (an "
                          "aggregate_grain: d^2, Jaeger's characteristic stress F / d^2)"));
  // Plausible: a block of 1 um^2 to 1 km^2 in section.
  keys.back().plausible = auto_or(between(1e-12, 1e6));
  keys.push_back(real_key(GOUGE_FIELD(compression, linear_viscosity_per_s), "1/s", at_least(0),
                          "viscous damping of every free particle, F = -c m v (ESyS-Particle's "
                          "LinDampingPrms viscosity); 0 = none"));
  // Plausible: ESyS-Particle runs use 1e-3 to a few thousand per second; above 1e7 the damping
  // stops a grain within a typical time step.
  keys.back().plausible = auto_or(between(1e-6, 1e7));
  keys.push_back(real_key(GOUGE_FIELD(compression, rotational_viscosity_per_s), "1/s", at_least(0),
                          "viscous damping of every free particle's spin, T = -c I omega "
                          "(ESyS-Particle's RotDampingPrms viscosity); 0 = none"));
  // Plausible: as compression.linear_viscosity_per_s.
  keys.back().plausible = auto_or(between(1e-6, 1e7));

  // Not a field: the parser keeps what was given (every setting adds to the list); what is
  // written is the keys whose values are outside their plausible range, so that a resolved
  // configuration (whose derived values may be too) reads back.
  keys.push_back(
      {"checks", "allow_implausible", ConfigValueType::text, "", any(), {},
       "keys whose values outside their plausible range are meant (comma-separated, e.g. "
       "\"loading.normal_stress_pa, psd.mean_diameter_m\"); a value outside its allowed range "
       "is an error even so",
       [](const SimulationConfig& c) -> ConfigValue {
         std::string list;
         for (const auto& name : implausible_keys(c)) list += (list.empty() ? "" : ", ") + name;
         return list;
       },
       [](SimulationConfig&, const ConfigValue&) {},
       {}});
  return keys;
}

#undef GOUGE_FIELD

}  // namespace

std::string_view config_type_name(ConfigValueType type) {
  switch (type) {
    case ConfigValueType::real: return "float";
    case ConfigValueType::integer: return "integer";
    case ConfigValueType::boolean: return "boolean";
    case ConfigValueType::text: return "string";
    case ConfigValueType::choice: return "string";
  }
  return "?";
}

bool NumericRange::contains(double value) const {
  if (std::isnan(value)) return false;
  if (low && (low_inclusive ? value < *low : value <= *low)) return false;
  if (high && (high_inclusive ? value > *high : value >= *high)) return false;
  return true;
}

std::string NumericRange::describe() const {
  if (low && high)
    return fmt::format("{}{}, {}{}", low_inclusive ? '[' : '(', *low, *high,
                       high_inclusive ? ']' : ')');
  if (low) return fmt::format("{} {}", low_inclusive ? ">=" : ">", *low);
  if (high) return fmt::format("{} {}", high_inclusive ? "<=" : "<", *high);
  return "any";
}

bool PlausibleRange::contains(double value) const {
  if (std::isnan(value)) return false;
  if (zero_means_auto && value == 0.0) return true;
  return !(low && value < *low) && !(high && value > *high);
}

std::vector<std::string> implausible_keys(const SimulationConfig& config) {
  std::vector<std::string> names;
  for (const auto& key : config_keys()) {
    if (!key.plausible.active()) continue;
    const ConfigValue value = key.get(config);
    const double number = std::holds_alternative<double>(value)
                              ? std::get<double>(value)
                              : static_cast<double>(std::get<std::int64_t>(value));
    if (!key.plausible.contains(number)) names.push_back(key.full_name());
  }
  return names;
}

std::string human_number(double value) {
  const double magnitude = std::abs(value);
  if (magnitude == 0.0 || (magnitude >= 1e-3 && magnitude < 1e6)) return fmt::format("{}", value);
  return shortest_scientific(value);
}

namespace {

// A range's end: "1e3", "1e-6", "0.05", "10".
std::string bound_text(double value) {
  const double magnitude = std::abs(value);
  if (magnitude == 0.0 || (magnitude >= 1e-2 && magnitude < 1e3)) return fmt::format("{}", value);
  return shortest_scientific(value);
}

// The unit prefixes a number of this unit is likely to have been typed in: the factor that
// makes it SI, as a power of ten, and the unit as the user thought it.
struct UnitSlip {
  int exponent;
  std::string_view unit;
};

std::vector<UnitSlip> unit_slips(const ConfigKey& key) {
  const std::string_view unit = key.unit;
  if (unit == "Pa") return {{3, "kPa"}, {6, "MPa"}, {9, "GPa"}};
  if (unit == "m") return {{-6, "um"}, {-3, "mm"}, {-2, "cm"}};
  if (unit == "m/s") return {{-3, "mm/s"}, {-6, "um/s"}, {-2, "cm/s"}};
  if (unit == "s") return {{-3, "ms"}, {-6, "us"}, {-9, "ns"}};
  if (unit == "kg/m^3") return {{3, "g/cm^3"}};
  if (unit == "N/m") return {{3, "kN/m"}, {6, "MN/m"}};
  if (key.plausible.percent) return {{-2, "%"}};
  return {};
}

bool read_double(const std::string& text, double& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size();
}

}  // namespace

std::string describe_plausible(const ConfigKey& key, bool with_unit) {
  const auto low = key.plausible.low ? key.plausible.low : key.range.low;
  const auto high = key.plausible.high ? key.plausible.high : key.range.high;
  std::string text;
  if (low && high) text = fmt::format("{} .. {}", bound_text(*low), bound_text(*high));
  else if (low) text = fmt::format(">= {}", bound_text(*low));
  else if (high) text = fmt::format("<= {}", bound_text(*high));
  else text = "any";
  if (with_unit && !key.unit.empty()) text += fmt::format(" {}", key.unit);
  if (key.plausible.zero_means_auto) text += " (or 0)";
  return text;
}

std::string plausible_guess(const ConfigKey& key, double value) {
  // The key's default is what such a value usually is: the guess nearest to it (on a log
  // scale) wins; when it is 0 ("auto"), the guess one prefix away.
  const double typical = std::abs(std::visit(
      [](const auto& v) -> double {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, double>) return v;
        else if constexpr (std::is_same_v<T, std::int64_t>) return static_cast<double>(v);
        else return 0.0;
      },
      key.get(SimulationConfig{})));
  std::string best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const UnitSlip& slip : unit_slips(key)) {
    // A percentage is a number above 1 (1.01 for a fraction is a slip of the finger, not of
    // the unit).
    if (slip.unit == "%" && !(std::abs(value) >= 2 && std::abs(value) <= 100)) continue;
    // "15" and MPa -> "15e6", read as the TOML reader would (no rounding of 15 x 1e6).
    const std::string written = human_number(value);
    std::string meant = written.find_first_of("eE") == std::string::npos
                            ? fmt::format("{}e{}", written, slip.exponent)
                            : shortest_scientific(value * std::pow(10.0, slip.exponent));
    double meant_value = 0.0;
    if (!read_double(meant, meant_value)) continue;
    if (!key.range.contains(meant_value) || !key.plausible.contains(meant_value) || meant_value == 0.0)
      continue;
    const double magnitude = std::abs(meant_value);
    if (magnitude >= 1e-2 && magnitude < 1e5) meant = fmt::format("{}", meant_value);  // "0.5", "2650"
    const double distance =
        typical > 0 ? std::abs(std::log10(magnitude / typical)) : static_cast<double>(std::abs(slip.exponent));
    if (distance < best_distance) {
      best_distance = distance;
      best = fmt::format("did you mean {} ({} {})?", meant, written, slip.unit);
    }
  }
  return best;
}

std::string ConfigKey::full_name() const {
  return table.empty() ? std::string(name) : fmt::format("{}.{}", table, name);
}

const std::vector<ConfigTable>& config_tables() {
  static const std::vector<ConfigTable> tables = {
      {"material", "the particles' material"},
      {"contact", "the contact law"},
      {"psd", "the particle size distribution of the gouge"},
      {"cell", "the shear cell: x shear direction (periodic), y across, z normal to the plates"},
      {"plates", "the rough plates: a layer of particles fixed to each"},
      {"loading", "compaction to the normal stress, then shear at constant velocity"},
      {"run", "time stepping and stopping"},
      {"output", "what is written to the run folder, and how often"},
      {"analysis", "the network measures taken during the run"},
      {"grains", "what a grain is: an unbreakable sphere, or a breakable aggregate of bonded particles"},
      {"bonds", "the brittle-beam bonds of breakable grains (ESyS-Particle's BrittleBeamPrms)"},
      {"compression", "a run of kind wall_compression: a bonded block (read from files, or one aggregate grain) between two approaching walls"},
      {"checks", "values outside their plausible range that are meant"},
  };
  return tables;
}

const std::vector<ConfigKey>& config_keys() {
  static const std::vector<ConfigKey> keys = make_keys();
  return keys;
}

const ConfigKey* find_config_key(std::string_view full_name) {
  for (const auto& key : config_keys())
    if (key.full_name() == full_name) return &key;
  return nullptr;
}

std::string format_toml_value(const ConfigValue& value) {
  if (const auto* real = std::get_if<double>(&value)) {
    if (std::isnan(*real)) return "nan";
    if (std::isinf(*real)) return *real > 0 ? "inf" : "-inf";
    const double magnitude = std::abs(*real);
    if (magnitude != 0.0 && (magnitude >= 1e5 || magnitude < 1e-2)) return shortest_scientific(*real);
    // fmt's "{}" is the shortest text that reads back as the same double.
    std::string text = fmt::format("{}", *real);
    if (text.find_first_of(".eE") == std::string::npos) text += ".0";
    return text;
  }
  if (const auto* integer = std::get_if<std::int64_t>(&value)) return fmt::format("{}", *integer);
  if (const auto* boolean = std::get_if<bool>(&value)) return *boolean ? "true" : "false";
  const auto& text = std::get<std::string>(value);
  std::string quoted = "\"";
  for (const char c : text) {
    switch (c) {
      case '"': quoted += "\\\""; break;
      case '\\': quoted += "\\\\"; break;
      case '\n': quoted += "\\n"; break;
      case '\t': quoted += "\\t"; break;
      case '\r': quoted += "\\r"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
          quoted += fmt::format("\\u{:04X}", static_cast<unsigned char>(c));
        else
          quoted += c;
    }
  }
  return quoted + "\"";
}

}  // namespace gouge
