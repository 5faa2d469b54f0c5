#include "engine/particle_transfer.h"

namespace gouge {

namespace {

bool walls_in_use(const ParticleStore& particles, const SideWalls& walls) {
  return walls.present && walls.spring_lo_m.size() == particles.size();
}

template <class T>
void reorder(std::vector<T>& v, const std::vector<std::size_t>& order) {
  std::vector<T> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = v[order[k]];
  v = std::move(out);
}

template <class F>
void for_each_array(ParticleStore& ps, SideWalls& walls, bool with_walls, F&& f) {
  f(ps.id); f(ps.role); f(ps.radius_m); f(ps.mass_kg); f(ps.inverse_mass); f(ps.inverse_inertia);
  f(ps.position_m); f(ps.velocity_m_per_s); f(ps.angular_velocity_rad_per_s); f(ps.force_n);
  f(ps.torque_n_m);
  if (with_walls) { f(walls.spring_lo_m); f(walls.spring_hi_m); f(walls.force_lo_n); f(walls.force_hi_n); }
}

}  // namespace

ParticleRecord record_of(const ParticleStore& ps, const SideWalls& walls, std::size_t p) {
  ParticleRecord r{};
  r.id = ps.id[p];
  r.role = ps.role[p];
  r.radius_m = ps.radius_m[p];
  r.mass_kg = ps.mass_kg[p];
  r.inverse_mass = ps.inverse_mass[p];
  r.inverse_inertia = ps.inverse_inertia[p];
  r.position_m = r.bin_position_m = ps.position_m[p];
  r.velocity_m_per_s = ps.velocity_m_per_s[p];
  r.angular_velocity_rad_per_s = ps.angular_velocity_rad_per_s[p];
  r.force_n = ps.force_n[p];
  r.torque_n_m = ps.torque_n_m[p];
  if (walls.present && p < walls.spring_lo_m.size()) {
    r.wall_spring_lo_m = walls.spring_lo_m[p];
    r.wall_spring_hi_m = walls.spring_hi_m[p];
    r.wall_force_lo_n = walls.force_lo_n[p];
    r.wall_force_hi_n = walls.force_hi_n[p];
  }
  return r;
}

void append_record(ParticleStore& ps, SideWalls* walls, const ParticleRecord& r) {
  const bool with_walls = walls && walls_in_use(ps, *walls);
  ps.id.push_back(r.id);
  ps.role.push_back(r.role);
  ps.radius_m.push_back(r.radius_m);
  ps.mass_kg.push_back(r.mass_kg);
  ps.inverse_mass.push_back(r.inverse_mass);
  ps.inverse_inertia.push_back(r.inverse_inertia);
  ps.position_m.push_back(r.position_m);
  ps.velocity_m_per_s.push_back(r.velocity_m_per_s);
  ps.angular_velocity_rad_per_s.push_back(r.angular_velocity_rad_per_s);
  ps.force_n.push_back(r.force_n);
  ps.torque_n_m.push_back(r.torque_n_m);
  if (with_walls) {
    walls->spring_lo_m.push_back(r.wall_spring_lo_m);
    walls->spring_hi_m.push_back(r.wall_spring_hi_m);
    walls->force_lo_n.push_back(r.wall_force_lo_n);
    walls->force_hi_n.push_back(r.wall_force_hi_n);
  }
}

void truncate_particles(ParticleStore& ps, SideWalls& walls, std::size_t count) {
  for_each_array(ps, walls, false, [&](auto& v) { v.resize(count); });
  if (walls.spring_lo_m.size() > count) {
    walls.spring_lo_m.resize(count);
    walls.spring_hi_m.resize(count);
    walls.force_lo_n.resize(count);
    walls.force_hi_n.resize(count);
  }
}

void reorder_particles(ParticleStore& ps, SideWalls& walls, const std::vector<std::size_t>& order) {
  const bool with_walls = walls_in_use(ps, walls);
  for_each_array(ps, walls, with_walls, [&](auto& v) { reorder(v, order); });
}

}  // namespace gouge
