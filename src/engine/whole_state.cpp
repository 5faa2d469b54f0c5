#include "engine/whole_state.h"

#include "engine/spatial_sort.h"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <cstring>
#include <numeric>

#include "core/error.h"
#include "engine/particle_transfer.h"
#include "engine/simulation.h"
#include "engine/slots_by_id.h"

namespace gouge {

namespace {

struct PairRecord {
  std::int64_t id_i, id_j;
  Vec3 spring_m, force_on_i_n, torque_on_i_n_m, torque_on_j_n_m;
};

int role_rank(Role r) { return r == Role::gouge ? 0 : r == Role::bottom ? 1 : 2; }

}  // namespace

WholeState gather_whole_state(const Simulation& sim) {
  const auto& ps = sim.cell().particles;
  const std::size_t n = sim.local_count();
  const auto& reference = sim.neighbours().reference_positions();
  const bool with_reference = reference.size() == n;
  std::vector<ParticleRecord> particles(n);
  for (std::size_t p = 0; p < n; ++p) particles[p] = record_of(ps, sim.walls(), p);
  if (with_reference)
    for (std::size_t p = 0; p < n; ++p) particles[p].bin_position_m = reference[p];
  std::vector<PairRecord> pairs;
  pairs.reserve(sim.pairs().size());
  for (std::size_t k = 0; k < sim.pairs().size(); ++k) {
    const auto a = sim.pairs().i[k], b = sim.pairs().j[k];
    if (static_cast<std::size_t>(a) >= n) continue;  // the rank that holds i gives the pair
    pairs.push_back({ps.id[a], ps.id[b], sim.pairs().spring_m[k], sim.pairs().force_on_i_n[k],
                     sim.pairs().torque_on_i_n_m[k], sim.pairs().torque_on_j_n_m[k]});
  }
  Bytes message;
  const std::uint64_t counts[3] = {particles.size(), pairs.size(), with_reference ? 1u : 0u};
  append_pod(message, counts, 3);
  append_pod(message, particles.data(), particles.size());
  append_pod(message, pairs.data(), pairs.size());
  const std::vector<Bytes> parts = sim.comm().gather_to_root(message);

  WholeState whole;
  if (!sim.comm().is_root()) return whole;
  std::vector<ParticleRecord> all;
  std::vector<PairRecord> all_pairs;
  bool all_reference = true;
  for (const Bytes& part : parts) {
    std::uint64_t c[3];
    std::memcpy(c, part.data(), sizeof c);
    const std::byte* at = part.data() + sizeof c;
    const std::size_t p0 = all.size(), k0 = all_pairs.size();
    all.resize(p0 + c[0]);
    std::memcpy(all.data() + p0, at, c[0] * sizeof(ParticleRecord));
    at += c[0] * sizeof(ParticleRecord);
    all_pairs.resize(k0 + c[1]);
    std::memcpy(all_pairs.data() + k0, at, c[1] * sizeof(PairRecord));
    all_reference = all_reference && c[2] == 1;
  }
  // Spatial order within each group (the order of the spatial sort, ids within a cell): what
  // reads the files walks neighbours that are near in memory, and the order depends only on
  // the positions, not on the ranks.
  const double h = sim.sort_cell_size_m() > 0 ? sim.sort_cell_size_m() : std::max(sim.cell().box.length().x, 1e-300);
  const SpatialOrder spatial(sim.cell().box, h, all.size());
  auto cell_key = [&](const Vec3& x) { return spatial.key(x); };
  std::vector<std::tuple<int, std::uint64_t, std::int64_t, std::size_t>> keys(all.size());
  for (std::size_t p = 0; p < all.size(); ++p)
    keys[p] = {role_rank(all[p].role), cell_key(all[p].position_m), all[p].id, p};
  std::sort(keys.begin(), keys.end());
  {
    std::vector<ParticleRecord> ordered(all.size());
    for (std::size_t p = 0; p < all.size(); ++p) ordered[p] = all[std::get<3>(keys[p])];
    all = std::move(ordered);
  }
  ShearCell& c = whole.cell;
  c.box = sim.cell().box;
  c.mean_diameter_m = sim.cell().mean_diameter_m;
  c.plate_diameter_m = sim.cell().plate_diameter_m;
  for (const auto& r : all) {
    append_record(c.particles, nullptr, r);
    if (sim.walls().present) {
      whole.wall_spring_lo_m.push_back(r.wall_spring_lo_m);
      whole.wall_spring_hi_m.push_back(r.wall_spring_hi_m);
      whole.wall_force_lo_n.push_back(r.wall_force_lo_n);
      whole.wall_force_hi_n.push_back(r.wall_force_hi_n);
    }
    if (all_reference) whole.neighbour_reference_m.push_back(r.bin_position_m);
  }
  std::size_t groups[3] = {0, 0, 0};
  for (const auto& r : all) ++groups[role_rank(r.role)];
  c.gouge_count = groups[0];
  c.bottom_begin = groups[0];
  c.bottom_end = c.top_begin = groups[0] + groups[1];
  c.top_end = all.size();

  const SlotsById slots(c.particles.id);
  auto slot = [&](std::int64_t id) {
    const std::int32_t found = slots.find(id);
    if (found < 0) throw Error("internal: a pair names particle " + std::to_string(id) + ", which no rank holds");
    return found;
  };
  std::vector<std::pair<std::int32_t, std::int32_t>> ends(all_pairs.size());
  for (std::size_t k = 0; k < all_pairs.size(); ++k) ends[k] = {slot(all_pairs[k].id_i), slot(all_pairs[k].id_j)};
  std::vector<std::size_t> order(all_pairs.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return ends[a] < ends[b]; });
  auto& pl = whole.pairs;
  for (std::size_t k : order) {
    pl.i.push_back(ends[k].first);
    pl.j.push_back(ends[k].second);
    pl.spring_m.push_back(all_pairs[k].spring_m);
    pl.force_on_i_n.push_back(all_pairs[k].force_on_i_n);
    pl.torque_on_i_n_m.push_back(all_pairs[k].torque_on_i_n_m);
    pl.torque_on_j_n_m.push_back(all_pairs[k].torque_on_j_n_m);
  }
  return whole;
}

}  // namespace gouge
