#include "io/vtk/vtk_writer.h"

#include <cmath>

#include <bit>
#include <fstream>
#include <unordered_map>

#include <fmt/format.h>

#include "core/atomic_file.h"
#include "core/error.h"
#include "io/vtk/base64.h"

namespace gouge::vtk {

namespace {

static_assert(std::endian::native == std::endian::little, "the files say LittleEndian");

template <typename T> constexpr const char* vtk_type();
template <> constexpr const char* vtk_type<double>() { return "Float64"; }
template <> constexpr const char* vtk_type<float>() { return "Float32"; }
template <> constexpr const char* vtk_type<std::int64_t>() { return "Int64"; }
template <> constexpr const char* vtk_type<std::int32_t>() { return "Int32"; }
template <> constexpr const char* vtk_type<std::uint8_t>() { return "UInt8"; }

// One <DataArray format="binary">: a UInt64 byte count, then the values, each base64 encoded on
// its own (as VTK's own writer does for uncompressed inline data).
template <typename T>
void data_array(std::string& out, const std::string& name, const std::vector<T>& values,
                int components = 1) {
  out += fmt::format("        <DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" "
                     "format=\"binary\">\n          ", vtk_type<T>(), name, components);
  const std::uint64_t bytes = values.size() * sizeof(T);
  append_base64(out, &bytes, sizeof bytes);
  append_base64(out, values.data(), bytes);
  out += "\n        </DataArray>\n";
}

std::vector<double> flat(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec3& p : v) { out.push_back(p.x); out.push_back(p.y); out.push_back(p.z); }
  return out;
}

std::string header(std::size_t points, const char* cell_kind, std::size_t cells) {
  return fmt::format(
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n  <PolyData>\n"
      "    <Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"{}\" "
      "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n",
      points, std::string(cell_kind) == "Verts" ? cells : 0,
      std::string(cell_kind) == "Lines" ? cells : 0);
}

void cells(std::string& out, const char* kind, std::size_t count, std::int64_t per_cell) {
  std::vector<std::int64_t> connectivity(count * per_cell), offsets(count);
  for (std::size_t k = 0; k < connectivity.size(); ++k) connectivity[k] = std::int64_t(k);
  for (std::size_t k = 0; k < count; ++k) offsets[k] = std::int64_t(k + 1) * per_cell;
  out += fmt::format("      <{}>\n", kind);
  data_array(out, "connectivity", connectivity);
  data_array(out, "offsets", offsets);
  out += fmt::format("      </{}>\n", kind);
}

const char* footer = "    </Piece>\n  </PolyData>\n</VTKFile>\n";

std::string xml_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else out += c;
  }
  return out;
}

}  // namespace

TimeAxis parse_time_axis(const std::string& name) {
  if (name == "strain") return TimeAxis::shear_strain;
  if (name == "step") return TimeAxis::step;
  if (name == "time") return TimeAxis::time_s;
  throw Error("time axis '" + name + "': expected 'strain', 'step' or 'time'");
}

double time_value(const Snapshot& s, TimeAxis axis) {
  switch (axis) {
    case TimeAxis::shear_strain: return std::isfinite(s.shear_strain) ? s.shear_strain : double(s.step);  // (unknown: by step)
    case TimeAxis::step: return double(s.step);
    case TimeAxis::time_s: return s.time_s;
  }
  return 0.0;
}

void write_particles_vtp(const std::filesystem::path& path, const Snapshot& s) {
  const auto& p = s.particles;
  std::string out = header(p.size(), "Verts", p.size());
  out += "      <Points>\n";
  data_array(out, "position", flat(p.position_m), 3);
  out += "      </Points>\n      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
  data_array(out, "radius", p.radius_m);
  data_array(out, "velocity", flat(p.velocity_m_per_s), 3);
  data_array(out, "angular_velocity", flat(p.angular_velocity_rad_per_s), 3);
  std::vector<std::uint8_t> role(p.size());
  for (std::size_t k = 0; k < p.size(); ++k) role[k] = std::uint8_t(p.role[k]);
  data_array(out, "role", role);
  data_array(out, "id", p.id);
  out += "      </PointData>\n";
  cells(out, "Verts", p.size(), 1);
  out += footer;
  write_text_atomically(path, out);
}

void write_contacts_vtp(const std::filesystem::path& path, const Snapshot& s,
                        const std::vector<std::int32_t>& cluster_label, double min_force_n) {
  const auto& c = s.contacts;
  if (!cluster_label.empty() && cluster_label.size() != c.size())
    throw Error(fmt::format("{}: {} cluster labels for {} contacts", path.string(),
                            cluster_label.size(), c.size()));
  std::unordered_map<std::int64_t, std::size_t> index_of;
  index_of.reserve(s.particles.size());
  for (std::size_t k = 0; k < s.particles.size(); ++k) index_of[s.particles.id[k]] = k;

  std::vector<Vec3> points, force, fn, ft;
  std::vector<double> magnitude, overlap;
  std::vector<std::int64_t> id_i, id_j;
  std::vector<std::int32_t> label;
  for (std::size_t k = 0; k < c.size(); ++k) {
    const Vec3 f = c.force_normal_n[k] + c.force_tangential_n[k];
    if (norm(f) < min_force_n) continue;
    const auto a = index_of.find(c.id_i[k]);
    if (a == index_of.end())
      throw Error(fmt::format("snapshot step {}: contact {} names particle id {}, which is not there",
                              s.step, k, c.id_i[k]));
    const Vec3 xi = s.particles.position_m[a->second];
    points.push_back(xi);
    // A wall's branch reaches i's mirror image: the line stops at the wall.
    points.push_back(xi + (is_wall(c.id_j[k]) ? 0.5 : 1.0) * c.branch_m[k]);
    force.push_back(f);
    fn.push_back(c.force_normal_n[k]);
    ft.push_back(c.force_tangential_n[k]);
    magnitude.push_back(norm(f));
    overlap.push_back(c.overlap_m[k]);
    id_i.push_back(c.id_i[k]);
    id_j.push_back(c.id_j[k]);
    if (!cluster_label.empty()) label.push_back(cluster_label[k]);
  }
  const std::size_t lines = magnitude.size();
  std::string out = header(points.size(), "Lines", lines);
  out += "      <Points>\n";
  data_array(out, "position", flat(points), 3);
  out += "      </Points>\n      <CellData Scalars=\"force_magnitude\" Vectors=\"force\">\n";
  data_array(out, "force", flat(force), 3);
  data_array(out, "force_magnitude", magnitude);
  data_array(out, "force_normal", flat(fn), 3);
  data_array(out, "force_tangential", flat(ft), 3);
  data_array(out, "overlap", overlap);
  data_array(out, "id_i", id_i);
  data_array(out, "id_j", id_j);
  if (!cluster_label.empty()) data_array(out, "cluster_at_F_c", label);
  out += "      </CellData>\n";
  cells(out, "Lines", lines, 2);
  out += footer;
  write_text_atomically(path, out);
}

void write_pvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries) {
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n  <Collection>\n";
  for (const auto& e : entries)
    out += fmt::format("    <DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" file=\"{}\"/>\n",
                       e.time, xml_escape(e.file));
  out += "  </Collection>\n</VTKFile>\n";
  write_text_atomically(path, out);
}

SeriesWriter::SeriesWriter(std::filesystem::path folder, TimeAxis axis, bool contacts)
    : m_folder(std::move(folder)), m_axis(axis), m_contacts(contacts) {
  std::filesystem::create_directories(m_folder);
}

void SeriesWriter::write(const Snapshot& s, const std::vector<std::int32_t>& cluster_label,
                         double min_force_n) {
  const double t = time_value(s, m_axis);
  const std::string particles = fmt::format("particles_{:012d}.vtp", s.step);
  write_particles_vtp(m_folder / particles, s);
  m_particles.push_back({t, particles});
  write_pvd(m_folder / "particles.pvd", m_particles);
  if (m_contacts) {
    const std::string contacts = fmt::format("contacts_{:012d}.vtp", s.step);
    write_contacts_vtp(m_folder / contacts, s, cluster_label, min_force_n);
    m_contact_files.push_back({t, contacts});
    write_pvd(m_folder / "contacts.pvd", m_contact_files);
  }
}

void SeriesWriter::add_existing(const Snapshot& s) {
  const double t = time_value(s, m_axis);
  m_particles.push_back({t, fmt::format("particles_{:012d}.vtp", s.step)});
  if (m_contacts) m_contact_files.push_back({t, fmt::format("contacts_{:012d}.vtp", s.step)});
}

}  // namespace gouge::vtk
