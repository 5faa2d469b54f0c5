#include "cli/foreign_input_options.h"

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <set>

#include "cli/commands.h"
#include "core/error.h"
#include "io/bond_breaks_hdf5.h"
#include "io/readers/boundary_spec.h"
#include "io/readers/esys_wall_series.h"
#include "io/readers/plate_force_file.h"
#include "io/readers/text_file.h"

namespace gouge::cli {
namespace {

std::vector<std::string> words(const std::string& text) {
  std::vector<std::string> out;
  for (auto w : readers::split_whitespace(text)) out.emplace_back(w);
  return out;
}

std::set<std::int64_t> wall_numbers(const std::string& text, const char* option) {
  std::set<std::int64_t> out;
  if (text.empty()) return out;
  for (const auto& r : readers::parse_id_ranges(text, option))
    for (auto w = r.first; w <= r.last; ++w) out.insert(w);
  return out;
}

// "FIRST:INTERVAL" -> {first, interval}, interval > 0.
std::array<std::int64_t, 2> parse_step_map(const std::string& text, const char* option) {
  const auto colon = text.find(':');
  double a = 0, d = 0;
  if (colon == std::string::npos || !readers::try_parse_double(text.substr(0, colon), a) ||
      !readers::try_parse_double(text.substr(colon + 1), d) || d <= 0 || a != std::floor(a) || d != std::floor(d)) {
    throw Error(fmt::format("{} '{}': expected FIRST:INTERVAL (whole numbers, INTERVAL > 0), e.g. 0:1000", option, text));
  }
  return {static_cast<std::int64_t>(a), static_cast<std::int64_t>(d)};
}

}  // namespace

ForeignInputOptionSet add_foreign_input_options(CLI::App* cmd, ForeignInputOptions& o) {
  const std::string group = "Foreign input (docs/readers.md)";
  ForeignInputOptionSet set;
  const auto add = [&](CLI::Option* opt) {
    opt->group(group);
    set.all.push_back(opt);
    return opt;
  };
  set.format = add(cmd->add_option("--format", o.format, "input format: " + foreign_format_names()));
  if (!o.format.empty()) set.format->capture_default_str();
  set.contacts = add(cmd->add_option(
      "--contacts", o.contacts,
      "contact files or shell patterns (quote them): LIGGGHTS/LAMMPS local dumps, ESyS "
      "field-saver files, MercuryDPM .fstat, CSV"));
  set.particles = add(cmd->add_option(
      "--particles", o.particles,
      "particle files or patterns: LAMMPS/LIGGGHTS data file or atom dump (matched to the "
      "contacts by time step), ESyS checkpoint worker files, MercuryDPM .data, CSV"));
  add(cmd->add_option("--columns", o.columns,
                      "LIGGGHTS: the keywords of compute pair/gran/local, in any order, e.g. \"id force "
                      "contactPoint\" (history=N for N history values; 'default' for no keywords). "
                      "LAMMPS: what each dumped column is, e.g. \"dist fx fy fz p1 p2 p3 patom1 patom2\""));
  add(cmd->add_option("--pair-style", o.pair_style,
                      "LAMMPS: the pair style whose pN values are dumped: granular, gran/hooke/history, "
                      "gran/hertz/history, gran/hooke")->capture_default_str());
  add(cmd->add_option("--plate-types", o.plate_types,
                      "atom types (ESyS tags, MercuryDPM species) of plate particles, split into top and "
                      "bottom at the middle of their heights along the normal axis, e.g. 2"));
  add(cmd->add_option("--top-types", o.top_types, "types whose particles are the top boundary"));
  add(cmd->add_option("--bottom-types", o.bottom_types, "types whose particles are the bottom boundary"));
  add(cmd->add_option("--top-ids", o.top_ids, "ids of top boundary particles, e.g. 241-480"));
  add(cmd->add_option("--bottom-ids", o.bottom_ids, "ids of bottom boundary particles, e.g. 1-240"));
  add(cmd->add_option("--top-wall", o.top_walls,
                      "native wall numbers that are the top boundary (MercuryDPM wall index; CSV with "
                      "--csv-native-walls)"));
  add(cmd->add_option("--bottom-wall", o.bottom_walls, "native wall numbers that are the bottom boundary"));
  add(cmd->add_option("--shear-axis", o.shear_axis, "the direction the top moves in: x, y or z")->capture_default_str());
  add(cmd->add_option("--normal-axis", o.normal_axis,
                      "the layer normal, bottom to top: x, y or z (ESyS-Particle's tutorial cell: y)")->capture_default_str());
  add(cmd->add_option("--periodic", o.periodic,
                      "periodic axes, e.g. x, xy or none (default: what the dump's BOX BOUNDS say; for "
                      "formats without a box: none)"));
  add(cmd->add_option("--box", o.box, "the box, when the files do not give it: xlo xhi ylo yhi zlo zhi (m)")->expected(6));
  add(cmd->add_option("--timestep", o.timestep_s,
                      "the run's time step in s: time = step * dt (LAMMPS dumps have no time); MercuryDPM: "
                      "step = time / dt"));
  add(cmd->add_option("--esys-steps", o.esys_steps,
                      "ESyS field-saver files are numbered n: step = FIRST + n * INTERVAL, given as "
                      "FIRST:INTERVAL (default: the one mapping that sends the files' numbers onto the "
                      "checkpoints' steps, printed when it is not the identity)"));
  add(cmd->add_option("--bonds", o.bonds,
                      "LAMMPS breakable grains: dump local files (or patterns) of compute property/local "
                      "batom1 batom2 [btype], the intact bonds of each step (ESyS checkpoints and LAMMPS data "
                      "files with a Bonds section list theirs themselves)"));
  add(cmd->add_option("--bond-columns", o.bond_columns,
                      "LAMMPS: what each column of the --bonds dumps is: batom1 batom2 btype or - (skip), "
                      "e.g. \"batom1 batom2 btype\""));
  add(cmd->add_option("--broken-bonds", o.broken_bonds,
                      "LAMMPS breakable grains: the dump local files of a bond_style's store/local fix (the "
                      "broken bonds), with or without header lines"));
  add(cmd->add_option("--broken-bond-columns", o.broken_bond_columns,
                      "LAMMPS: the store/local attributes in the order the bond_style command listed them "
                      "(id1 id2 time x y z x/ref y/ref z/ref, or - to skip), e.g. \"time id1 id2\""));
  add(cmd->add_option("--position-tolerance", o.position_tolerance_m,
                      "ESyS RAW2: how far (m) a saved position may be from the particle's, per axis, "
                      "modulo the periodic box (default: what the printed digits of both files may "
                      "round away)"));
  add(cmd->add_flag("--allow-step-mismatch", o.allow_step_mismatch,
                    "with a single particle frame, use it for contacts of other steps (approximate: the "
                    "geometry is not the one the forces came from; usually needs --drop-untouching-forces "
                    "too; input_rows.csv records the particle step used)"));
  add(cmd->add_flag("--drop-untouching-forces", o.drop_untouching_forces,
                    "drop, and count, rows whose particles do not touch but which carry a force (by default "
                    "they are an error: the positions given are not those the forces came from). The "
                    "network then lacks those forces, so F_c and K+1 may be too low"));
  add(cmd->add_flag("--csv-native-walls", o.csv_native_walls,
                    "CSV: a negative j is -(w+1) of native wall number w (map them with --top-wall/"
                    "--bottom-wall) instead of gouge's wall ids -1 bottom, -2 top"));
  add(cmd->add_option("--plate-forces", o.plate_forces,
                      "a plate-force series (LIGGGHTS/LAMMPS fix print with a '# step time ...' title): "
                      "timeseries.csv, the shear strain of each snapshot and the friction")
          ->check(CLI::ExistingFile));
  add(cmd->add_option("--plate-positions", o.plate_positions,
                      "ESyS-Particle: the walls' Position series (RAW_SERIES of a WallVectorFieldSaver, "
                      "e.g. wall_Position.dat); with it --plate-forces is the walls' Force series and "
                      "gives the friction of each wall, the positions the shear strain")
          ->check(CLI::ExistingFile));
  add(cmd->add_option("--plate-force-steps", o.plate_force_steps,
                      "ESyS-Particle wall series: the step of line i is FIRST + i * INTERVAL, given as "
                      "FIRST:INTERVAL (the saver's beginTimeStep and timeStepIncr)"));
  add(cmd->add_option("--esys-wall-order", o.esys_wall_order,
                      "ESyS-Particle wall series: the order of the walls in the saver's wallName list, "
                      "\"bottom,top\" (default) or \"top,bottom\"")->capture_default_str());
  add(cmd->add_option("--plate-force-columns", o.plate_force_columns,
                      "the quantity of each column of --plate-forces when it has no title line: " +
                          readers::plate_force_column_names()));
  return set;
}

ForeignInput to_foreign_input(const ForeignInputOptions& o) {
  ForeignInput in;
  in.format = parse_foreign_format(o.format);
  if (o.contacts.empty())
    throw Error("--contacts: no contact files given: name the dumps to read, e.g. --contacts "
                "'dump/contacts_*.dump' (quoted, gouge expands the pattern)");
  if (o.particles.empty())
    throw Error("--particles: no particle files given: the contacts need the particles' radii, "
                "positions and types (an atom dump, a data file, checkpoints)");
  for (const auto& p : o.contacts) for (auto& f : expand_file_pattern(p)) in.contact_files.push_back(f);
  for (const auto& p : o.particles) for (auto& f : expand_file_pattern(p)) in.particle_files.push_back(f);
  in.columns = words(o.columns);
  for (const auto& p : o.bonds) for (auto& f : expand_file_pattern(p)) in.bond_files.push_back(f);
  for (const auto& p : o.broken_bonds) for (auto& f : expand_file_pattern(p)) in.broken_bond_files.push_back(f);
  in.bond_columns = words(o.bond_columns);
  in.broken_bond_columns = words(o.broken_bond_columns);
  in.lammps_pair_style = o.pair_style;
  auto& b = in.assembly.boundaries;
  if (!o.plate_types.empty()) b.plate_types = readers::parse_int_set(o.plate_types, "--plate-types");
  if (!o.top_types.empty()) b.top_types = readers::parse_int_set(o.top_types, "--top-types");
  if (!o.bottom_types.empty()) b.bottom_types = readers::parse_int_set(o.bottom_types, "--bottom-types");
  if (!o.top_ids.empty()) b.top_ids = readers::parse_id_ranges(o.top_ids, "--top-ids");
  if (!o.bottom_ids.empty()) b.bottom_ids = readers::parse_id_ranges(o.bottom_ids, "--bottom-ids");
  for (auto w : wall_numbers(o.top_walls, "--top-wall")) b.top_walls.insert(w);
  for (auto w : wall_numbers(o.bottom_walls, "--bottom-wall")) b.bottom_walls.insert(w);
  in.assembly.shear_axis = readers::parse_axis(o.shear_axis, "--shear-axis");
  in.assembly.normal_axis = readers::parse_axis(o.normal_axis, "--normal-axis");
  if (!o.periodic.empty()) in.assembly.periodic = readers::parse_periodic(o.periodic, "--periodic");
  if (!o.box.empty()) {
    if (o.box.size() != 6) throw Error("--box: expected 6 numbers: xlo xhi ylo yhi zlo zhi");
    Box box;
    for (int k = 0; k < 3; ++k) {
      box.lo[k] = o.box[2 * k];
      box.hi[k] = o.box[2 * k + 1];
      if (!(box.hi[k] > box.lo[k])) throw Error(fmt::format("--box: {}hi must be above {}lo", "xyz"[k], "xyz"[k]));
    }
    in.assembly.box = box;
  }
  in.assembly.timestep_s = o.timestep_s;
  if (!o.esys_steps.empty()) in.esys_steps = parse_step_map(o.esys_steps, "--esys-steps");
  in.position_tolerance_m = o.position_tolerance_m;
  in.allow_step_mismatch = o.allow_step_mismatch;
  in.assembly.drop_untouching_forces = o.drop_untouching_forces;
  in.on_note = [](const std::string& note) { std::cerr << "note: " << note << "\n"; };
  in.csv_native_walls = o.csv_native_walls;
  const bool csv_roles = in.format == ForeignFormat::csv;  // a role column may name them
  if (b.empty() && !csv_roles) {
    throw Error("no boundary given: say which particles or walls are the top and bottom "
                "boundaries (--plate-types, --top-types/--bottom-types, --top-ids/--bottom-ids, "
                "--top-wall/--bottom-wall); without them no force chain can span the layer");
  }
  return in;
}

ForeignInput foreign_input_of_command_line(const ForeignInputOptions& o) {
  try {
    return to_foreign_input(o);
  } catch (const Error& e) {
    throw UsageError(e.what());
  }
}

std::vector<TimeseriesRow> read_plate_forces(const ForeignInputOptions& o) {
  if (!o.plate_positions.empty()) {
    if (o.plate_forces.empty()) throw Error("--plate-positions: give the walls' Force series with --plate-forces too");
    readers::EsysWallSeriesLayout layout;
    if (o.plate_force_steps.empty())
      throw Error("--plate-positions: give the series' steps with --plate-force-steps FIRST:INTERVAL (the wall "
                  "saver's beginTimeStep and timeStepIncr)");
    const auto steps = parse_step_map(o.plate_force_steps, "--plate-force-steps");
    layout.first_step = steps[0];
    layout.step_interval = steps[1];
    if (o.esys_wall_order == "top,bottom") layout.top_wall = 0, layout.bottom_wall = 1;
    else if (o.esys_wall_order != "bottom,top")
      throw Error(fmt::format("--esys-wall-order '{}': expected \"bottom,top\" or \"top,bottom\"", o.esys_wall_order));
    layout.shear_axis = readers::parse_axis(o.shear_axis, "--shear-axis");
    layout.normal_axis = readers::parse_axis(o.normal_axis, "--normal-axis");
    layout.timestep_s = o.timestep_s;
    return readers::read_esys_wall_series(o.plate_forces, o.plate_positions, layout);
  }
  if (o.plate_forces.empty()) return {};
  return readers::read_plate_force_file(o.plate_forces, words(o.plate_force_columns), o.timestep_s);
}

void join_plate_strain(Snapshot& snapshot, const std::vector<TimeseriesRow>& series) {
  if (series.empty()) return;
  const double strain = readers::shear_strain_at(series, snapshot.step);
  if (std::isfinite(strain)) snapshot.shear_strain = strain;
}

void write_foreign_bond_breaks(const std::filesystem::path& run_dir, std::vector<BondBreakRecord> breaks,
                               const ForeignInput& input) {
  if (input.assembly.timestep_s > 0.0)
    for (auto& b : breaks)
      if (!std::isfinite(b.time_s)) b.time_s = static_cast<double>(b.step) * input.assembly.timestep_s;
  std::filesystem::create_directories(run_dir);
  write_bond_breaks(run_dir / "bond_breaks.h5", breaks);
}

}  // namespace gouge::cli
