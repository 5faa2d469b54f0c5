#include "campaign/campaign_page.h"

#include <fmt/format.h>

#include <chrono>
#include <ctime>

#include "core/atomic_file.h"
#include "core/error.h"
#include "report/report_page.h"
#include "io/timeseries_table.h"

namespace gouge::campaign {

namespace fs = std::filesystem;

namespace {

nlohmann::json table_json(const TextTable& t) { return {{"columns", t.columns}, {"rows", t.rows}}; }

// Friction against strain of the shear stage, at most ~`points` rows (every k-th).
nlohmann::json friction_series(const RunOutcome& o, std::size_t points) {
  const TimeseriesTable ts = read_timeseries_csv(o.dir / "timeseries.csv");
  if (!ts.has("shear_strain") || !ts.has("friction")) return nullptr;
  const auto& strain = ts.column("shear_strain");
  const auto& friction = ts.column("friction");
  std::vector<std::size_t> rows;
  for (std::size_t k = 0; k < ts.rows; ++k)
    if (ts.stage.empty() || ts.stage[k] == stage_shear) rows.push_back(k);
  const std::size_t stride = std::max<std::size_t>(1, (rows.size() + points - 1) / points);
  std::vector<double> x, y;
  for (std::size_t n = 0; n < rows.size(); n += stride) {
    x.push_back(std::round(strain[rows[n]] * 1e5) / 1e5);
    y.push_back(std::round(friction[rows[n]] * 1e5) / 1e5);
  }
  return {{"run", o.run.name}, {"shear_strain", x}, {"friction", y}};
}

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

std::string plain_table(const TextTable& t) {
  std::string h = "<table><tr>";
  for (const auto& c : t.columns) h += "<th>" + html_escape(c) + "</th>";
  h += "</tr>\n";
  for (const auto& r : t.rows) {
    h += "<tr>";
    for (const auto& v : r) h += "<td>" + html_escape(v) + "</td>";
    h += "</tr>\n";
  }
  return h + "</table>\n";
}

// Without the bundled template: the tables, readable, no figures.
std::string plain_page(const CampaignSpec& spec, const CampaignTables& t) {
  return fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>gouge campaign {0}</title>"
      "<style>body{{font:14px system-ui,sans-serif;margin:24px}}table{{border-collapse:collapse}}"
      "td,th{{border:1px solid #ccc;padding:2px 6px;text-align:right}}</style></head><body>\n"
      "<h1>gouge campaign: {0}</h1><p>This gouge was built without the web front end (npm): "
      "the figures are missing; the tables are below and in the .csv / .md files beside this page.</p>\n"
      "<h2>Table 1</h2>{1}<h2>Table 2</h2>{2}<h2>Figs S1 and S2</h2>{3}<h2>Figs 7 and 8</h2>{4}"
      "<h2>The paper's statements, run by run</h2>{5}"
      "</body></html>\n",
      html_escape(spec.file.stem().string()), plain_table(t.table1), plain_table(t.table2),
      plain_table(t.figs_s1_s2), plain_table(t.figs_7_8), plain_table(t.statements));
}

}  // namespace

nlohmann::json campaign_page_data(const fs::path& out, const CampaignSpec& spec,
                                  const CampaignTables& tables, const std::vector<RunOutcome>& runs) {
  nlohmann::json status = nlohmann::json::array();
  nlohmann::json series = nlohmann::json::array();
  for (const auto& o : runs) {
    const fs::path report = o.dir / "report.html";
    status.push_back({{"run", o.run.name}, {"paper_row", o.run.paper_row},
                      {"state", o.state.state.empty() ? kind_name(o.state.kind) : o.state.state},
                      {"action", o.action}, {"shear_strain", o.state.shear_strain},
                      {"message", !o.error.empty() ? o.error : o.state.message},
                      {"config", o.run.config.filename().string()},
                      {"overrides", o.run.overrides},
                      {"report", fs::exists(report) ? fs::relative(report, out).string() : ""}});
    if (o.state.kind == RunFolderKind::finished) {
      try {
        series.push_back(friction_series(o, 600));
      } catch (const Error&) {
        // a run whose time series cannot be read has no curve; its table row says why
      }
    }
  }
  const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char when[64];
  std::strftime(when, sizeof when, "%Y-%m-%d %H:%M", std::localtime(&now));
  return {{"campaign", {{"name", spec.file.stem().string()}, {"file", spec.file.string()},
                        {"folder", out.string()}, {"generated", when},
                        {"steady_state_strain", spec.steady_state_strain}}},
          {"status", status},
          {"table1", table_json(tables.table1)},
          {"table2", table_json(tables.table2)},
          {"figs_s1_s2", table_json(tables.figs_s1_s2)},
          {"figs_7_8", table_json(tables.figs_7_8)},
          {"statements", table_json(tables.statements)},
          {"friction_series", series}};
}

fs::path write_campaign_page(const fs::path& out, const CampaignSpec& spec,
                             const CampaignTables& tables, const std::vector<RunOutcome>& runs) {
  const fs::path page = out / "campaign_report.html";
  const std::string page_template = gouge::campaign_template_html();
  if (page_template.empty()) {
    write_text_atomically(page, plain_page(spec, tables));
  } else {
    write_text_atomically(page, fill_report_template(page_template,
                                                     campaign_page_data(out, spec, tables, runs)));
  }
  return page;
}

}  // namespace gouge::campaign
