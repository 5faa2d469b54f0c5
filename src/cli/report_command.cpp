// `gouge report RUN_DIR`: the self-contained HTML report of a run (docs/report.md).
#include <chrono>
#include <cmath>
#include <iostream>
#include <sstream>

#include <fmt/format.h>

#include "cli/commands.h"
#include "core/error.h"
#include "report/run_report.h"

namespace gouge::cli {

std::pair<double, double> parse_strain_window(const std::string& text) {
  const auto fail = [&](const std::string& why) {
    throw UsageError("--strain-window '" + text + "': " + why);
  };
  const auto number = [&](const std::string& part) {
    std::size_t used = 0;
    double value = 0.0;
    try {
      value = std::stod(part, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != part.size() || !std::isfinite(value)) fail("expected FROM:TO, e.g. 0.66:0.8");
    return value;
  };
  const auto colon = text.find(':');
  if (colon == std::string::npos) fail("expected FROM:TO, e.g. 0.66:0.8");
  const std::pair<double, double> window{number(text.substr(0, colon)), number(text.substr(colon + 1))};
  if (window.first > window.second) fail("FROM must not exceed TO");
  return window;
}

void add_report_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "report",
      "Write RUN_DIR/report.html: one self-contained page (opens from disk, no network) with the\n"
      "friction, stress, thickness and inertial number against strain, strong-force orientations,\n"
      "F_c, K+1 and friction against strain, P(F/F_mean), percolation curves, cluster shapes, the\n"
      "paper's Tables 1 and 2, the configuration, and a 3D view of the force network of chosen\n"
      "snapshots with a threshold slider. Reads RUN_DIR/analysis/ when `gouge analyze` has run;\n"
      "without it the 3D view is built from the snapshots and the analysis figures say so.");
  struct Args {
    std::string run_dir, output, network_steps, window;
    bool all_networks = false;
    std::size_t max_networks = 8, max_contacts = 1'500'000;
    double min_force_over_mean = 1.0, steady_strain = 0.2;
    int digits = 6;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("RUN_DIR", args->run_dir, "the run folder (docs/run-folder.md)")
      ->required()->check(CLI::ExistingDirectory);
  cmd->add_option("-o,--output", args->output, "where to write the page (default RUN_DIR/report.html)");
  cmd->add_option("--network-steps", args->network_steps,
                  "comma-separated snapshot steps that get a 3D network view (default: evenly\n"
                  "spaced snapshots, the last one always, see --max-network-snapshots)");
  cmd->add_flag("--all-networks", args->all_networks,
                "embed the network of every snapshot (within --max-network-contacts)");
  cmd->add_option("--max-network-snapshots", args->max_networks,
                  "at most this many snapshots get a 3D network by default")
      ->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--max-network-contacts", args->max_contacts,
                  "total contacts embedded over all network snapshots; snapshots past it are\n"
                  "left out, latest kept (about 30 bytes per contact in the page)")
      ->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--network-min-force", args->min_force_over_mean,
                  "for snapshots without an analysis network file: embed the contacts with\n"
                  "F >= this x F_mean (0 embeds every contact)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd->add_option("--strain-window", args->window,
                  "FROM:TO, the shear strain window of the orientation and percolation figures\n"
                  "(the paper's 0.66:0.8); default: all snapshots. The page can change it.");
  cmd->add_option("--steady-state-strain", args->steady_strain,
                  "Table 1's friction mean and stdev use the shear rows from this strain on")
      ->capture_default_str();
  cmd->add_option("--digits", args->digits, "significant digits of the plotted numbers")
      ->capture_default_str()->check(CLI::Range(3, 17));
  cmd->callback([args] {
    ReportOptions o;
    o.output = args->output;
    o.all_networks = args->all_networks;
    o.max_network_snapshots = args->max_networks;
    o.max_network_contacts = args->max_contacts;
    o.network_min_force_over_mean = args->min_force_over_mean;
    o.steady_state_strain = args->steady_strain;
    o.significant_digits = args->digits;
    if (!args->network_steps.empty()) {
      std::string item;
      std::stringstream in(args->network_steps);
      while (std::getline(in, item, ',')) {
        try {
          std::size_t used = 0;
          o.network_steps.push_back(std::stoll(item, &used));
          if (used != item.size()) throw std::invalid_argument(item);
        } catch (const std::exception&) {
          throw UsageError("--network-steps: '" + item + "' is not a step number (expected e.g. 1000,5000)");
        }
      }
    }
    if (!args->window.empty()) o.strain_window = parse_strain_window(args->window);
    const auto t0 = std::chrono::steady_clock::now();
    const auto out = write_report(args->run_dir, o);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::cout << fmt::format("wrote {} ({:.1f} MB) in {:.2f} s\n", out.string(),
                             double(std::filesystem::file_size(out)) / 1e6, seconds);
  });
}

}  // namespace gouge::cli
