#include "engine/parallel.h"
#include "engine/contact_forces.h"

#include <algorithm>
#include <cmath>

namespace gouge {

namespace {

template <class Law>
ForcePassResult evaluate_pairs(const Law& law, double dt, const Box& box,
                               const ParticleStore& particles, PairList& pairs) {
  const std::size_t count = pairs.size();
  const Vec3* x = particles.position_m.data();
  const Vec3* v = particles.velocity_m_per_s.data();
  const Vec3* w = particles.angular_velocity_rad_per_s.data();
  const double* rad = particles.radius_m.data();
  const double lx = box.length().x, ly = box.length().y;
  const bool py = box.periodic[1];
  double worst = 0.0;
#pragma omp parallel for schedule(static) reduction(max : worst) if (count > kParallelMinimum)
  for (std::size_t k = 0; k < count; ++k) {
    const std::int32_t a = pairs.i[k], b = pairs.j[k];
    Vec3 d = x[a] - x[b];
    // positions are kept inside the box, so one shift is the minimum image
    if (d.x > 0.5 * lx) d.x -= lx; else if (d.x < -0.5 * lx) d.x += lx;
    if (py) { if (d.y > 0.5 * ly) d.y -= ly; else if (d.y < -0.5 * ly) d.y += ly; }
    const double r2 = norm2(d);
    const double rsum = rad[a] + rad[b];
    if (r2 >= rsum * rsum) {
      pairs.spring_m[k] = Vec3{};
      pairs.force_on_i_n[k] = Vec3{};
      pairs.torque_on_i_n_m[k] = Vec3{};
      pairs.torque_on_j_n_m[k] = Vec3{};
      continue;
    }
    const double dist = std::sqrt(r2);
    physics::ContactState s;
    s.normal = d * (1.0 / dist);
    s.overlap_m = rsum - dist;
    s.effective_radius_m = pairs.effective_radius_m[k];
    s.radius_sum_m = rsum;
    s.effective_mass_kg = pairs.effective_mass_kg[k];
    s.dt_s = dt;
    const double arm_a = rad[a] - 0.5 * s.overlap_m, arm_b = rad[b] - 0.5 * s.overlap_m;
    // contact-point velocities: v + w x arm, arm_a = -arm_a n, arm_b = +arm_b n
    s.relative_velocity = v[a] - v[b] - cross(w[a] * arm_a + w[b] * arm_b, s.normal);
    const physics::ContactForce f = law(s, pairs.spring_m[k]);
    const Vec3 total = f.normal_n + f.tangential_n;
    const Vec3 nxf = cross(s.normal, f.tangential_n);
    pairs.force_on_i_n[k] = total;
    pairs.torque_on_i_n_m[k] = nxf * (-arm_a);
    pairs.torque_on_j_n_m[k] = nxf * (-arm_b);
    worst = std::max(worst, s.overlap_m / std::min(rad[a], rad[b]));
  }
  return {worst, -1};
}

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

}  // namespace

ForcePassResult compute_contact_forces(const ContactLaw& law, double dt_s, const Box& box,
                                       ParticleStore& particles, std::size_t local_count,
                                       PairList& pairs, SideWalls& walls) {
  ForcePassResult result =
      std::visit([&](const auto& l) { return evaluate_pairs(l, dt_s, box, particles, pairs); }, law);

  const std::size_t n = local_count;
  Vec3* f = particles.force_n.data();
  Vec3* t = particles.torque_n_m.data();
  const Vec3* fk = pairs.force_on_i_n.data();
  const Vec3* tik = pairs.torque_on_i_n_m.data();
  const Vec3* tjk = pairs.torque_on_j_n_m.data();
  if (walls.present && walls.spring_lo_m.size() != n) {
    walls.spring_lo_m.assign(n, Vec3{});
    walls.spring_hi_m.assign(n, Vec3{});
    walls.force_lo_n.assign(n, Vec3{});
    walls.force_hi_n.assign(n, Vec3{});
  }
  double wall_worst = 0.0;
#pragma omp parallel for schedule(static) reduction(max : wall_worst) if (n > kParallelMinimum)
  for (std::size_t p = 0; p < n; ++p) {
    Vec3 fp{}, tp{};
    // partners by id: those with smaller ids (p is their j), then the larger (p is i)
    for (std::int32_t q = pairs.first_of_j[p]; q < pairs.first_of_j[p + 1]; ++q) {
      const std::int32_t k = pairs.pairs_of_j[q];
      fp -= fk[k];
      tp += tjk[k];
    }
    for (std::int32_t k = pairs.first_of_i[p]; k < pairs.first_of_i[p + 1]; ++k) {
      fp += fk[k];
      tp += tik[k];
    }
    if (walls.present && particles.role[p] == Role::gouge) {
      const double r = particles.radius_m[p];
      const double y = particles.position_m[p].y;
      const double over_lo = r - (y - walls.y_lo_m), over_hi = r - (walls.y_hi_m - y);
      std::visit(
          [&](const auto& l) {
            wall_contact(l, dt_s, over_lo, Vec3{0, 1, 0}, r, particles.mass_kg[p],
                         particles.velocity_m_per_s[p], particles.angular_velocity_rad_per_s[p],
                         walls.spring_lo_m[p], fp, tp, walls.force_lo_n[p]);
            wall_contact(l, dt_s, over_hi, Vec3{0, -1, 0}, r, particles.mass_kg[p],
                         particles.velocity_m_per_s[p], particles.angular_velocity_rad_per_s[p],
                         walls.spring_hi_m[p], fp, tp, walls.force_hi_n[p]);
          },
          walls.law);
      wall_worst = std::max(wall_worst, std::max(over_lo, over_hi) / r);
    }
    f[p] = fp;
    t[p] = tp;
  }
  if (wall_worst > result.max_overlap_fraction) result = {wall_worst, -1};
  return result;
}

}  // namespace gouge
