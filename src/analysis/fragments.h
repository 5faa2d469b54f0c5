#pragma once
// The fragments of breakable grains in one snapshot (docs/analysis.md, "Fragments"): the
// connected components of the intact bonds over the gouge particles, an unbonded particle being
// a fragment of one; each with its size, centre of mass, shape and parent grain.
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "core/bond_break.h"
#include "core/snapshot.h"

namespace gouge::analysis {

inline constexpr std::uint32_t no_fragment = std::numeric_limits<std::uint32_t>::max();

struct Fragment {
  std::uint32_t particles = 0;
  double volume_m3 = 0.0;        // sum of 4/3 pi r^3 (mass / density: the grains share one density)
  double diameter_m = 0.0;       // of the sphere of that volume, 2 (3 V / 4 pi)^(1/3)
  Vec3 centre_m;                 // centre of mass, back inside the box on periodic axes
  // Eigenvalues l1 >= l2 >= l3 of the gyration tensor of its particle centres, weighted by
  // volume: sum V_i (r_i - c)(r_i - c)^T / V, the centres unwrapped through the bonds.
  std::array<double, 3> gyration_m2{};
  std::int64_t grain = -1;       // parent grain: that of most of its particles (-1: unknown)
  std::int64_t first_id = -1;    // the id of its first particle in snapshot order (names it)
};

struct FragmentSet {
  std::vector<Fragment> fragments;                 // largest volume first; ties: snapshot order
  std::vector<std::uint32_t> fragment_of_particle; // by particle index; no_fragment for plates
  std::vector<std::int64_t> grain_of_particle;     // by particle index; -1 where unknown
  std::size_t intact_bonds = 0;                    // bonds between two gouge particles
};

// The grain of the particles whose bonds have all broken, which a snapshot's intact bonds no
// longer tell: from every break of the run (bond_breaks.h5), by particle id.
// It keeps the breaks too (step, ids, grain), for the new surface of each grain.
class BreakGrains {
 public:
  struct Break {
    std::int64_t step, id_i, id_j, grain;
  };
  BreakGrains() = default;
  explicit BreakGrains(const std::vector<BondBreakRecord>& breaks);
  std::int64_t find(std::int64_t particle_id) const;  // -1 when no break names it
  bool empty() const { return m_grain.empty(); }
  const std::vector<Break>& breaks() const { return m_breaks; }  // in step order

 private:
  std::vector<std::pair<std::int64_t, std::int64_t>> m_grain;  // (particle id, grain), sorted
  std::vector<Break> m_breaks;
};

// One union-find pass over the intact bonds, each bond's two centres joined by the minimum
// image, so that the pass unwraps every fragment across periodic sides too. A particle's
// grain is that of its intact bonds, else that of `breaks`, else -1. Throws gouge::Error for a
// bond naming a particle the snapshot does not hold.
FragmentSet find_fragments(const Snapshot& snapshot, const BreakGrains* breaks = nullptr);

}  // namespace gouge::analysis
