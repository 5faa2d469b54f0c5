#pragma once
// Cell list feeding a Verlet list with a skin: building costs O(N); the list is rebuilt only when
// some particle has moved more than half the skin since the last build. Every pair is oriented
// by global id (i has the smaller), whatever the slots, so that its force is the same bits on
// any rank count. With a domain decomposition the list holds every pair with at least one
// local particle (slots below `local_count`); ghosts sit after the local slots.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/snapshot.h"
#include "engine/lane_kernels.h"
#include "engine/pair_list.h"
#include "model/particle_store.h"

namespace gouge {

// Orders a pair list whose (i, j, spring) are set as PairList describes (the force-pass
// results too, when they are there: a list read from a checkpoint; else they are zeroed) and
// fills the per-pair constants (R*, m*) and each local particle's pairs in the order of the
// partners' ids (the order its forces are summed in).
void index_pairs(PairList& pairs, const ParticleStore& particles, std::size_t local_count);

// Where the grid of the search places the particles and which directions wrap around.
struct SearchLayout {
  std::size_t local_count = 0;                  // pairs are searched from these slots
  const std::vector<Vec3>* bin_positions = nullptr;  // null: the positions themselves
  std::array<bool, 3> wrap{};                   // periodic and not cut into bricks
};

class NeighbourList {
 public:
  explicit NeighbourList(double skin_m) : m_skin(skin_m) {}

  // Rebuilds `pairs` for the current positions (springs zero: see contact_history).
  void build(const ParticleStore& particles, const Box& box, const SearchLayout& layout,
             PairList& pairs);
  // One process, no ghosts: rebuilds and keeps the springs of the pairs that stay.
  void build(const ParticleStore& particles, const Box& box, PairList& pairs);
  // Whether one of the first `local_count` particles moved more than half the skin. The drift
  // may have made the check for the gouge (the first `gouge_count`) on its way
  // (`IntegrationData::reference`, with moved_limit2): `gouge_moved` is then its answer.
  bool needs_rebuild(const ParticleStore& particles, const Box& box, std::size_t local_count,
                     std::optional<bool> gouge_moved = std::nullopt, std::size_t gouge_count = 0) const;
  // The same check for the next step, made now: whether the next drift of the gouge (the
  // first `gouge.count` slots) or a plate move of at most `plate_step_m` can take one of the
  // first `local_count` particles past half the skin. The second half kick may have checked
  // the gouge's next drift on its way (with ahead_limit2): `gouge_will_move`. Never false when
  // the next step's needs_rebuild is true (it keeps a margin for rounding); a little early at
  // times.
  bool will_need_rebuild(const IntegrationData& gouge, std::optional<bool> gouge_will_move,
                         const ParticleStore& particles, const Box& box, std::size_t local_count,
                         double plate_step_m) const;
  double moved_limit2() const { return 0.25 * m_skin * m_skin; }
  double ahead_limit2() const {
    // (the prediction and the step's own arithmetic may differ by a rounding of the box length)
    const double limit = ahead_limit();
    return limit * limit;
  }

  double skin_m() const { return m_skin; }
  std::int64_t builds() const { return m_builds; }
  // For checkpoints: the positions at the last build decide when the next one happens.
  const std::vector<Vec3>& reference_positions() const { return m_reference; }
  void restore(std::vector<Vec3> reference, std::int64_t builds) {
    m_reference = std::move(reference);
    m_builds = builds;
  }

 private:
  double ahead_limit() const { return 0.5 * m_skin * (1.0 - 1e-9); }
  double m_skin;
  std::vector<Vec3> m_reference;
  std::int64_t m_builds = 0;
  // scratch, kept to avoid reallocating
  std::vector<std::int32_t> m_cell_start, m_cell_particles;
  // the particles in cell order, with what the search reads of each side by side (one
  // stream through a cell instead of five lookups a candidate)
  struct CellEntry {
    double x, y, z, radius;
    std::int64_t id;
    std::int32_t slot;
    std::int32_t plate;  // not a gouge grain (two plate particles make no pair)
  };
  std::vector<CellEntry> m_cell_entries;
  std::vector<std::vector<std::int32_t>> m_thread_i, m_thread_j;
};

}  // namespace gouge
