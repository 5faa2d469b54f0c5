// `gouge figures RUN_DIR`: the paper's figures of a run (or a campaign) as publication files,
// drawn by the Python package with matplotlib (python/gouge/paper_figures.py, docs/python.md). This
// command runs `python3 -m gouge.paper_figures` with the package that the build put beside the
// gouge binary (build/python), so that nothing needs installing.
#include <cstdlib>
#include <filesystem>

#include "cli/commands.h"
#include "core/child_process.h"
#include "core/error.h"

namespace gouge::cli {

namespace fs = std::filesystem;

namespace {

// build/python, beside build/gouge.
fs::path python_package_root() {
  return fs::read_symlink("/proc/self/exe").parent_path() / "python";
}

}  // namespace

void add_figures_command(CLI::App& app) {
  struct Args {
    std::string run_dir, output, format = "png", window;
  };
  auto args = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "figures",
      "Write the paper's figures of a run as one file each (docs/python.md): Fig. 4 (friction and\n"
      "normal stress against strain), Fig. 5 (strong-force orientations, fabric angle), Fig. 6a\n"
      "(friction, K+1 and F_c/F_max against strain), Fig. 6b (K+1 against F_c/F_max), F_max, F_c\n"
      "and F_mean against strain (the run's counterpart of Fig. S2), the percolation curve and\n"
      "P(F/F_mean) of the last snapshot; of a campaign folder, Figs. S1 and S2. Needs `gouge\n"
      "analyze RUN_DIR` first (without it: status 1, naming the figures). Drawn with matplotlib\n"
      "by the Python package built beside gouge.");
  cmd->add_option("RUN_DIR", args->run_dir, "a run folder, or a campaign's output folder")
      ->required()->check(CLI::ExistingDirectory);
  cmd->add_option("--format", args->format, "png (600 dpi), svg or pdf")
      ->capture_default_str()->check(CLI::IsMember({"png", "svg", "pdf"}));
  cmd->add_option("-o,--output", args->output, "the folder to write (default RUN_DIR/figures)");
  cmd->add_option("--strain-window", args->window,
                  "FROM:TO, the shear strain window of the figures of snapshots (the paper's 0.66:0.8; "
                  "Fig. 4 marks it); default: all snapshots");
  cmd->callback([args] {
    if (!args->window.empty()) parse_strain_window(args->window);  // the mistake said here, in one line
    const fs::path package = python_package_root();
    if (!fs::exists(package / "gouge" / "paper_figures.py"))
      throw Error(package.string() + "/gouge: the Python package was not built (it needs pybind11-dev and "
                  "python3-dev: scripts/install-deps.sh, then scripts/build.sh)");
    ChildCommand c;
    c.program = GOUGE_PYTHON;
    c.argv = {GOUGE_PYTHON, "-m", "gouge.paper_figures", args->run_dir, "--format", args->format};
    if (!args->output.empty()) c.argv.insert(c.argv.end(), {"-o", args->output});
    if (!args->window.empty()) c.argv.insert(c.argv.end(), {"--strain-window", args->window});
    const char* path = std::getenv("PYTHONPATH");
    c.environment = {"PYTHONPATH=" + package.string() + (path && *path ? std::string(":") + path : ""),
                     "MPLBACKEND=Agg"};
    const ChildResult r = run_child(c);
    // The script prints its own "gouge figures: error: ..." line.
    if (!r.succeeded()) throw CLI::RuntimeError(r.exit_code > 0 ? r.exit_code : 3);
  });
}

}  // namespace gouge::cli
