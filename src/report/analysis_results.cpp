#include "report/analysis_results.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "analysis/run_analysis.h"
#include "core/error.h"
#include "io/readers/text_file.h"

namespace gouge {

namespace {

std::vector<std::string> split(const std::string& line) {
  const auto cells = readers::split_csv(line);
  return {cells.begin(), cells.end()};
}

}  // namespace

CsvRows read_csv_rows(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw Error(path.string() + ": cannot open");
  CsvRows out;
  std::string line;
  if (!std::getline(in, line)) throw Error(path.string() + ":1: expected a header line");
  out.columns = split(line);
  std::size_t number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    auto cells = split(line);
    if (cells.size() != out.columns.size())
      throw Error(fmt::format("{}:{}: {} cells, expected {} (as in the header)", path.string(),
                              number, cells.size(), out.columns.size()));
    out.rows.push_back(std::move(cells));
  }
  return out;
}

std::optional<std::filesystem::path> AnalysisResults::network_file(std::int64_t step) const {
  const auto p = network_dir / analysis::network_file_name(step);
  if (std::filesystem::exists(p)) return p;
  return std::nullopt;
}

AnalysisResults read_analysis_results(const std::filesystem::path& run_dir) {
  AnalysisResults out;
  const auto dir = run_dir / "analysis";
  out.network_dir = dir / "network";
  const auto jsonl = dir / "snapshots.jsonl";
  if (std::filesystem::exists(jsonl)) {
    std::ifstream in(jsonl);
    std::string line;
    std::size_t number = 0;
    while (std::getline(in, line)) {
      ++number;
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      nlohmann::json object;
      try {
        object = nlohmann::json::parse(line);
      } catch (const nlohmann::json::parse_error& e) {
        throw Error(fmt::format("{}:{}: not a JSON object ({})", jsonl.string(), number, e.what()));
      }
      if (!object.is_object() || !object.contains("step") || !object["step"].is_number_integer())
        throw Error(fmt::format("{}:{}: expected an object with an integer \"step\"",
                                jsonl.string(), number));
      out.snapshots.push_back(std::move(object));
    }
    std::stable_sort(out.snapshots.begin(), out.snapshots.end(), [](const auto& a, const auto& b) {
      return a["step"].template get<std::int64_t>() < b["step"].template get<std::int64_t>();
    });
  }
  const auto table2 = dir / "summary_table2.csv";
  if (std::filesystem::exists(table2)) out.table2 = read_csv_rows(table2);
  return out;
}

}  // namespace gouge
