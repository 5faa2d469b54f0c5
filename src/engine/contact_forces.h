#pragma once
// The force pass: pair-major evaluation of every pair of the Verlet list (stored per pair),
// and a per-particle sum in the order of the partners' ids plus the side walls. It goes a
// block of particles at a time: a block's pairs, then the sums of the particles whose pairs
// are all done, while those pairs are still in cache. No atomics, and the same bits whatever
// the number of threads or ranks.
#include <cstdint>
#include <vector>

#include "core/snapshot.h"
#include "engine/contact_law.h"
#include "engine/pair_list.h"
#include "model/particle_store.h"

namespace gouge {

struct SideWalls {
  bool present = false;   // frictionless (or frictional) planes at y = lo and y = hi
  double y_lo_m = 0.0, y_hi_m = 0.0;
  ContactLaw law;         // wall contacts: R* = r_i, m* = m_i, Y* and G* of a rigid wall
  // per particle: tangential history and the last force from each wall
  std::vector<Vec3> spring_lo_m, spring_hi_m, force_lo_n, force_hi_n;
  // Per particle, whether the grain may touch a wall before the next neighbour-list build:
  // within the skin of one when the list was built (it moves less than half of it before the
  // next), or still holding a wall spring. Marked again for every new list (its generation).
  double skin_m = 0.0;
  std::vector<std::uint8_t> is_candidate;
  std::uint64_t candidates_generation = 0;
};

struct ForcePassResult {
  double max_overlap_fraction = 0.0;  // max over contacts of overlap / smaller radius
};

// How the force pass shares its blocks among the OpenMP threads: `cuts` in [0, 1], one more
// than the threads, moved after every pass half way towards equal times (engine/brick_balance's
// rule). The cores of a machine need not be equally fast (those of a shared or virtual machine
// seldom are); which thread sums which particle changes no bit. Empty: an even split.
struct ThreadShares {
  std::vector<double> cuts;
};

// Forces and torques of the first `local_count` particles (the ghosts after them get none).
// With `shares`, the threads' split of the blocks is read from it and balanced into it.
ForcePassResult compute_contact_forces(const ContactLaw& law, double dt_s, const Box& box,
                                       ParticleStore& particles, std::size_t local_count,
                                       PairList& pairs, SideWalls& walls, ThreadShares* shares = nullptr);

}  // namespace gouge
