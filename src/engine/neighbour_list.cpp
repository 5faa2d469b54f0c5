#include "engine/parallel.h"
#include "engine/neighbour_list.h"

#include "engine/contact_history.h"
#include "engine/lane_kernels.h"

#include <omp.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <utility>

namespace gouge {

namespace {

template <class T>
void permute(std::vector<T>& v, const std::vector<std::int32_t>& order) {
  if (v.size() != order.size()) return;
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v = std::move(out);
}

// Puts the pairs in the order PairList describes: local first member first, by (i, id of j),
// then those with a ghost first, by the same key. A build is already in that order but for its
// pairs with a ghost first; a list read from a checkpoint is sorted whole.
void order_pairs(PairList& pairs, const ParticleStore& particles, std::size_t local_count) {
  const std::size_t total = pairs.size();
  const std::int64_t* id = particles.id.data();
  auto key_less = [&](std::int32_t a, std::int32_t b) {
    const bool la = static_cast<std::size_t>(pairs.i[a]) < local_count;
    const bool lb = static_cast<std::size_t>(pairs.i[b]) < local_count;
    if (la != lb) return la;
    if (pairs.i[a] != pairs.i[b]) return pairs.i[a] < pairs.i[b];
    return id[pairs.j[a]] < id[pairs.j[b]];
  };
  std::vector<std::int32_t> order(total);
  for (std::size_t k = 0; k < total; ++k) order[k] = static_cast<std::int32_t>(k);
  auto ghost_first = std::stable_partition(order.begin(), order.end(), [&](std::int32_t k) {
    return static_cast<std::size_t>(pairs.i[k]) < local_count;
  });
  if (!std::is_sorted(order.begin(), ghost_first, key_less)) std::sort(order.begin(), ghost_first, key_less);
  std::sort(ghost_first, order.end(), key_less);
  bool identity = true;
  for (std::size_t k = 0; k < total && identity; ++k) identity = order[k] == static_cast<std::int32_t>(k);
  if (identity) return;
  permute(pairs.i, order);
  permute(pairs.j, order);
  for_each_field([&](const char*, auto& v) { permute(v, order); }, pairs);
}

}  // namespace

void index_pairs(PairList& pairs, const ParticleStore& particles, std::size_t local_count) {
  static std::atomic<std::uint64_t> generations{0};
  pairs.generation = ++generations;
  order_pairs(pairs, particles, local_count);
  const std::size_t total = pairs.i.size();
  const double* r = particles.radius_m.data();
  const double* m = particles.mass_kg.data();
  const Role* role = particles.role.data();
  const std::int64_t* id = particles.id.data();
  pairs.effective_radius_m.resize(total);
  pairs.effective_mass_kg.resize(total);
  for (std::size_t k = 0; k < total; ++k) {
    const auto a = pairs.i[k], b = pairs.j[k];
    pairs.effective_radius_m[k] = r[a] * r[b] / (r[a] + r[b]);
    // A plate particle is driven kinematically (infinite mass): m* is the grain's own mass,
    // or the damping would be 1/sqrt(2) of what the restitution asks for.
    if (role[a] != Role::gouge)
      pairs.effective_mass_kg[k] = m[b];
    else if (role[b] != Role::gouge)
      pairs.effective_mass_kg[k] = m[a];
    else
      pairs.effective_mass_kg[k] = m[a] * m[b] / (m[a] + m[b]);
  }
  // force-pass results: kept when they came with the pairs (a checkpoint), else zero
  if (pairs.force_on_i_n.size() != total) {
    pairs.force_on_i_n.assign(total, Vec3{});
    pairs.torque_on_i_n_m.assign(total, Vec3{});
    pairs.torque_on_j_n_m.assign(total, Vec3{});
  }
  auto& first_i = pairs.first_of_i;
  auto& first_j = pairs.first_of_j;
  first_i.assign(local_count + 1, 0);
  first_j.assign(local_count + 1, 0);
  for (std::size_t k = 0; k < total; ++k) {
    if (static_cast<std::size_t>(pairs.i[k]) < local_count) ++first_i[pairs.i[k] + 1];
    if (static_cast<std::size_t>(pairs.j[k]) < local_count) ++first_j[pairs.j[k] + 1];
  }
  for (std::size_t p = 0; p < local_count; ++p) {
    first_i[p + 1] += first_i[p];
    first_j[p + 1] += first_j[p];
  }
  pairs.pairs_of_j.resize(first_j[local_count]);
  std::vector<std::int32_t> fill(first_j.begin(), first_j.end() - 1);
  for (std::size_t k = 0; k < total; ++k)
    if (static_cast<std::size_t>(pairs.j[k]) < local_count)
      pairs.pairs_of_j[fill[pairs.j[k]]++] = static_cast<std::int32_t>(k);
  // (a build lists them by i's slot: the ids of the i's must be sorted within each particle)
#pragma omp parallel for schedule(static) if (local_count > kParallelMinimum)
  for (std::size_t p = 0; p < local_count; ++p)
    std::sort(pairs.pairs_of_j.begin() + first_j[p], pairs.pairs_of_j.begin() + first_j[p + 1],
              [&](std::int32_t x, std::int32_t y) { return id[pairs.i[x]] < id[pairs.i[y]]; });
}

bool NeighbourList::needs_rebuild(const ParticleStore& particles, const Box& box, std::size_t n,
                                  std::optional<bool> gouge_moved, std::size_t gouge_count) const {
  if (m_reference.size() != n) return true;
  if (!gouge_moved) gouge_count = 0;  // (all of them here)
  return gouge_moved.value_or(false) ||
         any_moved(particles.position_m, m_reference, gouge_count, n, box, moved_limit2());
}

bool NeighbourList::will_need_rebuild(const IntegrationData& gouge, std::optional<bool> gouge_will_move,
                                      const ParticleStore& particles, const Box& box, std::size_t n,
                                      double plate_step_m) const {
  if (m_reference.size() != n) return true;
  if (gouge_will_move ? *gouge_will_move : any_will_move(gouge, m_reference, box, ahead_limit2())) return true;
  const double plate_limit = std::max(0.0, ahead_limit() - plate_step_m * (1.0 + 1e-9));
  return any_moved(particles.position_m, m_reference, gouge.count, n, box, plate_limit * plate_limit);
}

void NeighbourList::build(const ParticleStore& particles, const Box& box, PairList& pairs) {
  auto springs = spring_records(pairs, particles);
  SearchLayout layout;
  layout.local_count = particles.size();
  layout.wrap = box.periodic;
  build(particles, box, layout, pairs);
  apply_spring_records(pairs, particles, springs);
  index_pairs(pairs, particles, particles.size());
}

void NeighbourList::build(const ParticleStore& particles, const Box& box,
                          const SearchLayout& layout, PairList& pairs) {
  const std::size_t n = particles.size(), n_local = layout.local_count;
  const Vec3* x = particles.position_m.data();
  const Vec3* bin = layout.bin_positions ? layout.bin_positions->data() : x;
  const double* r = particles.radius_m.data();
  const std::int64_t* id = particles.id.data();
  double r_max = 0.0;
  Vec3 lo = box.lo, hi = box.hi;
  for (int k = 0; k < 3; ++k)
    if (!layout.wrap[k]) lo[k] = hi[k] = n ? bin[0][k] : 0.0;
  for (std::size_t p = 0; p < n; ++p) {
    r_max = std::max(r_max, r[p]);
    for (int k = 0; k < 3; ++k) {
      if (layout.wrap[k]) continue;  // the grid spans the extent of the particles
      lo[k] = std::min(lo[k], bin[p][k]);
      hi[k] = std::max(hi[k], bin[p][k]);
    }
  }
  const double cutoff = 2.0 * r_max + m_skin;
  std::array<int, 3> nc{};
  std::array<double, 3> inv{};
  for (int k = 0; k < 3; ++k) {
    const double len = std::max(hi[k] - lo[k], 1e-300);
    nc[k] = std::max(1, static_cast<int>(std::floor(len / cutoff)));
    if (!layout.wrap[k]) nc[k] = std::max(1, static_cast<int>(std::floor(len / cutoff)) + 1);
    inv[k] = nc[k] / (layout.wrap[k] ? len : std::max(len, nc[k] * cutoff));
  }
  auto cell_coord = [&](const Vec3& p, int k) {
    const int c = static_cast<int>(std::floor((p[k] - lo[k]) * inv[k]));
    return std::clamp(c, 0, nc[k] - 1);
  };
  const std::size_t ncell = static_cast<std::size_t>(nc[0]) * nc[1] * nc[2];
  auto cell_index = [&](int cx, int cy, int cz) {
    return (static_cast<std::size_t>(cz) * nc[1] + cy) * nc[0] + cx;
  };

  // Counting sort of particles into cells.
  std::vector<std::int32_t> cell_of(n);
  m_cell_start.assign(ncell + 1, 0);
  for (std::size_t p = 0; p < n; ++p) {
    cell_of[p] = static_cast<std::int32_t>(
        cell_index(cell_coord(bin[p], 0), cell_coord(bin[p], 1), cell_coord(bin[p], 2)));
    ++m_cell_start[cell_of[p] + 1];
  }
  for (std::size_t c = 0; c < ncell; ++c) m_cell_start[c + 1] += m_cell_start[c];
  m_cell_particles.resize(n);
  {
    std::vector<std::int32_t> fill(m_cell_start.begin(), m_cell_start.end() - 1);
    for (std::size_t p = 0; p < n; ++p) m_cell_particles[fill[cell_of[p]]++] = static_cast<std::int32_t>(p);
  }

  m_cell_entries.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::int32_t q = m_cell_particles[k];
    m_cell_entries[k] = {x[q].x, x[q].y, x[q].z, r[q], id[q], q, particles.role[q] != Role::gouge};
  }
  const CellEntry* entry = m_cell_entries.data();
  const int threads = omp_get_max_threads();
  m_thread_i.resize(threads);
  m_thread_j.resize(threads);
  for (int t = 0; t < threads; ++t) {  // all, since a serial region fills only the first
    m_thread_i[t].clear();
    m_thread_j[t].clear();
  }
  const double skin = m_skin;
  const Role* role = particles.role.data();
  // The squared distance of the nearest images (core's minimum_image without its library
  // call: rounding by truncation, the same for |d| < half a period)
  const Vec3 len = box.length();
  const Vec3 period{box.periodic[0] ? len.x : 0.0, box.periodic[1] ? len.y : 0.0, box.periodic[2] ? len.z : 0.0};
  const Vec3 inverse{box.periodic[0] ? 1.0 / len.x : 0.0, box.periodic[1] ? 1.0 / len.y : 0.0,
                     box.periodic[2] ? 1.0 / len.z : 0.0};
  auto distance2 = [&](const Vec3& a, const Vec3& b) {
    double sum = 0.0;
    for (int k = 0; k < 3; ++k) {
      double d = b[k] - a[k];
      if (box.periodic[k]) {
        const double t = d * inverse[k];
        d -= period[k] * static_cast<double>(static_cast<long long>(t + (t >= 0.0 ? 0.5 : -0.5)));
      }
      sum += d * d;
    }
    return sum;
  };
  // The neighbour cells along each axis, each once: -1, 0 and +1, but a periodic axis of two
  // cells has one neighbour (-1 and +1 are the same cell) and of one cell none.
  int offsets[3][3], offset_count[3];
  for (int k = 0; k < 3; ++k) {
    offset_count[k] = layout.wrap[k] ? std::min(nc[k], 3) : 3;
    const int first = offset_count[k] == 3 ? -1 : 0;
    for (int o = 0; o < offset_count[k]; ++o) offsets[k][o] = first + o;
  }
#pragma omp parallel num_threads(threads) if (n_local > kParallelMinimum)
  {
    const int t = omp_get_thread_num();
    auto& out_i = m_thread_i[t];
    auto& out_j = m_thread_j[t];
    std::vector<std::pair<std::int64_t, std::int32_t>> candidates;  // (id, slot)
    std::array<std::size_t, 27> cells{};
#pragma omp for schedule(static)
    for (std::size_t p = 0; p < n_local; ++p) {
      const int cx = cell_coord(bin[p], 0), cy = cell_coord(bin[p], 1), cz = cell_coord(bin[p], 2);
      int count = 0;
      for (int oz = 0; oz < offset_count[2]; ++oz)
        for (int oy = 0; oy < offset_count[1]; ++oy)
          for (int ox = 0; ox < offset_count[0]; ++ox) {
            int c[3] = {cx + offsets[0][ox], cy + offsets[1][oy], cz + offsets[2][oz]};
            bool inside = true;
            for (int k = 0; k < 3; ++k) {
              if (c[k] < 0 || c[k] >= nc[k]) {
                if (layout.wrap[k]) c[k] = (c[k] + nc[k]) % nc[k]; else inside = false;
              }
            }
            if (inside) cells[count++] = cell_index(c[0], c[1], c[2]);
          }
      std::size_t room = 0;
      for (int c = 0; c < count; ++c) room += m_cell_start[cells[c] + 1] - m_cell_start[cells[c]];
      candidates.resize(room);
      std::size_t found = 0;
      const std::int64_t id_p = id[p];
      const Vec3 x_p = x[p];
      const double reach_p = r[p] + skin;
      const bool plate_p = role[p] != Role::gouge;
      for (int c = 0; c < count; ++c) {
        for (std::int32_t k = m_cell_start[cells[c]]; k < m_cell_start[cells[c] + 1]; ++k) {
          const CellEntry& q = entry[k];
          // a local pair once (from its smaller id), a pair with a ghost from the local end;
          // branch-free (each test is a coin toss for the branch predictor)
          const bool local_q = static_cast<std::size_t>(q.slot) < n_local;
          const bool other_end = local_q ? q.id > id_p : q.id != id_p;
          const bool both_plates = plate_p & (q.plate != 0);  // (both move rigidly)
          const double reach = reach_p + q.radius;
          const bool near = distance2(x_p, Vec3{q.x, q.y, q.z}) < reach * reach;
          candidates[found] = {q.id, q.slot};
          found += other_end & !both_plates & near;
        }
      }
      candidates.resize(found);
      // by id (the ids beside the slots: no lookups while sorting); a ghost may come twice
      // (two periodic images of a narrow brick): one pair
      std::sort(candidates.begin(), candidates.end());
      candidates.erase(std::unique(candidates.begin(), candidates.end(),
                                   [](const auto& a, const auto& b) { return a.first == b.first; }),
                       candidates.end());
      for (const auto& [id_q, q] : candidates) {
        const bool p_first = id_p < id_q;
        out_i.push_back(p_first ? static_cast<std::int32_t>(p) : q);
        out_j.push_back(p_first ? q : static_cast<std::int32_t>(p));
      }
    }
  }

  // Concatenate in thread order (= particle order).
  // The list's own buffers are reused (fresh memory costs a page fault per 4 KiB); the
  // force-pass results are dropped, so that index_pairs zeroes them.
  std::size_t total = 0;
  for (int t = 0; t < threads; ++t) total += m_thread_i[t].size();
  pairs.i.clear();
  pairs.j.clear();
  pairs.i.reserve(total);
  pairs.j.reserve(total);
  for (int t = 0; t < threads; ++t) {
    pairs.i.insert(pairs.i.end(), m_thread_i[t].begin(), m_thread_i[t].end());
    pairs.j.insert(pairs.j.end(), m_thread_j[t].begin(), m_thread_j[t].end());
  }
  pairs.spring_m.assign(total, Vec3{});
  pairs.force_on_i_n.clear();
  pairs.torque_on_i_n_m.clear();
  pairs.torque_on_j_n_m.clear();
  m_reference.assign(x, x + n_local);
  ++m_builds;
}

}  // namespace gouge
