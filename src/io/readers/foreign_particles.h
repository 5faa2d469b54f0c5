#pragma once
// The particles of one frame as a foreign code wrote them, before gouge roles are assigned:
// id, type (LAMMPS atom type, ESyS tag, MercuryDPM species), radius, position, velocities and,
// where the file has them, the per-particle force (for cross-checks).
#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/snapshot.h"
#include "io/readers/foreign_bonds.h"

namespace gouge::readers {

struct ForeignParticles {
  std::string file;
  std::int64_t step = -1;  // -1: the file does not say
  double time_s = -1.0;    // < 0: the file does not say
  std::optional<Box> box;
  std::vector<std::int64_t> id;
  std::vector<int> type;
  std::vector<double> radius_m;
  std::vector<Vec3> position_m;
  std::vector<Vec3> velocity_m_per_s;
  std::vector<Vec3> angular_velocity_rad_per_s;
  std::vector<Vec3> force_n;  // empty when the file has no forces
  std::vector<std::size_t> line;  // the file line each particle came from
  std::vector<int> role_hint;     // from a role column: 0 gouge, 1 top, 2 bottom (empty: none)
  // The intact bonds of breakable grains, where the frame lists them (ESyS checkpoint bonded
  // groups, LAMMPS Bonds section or bond dump); none: the frame says nothing about bonds.
  std::optional<ForeignBonds> bonds;
  std::unordered_map<std::int64_t, std::size_t> index_of_id;

  std::size_t size() const { return id.size(); }
  // Fills index_of_id; throws (naming file and line) on a repeated id or a bad radius.
  void build_index();
  const std::size_t* find(std::int64_t particle_id) const {
    auto it = index_of_id.find(particle_id);
    return it == index_of_id.end() ? nullptr : &it->second;
  }
};

// LAMMPS / LIGGGHTS `write_data` file, atom style sphere (= LIGGGHTS granular):
// Atoms: id type diameter density x y z [ix iy iz]; Velocities: id vx vy vz wx wy wz.
ForeignParticles read_lammps_data_file(const std::filesystem::path& path);

// LAMMPS / LIGGGHTS `dump custom` with id, x y z (or xu yu zu, xs ys zs), radius or diameter,
// and optionally type, vx vy vz, omegax omegay omegaz (or wx wy wz), fx fy fz. Any column order.
std::vector<ForeignParticles> read_lammps_atom_dump(const std::filesystem::path& path);

}  // namespace gouge::readers
