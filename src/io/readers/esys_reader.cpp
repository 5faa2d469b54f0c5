#include "io/readers/esys_reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <regex>
#include <fstream>
#include <set>
#include <unordered_map>

#include "core/error.h"
#include "io/readers/text_file.h"

namespace gouge::readers {
namespace {

namespace fs = std::filesystem;

// "snap_t=129000_1.txt" -> ("snap_t=129000", 1); no match: rank -1.
std::pair<std::string, int> split_checkpoint_name(const fs::path& p) {
  static const std::regex re(R"(^(.*_t=\d+)_(\d+)\.txt$)");
  std::smatch m;
  const std::string name = p.filename().string();
  if (std::regex_match(name, m, re)) return {m[1].str(), std::stoi(m[2].str())};
  return {name, -1};
}

std::string file_list(const std::vector<fs::path>& files) {
  std::string s;
  for (const auto& f : files) s += (s.empty() ? "" : ", ") + f.string();
  return s;
}

// Particle positions on a grid, for RAW2 matching modulo the periodic box.
class PositionIndex {
 public:
  PositionIndex(const ForeignParticles& p, const std::optional<Box>& box, double cell) : m_p(p), m_cell(cell) {
    if (box) m_box = *box;
    for (int a = 0; a < 3; ++a) {
      m_periodic[a] = box && box->periodic[a];
      if (m_periodic[a]) m_cells[a] = std::max<long>(1, static_cast<long>(std::floor(m_box.length()[a] / cell)));
    }
    for (std::size_t k = 0; k < p.size(); ++k) m_grid[pack(cell_of(p.position_m[k]))].push_back(k);
  }

  // The particle whose position matches x within tol[axis] on every axis (modulo the periodic
  // box) and whose radius matches r within r_tol; -1 if none, -2 if several.
  long find(const Vec3& x, const Vec3& tol, double r, double r_tol) const {
    long found = -1;
    const auto c = cell_of(x);
    // A periodic axis of 1 or 2 cells wraps onto itself: visit each of the 27 cells once.
    std::array<std::uint64_t, 27> visited{};
    std::size_t n_visited = 0;
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const std::uint64_t key = pack(wrap({c[0] + dx, c[1] + dy, c[2] + dz}));
          if (std::find(visited.begin(), visited.begin() + n_visited, key) != visited.begin() + n_visited) continue;
          visited[n_visited++] = key;
          auto it = m_grid.find(key);
          if (it == m_grid.end()) continue;
          for (std::size_t k : it->second) {
            if (std::fabs(m_p.radius_m[k] - r) > r_tol) continue;
            bool near = true;
            // + what the checkpoint's 9 printed digits may round away (relative 5e-9 at most)
            for (int a = 0; a < 3 && near; ++a)
              near = std::fabs(difference(m_p.position_m[k][a], x[a], a)) <= tol[a] + 1e-8 * std::fabs(m_p.position_m[k][a]);
            if (!near) continue;
            if (found >= 0) return -2;
            found = static_cast<long>(k);
          }
        }
    return found;
  }

 private:
  double difference(double a, double b, int axis) const {
    double d = a - b;
    if (m_periodic[axis]) {
      const double length = m_box.length()[axis];
      d -= length * std::nearbyint(d / length);
    }
    return d;
  }
  std::array<long, 3> cell_of(const Vec3& x) const {
    std::array<long, 3> c{};
    for (int a = 0; a < 3; ++a) {
      c[a] = m_periodic[a] ? static_cast<long>(std::floor((x[a] - m_box.lo[a]) / m_box.length()[a] * static_cast<double>(m_cells[a])))
                           : static_cast<long>(std::floor(x[a] / m_cell));
    }
    return wrap(c);
  }
  std::array<long, 3> wrap(std::array<long, 3> c) const {
    for (int a = 0; a < 3; ++a)
      if (m_periodic[a]) c[a] = ((c[a] % m_cells[a]) + m_cells[a]) % m_cells[a];
    return c;
  }
  static std::uint64_t pack(const std::array<long, 3>& c) {
    return (static_cast<std::uint64_t>(c[0] & 0x1fffff) << 42) |
           (static_cast<std::uint64_t>(c[1] & 0x1fffff) << 21) | static_cast<std::uint64_t>(c[2] & 0x1fffff);
  }
  const ForeignParticles& m_p;
  double m_cell;
  Box m_box;
  std::array<bool, 3> m_periodic{false, false, false};
  std::array<long, 3> m_cells{1, 1, 1};
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> m_grid;
};

// After the particles, TSubLattice::saveSnapShotData writes the bonded interaction groups:
// their number, then per group its type ("RotBonded", "Bonded", ...), its bond count and one
// line "id1 id2 tag" a bond (ParallelInteractionStorage_EB::saveSnapShotData,
// BondedInteractionCpData), then "TMIG <n>" and the meshes. The bonds listed are the intact
// ones. A bond between two workers' particles may be listed by both: kept once.
void read_bonded_groups(TextFile& file, ForeignParticles& out) {
  std::string_view line;
  if (!file.next_nonblank_line(line)) return;  // a file that stops after its particles: no bond groups
  const auto count_of = [&](std::string_view text, const char* what) {
    const auto t = split_whitespace(text);
    double x = 0.0;
    if (t.size() != 1 || !try_parse_double(t[0], x) || x < 0 || x != std::floor(x) || x > 1e15)
      file.fail(fmt::format("expected {} (one whole number) after the particles of an ESyS-Particle checkpoint "
                            "worker file, got '{}'", what, trim(text).substr(0, 60)));
    return static_cast<std::int64_t>(x);
  };
  const std::int64_t groups = count_of(line, "the number of bonded interaction groups");
  if (!out.bonds) out.bonds.emplace();
  out.bonds->from_file(file.name());
  std::set<std::pair<std::int64_t, std::int64_t>> listed;
  for (std::size_t k = 0; k < out.bonds->size(); ++k)
    listed.emplace(std::min(out.bonds->id_i[k], out.bonds->id_j[k]), std::max(out.bonds->id_i[k], out.bonds->id_j[k]));
  for (std::int64_t g = 0; g < groups; ++g) {
    if (!file.next_nonblank_line(line))
      file.fail(fmt::format("the file ends after {} of the {} bonded interaction groups it announces (truncated?)", g, groups));
    const auto type = split_whitespace(line);
    double number = 0.0;
    if (type.size() != 1 || try_parse_double(type[0], number))
      file.fail(fmt::format("expected the type of bonded interaction group {} of {} (e.g. 'RotBonded'), got '{}'",
                            g + 1, groups, trim(line).substr(0, 60)));
    const std::string type_name(type[0]);
    if (!file.next_nonblank_line(line))
      file.fail(fmt::format("the file ends before the bond count of the '{}' group (truncated?)", type_name));
    const std::int64_t bonds = count_of(line, "the number of bonds of the group");
    for (std::int64_t b = 0; b < bonds; ++b) {
      if (!file.next_nonblank_line(line))
        file.fail(fmt::format("the file ends after {} of the {} bonds of the '{}' group (truncated?)", b, bonds, type_name));
      const auto t = split_whitespace(line);
      if (t.size() < 3)
        file.fail(fmt::format("expected a bond 'id1 id2 tag' of the '{}' group ({} of {}), got {} value(s)", type_name,
                              b + 1, bonds, t.size()));
      const std::int64_t i = parse_int(t[0], file, 1, "id1"), j = parse_int(t[1], file, 2, "id2");
      parse_int(t[2], file, 3, "bond tag");
      if (listed.emplace(std::min(i, j), std::max(i, j)).second) out.bonds->add(i, j, file.line_number());
    }
  }
}

void read_worker_file(const fs::path& path, ForeignParticles& out) {
  TextFile file(path);
  std::string_view line;
  if (!file.next_nonblank_line(line)) file.fail("the file is empty: expected an ESyS-Particle checkpoint worker file");
  const auto first = split_whitespace(line);
  double count_d = 0.0;
  if (first.size() != 1 || !try_parse_double(first[0], count_d) || count_d < 0 || count_d != std::floor(count_d)) {
    file.fail(fmt::format("expected the number of particles (one whole number) on the first line of an "
                          "ESyS-Particle checkpoint worker file, got '{}'", trim(line).substr(0, 60)));
  }
  const auto count = static_cast<std::int64_t>(count_d);
  for (std::int64_t k = 0; k < count; ++k) {
    if (!file.next_line(line)) {
      file.fail(fmt::format("the file ends after {} of the {} particles its first line announces (truncated?)", k, count));
    }
    const auto t = split_whitespace(line);
    if (t.size() < 22) {
      file.fail(fmt::format("expected a particle line of at least 22 values (x y z radius id tag mass x0 y0 z0 "
                            "xold yold zold vx vy vz fx fy fz shift(3) ...), got {}", t.size()));
    }
    out.position_m.push_back({parse_double(t[0], file, 1, "x"), parse_double(t[1], file, 2, "y"),
                              parse_double(t[2], file, 3, "z")});
    out.radius_m.push_back(parse_double(t[3], file, 4, "radius"));
    out.id.push_back(parse_int(t[4], file, 5, "particle id"));
    out.type.push_back(static_cast<int>(parse_int(t[5], file, 6, "tag")));
    out.velocity_m_per_s.push_back({parse_double(t[13], file, 14, "vx"), parse_double(t[14], file, 15, "vy"),
                                    parse_double(t[15], file, 16, "vz")});
    out.force_n.push_back({parse_double(t[16], file, 17, "fx"), parse_double(t[17], file, 18, "fy"),
                           parse_double(t[18], file, 19, "fz")});
    // Rotational particles: ... shift(3) [inertia] quaternion(4) angular velocity(3) [flag]
    Vec3 w{};
    if (t.size() == 29 || t.size() == 31) {
      const std::size_t o = t.size() == 29 ? 26 : 27;
      w = {parse_double(t[o], file, o + 1, "wx"), parse_double(t[o + 1], file, o + 2, "wy"),
           parse_double(t[o + 2], file, o + 3, "wz")};
    }
    out.angular_velocity_rad_per_s.push_back(w);
    out.line.push_back(file.line_number());
  }
  read_bonded_groups(file, out);
}

}  // namespace

double printed_half_unit(std::string_view token) {
  token = trim(token);
  std::size_t e = token.find_first_of("eE");
  const std::string_view mantissa = token.substr(0, e);
  long exponent = 0;
  if (e != std::string_view::npos) {
    double x = 0.0;
    if (try_parse_double(token.substr(e + 1), x)) exponent = static_cast<long>(x);
  }
  const std::size_t dot = mantissa.find('.');
  const long decimals = dot == std::string_view::npos ? 0 : static_cast<long>(mantissa.size() - dot - 1);
  return 0.5 * std::pow(10.0, static_cast<double>(exponent - decimals));
}

std::int64_t esys_checkpoint_step(const fs::path& path) {
  static const std::regex re(R"(t=(\d+))");
  std::smatch m;
  const std::string name = path.filename().string();
  if (std::regex_search(name, m, re)) return std::stoll(m[1].str());
  return -1;
}

bool is_esys_master_file(const fs::path& path) {
  // Only the first line: worker files are large, and this is asked of every file given.
  std::ifstream in(path);
  if (!in) throw Error(fmt::format("{}: cannot open the file for reading", path.string()));
  std::string line;
  while (std::getline(in, line) && trim(line).empty()) {
  }
  const auto t = split_whitespace(line);
  double version = 0.0;
  return t.size() == 2 && t[0] == "V" && try_parse_double(t[1], version);
}

EsysCheckpointHeader read_esys_master(const fs::path& path) {
  TextFile file(path);
  EsysCheckpointHeader h;
  h.file = file.name();
  std::string_view line;
  const auto number_line = [&](const char* what) {
    if (!file.next_nonblank_line(line)) file.fail(fmt::format("the master file ends before {}", what));
    const auto t = split_whitespace(line);
    double x = 0.0;
    if (t.size() != 1 || !try_parse_double(t[0], x))
      file.fail(fmt::format("expected {} (one number) in an ESyS-Particle checkpoint master file, got '{}'", what,
                            trim(line).substr(0, 60)));
    return x;
  };
  if (!file.next_nonblank_line(line) || split_whitespace(line).empty() || split_whitespace(line)[0] != "V")
    file.fail("expected 'V <version>' on the first line of an ESyS-Particle checkpoint master file");
  h.total_steps = static_cast<std::int64_t>(number_line("the total number of time steps"));
  h.timestep_s = number_line("the time step");
  h.step = static_cast<std::int64_t>(number_line("the time step number of the checkpoint"));
  if (!file.next_nonblank_line(line)) file.fail("the master file ends before the version string");
  h.code_version = std::string(trim(line));
  bool have_box = false, have_periodic = false;
  std::string_view last;
  while (file.next_nonblank_line(line)) {
    const auto t = split_whitespace(line);
    if (t[0] == "BoundingBox") {
      if (t.size() != 7) file.fail(fmt::format("expected 'BoundingBox xlo ylo zlo xhi yhi zhi' (6 numbers), got {}", t.size() - 1));
      for (int a = 0; a < 3; ++a) {
        h.box.lo[a] = parse_double(t[1 + a], file, 2 + a, "box lower corner");
        h.box.hi[a] = parse_double(t[4 + a], file, 5 + a, "box upper corner");
      }
      have_box = true;
    } else if (t[0] == "PeriodicBoundaries") {
      if (t.size() != 4) file.fail(fmt::format("expected 'PeriodicBoundaries px py pz' (3 flags), got {}", t.size() - 1));
      for (int a = 0; a < 3; ++a) h.box.periodic[a] = parse_int(t[1 + a], file, 2 + a, "periodic flag") != 0;
      have_periodic = true;
    } else if (t[0] == "Dimension") {
      if (t.size() != 2 || t[1] != "3D") file.fail(fmt::format("expected 'Dimension 3D' (gouge reads 3D runs), got '{}'", trim(line)));
    } else {
      last = line;
    }
  }
  if (!have_box) file.fail("the master file has no 'BoundingBox' line");
  if (!have_periodic) file.fail("the master file has no 'PeriodicBoundaries' line");
  for (int a = 0; a < 3; ++a)
    if (h.box.periodic[a] && !(h.box.hi[a] > h.box.lo[a]))
      file.fail(fmt::format("axis {} is periodic but the BoundingBox has no extent along it", "xyz"[a]));
  for (auto name : split_whitespace(last)) h.worker_files.push_back(path.parent_path() / std::string(name));
  if (h.worker_files.empty()) file.fail("the master file names no worker files (expected them on its last line)");
  return h;
}

ForeignParticles read_esys_checkpoint(const std::vector<fs::path>& files) {
  if (files.empty()) throw Error("ESyS-Particle checkpoint: no files given");
  std::vector<fs::path> masters, workers;
  for (const auto& f : files) (is_esys_master_file(f) ? masters : workers).push_back(f);
  if (masters.empty()) {
    // Worker files alone: the master beside them holds the box and the periodic axes.
    const auto [prefix, rank] = split_checkpoint_name(workers.front());
    if (rank >= 1) {
      const fs::path beside = workers.front().parent_path() / (prefix + "_0.txt");
      if (fs::exists(beside) && is_esys_master_file(beside)) masters.push_back(beside);
    }
  }
  if (masters.size() > 1) throw Error(fmt::format("several checkpoint master files for one time step: {}", file_list(masters)));
  ForeignParticles out;
  std::vector<fs::path> to_read;
  const auto key = [](const fs::path& p) { return fs::weakly_canonical(p).string(); };
  if (!masters.empty()) {
    const EsysCheckpointHeader h = read_esys_master(masters.front());
    std::set<std::string> listed;
    for (const auto& w : h.worker_files) listed.insert(key(w));
    for (const auto& w : workers)
      if (!listed.count(key(w)))
        throw Error(fmt::format("{}: this worker file is not one of those the master file {} names ({})", w.string(),
                                h.file, file_list(h.worker_files)));
    to_read = h.worker_files;
    out.file = h.file;
    out.step = h.step;
    out.time_s = static_cast<double>(h.step) * h.timestep_s;
    out.box = h.box;
  } else {
    to_read = workers;
    out.file = workers.front().string();
    out.step = esys_checkpoint_step(workers.front());
  }
  for (const auto& w : to_read) {
    if (!fs::exists(w)) {
      throw Error(fmt::format("{}: the worker file {} that the master file names does not exist", out.file, w.string()));
    }
    read_worker_file(w, out);
  }
  if (out.size() == 0) {
    throw Error(fmt::format("{}: the checkpoint holds no particles (files read: {})", out.file, file_list(to_read)));
  }
  out.build_index();
  return out;
}

RawContacts read_esys_field(const fs::path& path, EsysFieldFormat format, const ForeignParticles* particles,
                            const std::optional<Box>& box, double position_tolerance_m) {
  TextFile file(path);
  RawContacts raw;
  raw.file = file.name();
  raw.orientation = ForceOrientation::by_repulsion;
  raw.zero_force_is_no_contact = true;
  const std::size_t base = format == EsysFieldFormat::raw_with_id ? 5 : 11;
  const char* layout = format == EsysFieldFormat::raw_with_id
                           ? "id1 id2 ipx ipy ipz v (or vx vy vz)"
                           : format == EsysFieldFormat::raw_with_pos_id
                                 ? "id1 id2 p1x p1y p1z p2x p2y p2z ipx ipy ipz v (or vx vy vz)"
                                 : "p1x p1y p1z r1 p2x p2y p2z r2 ipx ipy ipz v (or vx vy vz)";
  std::unique_ptr<PositionIndex> index;
  if (format == EsysFieldFormat::raw2) {
    if (!particles) throw Error(fmt::format("{}: RAW2 has no particle ids: give the checkpoint files as particles", raw.file));
    double rmax = 0.0;
    for (double r : particles->radius_m) rmax = std::max(rmax, r);
    index = std::make_unique<PositionIndex>(*particles, box, std::max(rmax, 4 * position_tolerance_m));
  }
  std::size_t width = 0;
  std::string_view line;
  CutRowCheck cut_rows;
  while (file.next_line(line)) {
    if (trim(line).empty()) continue;
    cut_rows.check(file, line);
    const auto t = split_whitespace(line);
    if (width == 0) {
      width = t.size();
      if (width != base + 1 && width != base + 3) {
        file.fail(fmt::format("expected {} or {} values ({}), got {}", base + 1, base + 3, layout, width));
      }
    }
    if (t.size() != width) {
      file.fail(fmt::format("expected {} values like the first line ({}), got {}", width, layout, t.size()));
    }
    std::vector<double> v(t.size());
    for (std::size_t c = 0; c < t.size(); ++c) v[c] = parse_double(t[c], file, c + 1, "value");
    RawContact c;
    c.line = file.line_number();
    if (format == EsysFieldFormat::raw2) {
      std::int64_t ids[2];
      for (int p = 0; p < 2; ++p) {
        const std::size_t o = 4 * static_cast<std::size_t>(p);
        const Vec3 x{v[o], v[o + 1], v[o + 2]};
        // The field saver prints fewer digits than the checkpoint: match within what its
        // printing may round away (the index adds the checkpoint's share).
        Vec3 tol;
        for (int a = 0; a < 3; ++a) {
          tol[a] = position_tolerance_m > 0.0 ? position_tolerance_m
                                               : 1.01 * printed_half_unit(t[o + static_cast<std::size_t>(a)]);
        }
        const double r_tol = position_tolerance_m > 0.0 ? position_tolerance_m
                                                        : 1.01 * printed_half_unit(t[o + 3]) + 1e-8 * std::fabs(v[o + 3]);
        const long k = index->find(x, tol, v[o + 3], r_tol);
        if (k == -1) {
          file.fail(fmt::format("particle {} of the row: no particle of {} is at ({}, {}, {}) with radius {} "
                                "(modulo the periodic box, within the printed digits): is it the checkpoint "
                                "of the same time step?{}",
                                p + 1, particles->file, t[o], t[o + 1], t[o + 2], t[o + 3],
                                box ? "" : " (no box is known: give the checkpoint master file or --box/--periodic)"));
        }
        if (k == -2) file.fail(fmt::format("several particles match ({}, {}, {}) within the printed digits", t[o], t[o + 1], t[o + 2]));
        ids[p] = particles->id[static_cast<std::size_t>(k)];
      }
      c.id_i = ids[0];
      c.id_j = ids[1];
    } else {
      c.id_i = integral_value(v[0], file, c.line, 1, "id1");
      c.id_j = integral_value(v[1], file, c.line, 2, "id2");
    }
    const std::size_t ip = base - 3;
    c.contact_point = Vec3{v[ip], v[ip + 1], v[ip + 2]};
    if (width == base + 3) c.force_total = Vec3{v[base], v[base + 1], v[base + 2]};
    else c.normal_force_magnitude = v[base];
    raw.rows.push_back(c);
  }
  return raw;
}

}  // namespace gouge::readers
