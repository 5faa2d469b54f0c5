#pragma once
// Each subcommand of `gouge` lives in its own file and registers itself on the app here.
#include <CLI/CLI.hpp>

#include <string>
#include <utility>

namespace gouge::cli {

// A run stopped by Ctrl-C or SIGTERM (checkpointed, resumable); the other exit codes are in main.cpp.
inline constexpr int kExitInterrupted = 130;

// A mistake in the command line itself that a subcommand finds (a malformed option value, options
// that do not go together, a path that is not there): like CLI11's own checks, one line with where
// --help is and exit status 2 (main.cpp), where a gouge::Error (a bad file, configuration or
// value read from a file) is exit status 1.
class UsageError : public CLI::ParseError {
 public:
  explicit UsageError(std::string message)
      : CLI::ParseError("UsageError", std::move(message), CLI::ExitCodes::ValidationError) {}
};

// --strain-window FROM:TO of `gouge report` and `gouge figures` (FROM <= TO), or a UsageError.
std::pair<double, double> parse_strain_window(const std::string& text);

void add_run_command(CLI::App& app);         // run_command.cpp: simulate a shear cell
void add_analyze_command(CLI::App& app);     // analyze_command.cpp: force networks of snapshots
void add_report_command(CLI::App& app);      // report_command.cpp: the HTML report
void add_export_vtk_command(CLI::App& app);  // export_vtk_command.cpp: VTK files for ParaView
void add_bench_command(CLI::App& app);       // bench_command.cpp: speed against the peers
void add_demo_command(CLI::App& app);        // demo_command.cpp: run + analyze + report
void add_campaign_command(CLI::App& app);    // campaign_command.cpp: many runs, paper tables
void add_convert_command(CLI::App& app);     // convert_command.cpp: other codes' dumps -> run folder
void add_figures_command(CLI::App& app);     // figures_command.cpp: the paper's figures (matplotlib)

}  // namespace gouge::cli
