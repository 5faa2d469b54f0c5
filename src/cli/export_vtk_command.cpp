// `gouge export-vtk RUN_DIR`: VTK XML files of the snapshots for ParaView (docs/vtk.md).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <unordered_map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "analysis/run_analysis.h"
#include "core/error.h"
#include "io/snapshot_hdf5.h"
#include "io/vtk/vtk_writer.h"

namespace gouge::cli {

namespace {

namespace fs = std::filesystem;

// The analysis's cluster labels at F_c (labels[0] of analysis/network/snapshot_<step>.json),
// mapped onto the snapshot's contacts by their pair of ids; -1 where there is none.
std::vector<std::int32_t> labels_at_fc(const fs::path& network_file, const Snapshot& s) {
  std::ifstream in(network_file);
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(in);
    const auto& ids = doc.at("particles").at("id");
    const auto& c = doc.at("contacts");
    const auto& ci = c.at("i");
    const auto& cj = c.at("j");
    if (!c.contains("labels") || c["labels"].empty()) return {};
    const auto& lab = c["labels"][0];
    std::map<std::pair<std::int64_t, std::int64_t>, std::int32_t> by_pair;
    for (std::size_t k = 0; k < ci.size(); ++k) {
      const std::int64_t a = ids.at(ci[k].get<std::size_t>()).get<std::int64_t>();
      const std::int64_t jj = cj[k].get<std::int64_t>();
      const std::int64_t b = jj < 0 ? jj : ids.at(std::size_t(jj)).get<std::int64_t>();
      by_pair[{a, b}] = lab.at(k).get<std::int32_t>();
      by_pair[{b, a}] = lab.at(k).get<std::int32_t>();
    }
    std::vector<std::int32_t> out(s.contacts.size(), -1);
    for (std::size_t k = 0; k < out.size(); ++k) {
      const auto it = by_pair.find({s.contacts.id_i[k], s.contacts.id_j[k]});
      if (it != by_pair.end()) out[k] = it->second;
    }
    return out;
  } catch (const nlohmann::json::exception& e) {
    throw Error(network_file.string() + ": not a gouge-network file (" + e.what() + ")");
  }
}

}  // namespace

void add_export_vtk_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "export-vtk",
      "Write VTK XML files of the run's snapshots for ParaView into RUN_DIR/vtk/:\n"
      "particles_<step>.vtp (points: radius, velocity, angular_velocity, role, id) and\n"
      "contacts_<step>.vtp (lines between particle centres, unwrapped across the periodic\n"
      "boundary, with force, force_magnitude, force_normal, force_tangential, overlap, id_i, id_j\n"
      "and cluster_at_F_c when `gouge analyze` has run), plus particles.pvd and contacts.pvd\n"
      "(time series). Open the .pvd files in ParaView.");
  struct Args {
    std::string run_dir, output, time = "strain", steps;
    std::size_t every = 1;
    bool no_contacts = false;
    double min_force = 0.0;
  };
  auto args = std::make_shared<Args>();
  cmd->add_option("RUN_DIR", args->run_dir, "the run folder (docs/run-folder.md)")
      ->required()->check(CLI::ExistingDirectory);
  cmd->add_option("-o,--output", args->output, "the folder to write (default RUN_DIR/vtk)");
  cmd->add_option("--time", args->time, "what the .pvd time is: strain (shear strain), step or time (s)")
      ->capture_default_str()->check(CLI::IsMember({"strain", "step", "time"}));
  cmd->add_option("--steps", args->steps, "comma-separated snapshot steps to export (default all)");
  cmd->add_option("--every", args->every, "export every n-th snapshot")
      ->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_flag("--no-contacts", args->no_contacts, "write the particles only");
  cmd->add_option("--min-force", args->min_force,
                  "leave out contacts with |F| below this, in newtons (default 0: all)")
      ->capture_default_str()->check(CLI::NonNegativeNumber);
  cmd->callback([args] {
    const fs::path run(args->run_dir);
    const fs::path out = args->output.empty() ? run / "vtk" : fs::path(args->output);
    std::map<std::int64_t, fs::path> files;
    static const std::regex name(R"(snapshot_(\d+)\.h5)");
    if (fs::is_directory(run / "snapshots"))
      for (const auto& e : fs::directory_iterator(run / "snapshots")) {
        std::smatch m;
        const std::string f = e.path().filename().string();
        if (std::regex_match(f, m, name)) files[std::stoll(m[1])] = e.path();
      }
    std::set<std::int64_t> wanted;  // (read before the run folder: a mistake of the command line first)
    if (!args->steps.empty()) {
      std::stringstream in(args->steps);
      std::string item;
      while (std::getline(in, item, ',')) {
        std::int64_t step = 0;
        std::size_t used = 0;
        try { step = std::stoll(item, &used); } catch (const std::exception&) {}
        if (used == 0 || used != item.size()) throw UsageError("--steps: '" + item + "' is not a step number");
        wanted.insert(step);
      }
    }
    if (files.empty()) throw Error((run / "snapshots").string() + ": no snapshot_<step>.h5 files");
    for (const std::int64_t step : wanted)
      if (!files.count(step)) throw Error(fmt::format("--steps: no snapshot at step {} in {}", step, run.string()));
    vtk::SeriesWriter writer(out, vtk::parse_time_axis(args->time), !args->no_contacts);
    std::size_t index = 0, written = 0;
    for (const auto& [step, path] : files) {
      if (!wanted.empty() && !wanted.count(step)) continue;
      if (index++ % args->every != 0) continue;
      const Snapshot s = read_snapshot_hdf5(path);
      const fs::path network = run / "analysis" / "network" / analysis::network_file_name(step);
      const auto labels = fs::exists(network) ? labels_at_fc(network, s) : std::vector<std::int32_t>{};
      writer.write(s, labels, args->min_force);
      ++written;
    }
    std::cout << fmt::format("wrote {} snapshot{} to {} (open particles.pvd / contacts.pvd in ParaView)\n",
                             written, written == 1 ? "" : "s", out.string());
  });
}

}  // namespace gouge::cli
