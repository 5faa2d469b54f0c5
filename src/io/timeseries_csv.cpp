#include "io/timeseries_csv.h"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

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

TimeseriesWriter::TimeseriesWriter(const std::filesystem::path& path, bool with_bonds)
    : m_out(path, OutputFile::Mode::append), m_with_bonds(with_bonds) {}

TimeseriesWriter TimeseriesWriter::create(const std::filesystem::path& path, bool with_bonds) {
  write_text_atomically(path, header_line(with_bonds));
  return TimeseriesWriter(path, with_bonds);
}

TimeseriesWriter TimeseriesWriter::resume(const std::filesystem::path& path,
                                          std::int64_t keep_up_to_step, bool with_bonds) {
  std::ifstream in(path);
  if (!in) throw Error(path.string() + ": missing: cannot resume the time series");
  std::string line, kept = header_line(with_bonds);
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    if (in.eof()) break;  // a last line without its newline: torn by a crash or a full disk
    if (line.empty()) continue;
    const auto comma = line.find(',');
    try {
      if (std::stoll(line.substr(0, comma)) > keep_up_to_step) break;
    } catch (const std::exception&) {
      break;  // a torn last line from a crash
    }
    kept += line + "\n";
  }
  in.close();
  write_text_atomically(path, kept);
  return TimeseriesWriter(path, with_bonds);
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
}

}  // namespace gouge
