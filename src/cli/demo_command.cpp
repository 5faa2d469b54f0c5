// gouge demo: the main job in one command: simulate the built-in default cell (or a given
// configuration), analyse its force networks, write the report, print where it is.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "analysis/run_analysis.h"
#include "cli/commands.h"
#include "core/error.h"
#include "engine/shear_cell_run.h"
#include "io/config_schema.h"
#include "io/config_toml.h"
#include "report/run_report.h"

namespace gouge::cli {

namespace fs = std::filesystem;

namespace {

struct DemoArgs {
  std::string config;
  std::string output = "gouge_demo";
  std::vector<std::string> overrides;
  std::vector<std::string> allow_implausible;
  bool quiet = false;
};

void execute(const DemoArgs& a) {
  stop_on_interrupt_signals();
  const fs::path dir = a.output;
  const bool resuming = fs::exists(dir / "checkpoint.h5");
  RunControl control;
  control.progress = !a.quiet;
  RunSummary summary;
  if (resuming) {
    // A demo interrupted earlier (or finished: then only the analysis and report are redone).
    std::cerr << "gouge demo: continuing the run in " << dir.string() << "\n";
    summary = resume_run(parse_config_toml(dir / "config.toml"), dir, control);
  } else {
    std::vector<std::string> overrides = a.overrides;
    for (const auto& key : a.allow_implausible) overrides.push_back(fmt::format("{}={}", kAllowImplausibleKey, key));
    const SimulationConfig config = load_config(a.config, overrides);
    std::cerr << fmt::format(
        "gouge demo: 1/3 simulating {} grains at {:.3g} MPa to shear strain {} in {}\n",
        config.cell.particles, config.loading.normal_stress_pa * 1e-6, config.run.shear_strain,
        dir.string());
    summary = start_run(config, dir, control);
  }
  if (summary.state != "finished") {
    const std::string how = "continue it with: gouge demo -o " + dir.string();
    if (stop_was_requested()) {
      std::cerr << "gouge demo: interrupted; " << how << "\n";
      throw CLI::RuntimeError(kExitInterrupted);
    }
    throw Error("the run stopped before its end; " + how);
  }
  std::cerr << "gouge demo: 2/3 analysing the force networks\n";
  analysis::RunOptions analysis_options;
  const analysis::RunAnalysis run = analysis::analyze_run(dir, analysis_options);
  std::cerr << "gouge demo: 3/3 writing the report\n";
  const fs::path page = write_report(dir, ReportOptions{});
  std::cout << fmt::format("{} snapshots analysed; Table 2 and correlations in {}\n",
                           run.snapshots.size(), (dir / "analysis").string());
  std::cout << "open " << fs::absolute(page).lexically_normal().string() << "\n";
}

}  // namespace

void add_demo_command(CLI::App& app) {
  auto args = std::make_shared<DemoArgs>();
  auto* cmd = app.add_subcommand(
      "demo",
      "The main job: simulate the built-in default shear cell (the paper's om015: gaussian "
      "d = 500 +- 44 um, 15 MPa, mu 0.5, I = 1e-3, to shear strain 0.5), analyse its force "
      "networks (gouge analyze) and write the report (gouge report); prints the page to open. "
      "Run again on the same folder to continue an interrupted demo.");
  cmd->add_option("config", args->config, "a TOML configuration instead of the built-in default")
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", args->output, "the run folder")->capture_default_str();
  cmd->add_option("--set", args->overrides, "override a configuration key (repeatable)");
  cmd->add_option("--allow-implausible", args->allow_implausible,
                  "accept this key's value outside its plausible range (as gouge run; repeatable)")
      ->allow_extra_args(false);  // one KEY each: `--allow-implausible KEY CONFIG` keeps CONFIG
  cmd->add_flag("-q,--quiet", args->quiet, "no progress line");
  cmd->callback([args] { execute(*args); });
}

}  // namespace gouge::cli
