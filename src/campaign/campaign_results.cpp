#include "campaign/campaign_results.h"

#include <fmt/format.h>

#include <ostream>

#include <nlohmann/json.hpp>

#include "campaign/campaign_page.h"
#include "campaign/campaign_tables.h"
#include "campaign/run_outcome.h"
#include "core/atomic_file.h"

namespace gouge::campaign {

namespace fs = std::filesystem;

std::map<std::string, RunFolderState> run_folder_states(const CampaignSpec& spec, const fs::path& folder) {
  std::map<std::string, RunFolderState> states;
  for (const auto& r : spec.runs) states[r.name] = inspect_run_folder(folder / "runs" / r.name);
  return states;
}

void write_campaign_status(const fs::path& folder, const std::vector<Planned>& plans,
                           const std::map<std::string, RunFolderState>& states) {
  nlohmann::json runs = nlohmann::json::array();
  for (const auto& p : plans) {
    const RunFolderState& s = states.at(p.run->name);
    runs.push_back({{"name", p.run->name}, {"paper_row", p.run->paper_row},
                    {"folder", fs::relative(p.dir, folder).string()}, {"state", s.state},
                    {"kind", kind_name(s.kind)}, {"shear_strain", s.shear_strain},
                    {"action", p.action}, {"wall_seconds", p.wall_seconds},
                    {"message", !p.message.empty() ? p.message : s.message}});
  }
  write_text_atomically(folder / "campaign_status.json", nlohmann::json{{"runs", runs}}.dump(1) + "\n");
}

int finish_campaign(const CampaignSpec& spec, const fs::path& folder, const std::vector<Planned>& plans,
                    const PaperTables* paper, bool analyse, int analysis_threads, std::ostream& out) {
  std::map<std::string, RunFolderState> states = run_folder_states(spec, folder);
  write_campaign_status(folder, plans, states);
  bool all_good = true;
  for (const auto& r : spec.runs)
    if (states[r.name].kind != RunFolderKind::finished) all_good = false;
  for (const auto& p : plans)
    if (p.action == "config changed" || p.action == "not run") all_good = false;
  if (analyse) {
    std::vector<RunOutcome> outcomes;
    for (const auto& r : spec.runs) {
      RunOutcome o;
      o.run = r;
      o.dir = folder / "runs" / r.name;
      o.state = states[r.name];
      for (const auto& p : plans)
        if (p.run->name == r.name) o.action = p.action;
      if (o.state.kind == RunFolderKind::finished) {
        out << fmt::format("  analysing {}\n", r.name);
        out.flush();
        collect_outcome(o, spec.steady_state_strain, analysis_threads);
        if (!o.error.empty()) {
          out << fmt::format("  {}: analysis: {}\n", r.name, o.error);
          all_good = false;
        }
      }
      outcomes.push_back(std::move(o));
    }
    const CampaignTables tables = campaign_tables(outcomes, paper, spec.steady_state_strain);
    write_campaign_tables(folder, tables, spec.steady_state_strain);
    const fs::path page = write_campaign_page(folder, spec, tables, outcomes);
    out << fmt::format("gouge campaign: tables in {} (table1, table2, figs_s1_s2, figs_7_8, statements .csv/.md), "
                       "page {}\n", folder.string(), page.string());
  }
  std::size_t finished = 0;
  for (const auto& [name, s] : states) finished += s.kind == RunFolderKind::finished;
  out << fmt::format("gouge campaign: {} of {} runs finished\n", finished, spec.runs.size());
  for (const auto& r : spec.runs) {
    const RunFolderState& s = states[r.name];
    if (s.kind == RunFolderKind::failed) out << fmt::format("  {}: FAILED: {}\n", r.name, s.message);
    else if (s.kind != RunFolderKind::finished)
      out << fmt::format("  {}: {} ({})\n", r.name, kind_name(s.kind), s.state.empty() ? "not started" : s.state);
  }
  return all_good ? 0 : 1;
}

}  // namespace gouge::campaign
