// gouge.read: other codes' dumps through the options of `gouge convert` / `gouge analyze
// --format` (cli/foreign_input_options), so the same files read the same way and the same
// mistakes give the same messages (they name the option as the command line spells it).
#include <pybind11/stl.h>

#include <fmt/format.h>

#include <map>

#include "cli/foreign_input_options.h"
#include "core/error.h"
#include "python/bindings.h"
#include "python/snapshot_binding.h"

namespace gouge::python {

namespace {

using cli::ForeignInputOptions;

// Every keyword gouge.read takes: the long option without "--", '-' as '_'.
cli::ForeignInputOptions foreign_options(const py::dict& kwargs) {
  ForeignInputOptions o;
  std::map<std::string, std::string*> texts{
      {"format", &o.format},           {"columns", &o.columns},
      {"pair_style", &o.pair_style},   {"plate_types", &o.plate_types},
      {"top_types", &o.top_types},     {"bottom_types", &o.bottom_types},
      {"top_ids", &o.top_ids},         {"bottom_ids", &o.bottom_ids},
      {"top_wall", &o.top_walls},      {"bottom_wall", &o.bottom_walls},
      {"shear_axis", &o.shear_axis},   {"normal_axis", &o.normal_axis},
      {"periodic", &o.periodic},       {"esys_steps", &o.esys_steps},
      {"plate_forces", &o.plate_forces}, {"plate_force_columns", &o.plate_force_columns},
      {"plate_positions", &o.plate_positions}, {"plate_force_steps", &o.plate_force_steps},
      {"esys_wall_order", &o.esys_wall_order}, {"bond_columns", &o.bond_columns},
      {"broken_bond_columns", &o.broken_bond_columns}};
  std::map<std::string, bool*> flags{{"allow_step_mismatch", &o.allow_step_mismatch},
                                     {"csv_native_walls", &o.csv_native_walls},
                                     {"drop_untouching_forces", &o.drop_untouching_forces}};
  for (const auto& [key_handle, value] : kwargs) {
    const std::string key = py::str(key_handle);
    if (value.is_none()) continue;
    if (auto t = texts.find(key); t != texts.end()) *t->second = value.cast<std::string>();
    else if (auto f = flags.find(key); f != flags.end()) *f->second = value.cast<bool>();
    else if (key == "contacts") o.contacts = value.cast<std::vector<std::string>>();
    else if (key == "particles") o.particles = value.cast<std::vector<std::string>>();
    else if (key == "bonds") o.bonds = value.cast<std::vector<std::string>>();
    else if (key == "broken_bonds") o.broken_bonds = value.cast<std::vector<std::string>>();
    else if (key == "box") o.box = value.cast<std::vector<double>>();
    else if (key == "timestep_s") o.timestep_s = value.cast<double>();
    else if (key == "position_tolerance_m") o.position_tolerance_m = value.cast<double>();
    else throw Error(fmt::format("gouge.read: unknown option '{}' (the options of gouge convert, "
                                 "'--' dropped and '-' written '_': docs/python.md)", key));
  }
  return o;
}

// The snapshots in step order, each with the shear strain of the plate-force series when one
// is given. `note` receives what the reading inferred (a step mapping, a master file).
py::list read_foreign_snapshots(const py::dict& kwargs, const py::object& note) {
  const ForeignInputOptions options = foreign_options(kwargs);
  ForeignInput in = cli::to_foreign_input(options);
  in.on_note = [&note](const std::string& text) { note(text); };
  const std::vector<TimeseriesRow> series = cli::read_plate_forces(options);
  std::vector<Snapshot> snapshots = read_foreign(in);
  py::list out;
  for (auto& s : snapshots) {
    cli::join_plate_strain(s, series);
    out.append(snapshot_to_python(std::move(s)));
  }
  return out;
}

}  // namespace

void bind_readers(py::module_& m) {
  m.def("read_foreign", &read_foreign_snapshots, py::arg("options"), py::arg("note"));
}

}  // namespace gouge::python
