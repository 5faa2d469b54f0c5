// gouge.simulate / gouge.resume: a run through engine/shear_cell_run (start_run, resume_run),
// with the steps running without the GIL. Every progress report takes the GIL back to call the
// caller's callback and to let Python see Ctrl-C (PyErr_CheckSignals); an exception there stops
// the run with a checkpoint (resumable) and is raised once the run has stopped.
#include <omp.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <optional>

#include "engine/shear_cell_run.h"
#include "io/config_toml.h"
#include "python/bindings.h"

namespace gouge::python {

namespace {

namespace fs = std::filesystem;

struct PythonRunOptions {
  py::object progress;          // None or a callable taking a dict
  bool progress_line = false;   // the CLI's progress line on stderr
  int threads = 0;              // 0: OpenMP's default
  std::int64_t stop_after_steps = -1;
};

py::dict summary_dict(const RunSummary& s, const fs::path& dir) {
  py::dict d;
  d["state"] = s.state;
  d["run_dir"] = dir.string();
  d["steps"] = s.steps;
  d["shear_strain"] = s.shear_strain;
  d["wall_seconds"] = s.wall_seconds;
  d["particle_steps_per_second"] = s.particle_steps_per_second;
  d["particles"] = s.particles;
  return d;
}

template <typename Start>
py::dict run_with_python(const fs::path& dir, const PythonRunOptions& options, Start start) {
  RunControl control;
  control.progress = options.progress_line;
  control.stop_after_steps = options.stop_after_steps;
  std::optional<py::error_already_set> raised;  // by the callback or by Ctrl-C
  control.on_progress = [&](const RunProgressReport& r) {
    py::gil_scoped_acquire locked;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (!options.progress.is_none()) {
        py::dict d;
        d["stage"] = r.stage;
        d["step"] = r.step;
        d["shear_strain"] = r.shear_strain;
        // of the stage; None where the engine does not know it (approach, compaction)
        d["fraction_done"] = r.fraction_done < 0 ? py::object(py::none()) : py::object(py::float_(r.fraction_done));
        d["text"] = r.text;
        options.progress(d);
      }
      return true;
    } catch (py::error_already_set& e) {
      raised.emplace(std::move(e));
      return false;
    }
  };
  if (options.threads > 0) omp_set_num_threads(options.threads);
  RunSummary summary;
  {
    py::gil_scoped_release unlocked;
    summary = start(control);
  }
  if (raised) throw std::move(*raised);
  return summary_dict(summary, dir);
}

py::dict simulate(const std::string& config_text, const std::string& config_path, const std::string& source_name,
                  const std::vector<std::string>& overrides, const fs::path& out, const PythonRunOptions& options) {
  const SimulationConfig config = config_path.empty() ? parse_config_text(config_text, source_name, overrides)
                                                      : load_config(config_path, overrides);
  return run_with_python(out, options, [&](const RunControl& c) { return start_run(config, out, c); });
}

py::dict resume(const fs::path& dir, const PythonRunOptions& options) {
  const SimulationConfig config = parse_config_toml(dir / "config.toml", {});
  return run_with_python(dir, options, [&](const RunControl& c) { return resume_run(config, dir, c); });
}

PythonRunOptions run_options(py::object progress, bool progress_line, int threads, std::int64_t stop_after_steps) {
  return {std::move(progress), progress_line, threads, stop_after_steps};
}

}  // namespace

void bind_simulation(py::module_& m) {
  m.def(
      "simulate",
      [](const std::string& config_text, const std::string& config_path, const std::string& source_name,
         const std::vector<std::string>& overrides, const fs::path& out, py::object progress, bool progress_line,
         int threads, std::int64_t stop_after_steps) {
        return simulate(config_text, config_path, source_name, overrides, out,
                        run_options(std::move(progress), progress_line, threads, stop_after_steps));
      },
      py::arg("config_text"), py::arg("config_path"), py::arg("source_name"), py::arg("overrides"), py::arg("out"),
      py::arg("progress"), py::arg("progress_line"), py::arg("threads"), py::arg("stop_after_steps"));
  m.def(
      "resume",
      [](const fs::path& dir, py::object progress, bool progress_line, int threads, std::int64_t stop_after_steps) {
        return resume(dir, run_options(std::move(progress), progress_line, threads, stop_after_steps));
      },
      py::arg("run_dir"), py::arg("progress"), py::arg("progress_line"), py::arg("threads"),
      py::arg("stop_after_steps"));
  m.def("config_to_toml", [](const std::string& text, const std::string& source_name,
                              const std::vector<std::string>& overrides) {
    return config_to_toml(parse_config_text(text, source_name, overrides));
  });
}

}  // namespace gouge::python
