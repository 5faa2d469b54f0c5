// gouge.analyze: the analysis of `gouge analyze` (analysis/snapshot_analysis) on a snapshot,
// returned as the object `gouge analyze --json` prints, plus the particles of every spanning
// cluster at every threshold.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <optional>

#include "analysis/analysis_json.h"
#include "analysis/snapshot_analysis.h"
#include "core/error.h"
#include "python/bindings.h"
#include "python/json_to_python.h"

namespace gouge::python {

namespace {

using namespace gouge::analysis;

// The ids of the particles of each spanning cluster (label order), ascending.
std::vector<std::vector<std::int64_t>> spanning_particle_ids(const Snapshot& s, const SnapshotAnalysis& a,
                                                             const ThresholdResult& t) {
  std::vector<std::vector<std::int64_t>> ids(t.clusters.spanning_clusters);
  for (std::size_t node = 0; node < t.clusters.label_of_node.size(); ++node) {
    const std::int32_t label = t.clusters.label_of_node[node];
    if (label >= 0 && std::uint32_t(label) < t.clusters.spanning_clusters)
      ids[std::size_t(label)].push_back(s.particles.id[a.graph.particle_of_node[node]]);
  }
  for (auto& v : ids) std::sort(v.begin(), v.end());
  return ids;
}

py::dict analyze(const Snapshot& s, const std::optional<std::vector<std::string>>& thresholds,
                 const std::string& force, const std::string& name) {
  AnalysisOptions options;
  if (force == "normal") options.force = ForceMeasure::normal;
  else if (force != "total")
    throw Error("force '" + force + "': expected \"total\" (|f_n + f_t|, the paper's) or \"normal\" (|f_n|)");
  if (thresholds) {
    std::vector<ThresholdSpec> specs;
    for (const auto& t : *thresholds) specs.push_back(parse_threshold(t));
    options.thresholds = with_F_c_first(specs);
  }
  SnapshotAnalysis a;
  {
    py::gil_scoped_release unlocked;  // the snapshot is held by the caller's Python object
    a = analyze_snapshot(s, options);
  }
  py::dict out = json_to_python(snapshot_json(a, std::nullopt, name));
  py::list results = out["thresholds"];
  for (std::size_t k = 0; k < a.thresholds.size(); ++k) {
    py::list spanning = results[k].cast<py::dict>()["spanning"];
    const auto ids = spanning_particle_ids(s, a, a.thresholds[k]);
    for (std::size_t l = 0; l < ids.size() && l < spanning.size(); ++l)
      spanning[l].cast<py::dict>()["particle_ids"] =
          py::array_t<std::int64_t>(py::ssize_t(ids[l].size()), ids[l].data());
  }
  return out;
}

}  // namespace

void bind_analysis(py::module_& m) {
  m.def("analyze_snapshot", &analyze, py::arg("snapshot"), py::arg("thresholds") = std::nullopt,
        py::arg("force") = "total", py::arg("name") = "");
}

}  // namespace gouge::python
