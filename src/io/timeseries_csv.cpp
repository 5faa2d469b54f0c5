#include "io/timeseries_csv.h"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/crc32.h"
#include "core/error.h"
#include "io/timeseries_table.h"

namespace gouge {

const std::vector<std::string>& timeseries_columns() {
  static const std::vector<std::string> columns = {
      "step", "time_s", "stage", "shear_strain", "shear_stress_pa", "normal_stress_pa",
      "shear_stress_top_pa", "shear_stress_bottom_pa", "normal_stress_top_pa",
      "normal_stress_bottom_pa", "friction_top", "friction_bottom", "friction", "thickness_m",
      "inertial_number", "kinetic_energy_j", "contacts", "coordination"};
  return columns;
}

const std::vector<std::string>& bond_timeseries_columns() {
  static const std::vector<std::string> columns = {"intact_bonds", "broken_bonds_tension", "broken_bonds_shear"};
  return columns;
}

namespace {
std::string header_line(bool with_bonds) {
  std::string h;
  for (const auto& c : timeseries_columns()) h += (h.empty() ? "" : ",") + c;
  if (with_bonds)
    for (const auto& c : bond_timeseries_columns()) h += "," + c;
  return h + "\n";
}
}  // namespace

TimeseriesWriter::TimeseriesWriter(const std::filesystem::path& path, bool with_bonds, const TimeseriesMark& mark)
    : m_out(path, OutputFile::Mode::append), m_with_bonds(with_bonds), m_mark(mark) {}

TimeseriesWriter TimeseriesWriter::create(const std::filesystem::path& path, bool with_bonds) {
  const std::string header = header_line(with_bonds);
  write_text_atomically(path, header);
  return TimeseriesWriter(path, with_bonds,
                          {static_cast<std::int64_t>(header.size()), crc32_of(header.data(), header.size()), -1});
}

namespace {

std::string read_whole(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string() + ": missing: cannot resume the time series");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// What the one reader of timeseries.csv (io/timeseries_table) says is wrong in `text`, "FILE:LINE:
// column ..." (empty when every cell reads).
std::string first_unreadable_cell(const std::string& text, const std::filesystem::path& path) {
  try {
    std::istringstream in(text);
    (void)read_timeseries_csv(in, path.string());
    return {};
  } catch (const Error& e) {
    return e.what();
  }
}

}  // namespace

TimeseriesWriter TimeseriesWriter::resume(const std::filesystem::path& path, const TimeseriesMark& mark,
                                          std::int64_t keep_up_to_step, bool with_bonds, bool drop_last_row) {
  const std::string text = read_whole(path);
  if (mark.bytes >= 0) {
    const auto marked = static_cast<std::size_t>(mark.bytes);
    const auto unreadable = [&] {
      const std::string where = first_unreadable_cell(text.substr(0, std::min(text.size(), marked)), path);
      return where.empty() ? std::string() : " (" + where + ")";
    };
    if (text.size() < marked)
      throw Error(fmt::format("{}: {} bytes, but the run had written {} by its checkpoint: rows are missing (the "
                              "file was cut or edited){}. Restore it, or start the run again",
                              path.string(), text.size(), marked, unreadable()));
    if (crc32_of(text.data(), marked) != mark.crc32)
      throw Error(fmt::format("{}: its rows up to the checkpoint differ from those the run wrote (the file was "
                              "edited or damaged){}. Restore it, or start the run again",
                              path.string(), unreadable()));
    TimeseriesMark kept = mark;
    if (drop_last_row && mark.last_row_at >= 0) {
      kept.bytes = mark.last_row_at;
      kept.crc32 = crc32_of(text.data(), static_cast<std::size_t>(kept.bytes));
      kept.last_row_at = -1;  // (unknown, and not needed again: the next row sets it)
    }
    write_text_atomically(path, text.substr(0, static_cast<std::size_t>(kept.bytes)));
    return TimeseriesWriter(path, with_bonds, kept);
  }
  if (const std::string where = first_unreadable_cell(text, path); !where.empty())
    throw Error(where + ": cannot resume the time series");
  std::istringstream in(text);
  std::string line, kept = header_line(with_bonds);
  std::getline(in, line);  // header
  std::int64_t last_row_at = -1;
  while (std::getline(in, line)) {
    if (in.eof() && !text.ends_with('\n')) break;  // a last line without its newline: torn by a crash or a full disk
    if (line.empty()) continue;
    if (std::stoll(line.substr(0, line.find(','))) > keep_up_to_step) break;
    last_row_at = static_cast<std::int64_t>(kept.size());
    kept += line + "\n";
  }
  if (drop_last_row && last_row_at >= 0) kept.resize(static_cast<std::size_t>(last_row_at));
  write_text_atomically(path, kept);
  return TimeseriesWriter(path, with_bonds, {static_cast<std::int64_t>(kept.size()), crc32_of(kept.data(), kept.size()), -1});
}

void TimeseriesWriter::append(const TimeseriesRow& r) {
  // 17 significant digits: the values read back exactly.
  std::string text = fmt::format(
      "{},{:.17g},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},"
      "{:.17g},{:.17g},{:.17g},{:.17g},{},{:.17g}",
      r.step, r.time_s, r.stage, r.shear_strain, r.shear_stress_pa, r.normal_stress_pa,
      r.shear_stress_top_pa, r.shear_stress_bottom_pa, r.normal_stress_top_pa,
      r.normal_stress_bottom_pa, r.friction_top, r.friction_bottom, r.friction, r.thickness_m,
      r.inertial_number, r.kinetic_energy_j, r.contacts, r.coordination);
  if (m_with_bonds) text += fmt::format(",{},{},{}", r.intact_bonds, r.broken_bonds_tension, r.broken_bonds_shear);
  text += "\n";
  const std::int64_t before = m_out.size();
  try {
    m_out.write(text);
  } catch (const StorageError&) {
    m_out.truncate_to(before);  // (a resume then finds the file as it was before this row)
    throw;
  }
  m_mark.last_row_at = m_mark.bytes;
  m_mark.bytes += static_cast<std::int64_t>(text.size());
  m_mark.crc32 = crc32_of(text.data(), text.size(), m_mark.crc32);
}

}  // namespace gouge
