#include "io/readers/foreign_particles.h"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <regex>

#include "core/error.h"
#include "io/readers/lammps_dump.h"
#include "io/readers/text_file.h"

namespace gouge::readers {

void ForeignParticles::build_index() {
  index_of_id.clear();
  index_of_id.reserve(id.size());
  for (std::size_t k = 0; k < id.size(); ++k) {
    const std::size_t where = k < line.size() ? line[k] : 0;
    if (!index_of_id.emplace(id[k], k).second) {
      throw Error(fmt::format("{}:{}: particle id {} appears twice", file, where, id[k]));
    }
    if (!(radius_m[k] > 0.0)) {
      throw Error(fmt::format("{}:{}: particle {} has radius {}: expected a positive radius", file,
                              where, id[k], radius_m[k]));
    }
  }
}

namespace {

bool is_section_keyword(std::string_view line) {
  auto t = trim(line);
  return !t.empty() && std::isalpha(static_cast<unsigned char>(t[0]));
}

std::string_view strip_comment(std::string_view line) {
  auto hash = line.find('#');
  return hash == std::string_view::npos ? line : line.substr(0, hash);
}

}  // namespace

ForeignParticles read_lammps_data_file(const std::filesystem::path& path) {
  TextFile file(path);
  ForeignParticles out;
  out.file = file.name();
  Box box;
  box.periodic = {false, false, false};  // a data file does not say; the caller decides
  std::int64_t natoms = -1;
  std::string_view line;
  if (!file.next_line(line)) file.fail("the file is empty: expected a LAMMPS data file");
  {
    static const std::regex step_re(R"(timestep\s*=\s*(\d+))");
    std::match_results<std::string_view::const_iterator> m;
    if (std::regex_search(line.begin(), line.end(), m, step_re)) out.step = std::stoll(m[1].str());
  }
  // Header: counts and box, up to the first section keyword.
  bool have_box[3] = {false, false, false};
  while (file.next_line(line)) {
    auto body = trim(strip_comment(line));
    if (body.empty()) continue;
    if (is_section_keyword(body)) {
      file.unread_line();
      break;
    }
    auto t = split_whitespace(body);
    if (t.size() == 2 && t[1] == "atoms") natoms = parse_int(t[0], file, 1, "number of atoms");
    if (t.size() == 4 && (t[2] == "xlo" || t[2] == "ylo" || t[2] == "zlo")) {
      const int k = t[2][0] - 'x';
      box.lo[k] = parse_double(t[0], file, 1, "box lo");
      box.hi[k] = parse_double(t[1], file, 2, "box hi");
      have_box[k] = true;
    }
    if (t.size() == 6 && t[3] == "xy") {
      file.fail("a triclinic box (xy xz yz) is not supported: gouge needs an orthogonal box");
    }
  }
  if (natoms < 0) file.fail("the header has no 'N atoms' line: expected a LAMMPS data file");
  for (int k = 0; k < 3; ++k) {
    if (!have_box[k]) file.fail(fmt::format("the header has no '{}lo {}hi' line", "xyz"[k], "xyz"[k]));
  }
  out.box = box;
  bool have_atoms = false;
  std::map<std::int64_t, std::size_t> velocity_rows;
  while (file.next_nonblank_line(line)) {
    auto body = trim(line);
    if (!is_section_keyword(body)) file.fail(fmt::format("expected a section name (Atoms, Velocities, ...), got '{}'", body.substr(0, 40)));
    auto words = split_whitespace(strip_comment(body));
    std::string section = words.empty() ? "" : std::string(words[0]);
    std::string style;
    if (auto hash = body.find('#'); hash != std::string_view::npos) style = std::string(trim(body.substr(hash + 1)));
    const std::size_t section_line = file.line_number();
    // Section rows run until the next section keyword or the end.
    std::vector<std::pair<std::size_t, std::vector<std::string_view>>> rows;
    while (file.next_line(line)) {
      auto b = trim(strip_comment(line));
      if (b.empty()) continue;
      if (is_section_keyword(b)) {
        file.unread_line();
        break;
      }
      rows.emplace_back(file.line_number(), split_whitespace(b));
    }
    if (section == "Atoms") {
      if (!style.empty() && style != "sphere" && style != "granular" && style != "bpm/sphere") {
        file.fail_at(section_line, fmt::format("Atoms section of style '{}': expected atom style "
                                               "sphere or granular (id type diameter density x y z) or "
                                               "bpm/sphere (id type molecule diameter density x y z)",
                                               style));
      }
      // bpm/sphere (LAMMPS BPM package) has a molecule id after the type.
      const std::size_t shift = style == "bpm/sphere" ? 1 : 0;
      if (static_cast<std::int64_t>(rows.size()) != natoms) {
        file.fail_at(rows.empty() ? section_line : rows.back().first,
                     fmt::format("the Atoms section has {} rows, the header says {} atoms "
                                 "(truncated file?)", rows.size(), natoms));
      }
      for (auto& row : rows) {
        // (named references, not a structured binding: clang 14, which builds the fuzz
        // targets, cannot capture a binding in the lambda below)
        const std::size_t lineno = row.first;
        const auto& t = row.second;
        if (t.size() != 7 + shift && t.size() != 10 + shift) {
          file.fail_at(lineno, shift ? fmt::format("Atoms (bpm/sphere): expected 8 or 11 values (id type molecule "
                                                   "diameter density x y z [ix iy iz]), got {}", t.size())
                                     : fmt::format("Atoms (sphere): expected 7 or 10 values (id type "
                                                   "diameter density x y z [ix iy iz]), got {}", t.size()));
        }
        auto num = [&](std::size_t c, const char* what) {
          double v = 0.0;
          if (!try_parse_double(t[c], v) || !std::isfinite(v)) {
            file.fail_at(lineno, fmt::format("column {} ({}): expected a finite number, got '{}'",
                                             c + 1, what, t[c]));
          }
          return v;
        };
        out.id.push_back(integral_value(num(0, "id"), file, lineno, 1, "id"));
        out.type.push_back(static_cast<int>(integral_value(num(1, "type"), file, lineno, 2, "type")));
        out.radius_m.push_back(0.5 * num(2 + shift, "diameter"));
        num(3 + shift, "density");
        out.position_m.push_back({num(4 + shift, "x"), num(5 + shift, "y"), num(6 + shift, "z")});
        out.line.push_back(lineno);
      }
      have_atoms = true;
    } else if (section == "Velocities") {
      if (!have_atoms) file.fail_at(section_line, "Velocities came before Atoms");
      out.velocity_m_per_s.assign(out.id.size(), Vec3{});
      out.angular_velocity_rad_per_s.assign(out.id.size(), Vec3{});
      std::unordered_map<std::int64_t, std::size_t> index;
      for (std::size_t k = 0; k < out.id.size(); ++k) index[out.id[k]] = k;
      for (auto& row : rows) {
        // (named references, not a structured binding: clang 14, which builds the fuzz
        // targets, cannot capture a binding in the lambda below)
        const std::size_t lineno = row.first;
        const auto& t = row.second;
        if (t.size() != 7) {
          file.fail_at(lineno, fmt::format("Velocities (sphere): expected 7 values (id vx vy vz "
                                           "wx wy wz), got {}", t.size()));
        }
        double v[7];
        for (int c = 0; c < 7; ++c) {
          if (!try_parse_double(t[c], v[c]) || !std::isfinite(v[c])) {
            file.fail_at(lineno, fmt::format("column {}: expected a finite number, got '{}'", c + 1, t[c]));
          }
        }
        const std::int64_t pid = integral_value(v[0], file, lineno, 1, "id");
        auto it = index.find(pid);
        if (it == index.end()) file.fail_at(lineno, fmt::format("Velocities: unknown atom id {}", pid));
        out.velocity_m_per_s[it->second] = {v[1], v[2], v[3]};
        out.angular_velocity_rad_per_s[it->second] = {v[4], v[5], v[6]};
      }
    } else if (section == "Bonds") {
      // bond-id type atom1 atom2; a broken bond of the BPM package has type 0 (not intact)
      if (!out.bonds) out.bonds.emplace();
      out.bonds->from_file(file.name());
      for (auto& row : rows) {
        const std::size_t lineno = row.first;
        const auto& t = row.second;
        if (t.size() != 4)
          file.fail_at(lineno, fmt::format("Bonds: expected 4 values (bond-id type atom1 atom2), got {}", t.size()));
        std::int64_t v[4];
        for (std::size_t c = 0; c < 4; ++c) {
          double x = 0.0;
          if (!try_parse_double(t[c], x)) file.fail_at(lineno, fmt::format("Bonds: column {}: expected a whole number, got '{}'", c + 1, t[c]));
          v[c] = integral_value(x, file, lineno, c + 1, c == 1 ? "bond type" : c == 0 ? "bond id" : "atom id");
        }
        if (v[1] > 0) out.bonds->add(v[2], v[3], lineno);
      }
    }
    // Other sections (Masses, Pair Coeffs, ...) carry nothing gouge needs.
  }
  if (!have_atoms) throw Error(fmt::format("{}: no Atoms section: expected a LAMMPS data file", out.file));
  if (out.velocity_m_per_s.empty()) {
    out.velocity_m_per_s.assign(out.id.size(), Vec3{});
    out.angular_velocity_rad_per_s.assign(out.id.size(), Vec3{});
  }
  out.build_index();
  return out;
}

std::vector<ForeignParticles> read_lammps_atom_dump(const std::filesystem::path& path) {
  auto frames = read_lammps_dump(path);
  std::vector<ForeignParticles> out;
  for (const DumpFrame& f : frames) {
    std::map<std::string, std::size_t> col;
    for (std::size_t c = 0; c < f.columns.size(); ++c) col[f.columns[c]] = c;
    auto has = [&](const char* name) { return col.count(name) > 0; };
    auto need = [&](std::initializer_list<const char*> names, const char* what) -> std::size_t {
      for (const char* n : names) {
        if (has(n)) return col[n];
      }
      throw Error(fmt::format("{}:{}: the ITEM: {} header has no {} column (expected one of "
                              "the dump custom names: {})", f.file, f.header_line, f.label, what,
                              fmt::join(names, ", ")));
    };
    const std::size_t cid = need({"id"}, "particle id");
    int position_kind = 0;  // 0 wrapped, 1 unwrapped, 2 scaled, 3 scaled unwrapped
    std::size_t cx = 0;
    if (has("x")) cx = col["x"];
    else if (has("xu")) { cx = col["xu"]; position_kind = 1; }
    else if (has("xs")) { cx = col["xs"]; position_kind = 2; }
    else if (has("xsu")) { cx = col["xsu"]; position_kind = 3; }
    else need({"x", "xu", "xs", "xsu"}, "x position");
    const char* ynames[] = {"y", "yu", "ys", "ysu"};
    const char* znames[] = {"z", "zu", "zs", "zsu"};
    const std::size_t cy = need({ynames[position_kind]}, "y position");
    const std::size_t cz = need({znames[position_kind]}, "z position");
    std::size_t crad = 0;
    double radius_scale = 1.0;
    if (has("radius")) crad = col["radius"];
    else if (has("diameter")) { crad = col["diameter"]; radius_scale = 0.5; }
    else need({"radius", "diameter"}, "radius");
    const bool has_type = has("type");
    const bool has_v = has("vx") && has("vy") && has("vz");
    const bool has_w = has("omegax") && has("omegay") && has("omegaz");
    const bool has_w2 = has("wx") && has("wy") && has("wz");
    const bool has_f = has("fx") && has("fy") && has("fz");

    ForeignParticles p;
    p.file = f.file;
    p.step = f.step;
    p.time_s = f.time_s;
    p.box = f.box;
    const Vec3 len = f.box.length();
    for (std::size_t r = 0; r < f.rows(); ++r) {
      const double idv = f.at(r, cid);
      if (std::fabs(idv - std::nearbyint(idv)) > 1e-9) {
        throw Error(fmt::format("{}:{}: column {} (id): expected an integer, got {}", f.file,
                                f.row_lines[r], cid + 1, idv));
      }
      p.id.push_back(static_cast<std::int64_t>(std::nearbyint(idv)));
      p.type.push_back(has_type ? static_cast<int>(std::nearbyint(f.at(r, col["type"]))) : 1);
      p.radius_m.push_back(radius_scale * f.at(r, crad));
      Vec3 x{f.at(r, cx), f.at(r, cy), f.at(r, cz)};
      if (position_kind >= 2) {
        for (int k = 0; k < 3; ++k) x[k] = f.box.lo[k] + x[k] * len[k];
      }
      if (position_kind == 1 || position_kind == 3) {  // wrap unwrapped positions into the box
        for (int k = 0; k < 3; ++k) {
          if (f.box.periodic[k]) x[k] -= len[k] * std::floor((x[k] - f.box.lo[k]) / len[k]);
        }
      }
      p.position_m.push_back(x);
      p.velocity_m_per_s.push_back(has_v ? Vec3{f.at(r, col["vx"]), f.at(r, col["vy"]), f.at(r, col["vz"])} : Vec3{});
      Vec3 w{};
      if (has_w) w = {f.at(r, col["omegax"]), f.at(r, col["omegay"]), f.at(r, col["omegaz"])};
      else if (has_w2) w = {f.at(r, col["wx"]), f.at(r, col["wy"]), f.at(r, col["wz"])};
      p.angular_velocity_rad_per_s.push_back(w);
      if (has_f) p.force_n.push_back({f.at(r, col["fx"]), f.at(r, col["fy"]), f.at(r, col["fz"])});
      p.line.push_back(f.row_lines[r]);
    }
    p.build_index();
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace gouge::readers
