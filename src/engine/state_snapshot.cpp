#include "engine/state_snapshot.h"

#include "engine/whole_state.h"

namespace gouge {

Snapshot snapshot_of(const Simulation& sim, double shear_strain) {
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
      for (int side = 0; side < 2; ++side) {
        const Vec3 f = side == 0 ? whole.walls.force_lo_n[p] : whole.walls.force_hi_n[p];
        if (norm2(f) == 0.0) continue;
        const Vec3 x = ps.position_m[p];
        const double wall_y = side == 0 ? sim.walls().y_lo_m : sim.walls().y_hi_m;
        const Vec3 point{x.x, wall_y, x.z};
        const Vec3 n{0.0, side == 0 ? 1.0 : -1.0, 0.0};
        c.id_i.push_back(ps.id[p]);
        c.id_j.push_back(side == 0 ? wall_id::side_lo : wall_id::side_hi);
        c.contact_point_m.push_back(point);
        c.force_normal_n.push_back(n * dot(f, n));
        c.force_tangential_n.push_back(f - n * dot(f, n));
        c.branch_m.push_back((point - x) * 2.0);
        c.overlap_m.push_back(ps.radius_m[p] - std::abs(x.y - wall_y));
      }
    }
  }
  return s;
}

}  // namespace gouge
