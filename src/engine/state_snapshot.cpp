#include "engine/state_snapshot.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "engine/slots_by_id.h"
#include "engine/spatial_sort.h"
#include "engine/whole_state.h"

namespace gouge {

namespace {

// A gouge particle's contacts with the two frictionless side walls (normal to y), one per wall
// that pushes on it, as the snapshot contract describes wall contacts.
void add_side_wall_contacts(SnapshotContacts& c, const SideWalls& walls, std::int64_t id, const Vec3& x,
                            double radius_m, const Vec3& force_lo_n, const Vec3& force_hi_n) {
  for (int side = 0; side < 2; ++side) {
    const Vec3 f = side == 0 ? force_lo_n : force_hi_n;
    if (norm2(f) == 0.0) continue;
    const double wall_y = side == 0 ? walls.y_lo_m : walls.y_hi_m;
    const Vec3 point{x.x, wall_y, x.z};
    const Vec3 normal{0.0, side == 0 ? 1.0 : -1.0, 0.0};
    c.id_i.push_back(id);
    c.id_j.push_back(side == 0 ? wall_id::side_lo : wall_id::side_hi);
    c.contact_point_m.push_back(point);
    c.force_normal_n.push_back(normal * dot(f, normal));
    c.force_tangential_n.push_back(f - normal * dot(f, normal));
    c.branch_m.push_back((point - x) * 2.0);
    c.overlap_m.push_back(radius_m - std::abs(x.y - wall_y));
  }
}

int role_rank(Role r) { return r == Role::gouge ? 0 : r == Role::bottom ? 1 : 2; }

// One rank, spheres: the snapshot snapshot_of makes through gather_whole_state,
// read straight from the state: the particles in whole_state's order (role, spatial key, id)
// and the touching pairs in its pair order (the two new slots), without the byte records of
// every field that a checkpoint needs (the in-run analysis takes one often: bench/RESULTS-analysis.md).
Snapshot snapshot_on_one_rank(const Simulation& sim, double shear_strain) {
  const auto& ps = sim.cell().particles;
  const std::size_t n = sim.local_count();
  const double h = sim.sort_cell_size_m() > 0 ? sim.sort_cell_size_m() : std::max(sim.cell().box.length().x, 1e-300);
  const SpatialOrder spatial(sim.cell().box, h, n);
  std::vector<std::tuple<int, std::uint64_t, std::int64_t, std::size_t>> keys(n);
  for (std::size_t p = 0; p < n; ++p) keys[p] = {role_rank(ps.role[p]), spatial.key(ps.position_m[p]), ps.id[p], p};
  std::sort(keys.begin(), keys.end());
  std::vector<std::size_t> order(n);
  std::vector<std::int32_t> new_slot(n);
  for (std::size_t q = 0; q < n; ++q) {
    order[q] = std::get<3>(keys[q]);
    new_slot[order[q]] = static_cast<std::int32_t>(q);
  }
  const std::vector<std::int64_t> local_ids(ps.id.begin(), ps.id.begin() + static_cast<std::ptrdiff_t>(n));
  const SlotsById slot_of_id(local_ids);
  Snapshot s;
  s.step = sim.step_count();
  s.time_s = sim.time_s();
  s.shear_strain = shear_strain;
  s.box = sim.cell().box;
  s.source = "gouge";
  auto& out = s.particles;
  out.id.resize(n);
  out.radius_m.resize(n);
  out.position_m.resize(n);
  out.velocity_m_per_s.resize(n);
  out.angular_velocity_rad_per_s.resize(n);
  out.role.resize(n);
  for (std::size_t q = 0; q < n; ++q) {
    const std::size_t p = order[q];
    out.id[q] = ps.id[p];
    out.radius_m[q] = ps.radius_m[p];
    out.position_m[q] = ps.position_m[p];
    out.velocity_m_per_s[q] = ps.velocity_m_per_s[p];
    out.angular_velocity_rad_per_s[q] = ps.angular_velocity_rad_per_s[p];
    out.role[q] = ps.role[p];
  }
  // the touching pairs (a ghost end by its particle's id), in whole_state's pair order
  const auto& pairs = sim.pairs();
  std::vector<std::tuple<std::int32_t, std::int32_t, std::size_t>> touching;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto i = static_cast<std::size_t>(pairs.i[k]), j = static_cast<std::size_t>(pairs.j[k]);
    if (i >= n || norm2(pairs.force_on_i_n[k]) == 0.0) continue;
    const std::int32_t b = j < n ? new_slot[j] : new_slot[static_cast<std::size_t>(slot_of_id.find(ps.id[j]))];
    touching.emplace_back(new_slot[i], b, k);
  }
  std::sort(touching.begin(), touching.end());
  auto& c = s.contacts;
  for (const auto& [a, b, k] : touching) {
    const Vec3 f = pairs.force_on_i_n[k];
    const Vec3 branch = minimum_image(s.box, out.position_m[a], out.position_m[b]);  // x_b - x_a
    const double dist = norm(branch);
    const Vec3 normal = branch * (-1.0 / dist);  // from b to a, as in the force pass
    const double overlap = out.radius_m[a] + out.radius_m[b] - dist;
    const Vec3 fn = normal * dot(f, normal);
    c.id_i.push_back(out.id[a]);
    c.id_j.push_back(out.id[b]);
    c.contact_point_m.push_back(out.position_m[a] - normal * (out.radius_m[a] - 0.5 * overlap));
    c.force_normal_n.push_back(fn);
    c.force_tangential_n.push_back(f - fn);
    c.branch_m.push_back(branch);
    c.overlap_m.push_back(overlap);
  }
  // the side walls' contacts of the gouge particles (they come first), as snapshot_of adds them
  const SideWalls& walls = sim.walls();
  if (walls.present && !walls.force_lo_n.empty()) {
    for (std::size_t q = 0; q < n && out.role[q] == Role::gouge; ++q) {
      const std::size_t p = order[q];
      add_side_wall_contacts(c, walls, out.id[q], out.position_m[q], out.radius_m[q],
                             walls.force_lo_n[p], walls.force_hi_n[p]);
    }
  }
  return s;
}

}  // namespace

Snapshot snapshot_of(const Simulation& sim, double shear_strain) {
  const SideWalls& walls = sim.walls();
  const bool walls_by_slot = !walls.present || walls.force_lo_n.empty() ||
                             (walls.force_lo_n.size() >= sim.local_count() && walls.force_hi_n.size() >= sim.local_count());
  if (sim.comm().size() == 1 && walls_by_slot && sim.bonds().intact_flags().empty())
    return snapshot_on_one_rank(sim, shear_strain);
  return snapshot_of_gathered(sim, shear_strain);
}

Snapshot snapshot_of_gathered(const Simulation& sim, double shear_strain) {
  const WholeState whole = gather_whole_state(sim);
  Snapshot s;
  if (!sim.comm().is_root()) return s;
  s.step = sim.step_count();
  s.time_s = sim.time_s();
  s.shear_strain = shear_strain;
  s.box = sim.cell().box;
  s.source = "gouge";
  const auto& ps = whole.cell.particles;
  s.particles.id = ps.id;
  s.particles.radius_m = ps.radius_m;
  s.particles.position_m = ps.position_m;
  s.particles.velocity_m_per_s = ps.velocity_m_per_s;
  s.particles.angular_velocity_rad_per_s = ps.angular_velocity_rad_per_s;
  s.particles.role = ps.role;

  auto& c = s.contacts;
  const auto& pairs = whole.pairs;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const Vec3 f = pairs.force_on_i_n[k];
    if (norm2(f) == 0.0) continue;  // in the list but not touching
    const auto a = pairs.i[k], b = pairs.j[k];
    const Vec3 branch = minimum_image(s.box, ps.position_m[a], ps.position_m[b]);  // x_b - x_a
    const double dist = norm(branch);
    const Vec3 n = branch * (-1.0 / dist);  // from b to a, as in the force pass
    const double overlap = ps.radius_m[a] + ps.radius_m[b] - dist;
    const Vec3 fn = n * dot(f, n);
    c.id_i.push_back(ps.id[a]);
    c.id_j.push_back(ps.id[b]);
    c.contact_point_m.push_back(ps.position_m[a] - n * (ps.radius_m[a] - 0.5 * overlap));
    c.force_normal_n.push_back(fn);
    c.force_tangential_n.push_back(f - fn);
    c.branch_m.push_back(branch);
    c.overlap_m.push_back(overlap);
  }
  // the intact bonds with their loads (gathered from the ranks)
  for (std::size_t k = 0; k < whole.bonds.size(); ++k) {
    const auto& f = whole.bond_forces[k];
    auto& b = s.bonds;
    b.id_i.push_back(whole.bonds.id_i[k]);
    b.id_j.push_back(whole.bonds.id_j[k]);
    b.grain.push_back(whole.bonds.grain[k]);
    b.force_on_i_n.push_back(f.force_i);
    b.normal_force_n.push_back(f.normal_force_n);
    b.shear_force_n.push_back(f.shear_force_n);
    b.bending_moment_nm.push_back(f.bending_moment_nm);
    b.twisting_moment_nm.push_back(f.twisting_moment_nm);
    b.normal_term.push_back(f.normal_term);
    b.shear_term.push_back(f.shear_term);
  }
  if (sim.walls().present && !whole.walls.force_lo_n.empty()) {
    for (std::size_t p = 0; p < whole.cell.gouge_count; ++p) {
      add_side_wall_contacts(c, sim.walls(), ps.id[p], ps.position_m[p], ps.radius_m[p],
                             whole.walls.force_lo_n[p], whole.walls.force_hi_n[p]);
    }
  }
  return s;
}

}  // namespace gouge
