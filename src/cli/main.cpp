// The `gouge` command: one binary, one subcommand per pipeline stage.
// Every error is printed as "gouge <subcommand>: error: <what>" on stderr. Exit status
// (README.md, "Exit status"): 0 done, 1 an input or runtime error, 2 a usage error (the
// command line), 3 an internal error (a bug), 130 interrupted (a run stopped by Ctrl-C or
// SIGTERM, with a checkpoint).
#include <chrono>
#include <iostream>
#include <string>
#include <thread>

#include "cli/commands.h"
#include "core/error.h"
#include "core/memory_reuse.h"
#include "engine/communicator.h"
#include "engine/lane_kernels.h"
#include "engine/mpi_session.h"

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

// An error on one rank of an MPI run: the others may be waiting for it in a collective, so the
// whole job ends. Rank 0 says it; another rank waits a moment first, so that an error every
// rank met is printed once.
int end_job(const std::string& message, int code) {
  gouge::Communicator& world = gouge::world_communicator();
  if (world.size() == 1) {
    std::cerr << message;
    return code;
  }
  if (!world.is_root()) std::this_thread::sleep_for(std::chrono::seconds(2));
  std::cerr << (world.is_root() ? "" : "(rank " + std::to_string(world.rank()) + ") ") << message;
  std::cerr.flush();
  world.abort(code);
  return code;  // (abort does not return)
}

}  // namespace

int main(int argc, char** argv) {
  gouge::keep_freed_memory_for_reuse();
  gouge::MpiSession mpi(argc, argv);  // `mpirun -np N gouge run ...`: one run on N ranks
  CLI::App app{
      "gouge: simulate sheared granular layers with the discrete element method and measure\n"
      "their strong force networks by percolation (Mair, Jettestuen & Abe, 2019)."};
  app.require_subcommand(1);
  app.set_version_flag("--version", [] {
    return std::string("gouge 0.1.0") + (gouge::built_with_mpi() ? " (with MPI" : " (without MPI") +
           ", lane kernels: " + gouge::name_of(gouge::best_kernel()) + ")";
  });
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
    return end_job(command_name(app) + ": error: " + e.what() + "\n", kExitInputError);
  } catch (const std::exception& e) {
    return end_job(command_name(app) + ": internal error: " + e.what() + "\n", kExitInternalError);
  }
  return 0;
}
