#pragma once
// The tangential springs of the pair list keyed by the two particles' global ids, so that they
// survive what renumbers the local slots: a neighbour-list build, the spatial sort, particles
// moving to another rank (their springs go with them), a resume on another rank count.
#include <cstdint>
#include <vector>

#include "core/vec3.h"
#include "engine/pair_list.h"
#include "model/particle_store.h"

namespace gouge {

struct SpringRecord {
  std::int64_t id_i, id_j;  // id_i < id_j: the spring is the displacement of i relative to j
  Vec3 spring_m;
};

// The non-zero springs of the list (a pair that is not touching has none), sorted by ids.
std::vector<SpringRecord> spring_records(const PairList& pairs, const ParticleStore& particles);
// Sorts by ids and keeps one record per pair (two ranks that both held a pair hold the same).
void sort_unique(std::vector<SpringRecord>& records);
// Sets each pair's spring from the sorted records (zero where there is none).
void apply_spring_records(PairList& pairs, const ParticleStore& particles,
                          const std::vector<SpringRecord>& sorted_records);

// The springs of `previous` given to the same pairs of `pairs` when no particle has changed its
// slot since `previous` was built (one process, no spatial sort in between): found by slot in
// each particle's few pairs, without sorting by id.
void carry_springs_by_slot(const PairList& previous, PairList& pairs, std::size_t local_count);

}  // namespace gouge
