#include "engine/side_walls.h"

#include <algorithm>
#include <variant>

#include "engine/lane_kernels.h"

namespace gouge {

namespace {

template <class Law>
void wall_contact(const Law& law, double dt, double overlap, const Vec3& normal, double radius,
                  double mass, const Vec3& vel, const Vec3& omega, Vec3& spring, Vec3& force,
                  Vec3& torque, Vec3& wall_force) {
  if (overlap <= 0.0) {
    spring = Vec3{};
    wall_force = Vec3{};
    return;
  }
  physics::ContactState s;
  s.normal = normal;  // from the wall to the particle
  s.overlap_m = overlap;
  s.effective_radius_m = radius;
  s.radius_sum_m = 2.0 * radius;
  s.effective_mass_kg = mass;
  s.dt_s = dt;
  const double arm = radius - overlap;
  s.relative_velocity = vel - cross(omega * arm, normal);
  const physics::ContactForce f = law(s, spring);
  wall_force = f.normal_n + f.tangential_n;
  force += wall_force;
  torque += cross(normal, f.tangential_n) * (-arm);
}

// Particle p's contacts with both side walls, added to its force and torque. Reads the particle
// as the pair pass packed it (in cache: its pairs were just evaluated). Returns the larger
// overlap / radius.
template <class Law>
double add_wall_contacts(const Law& law, double dt_s, const double* packed, std::size_t p, SideWalls& walls,
                         Vec3& force, Vec3& torque) {
  const double y = packed[1], r = packed[3], mass = packed[11];
  const Vec3 velocity{packed[4], packed[5], packed[6]}, omega{packed[8], packed[9], packed[10]};
  const double over_lo = r - (y - walls.y_lo_m), over_hi = r - (walls.y_hi_m - y);
  wall_contact(law, dt_s, over_lo, Vec3{0, 1, 0}, r, mass, velocity, omega, walls.spring_lo_m[p], force, torque,
               walls.force_lo_n[p]);
  wall_contact(law, dt_s, over_hi, Vec3{0, -1, 0}, r, mass, velocity, omega, walls.spring_hi_m[p], force, torque,
               walls.force_hi_n[p]);
  return std::max(over_lo, over_hi) / r;
}

}  // namespace

void SideWalls::prepare(const ParticleStore& particles, std::size_t n, std::uint64_t list_generation) {
  if (spring_lo_m.size() != n) {
    spring_lo_m.assign(n, Vec3{});
    spring_hi_m.assign(n, Vec3{});
    force_lo_n.assign(n, Vec3{});
    force_hi_n.assign(n, Vec3{});
  }
  if (candidates_generation == list_generation) return;
  // The grains that may touch a side wall before the next list build: within the skin of one
  // now (a grain moves at most the skin from here before the next build, half of it when the
  // list was just built) or still holding a wall spring or force.
  is_candidate.assign(n, 0);
  for (std::size_t p = 0; p < n; ++p) {
    if (particles.role[p] != Role::gouge) continue;
    const double r = particles.radius_m[p];
    const double y = particles.position_m[p].y;
    const double gap = std::min(y - y_lo_m, y_hi_m - y) - r;
    const bool holds = spring_lo_m[p] != Vec3{} || spring_hi_m[p] != Vec3{} || force_lo_n[p] != Vec3{} ||
                       force_hi_n[p] != Vec3{};
    if (gap < skin_m || holds) is_candidate[p] = 1;
  }
  candidates_generation = list_generation;
}

double SideWalls::add_to(const ForcePass& pass, const std::int32_t* list, std::size_t count) {
  double worst = 0.0;
  std::visit(
      [&](const auto& l) {
        for (std::size_t q = 0; q < count; ++q) {
          const auto p = static_cast<std::size_t>(list[q]);
          if (is_candidate[p])
            worst = std::max(worst, add_wall_contacts(l, pass.dt_s, pass.contacts.packed(p), p, *this,
                                                      pass.particles.force_n[p], pass.particles.torque_n_m[p]));
        }
      },
      law);
  return worst;
}

}  // namespace gouge
