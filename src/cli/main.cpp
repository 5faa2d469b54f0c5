// The `gouge` command: one binary, one subcommand per pipeline stage.
// Every error is printed as "gouge <subcommand>: error: <what>" on stderr. Exit status
// (README.md, "Exit status"): 0 done, 1 an input or runtime error, 2 a usage error (the
// command line), 3 an internal error (a bug), 130 interrupted (a run stopped by Ctrl-C or
// SIGTERM, with a checkpoint).
#include <iostream>
#include <string>

#include "cli/commands.h"
#include "core/error.h"
#include "core/memory_reuse.h"

namespace {

constexpr int kExitInputError = 1;
constexpr int kExitUsageError = 2;
constexpr int kExitInternalError = 3;

// "gouge run", or "gouge" when no subcommand was recognised.
std::string command_name(const CLI::App& app) {
  std::string name = "gouge";
  for (const CLI::App* sub = &app; !sub->get_subcommands().empty();) {
    sub = sub->get_subcommands().front();
    name += " " + sub->get_name();
  }
  return name;
}

}  // namespace

int main(int argc, char** argv) {
  gouge::keep_freed_memory_for_reuse();
  CLI::App app{
      "gouge: simulate sheared granular layers with the discrete element method and measure\n"
      "their strong force networks by percolation (Mair, Jettestuen & Abe, 2019)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "gouge 0.1.0");
  gouge::cli::add_run_command(app);
  gouge::cli::add_analyze_command(app);
  gouge::cli::add_report_command(app);
  gouge::cli::add_export_vtk_command(app);
  gouge::cli::add_bench_command(app);
  gouge::cli::add_demo_command(app);
  gouge::cli::add_campaign_command(app);
  gouge::cli::add_convert_command(app);
  gouge::cli::add_figures_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a subcommand's own exit status (campaign: 1, 130)
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) return app.exit(e);  // --help, --version
    std::cerr << command_name(app) << ": error: " << e.what() << "\n"
              << "Run '" << command_name(app) << " --help' for the options.\n";
    return kExitUsageError;
  } catch (const gouge::Error& e) {
    std::cerr << command_name(app) << ": error: " << e.what() << "\n";
    return kExitInputError;
  } catch (const std::exception& e) {
    std::cerr << command_name(app) << ": internal error: " << e.what() << "\n";
    return kExitInternalError;
  }
  return 0;
}
