#include "io/snapshot_hdf5.h"

#include <algorithm>
#include <string>

#include "core/error.h"
#include "io/hdf5_file.h"

namespace gouge {

namespace {

std::vector<std::uint8_t> periodic_flags(const Box& box) {
  return {std::uint8_t(box.periodic[0]), std::uint8_t(box.periodic[1]),
          std::uint8_t(box.periodic[2])};
}

Vec3 read_corner(const h5::Location& box, const std::string& name) {
  const auto v = box.read_doubles(name);
  if (v.size() != 3) box.fail("dataset '" + name + "' has " + std::to_string(v.size()) +
                              " values, expected 3");
  return {v[0], v[1], v[2]};
}

template <typename T>
void expect_rows(const h5::Location& loc, const std::string& name, const std::vector<T>& v,
                 std::size_t rows, const std::string& reference) {
  if (v.size() != rows)
    loc.fail("dataset '" + name + "' has " + std::to_string(v.size()) + " rows, but '" +
             reference + "' has " + std::to_string(rows));
}

int read_axis(const h5::Location& root, const std::string& name, int fallback) {
  if (!root.has_attribute(name)) return fallback;
  const std::int64_t axis = root.int64_attribute(name);
  if (axis < 0 || axis > 2)
    root.fail("attribute '" + name + "' is " + std::to_string(axis) +
              ", expected 0 (x), 1 (y) or 2 (z)");
  return int(axis);
}

}  // namespace

void write_snapshot_hdf5(const std::filesystem::path& path, const Snapshot& s) {
  h5::write_file(path, [&](const h5::Location& root) {
    root.set_attribute("format", std::string("gouge-snapshot"));
    root.set_attribute("format_version", snapshot_format_version);
    root.set_attribute("step", std::int64_t(s.step));
    root.set_attribute("time_s", s.time_s);
    root.set_attribute("shear_strain", s.shear_strain);
    root.set_attribute("source", s.source);
    root.set_attribute("shear_axis", std::int64_t(s.shear_axis));
    root.set_attribute("normal_axis", std::int64_t(s.normal_axis));
    root.set_attribute("units", std::string("SI"));

    const h5::Location box = root.create_group("box");
    box.write("lo", std::vector<double>{s.box.lo.x, s.box.lo.y, s.box.lo.z});
    box.write("hi", std::vector<double>{s.box.hi.x, s.box.hi.y, s.box.hi.z});
    box.write("periodic", periodic_flags(s.box));

    const auto& p = s.particles;
    const h5::Location particles = root.create_group("particles");
    particles.write("id", p.id);
    particles.write("radius", p.radius_m);
    particles.write("position", p.position_m);
    particles.write("velocity", p.velocity_m_per_s);
    particles.write("angular_velocity", p.angular_velocity_rad_per_s);
    std::vector<std::uint8_t> role(p.role.size());
    for (std::size_t k = 0; k < role.size(); ++k) role[k] = std::uint8_t(p.role[k]);
    particles.write("role", role);

    const auto& c = s.contacts;
    const h5::Location contacts = root.create_group("contacts");
    contacts.write("id_i", c.id_i);
    contacts.write("id_j", c.id_j);
    contacts.write("contact_point", c.contact_point_m);
    contacts.write("force_normal", c.force_normal_n);
    contacts.write("force_tangential", c.force_tangential_n);
    contacts.write("branch", c.branch_m);
    contacts.write("overlap", c.overlap_m);
    if (s.bonds.size() > 0) {  // (breakable grains only: other snapshots are as before)
      const auto& b = s.bonds;
      const h5::Location bonds = root.create_group("bonds");
      bonds.write("id_i", b.id_i);
      bonds.write("id_j", b.id_j);
      bonds.write("grain", b.grain);
      bonds.write("force_on_i", b.force_on_i_n);
      bonds.write("normal_force", b.normal_force_n);
      bonds.write("shear_force", b.shear_force_n);
      bonds.write("bending_moment", b.bending_moment_nm);
      bonds.write("twisting_moment", b.twisting_moment_nm);
      bonds.write("normal_term", b.normal_term);
      bonds.write("shear_term", b.shear_term);
    }
  });
}

Snapshot read_snapshot_hdf5(const std::filesystem::path& path, SnapshotContent content) {
  const bool everything = content == SnapshotContent::everything;
  const h5::Location root = h5::open_file(path);
  if (!root.has_attribute("format"))
    root.fail("not a gouge snapshot (no 'format' attribute on '/')");
  const std::string format = root.string_attribute("format");
  if (format != "gouge-snapshot")
    root.fail("attribute 'format' is '" + format + "', expected 'gouge-snapshot'");
  const std::int64_t version = root.int64_attribute("format_version");
  if (version > snapshot_format_version)
    root.fail("format_version " + std::to_string(version) + " is newer than this gouge reads (" +
              std::to_string(snapshot_format_version) + ")");

  Snapshot s;
  s.step = root.int64_attribute("step");
  s.time_s = root.double_attribute("time_s");
  s.shear_strain = root.double_attribute("shear_strain");
  s.source = root.has_attribute("source") ? root.string_attribute("source") : "";
  s.shear_axis = read_axis(root, "shear_axis", 0);
  s.normal_axis = read_axis(root, "normal_axis", 2);
  if (s.shear_axis == s.normal_axis)
    root.fail("shear_axis and normal_axis are both " + std::to_string(s.shear_axis));

  const h5::Location box = root.open_group("box");
  s.box.lo = read_corner(box, "lo");
  s.box.hi = read_corner(box, "hi");
  const auto periodic = box.read_uint8s("periodic");
  if (periodic.size() != 3) box.fail("dataset 'periodic' must have 3 values");
  for (int k = 0; k < 3; ++k) s.box.periodic[k] = periodic[k] != 0;

  const h5::Location particles = root.open_group("particles");
  auto& p = s.particles;
  p.id = particles.read_int64s("id");
  const std::size_t n = p.id.size();
  p.radius_m = particles.read_doubles("radius");
  expect_rows(particles, "radius", p.radius_m, n, "id");
  p.position_m = particles.read_vec3s("position");
  expect_rows(particles, "position", p.position_m, n, "id");
  if (everything) {
    p.velocity_m_per_s = particles.read_vec3s("velocity");
    expect_rows(particles, "velocity", p.velocity_m_per_s, n, "id");
    p.angular_velocity_rad_per_s = particles.read_vec3s("angular_velocity");
    expect_rows(particles, "angular_velocity", p.angular_velocity_rad_per_s, n, "id");
  }
  const auto role = particles.read_uint8s("role");
  expect_rows(particles, "role", role, n, "id");
  p.role.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    if (role[k] > 2)
      particles.fail("dataset 'role' row " + std::to_string(k) + " is " +
                     std::to_string(int(role[k])) + ", expected 0 (gouge), 1 (top) or 2 (bottom)");
    p.role[k] = Role(role[k]);
  }

  const h5::Location contacts = root.open_group("contacts");
  auto& c = s.contacts;
  c.id_i = contacts.read_int64s("id_i");
  const std::size_t m = c.id_i.size();
  c.id_j = contacts.read_int64s("id_j");
  expect_rows(contacts, "id_j", c.id_j, m, "id_i");
  const auto names_top_or_bottom_wall = [](const std::vector<std::int64_t>& ids) {
    return std::any_of(ids.begin(), ids.end(),
                       [](std::int64_t id) { return id == wall_id::top || id == wall_id::bottom; });
  };
  if (everything || names_top_or_bottom_wall(c.id_i) || names_top_or_bottom_wall(c.id_j)) {
    c.contact_point_m = contacts.read_vec3s("contact_point");
    expect_rows(contacts, "contact_point", c.contact_point_m, m, "id_i");
  }
  c.force_normal_n = contacts.read_vec3s("force_normal");
  expect_rows(contacts, "force_normal", c.force_normal_n, m, "id_i");
  c.force_tangential_n = contacts.read_vec3s("force_tangential");
  expect_rows(contacts, "force_tangential", c.force_tangential_n, m, "id_i");
  c.branch_m = contacts.read_vec3s("branch");
  expect_rows(contacts, "branch", c.branch_m, m, "id_i");
  if (everything) {
    c.overlap_m = contacts.read_doubles("overlap");
    expect_rows(contacts, "overlap", c.overlap_m, m, "id_i");
  }
  if (root.exists("bonds")) {
    const h5::Location bonds = root.open_group("bonds");
    auto& b = s.bonds;
    b.id_i = bonds.read_int64s("id_i");
    const std::size_t nb = b.id_i.size();
    b.id_j = bonds.read_int64s("id_j");
    expect_rows(bonds, "id_j", b.id_j, nb, "id_i");
    b.grain = bonds.read_int64s("grain");
    expect_rows(bonds, "grain", b.grain, nb, "id_i");
  }
  if (everything && root.exists("bonds")) {
    const h5::Location bonds = root.open_group("bonds");
    auto& b = s.bonds;
    const std::size_t nb = b.id_i.size();
    b.force_on_i_n = bonds.read_vec3s("force_on_i");
    expect_rows(bonds, "force_on_i", b.force_on_i_n, nb, "id_i");
    const std::pair<const char*, std::vector<double>*> scalars[] = {
        {"normal_force", &b.normal_force_n}, {"shear_force", &b.shear_force_n},
        {"bending_moment", &b.bending_moment_nm}, {"twisting_moment", &b.twisting_moment_nm},
        {"normal_term", &b.normal_term}, {"shear_term", &b.shear_term}};
    for (const auto& [name, column] : scalars) {
      *column = bonds.read_doubles(name);
      expect_rows(bonds, name, *column, nb, "id_i");
    }
  }
  return s;
}

}  // namespace gouge
