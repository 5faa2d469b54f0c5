#include "io/readers/lammps_bonds.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <tuple>

#include "core/error.h"
#include "io/readers/lammps_dump.h"
#include "io/readers/text_file.h"

namespace gouge::readers {
namespace {

constexpr double unknown = std::numeric_limits<double>::quiet_NaN();

bool starts_with_item(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw Error(fmt::format("{}: cannot open the file for reading", path.string()));
  std::string line;
  while (std::getline(in, line)) {
    const auto t = trim(line);
    if (!t.empty()) return t.rfind("ITEM:", 0) == 0;
  }
  return false;
}

// Column k of each attribute in `known` (absent: not in the file), from `columns` or, when none
// is given, from the dump header's own names.
std::map<std::string, std::size_t> column_map(const std::filesystem::path& path, const std::vector<std::string>& columns,
                                              const std::vector<std::string>& header,
                                              const std::vector<std::string>& known, const char* option,
                                              const char* example) {
  const std::vector<std::string>& names = columns.empty() ? header : columns;
  if (names.empty())
    throw Error(fmt::format("{}: the file has no header naming its columns: say what each is with {} (e.g. \"{}\")",
                            path.string(), option, example));
  std::map<std::string, std::size_t> out;
  for (std::size_t k = 0; k < names.size(); ++k) {
    if (names[k] == "-") continue;
    if (std::find(known.begin(), known.end(), names[k]) == known.end()) {
      if (columns.empty())
        throw Error(fmt::format("{}: the dump's column {} is '{}', which does not say what it holds: list the "
                                "columns with {} (e.g. \"{}\")",
                                path.string(), k + 1, names[k], option, example));
      throw Error(fmt::format("{} \"{}\": '{}' is not one of {} (or '-' to skip a column)", option,
                              fmt::join(columns, " "), names[k], fmt::join(known, " ")));
    }
    if (!out.emplace(names[k], k).second)
      throw Error(fmt::format("{}: '{}' is named twice among the columns", option, names[k]));
  }
  if (!header.empty() && !columns.empty() && columns.size() != header.size())
    throw Error(fmt::format("{}: {} names {} columns, the dump has {} ({})", path.string(), option, columns.size(),
                            header.size(), fmt::join(header, " ")));
  return out;
}

std::int64_t id_value(double v, const std::string& file, std::size_t line, std::size_t column, const char* what) {
  if (!std::isfinite(v) || v != std::floor(v) || std::fabs(v) > 9e15)
    throw Error(fmt::format("{}:{}: column {} ({}): expected a whole number, got {}", file, line, column + 1, what, v));
  return static_cast<std::int64_t>(v);
}

// Rows of a file: the frames of a dump, or, without ITEM lines, every non-comment line.
struct Rows {
  struct Row {
    std::int64_t frame_step = -1;  // -1: no dump header says it
    std::size_t line = 0;
    std::vector<double> values;
  };
  std::string file;
  std::vector<std::string> header;  // the dump's column names (none without a header)
  std::vector<Row> rows;
};

Rows read_rows(const std::filesystem::path& path, std::size_t width_without_header, const char* option) {
  Rows out;
  out.file = path.string();
  if (starts_with_item(path)) {
    for (const DumpFrame& f : read_lammps_dump(path)) {
      if (!out.header.empty() && out.header != f.columns)
        throw Error(fmt::format("{}:{}: the columns differ from the first frame's ({})", f.file, f.columns_line,
                                fmt::join(out.header, " ")));
      out.header = f.columns;
      for (std::size_t r = 0; r < f.rows(); ++r) {
        Rows::Row row{f.step, f.row_lines[r], {}};
        for (std::size_t c = 0; c < f.columns.size(); ++c) row.values.push_back(f.at(r, c));
        out.rows.push_back(std::move(row));
      }
    }
    return out;
  }
  if (width_without_header == 0)
    throw Error(fmt::format("{}: the file has no ITEM header lines: say what each column is with {}", path.string(), option));
  TextFile file(path);
  std::string_view line;
  while (file.next_line(line)) {
    const auto body = trim(line);
    if (body.empty() || body[0] == '#') continue;
    const auto t = split_whitespace(body);
    if (t.size() != width_without_header)
      file.fail(fmt::format("expected {} values (the columns of {}), got {} (a cut row?)", width_without_header, option,
                            t.size()));
    Rows::Row row{-1, file.line_number(), {}};
    for (std::size_t c = 0; c < t.size(); ++c) row.values.push_back(parse_double(t[c], file, c + 1, "value"));
    out.rows.push_back(std::move(row));
  }
  return out;
}

}  // namespace

std::vector<std::pair<std::int64_t, ForeignBonds>> read_lammps_bond_dump(const std::filesystem::path& path,
                                                                         const std::vector<std::string>& columns) {
  if (!starts_with_item(path))
    throw Error(fmt::format("{}: expected a LAMMPS dump local (ITEM: TIMESTEP ...) of compute property/local "
                            "batom1 batom2", path.string()));
  const std::vector<DumpFrame> frames = read_lammps_dump(path);
  const std::vector<std::string> header = frames.empty() ? std::vector<std::string>{} : frames.front().columns;
  const auto at = column_map(path, columns, header, {"batom1", "batom2", "btype"}, "--bond-columns",
                             "batom1 batom2 btype");
  if (!at.count("batom1") || !at.count("batom2"))
    throw Error(fmt::format("{}: --bond-columns must name batom1 and batom2 (the two atoms of each bond)", path.string()));
  std::vector<std::pair<std::int64_t, ForeignBonds>> out;
  for (const DumpFrame& f : frames) {
    if (f.columns != header)
      throw Error(fmt::format("{}:{}: the columns differ from the first frame's ({})", f.file, f.columns_line,
                              fmt::join(header, " ")));
    ForeignBonds b;
    b.from_file(f.file);
    for (std::size_t r = 0; r < f.rows(); ++r) {
      if (at.count("btype") && f.at(r, at.at("btype")) <= 0) continue;  // broken (0) or switched off (< 0)
      b.add(id_value(f.at(r, at.at("batom1")), f.file, f.row_lines[r], at.at("batom1"), "batom1"),
            id_value(f.at(r, at.at("batom2")), f.file, f.row_lines[r], at.at("batom2"), "batom2"), f.row_lines[r]);
    }
    out.emplace_back(f.step, std::move(b));
  }
  return out;
}

std::vector<BondBreakRecord> read_lammps_broken_bonds(const std::filesystem::path& path,
                                                      const std::vector<std::string>& columns) {
  const Rows rows = read_rows(path, columns.size(), "--broken-bond-columns");
  const auto at = column_map(path, columns, rows.header,
                             {"id1", "id2", "time", "x", "y", "z", "x/ref", "y/ref", "z/ref"},
                             "--broken-bond-columns", "time id1 id2");
  if (!at.count("id1") || !at.count("id2"))
    throw Error(fmt::format("{}: --broken-bond-columns must name id1 and id2 (the atoms of each broken bond)",
                            path.string()));
  const bool position = at.count("x") && at.count("y") && at.count("z");
  std::vector<BondBreakRecord> out;
  for (const Rows::Row& row : rows.rows) {
    BondBreakRecord r;
    r.id_i = id_value(row.values[at.at("id1")], rows.file, row.line, at.at("id1"), "id1");
    r.id_j = id_value(row.values[at.at("id2")], rows.file, row.line, at.at("id2"), "id2");
    if (at.count("time")) r.step = id_value(row.values[at.at("time")], rows.file, row.line, at.at("time"), "time (step)");
    else if (row.frame_step >= 0) r.step = row.frame_step;  // broke at or before the dump's step
    else
      throw Error(fmt::format("{}:{}: no 'time' attribute and no dump header: the step of the break is unknown "
                              "(add time to the store/local attributes)", rows.file, row.line));
    r.time_s = r.shear_strain = unknown;
    r.midpoint_m = position ? Vec3{row.values[at.at("x")], row.values[at.at("y")], row.values[at.at("z")]}
                            : Vec3{unknown, unknown, unknown};
    r.bond_vector_m = {unknown, unknown, unknown};
    r.normal_force_n = r.shear_force_n = r.bending_moment_nm = r.twisting_moment_nm = unknown;
    r.normal_term = r.shear_term = r.elastic_energy_j = unknown;
    if (r.id_i == r.id_j)
      throw Error(fmt::format("{}:{}: a broken bond of atom {} to itself", rows.file, row.line, r.id_i));
    out.push_back(r);
  }
  std::stable_sort(out.begin(), out.end(), [](const BondBreakRecord& a, const BondBreakRecord& b) {
    return std::tie(a.step, a.id_i, a.id_j) < std::tie(b.step, b.id_i, b.id_j);
  });
  return out;
}

}  // namespace gouge::readers
