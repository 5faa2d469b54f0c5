#pragma once
// Which particles (or walls) of a foreign run are the top and bottom boundaries, as the user
// states them: plate atom types split by height, explicit types, id ranges, or wall numbers.
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "core/snapshot.h"

namespace gouge::readers {

struct IdRange {
  std::int64_t first = 0, last = 0;  // inclusive
  bool contains(std::int64_t id) const { return id >= first && id <= last; }
};

// "1-240,300,310-320" -> ranges; throws gouge::Error naming `option` on bad text.
std::vector<IdRange> parse_id_ranges(const std::string& text, const std::string& option);
// "2,3" -> {2, 3}
std::set<int> parse_int_set(const std::string& text, const std::string& option);
// "x" / "y" / "z" -> 0 / 1 / 2
int parse_axis(const std::string& text, const std::string& option);
// "x", "xy", "none" -> periodic flags
std::array<bool, 3> parse_periodic(const std::string& text, const std::string& option);

struct BoundarySpec {
  std::set<int> plate_types;   // particles of these types are plates, split by height
  std::set<int> top_types, bottom_types;
  std::vector<IdRange> top_ids, bottom_ids;
  std::set<std::int64_t> top_walls, bottom_walls;  // native wall numbers of the foreign code
  bool empty() const {
    return plate_types.empty() && top_types.empty() && bottom_types.empty() && top_ids.empty() &&
           bottom_ids.empty() && top_walls.empty() && bottom_walls.empty();
  }
};

// What assemble_snapshot needs besides the particles and contacts.
struct AssemblyOptions {
  BoundarySpec boundaries;
  int shear_axis = 0;
  int normal_axis = 2;
  std::optional<std::array<bool, 3>> periodic;  // overrides what the files say
  std::optional<Box> box;                       // overrides what the files say
  double timestep_s = -1.0;                     // to compute time from the step when > 0
  std::string source;                           // "liggghts", "lammps", ...
  // A contact is dropped as "not touching" when r_i + r_j - distance is below
  // -touch_tolerance * (r_i + r_j): dumps round positions to ~6 digits.
  double touch_tolerance = 1e-3;
  // A row whose particles do not touch but which carries a force is an error (the positions are
  // not those the forces came from); with this set it is dropped and counted instead.
  bool drop_untouching_forces = false;
};

}  // namespace gouge::readers
