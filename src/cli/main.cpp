// The `gouge` command: one binary, one subcommand per pipeline stage.
// Every error is printed as one line "gouge <subcommand>: error: <what>" on stderr; a usage
// error ends with where --help is, and a misspelt command or option with the closest one
// (io/closest_name, as for the configuration keys). Exit status (README.md, "Exit status"):
// 0 done, 1 an input or runtime error, 2 a usage error (the command line: CLI11's own checks
// and the subcommands' cli::UsageError), 3 an internal error (a bug), 130 interrupted (a run
// stopped by Ctrl-C or SIGTERM, with a checkpoint).
#include <cctype>
#include <chrono>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "cli/commands.h"
#include "cli/help_formatter.h"
#include "core/error.h"
#include "core/memory_reuse.h"
#include "engine/communicator.h"
#include "engine/lane_kernels.h"
#include "engine/mpi_session.h"
#include "io/closest_name.h"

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

// The deepest subcommand named on the command line (the app itself when none was).
const CLI::App* innermost(const CLI::App& app) {
  const CLI::App* sub = &app;
  while (!sub->get_subcommands().empty()) sub = sub->get_subcommands().front();
  return sub;
}

std::vector<std::string> command_names(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
    names.push_back(sub->get_name());
  return names;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const auto& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

// CLI11's message, made one line, or the misspelt command or option with the closest one:
// "'anaylze' is not a gouge command (did you mean analyze?)", "unknown option --thresold (did
// you mean --threshold?)".
std::string usage_message(const CLI::App& app, const CLI::ParseError& error, int argc, char** argv) {
  std::string message = error.what();
  for (char& c : message)
    if (c == '\n') c = ' ';
  const CLI::App* sub = innermost(app);
  if (sub == &app) {  // no command recognised: the first word is the one misspelt, if any
    for (int i = 1; i < argc; ++i) {
      const std::string word = argv[i];
      if (word.empty() || word[0] == '-') continue;
      const auto commands = command_names(app);
      const auto guess = gouge::closest_name(word, commands);
      return "'" + word + "' is not a gouge command " +
             (guess ? "(did you mean " + *guess + "?)" : "(the commands: " + joined(commands) + ")");
    }
  }
  // An unknown option before whatever CLI11 stopped at: its value may have been taken for a
  // positional argument ("run --threds 2": "2" is no CONFIG file), a consequence of it.
  std::vector<std::string> options;
  for (const CLI::App* a = sub; a; a = a->get_parent())
    for (const CLI::Option* o : a->get_options()) {
      for (const auto& name : o->get_lnames()) options.push_back("--" + name);
      for (const auto& name : o->get_snames()) options.push_back("-" + name);
    }
  for (const std::string& extra : app.remaining(true)) {
    if (extra.size() < 2 || extra[0] != '-' || std::isdigit(static_cast<unsigned char>(extra[1]))) continue;
    const std::string typed = extra.substr(0, extra.find('='));  // --thresold=0.9Fc
    const auto guess = gouge::closest_name(typed, options);
    return "unknown option " + typed + (guess ? " (did you mean " + *guess + "?)" : "");
  }
  if (sub == &app && dynamic_cast<const CLI::RequiredError*>(&error))
    return "a command is required: " + joined(command_names(app));
  return message;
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
  app.formatter(std::make_shared<gouge::cli::WrappingFormatter>());  // (before the subcommands: they copy it)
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
    std::cerr << command_name(app) << ": error: " << usage_message(app, e, argc, argv) << "; see '"
              << command_name(app) << " --help'\n";
    return kExitUsageError;
  } catch (const gouge::Error& e) {
    return end_job(command_name(app) + ": error: " + e.what() + "\n", kExitInputError);
  } catch (const std::exception& e) {
    return end_job(command_name(app) + ": internal error: " + e.what() + "\n", kExitInternalError);
  }
  return 0;
}
