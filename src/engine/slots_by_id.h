#pragma once
// Which slot holds a global id: the lookup a resume, a gather and a ghost list need after
// slots were renumbered. Sorted (id, slot) pairs and a binary search; an id held twice (a ghost
// seen as two periodic images) finds either slot.
#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace gouge {

class SlotsById {
 public:
  explicit SlotsById(const std::vector<std::int64_t>& ids) : m_pairs(ids.size()) {
    for (std::size_t p = 0; p < ids.size(); ++p) m_pairs[p] = {ids[p], static_cast<std::int32_t>(p)};
    std::sort(m_pairs.begin(), m_pairs.end());
  }
  // The slot of `id`, or -1 when no slot holds it.
  std::int32_t find(std::int64_t id) const {
    const auto it = std::lower_bound(m_pairs.begin(), m_pairs.end(), std::make_pair(id, std::int32_t{-1}));
    return it != m_pairs.end() && it->first == id ? it->second : -1;
  }

 private:
  std::vector<std::pair<std::int64_t, std::int32_t>> m_pairs;
};

}  // namespace gouge
