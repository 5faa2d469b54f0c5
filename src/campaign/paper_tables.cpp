#include "campaign/paper_tables.h"

#include <fmt/format.h>

#include <charconv>
#include <fstream>

#include "core/error.h"
#include "io/readers/text_file.h"

namespace gouge::campaign {

namespace {

std::vector<std::string> split(const std::string& line) {
  const auto fields = readers::split_csv(line);
  return {fields.begin(), fields.end()};
}

bool parses_as_number(const std::string& s) {
  double v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size();
}

// Columns that hold text; every other non-empty cell must be a number.
bool text_column(const std::string& name) {
  return name == "simulation" || name == "psd" || name == "note";
}

}  // namespace

std::string PaperRow::text(const std::string& column) const {
  const auto it = values.find(column);
  return it == values.end() ? std::string() : it->second;
}

std::optional<double> PaperRow::number(const std::string& column) const {
  const std::string t = text(column);
  if (t.empty()) return std::nullopt;
  double v = 0;
  std::from_chars(t.data(), t.data() + t.size(), v);
  return v;
}

PaperTables PaperTables::read(const std::filesystem::path& csv) {
  std::ifstream in(csv);
  if (!in) throw Error(csv.string() + ": cannot read the paper's tables");
  std::string line;
  if (!std::getline(in, line)) throw Error(csv.string() + ": empty file");
  const auto header = split(line);
  if (header.empty() || header.front() != "simulation")
    throw Error(csv.string() + ":1: the first column must be `simulation`");
  PaperTables t;
  std::size_t number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty() || line.front() == '#') continue;
    const auto fields = split(line);
    if (fields.size() != header.size())
      throw Error(fmt::format("{}:{}: {} fields, the header has {}", csv.string(), number,
                              fields.size(), header.size()));
    PaperRow row;
    row.simulation = fields.front();
    for (std::size_t k = 0; k < header.size(); ++k) {
      if (!text_column(header[k]) && !fields[k].empty() && !parses_as_number(fields[k]))
        throw Error(fmt::format("{}:{}: column {}: \"{}\" is not a number", csv.string(), number,
                                header[k], fields[k]));
      row.values[header[k]] = fields[k];
    }
    if (t.find(row.simulation))
      throw Error(fmt::format("{}:{}: simulation {} appears twice", csv.string(), number, row.simulation));
    t.m_rows.push_back(std::move(row));
  }
  return t;
}

const PaperRow* PaperTables::find(const std::string& simulation) const {
  for (const auto& r : m_rows)
    if (r.simulation == simulation) return &r;
  return nullptr;
}

}  // namespace gouge::campaign
