#pragma once
// The two text files of a block read from outside (a wall_compression run): its particles, one
// "id x y z radius tag" a line, and its bonds, one "id1 id2 tag" a line (the layout ESyS-Particle
// scripts and GenGeo write out). '#' starts a comment (whole line or after the values); blank
// lines are ignored; any whitespace separates the fields.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/vec3.h"

namespace gouge {

struct BlockParticleRow {
  std::int64_t id;
  Vec3 position_m;
  double radius_m;
  std::int64_t tag;
};

struct BlockBondRow {
  std::int64_t id_a, id_b;
  std::int64_t tag;
  std::size_t line;  // where it was read (for the builder's messages)
};

// In file order. Throws gouge::Error naming file:line for a line that is not six fields of the
// right kinds (integer id >= 0, finite coordinates, radius > 0, integer tag) or repeats an id,
// and naming the file if it cannot be read or holds no particle.
std::vector<BlockParticleRow> read_block_particles(const std::filesystem::path& file);

// In file order. Throws gouge::Error naming file:line for a line that is not three integers,
// joins a particle to itself or repeats a pair (either order); naming the file if unreadable.
// The ids are checked against the particles by the builder (model/file_block).
std::vector<BlockBondRow> read_block_bonds(const std::filesystem::path& file);

}  // namespace gouge
