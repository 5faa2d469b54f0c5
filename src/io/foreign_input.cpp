#include "io/foreign_input.h"

#include <fmt/format.h>
#include <glob.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <set>

#include "core/error.h"
#include "io/readers/csv_reader.h"
#include "io/readers/esys_reader.h"
#include "io/readers/foreign_bonds.h"
#include "io/readers/foreign_particles.h"
#include "io/readers/lammps_bonds.h"
#include "io/readers/lammps_contacts.h"
#include "io/readers/liggghts_contacts.h"
#include "io/readers/mercury_reader.h"
#include "io/readers/snapshot_assembly.h"
#include "io/readers/text_file.h"

namespace gouge {
namespace {

using readers::ForeignParticles;
using readers::RawContacts;

struct FormatName {
  ForeignFormat format;
  const char* name;
};
constexpr FormatName kFormats[] = {
    {ForeignFormat::liggghts, "liggghts"},
    {ForeignFormat::lammps, "lammps"},
    {ForeignFormat::esys_raw_with_id, "esys-raw-with-id"},
    {ForeignFormat::esys_raw_with_pos_id, "esys-raw-with-pos-id"},
    {ForeignFormat::esys_raw2, "esys-raw2"},
    {ForeignFormat::mercury, "mercury"},
    {ForeignFormat::csv, "csv"},
};

bool is_esys(ForeignFormat f) {
  return f == ForeignFormat::esys_raw_with_id || f == ForeignFormat::esys_raw_with_pos_id ||
         f == ForeignFormat::esys_raw2;
}

// Natural order: compare runs of digits as numbers.
bool natural_less(const std::string& a, const std::string& b) {
  std::size_t i = 0, j = 0;
  while (i < a.size() && j < b.size()) {
    if (std::isdigit(static_cast<unsigned char>(a[i])) && std::isdigit(static_cast<unsigned char>(b[j]))) {
      std::size_t i2 = i, j2 = j;
      while (i2 < a.size() && std::isdigit(static_cast<unsigned char>(a[i2]))) ++i2;
      while (j2 < b.size() && std::isdigit(static_cast<unsigned char>(b[j2]))) ++j2;
      const std::string na = a.substr(i, i2 - i), nb = b.substr(j, j2 - j);
      const std::size_t za = na.find_first_not_of('0'), zb = nb.find_first_not_of('0');
      const std::string sa = za == std::string::npos ? "" : na.substr(za);
      const std::string sb = zb == std::string::npos ? "" : nb.substr(zb);
      if (sa.size() != sb.size()) return sa.size() < sb.size();
      if (sa != sb) return sa < sb;
      i = i2;
      j = j2;
    } else {
      if (a[i] != b[j]) return a[i] < b[j];
      ++i;
      ++j;
    }
  }
  return a.size() - i < b.size() - j;
}

bool looks_like_dump(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) {
    auto t = readers::trim(line);
    if (t.empty()) continue;
    return t.rfind("ITEM:", 0) == 0;
  }
  return false;
}

std::vector<ForeignParticles> load_particles(const ForeignInput& in) {
  std::vector<ForeignParticles> frames;
  if (in.particle_files.empty()) {
    throw Error(fmt::format("format {}: no particle file given (--particles): the contacts need "
                            "the particles' radii, positions and types",
                            foreign_format_name(in.format)));
  }
  switch (in.format) {
    case ForeignFormat::liggghts:
    case ForeignFormat::lammps:
      for (const auto& p : in.particle_files) {
        if (looks_like_dump(p)) {
          for (auto& f : readers::read_lammps_atom_dump(p)) frames.push_back(std::move(f));
        } else {
          frames.push_back(readers::read_lammps_data_file(p));
        }
      }
      break;
    case ForeignFormat::esys_raw_with_id:
    case ForeignFormat::esys_raw_with_pos_id:
    case ForeignFormat::esys_raw2: {
      std::map<std::int64_t, std::vector<std::filesystem::path>> by_step;
      for (const auto& p : in.particle_files) by_step[readers::esys_checkpoint_step(p)].push_back(p);
      for (auto& [step, files] : by_step) {
        frames.push_back(readers::read_esys_checkpoint(files));
        const ForeignParticles& f = frames.back();
        if (f.box && in.on_note && std::none_of(files.begin(), files.end(), readers::is_esys_master_file))
          in.on_note(fmt::format("{}: box and periodic axes from the master file beside the worker files", f.file));
        if (!f.box && !in.assembly.periodic) {
          throw Error(fmt::format(
              "{}: no checkpoint master file (<prefix>_t=<step>_0.txt) was given or found beside the worker "
              "files, so the box and the periodic axes are unknown: give the master file as --particles, or "
              "say --periodic (e.g. x, or none) and --box", f.file));
        }
      }
      break;
    }
    case ForeignFormat::mercury:
      for (const auto& p : in.particle_files) {
        for (auto& f : readers::read_mercury_data(p)) frames.push_back(std::move(f));
      }
      break;
    case ForeignFormat::csv:
      for (const auto& p : in.particle_files) frames.push_back(readers::read_csv_particles(p));
      break;
  }
  if (in.format == ForeignFormat::mercury && in.assembly.timestep_s > 0.0) {
    for (auto& f : frames) f.step = std::llround(f.time_s / in.assembly.timestep_s);
  }
  return frames;
}

// The bonds of breakable grains: LAMMPS bond dumps attached to the particle frames of their
// steps, the intact bonds of frames without them from a broken-bond file, each bond's grain,
// and the run's breaks (from the broken-bond file, else the frames' differences). None when
// no frame lists bonds and no broken-bond file is given.
std::optional<std::vector<BondBreakRecord>> load_bonds(const ForeignInput& in, std::vector<ForeignParticles>& frames) {
  const bool lammps = in.format == ForeignFormat::lammps || in.format == ForeignFormat::liggghts;
  if (!lammps && (!in.bond_files.empty() || !in.broken_bond_files.empty()))
    throw Error(fmt::format("format {}: --bonds and --broken-bonds are LAMMPS dumps (ESyS-Particle checkpoints list "
                            "their bonds themselves)", foreign_format_name(in.format)));
  for (const auto& path : in.bond_files) {
    for (auto& step_bonds : readers::read_lammps_bond_dump(path, in.bond_columns)) {
      // (named, not a structured binding: clang 14, which builds the fuzz targets, cannot capture one)
      const std::int64_t step = step_bonds.first;
      auto& bonds = step_bonds.second;
      auto frame = std::find_if(frames.begin(), frames.end(), [&](const ForeignParticles& f) { return f.step == step; });
      if (frame == frames.end())
        throw Error(fmt::format("{}: the bonds of step {} have no particle frame of that step (the particle files "
                                "hold {} frame(s))", path.string(), step, frames.size()));
      frame->bonds = std::move(bonds);
    }
  }
  std::vector<BondBreakRecord> from_file;
  for (const auto& path : in.broken_bond_files)
    for (const auto& r : readers::read_lammps_broken_bonds(path, in.broken_bond_columns)) from_file.push_back(r);
  const bool any_bonds = std::any_of(frames.begin(), frames.end(), [](const ForeignParticles& f) { return f.bonds.has_value(); });
  if (!any_bonds && from_file.empty()) return std::nullopt;
  std::stable_sort(frames.begin(), frames.end(), [](const ForeignParticles& a, const ForeignParticles& b) { return a.step < b.step; });
  if (!from_file.empty()) readers::fill_bonds_from_breaks(frames, from_file);
  std::vector<BondBreakRecord> breaks = readers::attach_bond_history(frames);
  if (from_file.empty()) return breaks;
  std::stable_sort(from_file.begin(), from_file.end(), [](const BondBreakRecord& a, const BondBreakRecord& b) {
    return a.step < b.step;
  });
  readers::complete_break_records(from_file, breaks, frames);
  return from_file;
}

// The frames of one contact file (most dumps hold one, a MercuryDPM .fstat all of them).
std::vector<RawContacts> load_contact_file(const ForeignInput& in, const std::filesystem::path& p,
                                           const std::vector<ForeignParticles>& particles) {
  std::vector<RawContacts> frames;
  switch (in.format) {
    case ForeignFormat::liggghts:
      for (auto& f : readers::read_liggghts_contacts(p, in.columns)) frames.push_back(std::move(f));
      break;
    case ForeignFormat::lammps:
      for (auto& f : readers::read_lammps_pair_local(p, in.columns, in.lammps_pair_style)) frames.push_back(std::move(f));
      break;
    case ForeignFormat::esys_raw_with_id:
    case ForeignFormat::esys_raw_with_pos_id:
    case ForeignFormat::esys_raw2: {
      const std::int64_t n = readers::step_from_file_name(p);
      if (n < 0) throw Error(fmt::format("{}: expected the field saver's file number in the name (<name>.<n>[.dat])", p.string()));
      const std::array<std::int64_t, 2> map = in.esys_steps.value_or(std::array<std::int64_t, 2>{0, 1});
      const std::int64_t step = map[0] + n * map[1];
      const auto fmt_kind = in.format == ForeignFormat::esys_raw_with_id ? readers::EsysFieldFormat::raw_with_id
                            : in.format == ForeignFormat::esys_raw_with_pos_id ? readers::EsysFieldFormat::raw_with_pos_id
                                                                               : readers::EsysFieldFormat::raw2;
      const ForeignParticles* match = nullptr;
      for (const auto& f : particles) {
        if (f.step == step) match = &f;
      }
      if (!match && particles.size() == 1 && (particles.front().step < 0 || in.allow_step_mismatch))
        match = &particles.front();
      std::optional<Box> box = in.assembly.box ? in.assembly.box : match ? match->box : std::nullopt;
      if (box && in.assembly.periodic) box->periodic = *in.assembly.periodic;
      RawContacts raw = readers::read_esys_field(p, fmt_kind, match, box, in.position_tolerance_m);
      raw.step = step;
      frames.push_back(std::move(raw));
      break;
    }
    case ForeignFormat::mercury:
      for (auto& f : readers::read_mercury_fstat(p)) {
        if (in.assembly.timestep_s > 0.0) f.step = std::llround(f.time_s / in.assembly.timestep_s);
        frames.push_back(std::move(f));
      }
      break;
    case ForeignFormat::csv:
      frames.push_back(readers::read_csv_contacts(p, in.csv_native_walls));
      break;
  }
  std::stable_sort(frames.begin(), frames.end(), [](const RawContacts& a, const RawContacts& b) {
    return a.step != b.step ? a.step < b.step : a.time_s < b.time_s;
  });
  return frames;
}

const ForeignParticles& match_particles(const ForeignInput& in, const RawContacts& c,
                                        const std::vector<ForeignParticles>& particles) {
  const bool by_time = in.format == ForeignFormat::mercury && c.step < 0;
  for (const auto& p : particles) {
    if (by_time) {
      if (std::fabs(p.time_s - c.time_s) <= 1e-9 * std::max(1.0, std::fabs(c.time_s))) return p;
    } else if (p.step == c.step && c.step >= 0) {
      return p;
    }
  }
  if (particles.size() == 1 && (particles.front().step < 0 || in.allow_step_mismatch) && !by_time) {
    return particles.front();
  }
  std::string have;
  for (const auto& p : particles) {
    have += fmt::format("{}{} ({})", have.empty() ? "" : ", ",
                        by_time ? fmt::format("t = {}", p.time_s) : fmt::format("step {}", p.step), p.file);
  }
  throw Error(fmt::format("{}: no particle frame for {} {}: the particle files hold {}. Give a "
                          "particle file (atom dump or data file) written at the same step{}",
                          c.file, by_time ? "time" : "step",
                          by_time ? fmt::format("{}", c.time_s) : fmt::format("{}", c.step), have,
                          particles.size() == 1 ? " (or --allow-step-mismatch to use the one there is)" : ""));
}

// ESyS names field-saver files by a number n that need not be the step. Without --esys-steps,
// find the one mapping step = first + n * interval that sends the files' numbers onto the
// checkpoints' steps; refuse to guess when there is none.
std::array<std::int64_t, 2> infer_esys_steps(const ForeignInput& in, const std::vector<ForeignParticles>& particles) {
  std::set<std::int64_t> numbers, steps;
  for (const auto& f : in.contact_files) numbers.insert(readers::step_from_file_name(f));
  for (const auto& p : particles)
    if (p.step >= 0) steps.insert(p.step);
  const auto list = [](const std::set<std::int64_t>& v) {
    std::string s;
    for (auto x : v) s += fmt::format("{}{}", s.empty() ? "" : ", ", x);
    return s;
  };
  if (steps.empty() || std::includes(steps.begin(), steps.end(), numbers.begin(), numbers.end())) return {0, 1};
  const std::vector<std::int64_t> n(numbers.begin(), numbers.end()), t(steps.begin(), steps.end());
  std::optional<std::array<std::int64_t, 2>> map;
  if (n.size() == t.size()) {
    const std::int64_t rise = n.size() == 1 ? 1 : t[1] - t[0], run = n.size() == 1 ? 1 : n[1] - n[0];
    const std::int64_t interval = rise % run == 0 ? rise / run : 0;
    bool all = interval > 0;
    for (std::size_t k = 0; all && k < n.size(); ++k) all = t[0] - interval * n[0] + interval * n[k] == t[k];
    if (all) map = std::array<std::int64_t, 2>{t[0] - interval * n[0], interval};
  }
  if (!map) {
    throw Error(fmt::format("the ESyS field-saver files are numbered {} and the checkpoints are of steps {}: no "
                            "step = FIRST + n * INTERVAL matches them one to one; give --esys-steps FIRST:INTERVAL",
                            list(numbers), list(steps)));
  }
  if (in.on_note)
    in.on_note(fmt::format("ESyS field-saver files numbered {} .. {} matched to the checkpoints of steps {} .. {} "
                           "(step = {} + {} n; --esys-steps says otherwise)",
                           n.front(), n.back(), t.front(), t.back(), (*map)[0], (*map)[1]));
  return *map;
}

}  // namespace

ForeignFormat parse_foreign_format(const std::string& name) {
  std::string n = readers::lowercase(name);
  std::replace(n.begin(), n.end(), '_', '-');
  if (n == "mercurydpm") n = "mercury";
  if (n == "raw-with-id") n = "esys-raw-with-id";
  if (n == "raw-with-pos-id") n = "esys-raw-with-pos-id";
  if (n == "raw2") n = "esys-raw2";
  for (const FormatName& f : kFormats) {
    if (n == f.name) return f.format;
  }
  throw Error(fmt::format("--format '{}': expected one of {}", name, foreign_format_names()));
}

const char* foreign_format_name(ForeignFormat format) {
  for (const FormatName& f : kFormats) {
    if (f.format == format) return f.name;
  }
  return "unknown";
}

std::string foreign_format_names() {
  std::string s;
  for (const FormatName& f : kFormats) s += std::string(s.empty() ? "" : ", ") + f.name;
  return s;
}

std::vector<std::filesystem::path> expand_file_pattern(const std::string& pattern) {
  if (pattern.find_first_of("*?[") == std::string::npos) return {pattern};
  glob_t g{};
  const int rc = ::glob(pattern.c_str(), 0, nullptr, &g);
  std::vector<std::string> names;
  if (rc == 0) {
    for (std::size_t k = 0; k < g.gl_pathc; ++k) names.emplace_back(g.gl_pathv[k]);
  }
  globfree(&g);
  if (names.empty()) throw Error(fmt::format("'{}': no file matches the pattern", pattern));
  std::sort(names.begin(), names.end(), natural_less);
  return {names.begin(), names.end()};
}

void for_each_foreign_snapshot(const ForeignInput& input,
                               const std::function<void(Snapshot&&, const ForeignSnapshotInfo&)>& consume) {
  ForeignInput in = input;
  if (in.assembly.source.empty()) {
    in.assembly.source = is_esys(in.format) ? "esys" : in.format == ForeignFormat::mercury ? "mercurydpm"
                                                                                          : foreign_format_name(in.format);
  }
  if (in.format == ForeignFormat::csv && !in.csv_native_walls) {
    in.assembly.boundaries.bottom_walls.insert(-wall_id::bottom - 1);
    in.assembly.boundaries.top_walls.insert(-wall_id::top - 1);
  }
  if (in.assembly.shear_axis == in.assembly.normal_axis) {
    throw Error("the shear axis and the normal axis are the same: expected two different axes");
  }
  if (in.contact_files.empty()) throw Error("no contact file given (--contacts)");
  std::vector<ForeignParticles> frames = load_particles(in);
  if (const auto breaks = load_bonds(in, frames); breaks && in.on_bond_breaks) in.on_bond_breaks(*breaks);
  const std::vector<ForeignParticles>& particles = frames;
  if (is_esys(in.format) && !in.esys_steps) in.esys_steps = infer_esys_steps(in, particles);
  // One contact file in memory at a time: a long run's dumps need not fit together.
  for (const auto& file : in.contact_files) {
    for (const RawContacts& c : load_contact_file(in, file, particles)) {
      const ForeignParticles& p = match_particles(in, c, particles);
      ForeignSnapshotInfo info;
      info.contact_file = file;
      info.particle_file = p.file;
      info.particle_step = p.step;
      Snapshot s = readers::assemble_snapshot(p, c, in.assembly, &info.rows);
      consume(std::move(s), info);
    }
  }
}

void for_each_foreign_snapshot(
    const ForeignInput& input,
    const std::function<void(Snapshot&&, const std::filesystem::path& contact_file)>& consume) {
  for_each_foreign_snapshot(input, [&](Snapshot&& s, const ForeignSnapshotInfo& info) { consume(std::move(s), info.contact_file); });
}

void for_each_foreign_snapshot(const ForeignInput& input,
                               const std::function<void(Snapshot&&)>& consume) {
  for_each_foreign_snapshot(input, [&](Snapshot&& s, const ForeignSnapshotInfo&) { consume(std::move(s)); });
}

std::string input_rows_csv_header() {
  return "step,contact_file,particle_file,particle_step,rows,contacts,duplicates,boundary_boundary,zero_force,"
         "not_touching,not_touching_with_force_dropped,forces_flipped\n";
}

std::string input_rows_csv_line(std::int64_t step, const ForeignSnapshotInfo& info) {
  const auto quoted = [](const std::string& text) {
    std::string q = "\"";
    for (char ch : text) q += ch == '"' ? std::string("\"\"") : std::string(1, ch);
    return q + "\"";
  };
  const auto& r = info.rows;
  return fmt::format("{},{},{},{},{},{},{},{},{},{},{},{}\n", step, quoted(info.contact_file.string()),
                     quoted(info.particle_file), info.particle_step, r.rows, r.kept, r.duplicates,
                     r.boundary_boundary, r.zero_force, r.not_touching, r.not_touching_with_force,
                     r.flipped_orientation ? 1 : 0);
}

std::string input_rows_summary(const readers::AssemblyReport& t, std::size_t snapshots) {
  std::string s = fmt::format("input rows: {} in {} snapshot(s): {} contacts", t.rows, snapshots, t.kept);
  const auto add = [&](std::size_t count, const char* what) {
    if (count > 0) s += fmt::format(", {} {}", count, what);
  };
  add(t.zero_force, "zero-force (listed pairs that do not touch)");
  add(t.not_touching, "not touching (no force)");
  add(t.boundary_boundary, "boundary-boundary");
  add(t.duplicates, "duplicates");
  add(t.not_touching_with_force, "NOT TOUCHING BUT WITH A FORCE, dropped (--drop-untouching-forces)");
  if (t.flipped_orientation) s += "; forces turned to act on the first particle";
  return s;
}

std::vector<Snapshot> read_foreign(const ForeignInput& input) {
  std::vector<Snapshot> out;
  for_each_foreign_snapshot(input, [&](Snapshot&& s) { out.push_back(std::move(s)); });
  std::stable_sort(out.begin(), out.end(), [](const Snapshot& a, const Snapshot& b) {
    return a.step != b.step ? a.step < b.step : a.time_s < b.time_s;
  });
  return out;
}

}  // namespace gouge
