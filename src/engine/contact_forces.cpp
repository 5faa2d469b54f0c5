#include "engine/parallel.h"
#include "engine/contact_forces.h"

#include "engine/lane_kernels.h"

#include <algorithm>
#include <cmath>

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

// The grains that may touch a side wall before the next list build (SideWalls::candidates):
// within the skin of one now (a grain moves at most the skin from here before the next build,
// half of it when the list was just built) or still holding a wall spring or force.
void list_wall_candidates(const ParticleStore& particles, std::size_t n, SideWalls& walls) {
  walls.candidates.clear();
  for (std::size_t p = 0; p < n; ++p) {
    if (particles.role[p] != Role::gouge) continue;
    const double r = particles.radius_m[p];
    const double y = particles.position_m[p].y;
    const double gap = std::min(y - walls.y_lo_m, walls.y_hi_m - y) - r;
    const bool holds = walls.spring_lo_m[p] != Vec3{} || walls.spring_hi_m[p] != Vec3{} ||
                       walls.force_lo_n[p] != Vec3{} || walls.force_hi_n[p] != Vec3{};
    if (gap < walls.skin_m || holds) walls.candidates.push_back(static_cast<std::int32_t>(p));
  }
}

// The side walls, after the pairs (the same order of sums on every rank). Returns the largest
// overlap / radius against a wall.
template <class Law>
double add_wall_contacts(const Law& law, double dt_s, ParticleStore& particles, SideWalls& walls) {
  double worst = 0.0;
  const std::size_t count = walls.candidates.size();
#pragma omp parallel for schedule(static) reduction(max : worst) if (count > kParallelMinimum)
  for (std::size_t c = 0; c < count; ++c) {
    const std::size_t p = static_cast<std::size_t>(walls.candidates[c]);
    const double r = particles.radius_m[p];
    const double y = particles.position_m[p].y;
    const double over_lo = r - (y - walls.y_lo_m), over_hi = r - (walls.y_hi_m - y);
    Vec3& fp = particles.force_n[p];
    Vec3& tp = particles.torque_n_m[p];
    wall_contact(law, dt_s, over_lo, Vec3{0, 1, 0}, r, particles.mass_kg[p], particles.velocity_m_per_s[p],
                 particles.angular_velocity_rad_per_s[p], walls.spring_lo_m[p], fp, tp, walls.force_lo_n[p]);
    wall_contact(law, dt_s, over_hi, Vec3{0, -1, 0}, r, particles.mass_kg[p], particles.velocity_m_per_s[p],
                 particles.angular_velocity_rad_per_s[p], walls.spring_hi_m[p], fp, tp, walls.force_hi_n[p]);
    worst = std::max(worst, std::max(over_lo, over_hi) / r);
  }
  return worst;
}

}  // namespace

ForcePassResult compute_contact_forces(const ContactLaw& law, double dt_s, const Box& box,
                                       ParticleStore& particles, std::size_t local_count,
                                       PairList& pairs, SideWalls& walls) {
  ForcePassResult result{evaluate_pair_forces(law, dt_s, box, particles, pairs), -1};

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
  constexpr std::int32_t kSumPrefetch = 16;
  const std::int32_t count_j = static_cast<std::int32_t>(pairs.pairs_of_j.size());
  const bool prefetch = pairs.size() * 3 * sizeof(Vec3) > kPairKernelPrefetchBytes;
#pragma omp parallel for schedule(static) if (n > kParallelMinimum)
  for (std::size_t p = 0; p < n; ++p) {
    Vec3 fp{}, tp{};
    // partners by id: those with smaller ids (p is their j), then the larger (p is i)
    for (std::int32_t q = pairs.first_of_j[p]; q < pairs.first_of_j[p + 1]; ++q) {
      const std::int32_t k = pairs.pairs_of_j[q];
      // (these pairs are scattered: fetch those a few particles ahead)
      if (prefetch && q + kSumPrefetch < count_j) {
        __builtin_prefetch(fk + pairs.pairs_of_j[q + kSumPrefetch]);
        __builtin_prefetch(tjk + pairs.pairs_of_j[q + kSumPrefetch]);
      }
      fp -= fk[k];
      tp += tjk[k];
    }
    for (std::int32_t k = pairs.first_of_i[p]; k < pairs.first_of_i[p + 1]; ++k) {
      fp += fk[k];
      tp += tik[k];
    }
    f[p] = fp;
    t[p] = tp;
  }
  double wall_worst = 0.0;
  if (walls.present) {
    if (walls.candidates_generation != pairs.generation) {
      list_wall_candidates(particles, n, walls);
      walls.candidates_generation = pairs.generation;
    }
    std::visit([&](const auto& l) { wall_worst = add_wall_contacts(l, dt_s, particles, walls); }, walls.law);
  }
  if (wall_worst > result.max_overlap_fraction) result = {wall_worst, -1};
  return result;
}

}  // namespace gouge
