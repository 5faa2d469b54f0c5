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

int role_rank(Role r) { return r == Role::gouge ? 0 : r == Role::bottom ? 1 : 2; }

// A pair as it goes to rank 0: the two global ids, then its fields (for_each_field of PairList).
std::size_t pair_record_bytes() {
  static const std::size_t bytes = [] {
    std::size_t b = 2 * sizeof(std::int64_t);
    PairList none;
    for_each_field([&](const char*, auto& v) { b += sizeof(typename std::decay_t<decltype(v)>::value_type); }, none);
    return b;
  }();
  return bytes;
}

}  // namespace

WholeState gather_whole_state(const Simulation& sim) {
  const auto& ps = sim.cell().particles;
  const std::size_t n = sim.local_count();
  const auto& reference = sim.neighbours().reference_positions();
  const bool with_reference = reference.size() == n;
  const auto& pl = sim.pairs();
  std::uint64_t pair_count = 0;
  for (std::size_t k = 0; k < pl.size(); ++k) pair_count += static_cast<std::size_t>(pl.i[k]) < n;
  // the intact bonds' last forces, each from the rank that holds its first particle (every rank
  // holds the whole list, the same one)
  const Bonds& bonds = sim.bonds();
  std::vector<std::uint64_t> bond_index;
  std::vector<physics::BondForce> bond_force;
  for (std::size_t k = 0; k < bonds.intact_flags().size(); ++k)
    if (bonds.intact_flags()[k] && bonds.reports(k)) {
      bond_index.push_back(k);
      bond_force.push_back(bonds.last_forces()[k]);
    }
  Bytes message;
  const std::uint64_t counts[4] = {n, pair_count, with_reference ? 1u : 0u, bond_index.size()};
  append_pod(message, counts, 4);
  message.reserve(message.size() + n * particle_record_bytes() + pair_count * pair_record_bytes());
  for (std::size_t p = 0; p < n; ++p)
    append_particle_record(message, ps, &sim.walls(), p, with_reference ? reference[p] : ps.position_m[p]);
  for (std::size_t k = 0; k < pl.size(); ++k) {
    const auto a = pl.i[k], b = pl.j[k];
    if (static_cast<std::size_t>(a) >= n) continue;  // the rank that holds i gives the pair
    append_pod(message, &ps.id[a], 1);
    append_pod(message, &ps.id[b], 1);
    for_each_field([&](const char*, const auto& v) { append_pod(message, &v[k], 1); }, pl);
  }
  append_pod(message, bond_index.data(), bond_index.size());
  append_pod(message, bond_force.data(), bond_force.size());
  const std::vector<Bytes> parts = sim.comm().gather_to_root(message);

  WholeState whole;
  if (!sim.comm().is_root()) return whole;
  ShearCell& c = whole.cell;
  auto& all = c.particles;
  // (every rank's list is the whole one)
  whole.bonds = bonds.intact_list();
  whole.bond_broke_in_last_step = bonds.broke_in_last_pass();
  // bond k of the list is bond intact_before[k] of the intact ones
  std::vector<std::size_t> intact_before(bonds.intact_flags().size(), 0);
  for (std::size_t k = 0, c = 0; k < intact_before.size(); ++k) {
    intact_before[k] = c;
    c += bonds.intact_flags()[k];
  }
  whole.bond_forces.assign(whole.bonds.size(), physics::BondForce{});
  WallHistory* walls = sim.walls().present ? &whole.walls : nullptr;
  std::vector<Vec3> bins;
  std::vector<const std::byte*> pair_records;
  bool all_reference = true;
  for (const Bytes& part : parts) {
    std::uint64_t count[4];
    std::memcpy(count, part.data(), sizeof count);
    const std::byte* at = part.data() + sizeof count;
    for (std::uint64_t p = 0; p < count[0]; ++p, at += particle_record_bytes())
      bins.push_back(append_from_record(at, all, walls));
    for (std::uint64_t k = 0; k < count[1]; ++k, at += pair_record_bytes()) pair_records.push_back(at);
    const std::byte* forces = at + count[3] * sizeof(std::uint64_t);
    for (std::uint64_t b = 0; b < count[3]; ++b) {
      std::uint64_t k;
      std::memcpy(&k, at + b * sizeof k, sizeof k);
      if (k >= intact_before.size()) throw Error("internal: a rank sent the force of bond " + std::to_string(k) + ", which the list lacks");
      std::memcpy(&whole.bond_forces[intact_before[k]], forces + b * sizeof(physics::BondForce), sizeof(physics::BondForce));
    }
    all_reference = all_reference && count[2] == 1;
  }
  // Spatial order within each group (the order of the spatial sort, ids within a cell): what
  // reads the files walks neighbours that are near in memory, and the order depends only on
  // the positions, not on the ranks.
  const double h = sim.sort_cell_size_m() > 0 ? sim.sort_cell_size_m() : std::max(sim.cell().box.length().x, 1e-300);
  const SpatialOrder spatial(sim.cell().box, h, all.size());
  std::vector<std::tuple<int, std::uint64_t, std::int64_t, std::size_t>> keys(all.size());
  for (std::size_t p = 0; p < all.size(); ++p)
    keys[p] = {role_rank(all.role[p]), spatial.key(all.position_m[p]), all.id[p], p};
  std::sort(keys.begin(), keys.end());
  std::vector<std::size_t> order(all.size());
  for (std::size_t p = 0; p < all.size(); ++p) order[p] = std::get<3>(keys[p]);
  reorder_particles(all, walls, order);
  if (all_reference)
    for (std::size_t p : order) whole.neighbour_reference_m.push_back(bins[p]);
  c.box = sim.cell().box;
  c.mean_diameter_m = sim.cell().mean_diameter_m;
  c.plate_diameter_m = sim.cell().plate_diameter_m;
  std::size_t groups[3] = {0, 0, 0};
  for (Role r : all.role) ++groups[role_rank(r)];
  c.gouge_count = groups[0];
  c.bottom_begin = groups[0];
  c.bottom_end = c.top_begin = groups[0] + groups[1];
  c.top_end = all.size();

  const SlotsById slots(all.id);
  auto slot = [&](std::int64_t id) {
    const std::int32_t found = slots.find(id);
    if (found < 0) throw Error("internal: a pair names particle " + std::to_string(id) + ", which no rank holds");
    return found;
  };
  std::vector<std::pair<std::int32_t, std::int32_t>> ends(pair_records.size());
  for (std::size_t k = 0; k < pair_records.size(); ++k) {
    std::int64_t ids[2];
    std::memcpy(ids, pair_records[k], sizeof ids);
    ends[k] = {slot(ids[0]), slot(ids[1])};
  }
  std::vector<std::size_t> pair_order(pair_records.size());
  std::iota(pair_order.begin(), pair_order.end(), 0);
  std::sort(pair_order.begin(), pair_order.end(), [&](std::size_t a, std::size_t b) { return ends[a] < ends[b]; });
  auto& out = whole.pairs;
  for (std::size_t k : pair_order) {
    out.i.push_back(ends[k].first);
    out.j.push_back(ends[k].second);
    const std::byte* at = pair_records[k] + 2 * sizeof(std::int64_t);
    for_each_field([&](const char*, auto& v) {
      using T = typename std::decay_t<decltype(v)>::value_type;
      T value;
      std::memcpy(&value, at, sizeof value);
      v.push_back(value);
      at += sizeof value;
    }, out);
  }
  return whole;
}

}  // namespace gouge
