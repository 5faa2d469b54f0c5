#pragma once
// The content of one snapshot (docs/run-folder.md): the only thing the analysis reads.
// The engine fills it from its state; the HDF5 reader and the foreign-dump readers fill it
// from files. Structure of arrays, SI units throughout.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec3.h"

namespace gouge {

// What a particle is to the analysis. Plate particles are boundary flags, not network nodes.
enum class Role : std::uint8_t { gouge = 0, top = 1, bottom = 2 };

const char* role_name(Role role);

// Negative ids in a contact's second slot name walls instead of particles.
namespace wall_id {
inline constexpr std::int64_t bottom = -1;  // a bottom wall counts as the bottom boundary
inline constexpr std::int64_t top = -2;     // a top wall counts as the top boundary
inline constexpr std::int64_t side_lo = -3; // frictionless side walls (y): neither boundary
inline constexpr std::int64_t side_hi = -4;
inline constexpr std::int64_t other = -5;   // any other wall of a foreign code
}  // namespace wall_id

inline bool is_wall(std::int64_t id) { return id < 0; }

struct Box {
  Vec3 lo, hi;
  std::array<bool, 3> periodic{true, false, false};
  Vec3 length() const { return hi - lo; }
};

struct SnapshotParticles {
  std::vector<std::int64_t> id;
  std::vector<double> radius_m;
  std::vector<Vec3> position_m;
  std::vector<Vec3> velocity_m_per_s;
  std::vector<Vec3> angular_velocity_rad_per_s;
  std::vector<Role> role;
  std::size_t size() const { return id.size(); }
};

// Force vectors are the force ON particle id_i FROM id_j (or from the wall id_j).
// branch_m is x_j - x_i by minimum image (for a wall: from the centre of i to the contact point,
// doubled, i.e. the branch to i's mirror image). contact_point_m may lie slightly outside the
// periodic box.
struct SnapshotContacts {
  std::vector<std::int64_t> id_i, id_j;
  std::vector<Vec3> contact_point_m;
  std::vector<Vec3> force_normal_n;
  std::vector<Vec3> force_tangential_n;
  std::vector<Vec3> branch_m;
  std::vector<double> overlap_m;
  std::size_t size() const { return id_i.size(); }
};

// The intact bonds of breakable grains (none for spherical grains or foreign dumps), each with
// the loads of the last step: force_on_i_n is the bond's whole force on id_i (id_j gets the
// opposite), normal_force_n its axial part, > 0 in tension; N and S are the terms of the
// breaking criterion (a bond breaks at N > T or S > 1 - N).
struct SnapshotBonds {
  std::vector<std::int64_t> id_i, id_j, grain;
  std::vector<Vec3> force_on_i_n;
  std::vector<double> normal_force_n, shear_force_n, bending_moment_nm, twisting_moment_nm;
  std::vector<double> normal_term, shear_term;
  std::size_t size() const { return id_i.size(); }
};

struct Snapshot {
  std::int64_t step = 0;
  double time_s = 0.0;
  double shear_strain = 0.0;
  Box box;
  int shear_axis = 0;   // the direction the top boundary moves in (x for gouge's cell)
  int normal_axis = 2;  // the layer normal, from bottom to top (z for gouge's cell)
  std::string source;   // where it came from: "gouge", "liggghts", "lammps", "esys", ...
  SnapshotParticles particles;
  SnapshotContacts contacts;
  SnapshotBonds bonds;
};

// The minimum-image displacement b - a in a (partly) periodic box.
Vec3 minimum_image(const Box& box, const Vec3& a, const Vec3& b);

}  // namespace gouge
