#pragma once
// The force pass: pair-major evaluation of every pair of the Verlet list (stored per pair),
// and a per-particle sum in the order of the partners' ids plus the side walls. It goes a
// block of particles at a time: a block's pairs, then the sums of the particles whose pairs
// are all done, while those pairs are still in cache. No atomics, and the same bits whatever
// the number of threads or ranks.
#include <span>
#include <cstdint>
#include <vector>

#include "core/snapshot.h"
#include "engine/contact_law.h"
#include "engine/interaction.h"
#include "engine/pair_list.h"
#include "engine/side_walls.h"
#include "model/particle_store.h"

namespace gouge {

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

// Forces and torques of the first `local_count` particles (the ghosts after them get none):
// the contacts of `pairs`, then each of `added` in turn (engine/interaction.h). With `shares`,
// the threads' split of the blocks is read from it and balanced into it.
ForcePassResult compute_forces(const ContactLaw& law, double dt_s, const Box& box, ParticleStore& particles,
                               std::size_t local_count, PairList& pairs, std::span<Interaction* const> added,
                               ThreadShares* shares = nullptr);
// The contacts, then the side walls when they are present.
ForcePassResult compute_contact_forces(const ContactLaw& law, double dt_s, const Box& box,
                                       ParticleStore& particles, std::size_t local_count,
                                       PairList& pairs, SideWalls& walls, ThreadShares* shares = nullptr);

}  // namespace gouge
