#include "python/snapshot_binding.h"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <fmt/format.h>

#include <memory>

#include "core/error.h"
#include "io/snapshot_hdf5.h"
#include "python/bindings.h"

namespace gouge::python {

namespace {

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be three packed doubles for numpy views");
static_assert(sizeof(Role) == 1, "Role must be one byte for a uint8 view");

// Read-only: the memory is the snapshot's, which analyze() and write() read as it is.
template <typename A>
A read_only(A a) {
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

// A numpy array over `v`'s memory, kept alive by `owner` (the Python snapshot).
template <typename T>
py::array_t<T> view(const std::vector<T>& v, py::handle owner) {
  return read_only(py::array_t<T>({py::ssize_t(v.size())}, {py::ssize_t(sizeof(T))}, v.data(), owner));
}

py::array_t<double> view(const std::vector<Vec3>& v, py::handle owner) {
  return read_only(py::array_t<double>({py::ssize_t(v.size()), py::ssize_t(3)},
                                       {py::ssize_t(sizeof(Vec3)), py::ssize_t(sizeof(double))},
                                       v.empty() ? nullptr : &v.front().x, owner));
}

py::array_t<std::uint8_t> view(const std::vector<Role>& v, py::handle owner) {
  return read_only(py::array_t<std::uint8_t>({py::ssize_t(v.size())}, {py::ssize_t(1)},
                                             reinterpret_cast<const std::uint8_t*>(v.data()), owner));
}

// Getters of read-only properties: a view of one array of the particles or the contacts.
template <typename T>
auto particle_array(std::vector<T> SnapshotParticles::*member) {
  return [member](py::object self) { return view(self.cast<const Snapshot&>().particles.*member, self); };
}
template <typename T>
auto contact_array(std::vector<T> SnapshotContacts::*member) {
  return [member](py::object self) { return view(self.cast<const Snapshot&>().contacts.*member, self); };
}
template <typename T>
auto bond_array(std::vector<T> SnapshotBonds::*member) {
  return [member](py::object self) { return view(self.cast<const Snapshot&>().bonds.*member, self); };
}

// Copies an (n, 3) array of doubles (any n; `what` names it in messages).
std::vector<Vec3> vec3s(const py::array_t<double, py::array::c_style | py::array::forcecast>& a,
                        std::size_t n, const char* what) {
  if (a.ndim() != 2 || a.shape(1) != 3 || std::size_t(a.shape(0)) != n)
    throw Error(fmt::format("{}: expected an array of shape ({}, 3)", what, n));
  std::vector<Vec3> out(n);
  const double* p = a.data();
  for (std::size_t k = 0; k < n; ++k) out[k] = {p[3 * k], p[3 * k + 1], p[3 * k + 2]};
  return out;
}

template <typename T>
std::vector<T> values(const py::array_t<T, py::array::c_style | py::array::forcecast>& a, std::size_t n,
                      const char* what) {
  if (a.ndim() != 1 || std::size_t(a.shape(0)) != n)
    throw Error(fmt::format("{}: expected an array of shape ({},)", what, n));
  return std::vector<T>(a.data(), a.data() + n);
}

using Ints = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;
using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Bytes = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>;

// A snapshot from arrays (the Python package checks and shapes them first); velocities are zero.
Snapshot make_snapshot(const Ints& particle_id, const Bytes& role, const Doubles& radius,
                       const Doubles& position, const Ints& id_i, const Ints& id_j,
                       const Doubles& force_normal, const Doubles& force_tangential,
                       const Doubles& branch, const Doubles& contact_point, const Doubles& box_lo,
                       const Doubles& box_hi, const std::array<bool, 3>& periodic, int shear_axis,
                       int normal_axis, std::int64_t step, double time_s, double shear_strain,
                       const std::string& source) {
  Snapshot s;
  const std::size_t n = particle_id.ndim() == 1 ? std::size_t(particle_id.shape(0)) : 0;
  s.particles.id = values<std::int64_t>(particle_id, n, "particle ids");
  for (std::uint8_t r : values<std::uint8_t>(role, n, "roles")) {
    if (r > 2) throw Error(fmt::format("roles: {} is not a role (0 gouge, 1 top, 2 bottom)", int(r)));
    s.particles.role.push_back(Role(r));
  }
  s.particles.radius_m = values<double>(radius, n, "radii");
  s.particles.position_m = vec3s(position, n, "positions");
  s.particles.velocity_m_per_s.assign(n, Vec3{});
  s.particles.angular_velocity_rad_per_s.assign(n, Vec3{});
  const std::size_t c = id_i.ndim() == 1 ? std::size_t(id_i.shape(0)) : 0;
  s.contacts.id_i = values<std::int64_t>(id_i, c, "contact ends (first)");
  s.contacts.id_j = values<std::int64_t>(id_j, c, "contact ends (second)");
  s.contacts.force_normal_n = vec3s(force_normal, c, "forces");
  s.contacts.force_tangential_n = vec3s(force_tangential, c, "tangential forces");
  s.contacts.branch_m = vec3s(branch, c, "branch vectors");
  s.contacts.contact_point_m = vec3s(contact_point, c, "contact points");
  s.contacts.overlap_m.assign(c, 0.0);
  const auto lo = values<double>(box_lo, 3, "box lo"), hi = values<double>(box_hi, 3, "box hi");
  s.box.lo = {lo[0], lo[1], lo[2]};
  s.box.hi = {hi[0], hi[1], hi[2]};
  s.box.periodic = periodic;
  s.shear_axis = shear_axis;
  s.normal_axis = normal_axis;
  s.step = step;
  s.time_s = time_s;
  s.shear_strain = shear_strain;
  s.source = source;
  return s;
}

}  // namespace

py::object snapshot_to_python(Snapshot&& snapshot) {
  return py::cast(std::make_shared<Snapshot>(std::move(snapshot)));
}

void bind_snapshot(py::module_& m) {
  py::class_<Snapshot, std::shared_ptr<Snapshot>>(
      m, "Snapshot",
      "One snapshot (docs/run-folder.md): particles and contacts in SI units. The array attributes "
      "are numpy views of the snapshot's own memory, not copies.")
      .def_readonly("step", &Snapshot::step)
      .def_readonly("time_s", &Snapshot::time_s)
      .def_readonly("shear_strain", &Snapshot::shear_strain)
      .def_readonly("source", &Snapshot::source)
      .def_readonly("shear_axis", &Snapshot::shear_axis)
      .def_readonly("normal_axis", &Snapshot::normal_axis)
      .def_property_readonly("box_lo_m", [](const Snapshot& s) {
        return std::array<double, 3>{s.box.lo.x, s.box.lo.y, s.box.lo.z};
      })
      .def_property_readonly("box_hi_m", [](const Snapshot& s) {
        return std::array<double, 3>{s.box.hi.x, s.box.hi.y, s.box.hi.z};
      })
      .def_property_readonly("periodic", [](const Snapshot& s) { return s.box.periodic; })
      .def_property_readonly("n_particles", [](const Snapshot& s) { return s.particles.size(); })
      .def_property_readonly("n_contacts", [](const Snapshot& s) { return s.contacts.size(); })
      .def_property_readonly("particle_id", particle_array(&SnapshotParticles::id))
      .def_property_readonly("radius_m", particle_array(&SnapshotParticles::radius_m))
      .def_property_readonly("position_m", particle_array(&SnapshotParticles::position_m))
      .def_property_readonly("velocity_m_per_s", particle_array(&SnapshotParticles::velocity_m_per_s))
      .def_property_readonly("angular_velocity_rad_per_s",
                             particle_array(&SnapshotParticles::angular_velocity_rad_per_s))
      .def_property_readonly("role", particle_array(&SnapshotParticles::role))
      .def_property_readonly("contact_id_i", contact_array(&SnapshotContacts::id_i))
      .def_property_readonly("contact_id_j", contact_array(&SnapshotContacts::id_j))
      .def_property_readonly("contact_point_m", contact_array(&SnapshotContacts::contact_point_m))
      .def_property_readonly("force_normal_n", contact_array(&SnapshotContacts::force_normal_n))
      .def_property_readonly("force_tangential_n", contact_array(&SnapshotContacts::force_tangential_n))
      .def_property_readonly("branch_m", contact_array(&SnapshotContacts::branch_m))
      .def_property_readonly("overlap_m", contact_array(&SnapshotContacts::overlap_m))
      // breakable grains: the intact bonds and their loads (empty arrays otherwise)
      .def_property_readonly("n_bonds", [](const Snapshot& s) { return s.bonds.size(); })
      .def_property_readonly("bond_id_i", bond_array(&SnapshotBonds::id_i))
      .def_property_readonly("bond_id_j", bond_array(&SnapshotBonds::id_j))
      .def_property_readonly("bond_grain", bond_array(&SnapshotBonds::grain))
      .def_property_readonly("bond_force_on_i_n", bond_array(&SnapshotBonds::force_on_i_n))
      .def_property_readonly("bond_normal_force_n", bond_array(&SnapshotBonds::normal_force_n))
      .def_property_readonly("bond_shear_force_n", bond_array(&SnapshotBonds::shear_force_n))
      .def_property_readonly("bond_bending_moment_nm", bond_array(&SnapshotBonds::bending_moment_nm))
      .def_property_readonly("bond_twisting_moment_nm", bond_array(&SnapshotBonds::twisting_moment_nm))
      .def_property_readonly("bond_normal_term", bond_array(&SnapshotBonds::normal_term))
      .def_property_readonly("bond_shear_term", bond_array(&SnapshotBonds::shear_term))
      .def_property_readonly(
          "contact_ends",
          [](const Snapshot& s) {  // a new (C, 2) array: the snapshot keeps the two ends apart
            py::array_t<std::int64_t> ends({py::ssize_t(s.contacts.size()), py::ssize_t(2)});
            auto e = ends.mutable_unchecked<2>();
            for (std::size_t c = 0; c < s.contacts.size(); ++c) {
              e(py::ssize_t(c), 0) = s.contacts.id_i[c];
              e(py::ssize_t(c), 1) = s.contacts.id_j[c];
            }
            return ends;
          },
          "(C, 2) contact_id_i and contact_id_j side by side (a copy), as gouge.analyze(ends=...) takes them")
      .def("write", [](const Snapshot& s, const std::filesystem::path& path) { write_snapshot_hdf5(path, s); },
           py::arg("path"), "Writes the snapshot as a gouge snapshot file (HDF5), atomically.")
      .def("__repr__", [](const Snapshot& s) {
        return fmt::format("<gouge.Snapshot step {} ({}): {} particles, {} contacts>", s.step,
                           s.source.empty() ? "?" : s.source, s.particles.size(), s.contacts.size());
      });
  m.def("read_snapshot", [](const std::filesystem::path& path) { return snapshot_to_python(read_snapshot_hdf5(path)); },
        py::arg("path"));
  m.def("make_snapshot",
        [](const Ints& particle_id, const Bytes& role, const Doubles& radius, const Doubles& position,
           const Ints& id_i, const Ints& id_j, const Doubles& force_normal, const Doubles& force_tangential,
           const Doubles& branch, const Doubles& contact_point, const Doubles& box_lo, const Doubles& box_hi,
           const std::array<bool, 3>& periodic, int shear_axis, int normal_axis, std::int64_t step,
           double time_s, double shear_strain, const std::string& source) {
          return snapshot_to_python(make_snapshot(particle_id, role, radius, position, id_i, id_j, force_normal,
                                                  force_tangential, branch, contact_point, box_lo, box_hi,
                                                  periodic, shear_axis, normal_axis, step, time_s,
                                                  shear_strain, source));
        });
}

}  // namespace gouge::python
