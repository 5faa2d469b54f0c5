#pragma once
// A kind of interaction beside the contacts of the pair list: the side walls now, the bonds of
// breakable grains next. The force pass sums each local particle's contacts first (in the order
// of its partners' global ids), then asks each added interaction, in the order the pass was
// given them, to add its forces and torques to the same particles, each in an order of its own
// that depends on no slot, thread or rank (the walls: lower, then upper; bonds: by the partners'
// ids). A particle's force is then one fixed sequence of additions, so the bits do not depend
// on the number of threads or ranks. (HOOMD-blue's separate force computes and LAMMPS's pair
// and bond styles are the same cut.)
#include <cstddef>
#include <cstdint>

#include "core/snapshot.h"
#include "model/particle_store.h"

namespace gouge {

class PairPass;

// What an added interaction sees of one force pass.
struct ForcePass {
  double dt_s;
  const Box& box;
  ParticleStore& particles;
  std::size_t local_count;
  const PairPass& contacts;  // the particles as the pair pass packed them (PairPass::packed)
};

class Interaction {
 public:
  virtual ~Interaction() = default;
  // Once a force pass, before any particle is summed, on one thread. `list_generation` is the
  // pair list's (PairList::generation): what was derived from the slots is stale when it changes.
  virtual void prepare(const ParticleStore& particles, std::size_t local_count, std::uint64_t list_generation) = 0;
  // Adds this interaction's forces and torques to each of the `count` local particles listed,
  // on the calling thread (threads call it with disjoint lists); returns its largest overlap (a
  // fraction of the radius) for the instability check, 0 if it has none.
  virtual double add_to(const ForcePass& pass, const std::int32_t* particles, std::size_t count) = 0;
};

}  // namespace gouge
