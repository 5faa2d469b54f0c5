#pragma once
// A snapshot's particle ids -> indices. Ids of gouge's own files are dense; foreign ids may not
// be: a table when the id range is small, a hash map otherwise.
#include <algorithm>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "core/error.h"
#include "core/snapshot.h"

namespace gouge::analysis {

class ParticleIndex {
 public:
  // Throws gouge::Error for a negative id or an id held twice.
  ParticleIndex(const std::vector<std::int64_t>& ids, std::int64_t step) {
    std::int64_t max_id = -1;
    for (std::int64_t id : ids) {
      if (id < 0)
        throw Error("snapshot step " + std::to_string(step) + ": negative particle id " +
                    std::to_string(id));
      max_id = std::max(max_id, id);
    }
    m_dense = max_id < std::int64_t(4 * ids.size() + 1024);
    if (m_dense) m_table.assign(std::size_t(max_id + 1), -1);
    for (std::size_t k = 0; k < ids.size(); ++k) {
      const bool fresh = m_dense ? m_table[std::size_t(ids[k])] < 0
                                 : m_map.try_emplace(ids[k], std::int64_t(k)).second;
      if (!fresh)
        throw Error("snapshot step " + std::to_string(step) + ": particle id " +
                    std::to_string(ids[k]) + " appears twice");
      if (m_dense) m_table[std::size_t(ids[k])] = std::int64_t(k);
    }
  }
  // The index of `id`, -1 when the snapshot has no such particle.
  std::int64_t find(std::int64_t id) const {
    if (id < 0) return -1;
    if (m_dense) return id < std::int64_t(m_table.size()) ? m_table[std::size_t(id)] : -1;
    auto it = m_map.find(id);
    return it == m_map.end() ? -1 : it->second;
  }

 private:
  bool m_dense = true;
  std::vector<std::int64_t> m_table;
  std::unordered_map<std::int64_t, std::int64_t> m_map;
};

// The indices of bond k's two particles in the snapshot. Throws gouge::Error naming the bond
// and the id the snapshot does not hold.
inline std::pair<std::size_t, std::size_t> bond_ends(const ParticleIndex& index, const Snapshot& s,
                                                     std::size_t k) {
  const auto& b = s.bonds;
  const std::int64_t i = index.find(b.id_i[k]), j = index.find(b.id_j[k]);
  if (i < 0 || j < 0)
    throw Error("snapshot step " + std::to_string(s.step) + ": bond " + std::to_string(k) +
                " names particle id " + std::to_string(i < 0 ? b.id_i[k] : b.id_j[k]) +
                ", which the snapshot does not hold");
  return {std::size_t(i), std::size_t(j)};
}

}  // namespace gouge::analysis
