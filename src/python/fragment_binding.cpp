// Breakable grains for the Python package (gouge.Run.breaks, .fragments): a run's break records
// (RUN_DIR/bond_breaks.h5, io/bond_breaks_hdf5) as numpy columns, and one snapshot's fragment
// table made by the very code `gouge analyze` writes analysis/fragments/ with.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <optional>
#include <string>
#include <type_traits>

#include "analysis/fragment_analysis.h"
#include "analysis/fragments.h"
#include "core/error.h"
#include "io/bond_breaks_hdf5.h"
#include "io/snapshot_hdf5.h"
#include "python/bindings.h"

namespace gouge::python {

namespace {

// {column: array}, the file's columns in its order; a 3-vector column `name_m` becomes three,
// name_x_m, name_y_m, name_z_m. No path: the same columns, empty.
py::dict bond_break_columns(const std::optional<std::filesystem::path>& path) {
  const std::vector<BondBreakRecord> breaks = path ? read_bond_breaks(*path) : std::vector<BondBreakRecord>{};
  py::dict out;
  for_each_column([&](const char* name, auto member) {
    using T = std::decay_t<decltype(breaks[0].*member)>;
    if constexpr (std::is_same_v<T, Vec3>) {
      std::string base(name);
      base = base.substr(0, base.size() - 2);  // "midpoint_m" -> "midpoint"
      for (int axis = 0; axis < 3; ++axis) {
        std::vector<double> column;
        for (const auto& r : breaks) column.push_back((r.*member)[axis]);
        out[py::str(base + "_" + "xyz"[axis] + "_m")] = py::array_t<double>(py::ssize_t(column.size()), column.data());
      }
    } else {
      using Stored = std::conditional_t<std::is_integral_v<T>, std::int64_t, double>;
      std::vector<Stored> column;
      for (const auto& r : breaks) column.push_back(static_cast<Stored>(r.*member));
      out[py::str(name)] = py::array_t<Stored>(py::ssize_t(column.size()), column.data());
    }
  });
  return out;
}

// The fragment table of a snapshot file (analysis/fragments/snapshot_<step>.csv's text), the
// grains of detached particles from the run's breaks when given.
std::string fragment_table(const std::filesystem::path& snapshot, const std::optional<std::filesystem::path>& breaks) {
  const Snapshot s = read_snapshot_hdf5(snapshot, SnapshotContent::analysis);
  analysis::FragmentOptions options;
  if (breaks) options.breaks = std::make_shared<const analysis::BreakGrains>(read_bond_breaks(*breaks));
  if (!analysis::has_fragments(s, options))
    throw Error(snapshot.string() + ": the snapshot has no bonds and the run broke none: not a run of breakable grains "
                                    "(grains.kind = \"aggregate\"), so it has no fragments");
  return analysis::fragment_table_csv(analysis::find_fragments(s, options.breaks.get()));
}

}  // namespace

void bind_fragments(py::module_& m) {
  m.def("bond_break_columns", &bond_break_columns, py::arg("path"));
  m.def("fragment_table", &fragment_table, py::arg("snapshot"), py::arg("breaks"));
}

}  // namespace gouge::python
