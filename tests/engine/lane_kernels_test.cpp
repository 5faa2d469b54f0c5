// The SIMD pair kernels against the scalar law, pair by pair: every instruction set this CPU
// runs must give the same bits as the scalar reference, and the scalar reference must be the
// contact law of physics/ applied to each pair on its own (an independent loop written here).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include "engine/lane_kernels.h"
#include "physics/material.h"
#include "physics/restitution.h"

namespace gouge {
namespace {

struct PairCase {
  Box box;
  ParticleStore particles;
  PairList pairs;
};

// `count` pairs among 3 count particles scattered in a periodic-x box, most of them touching
// (some across the periodic boundary), some sliding, some with an old spring out of the plane.
PairCase random_pairs(std::size_t count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  PairCase c;
  c.box.lo = {0, 0, 0};
  c.box.hi = {0.01, 0.005, 0.01};
  c.box.periodic = {true, false, false};
  const std::size_t n = 3 * count + 2;
  auto& ps = c.particles;
  for (std::size_t p = 0; p < n; ++p) {
    ps.position_m.push_back({u(rng) * 0.01, u(rng) * 0.005, u(rng) * 0.01});
    ps.velocity_m_per_s.push_back({u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5});
    ps.angular_velocity_rad_per_s.push_back({1e3 * (u(rng) - 0.5), 1e3 * (u(rng) - 0.5), 1e3 * (u(rng) - 0.5)});
    ps.radius_m.push_back(2.5e-4 * (0.9 + 0.2 * u(rng)));
    ps.mass_kg.push_back(1.7e-7 * (0.9 + 0.2 * u(rng)));  // (packed with the particle; the walls read it)
    ps.id.push_back(static_cast<std::int64_t>(p));
  }
  for (std::size_t k = 0; k < count; ++k) {
    const std::int32_t a = static_cast<std::int32_t>(rng() % n);
    std::int32_t b = static_cast<std::int32_t>(rng() % n);
    if (b == a) b = (a + 1) % static_cast<std::int32_t>(n);
    // place b near a: overlapping by up to 1 % of the radii, or apart (a Verlet pair not touching)
    const double rsum = ps.radius_m[a] + ps.radius_m[b];
    const double gap = u(rng) < 0.7 ? -0.01 * rsum * u(rng) : 0.05 * rsum * u(rng);
    Vec3 dir{u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5};
    dir = dir * (1.0 / norm(dir));
    Vec3 xb = ps.position_m[a] + dir * (rsum + gap);
    xb.x = std::fmod(xb.x + 0.01, 0.01);  // across the periodic boundary when it wraps
    ps.position_m[b] = xb;
    c.pairs.i.push_back(a);
    c.pairs.j.push_back(b);
    const double ra = ps.radius_m[a], rb = ps.radius_m[b];
    c.pairs.effective_radius_m.push_back(ra * rb / (ra + rb));
    c.pairs.effective_mass_kg.push_back(1e-7 * (0.5 + u(rng)));
    const double scale = u(rng) < 0.3 ? 0.0 : 1e-6 * u(rng) * (u(rng) < 0.2 ? 50.0 : 1.0);  // some slide
    c.pairs.spring_m.push_back({scale * (u(rng) - 0.5), scale * (u(rng) - 0.5), scale * (u(rng) - 0.5)});
  }
  c.pairs.force_on_i_n.assign(count, Vec3{9, 9, 9});  // overwritten
  c.pairs.torque_on_i_n_m.assign(count, Vec3{9, 9, 9});
  c.pairs.torque_on_j_n_m.assign(count, Vec3{9, 9, 9});
  return c;
}

std::vector<ContactLaw> laws() {
  const double g = 22e9, nu = 0.25, y = physics::youngs_modulus_pa(g, nu);
  HertzMindlinLaw hertz;
  hertz.params = {physics::effective_youngs_modulus_pa(y, nu), physics::effective_shear_modulus_pa(y, nu), 0.5,
                  physics::exact_hertz_damping_factor(0.5)};
  LinearSpringDashpotLaw linear;
  linear.params = {1e6, 3e5, 0.6, 0.2, 0.0, 0.0};
  LinearSpringDashpotLaw scaled = linear;
  scaled.params.stiffness_modulus_pa = 1e10;
  scaled.params.tangential_to_normal = 0.3;
  HertzMindlinLaw frictionless = hertz;
  frictionless.params.friction = 0.0;
  return {hertz, linear, scaled, frictionless};
}

bool same_bits(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(Vec3)) == 0;
}

TEST(LaneKernels, EveryInstructionSetGivesTheScalarBits) {
  int compared = 0;
  for (std::size_t count : {1u, 7u, 8u, 9u, 17u, 1001u}) {
    for (const ContactLaw& law : laws()) {
      PairCase reference = random_pairs(count, 7 + count);
      const double dt = 5e-8;
      const double worst_ref = evaluate_pair_forces(law, dt, reference.box, reference.particles, reference.pairs,
                                                    KernelIsa::scalar);
      for (KernelIsa isa : {KernelIsa::portable, KernelIsa::avx2, KernelIsa::avx512}) {
        if (!cpu_runs(isa)) continue;
        PairCase c = random_pairs(count, 7 + count);
        const double worst = evaluate_pair_forces(law, dt, c.box, c.particles, c.pairs, isa);
        SCOPED_TRACE(name_of(isa) + ", " + std::to_string(count) + " pairs, law " + std::to_string(law.index()));
        EXPECT_EQ(worst, worst_ref);
        EXPECT_TRUE(same_bits(c.pairs.spring_m, reference.pairs.spring_m));
        EXPECT_TRUE(same_bits(c.pairs.force_on_i_n, reference.pairs.force_on_i_n));
        EXPECT_TRUE(same_bits(c.pairs.torque_on_i_n_m, reference.pairs.torque_on_i_n_m));
        EXPECT_TRUE(same_bits(c.pairs.torque_on_j_n_m, reference.pairs.torque_on_j_n_m));
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 0);  // the portable kernel runs everywhere
}

// The scalar kernel is the law of physics/ on each pair: written out here once more, from the
// definitions (minimum image in x, normal from j to i, lever arms r - overlap / 2).
TEST(LaneKernels, ScalarKernelIsTheContactLawPairByPair) {
  const std::size_t count = 2000;
  for (const ContactLaw& law : laws()) {
    PairCase c = random_pairs(count, 99);
    const PairCase before = c;
    const double dt = 5e-8;
    const double worst = evaluate_pair_forces(law, dt, c.box, c.particles, c.pairs, KernelIsa::scalar);
    double expected_worst = 0.0;
    int touching = 0, sliding = 0;
    for (std::size_t k = 0; k < count; ++k) {
      const auto& ps = before.particles;
      const std::int32_t a = before.pairs.i[k], b = before.pairs.j[k];
      Vec3 d = ps.position_m[a] - ps.position_m[b];
      d.x -= 0.01 * std::nearbyint(d.x / 0.01);
      const double dist = norm(d), rsum = ps.radius_m[a] + ps.radius_m[b];
      if (dist >= rsum) {
        EXPECT_EQ(c.pairs.force_on_i_n[k], Vec3{});
        EXPECT_EQ(c.pairs.spring_m[k], Vec3{});
        continue;
      }
      ++touching;
      physics::ContactState s;
      s.normal = d * (1.0 / dist);
      s.overlap_m = rsum - dist;
      s.effective_radius_m = before.pairs.effective_radius_m[k];
      s.effective_mass_kg = before.pairs.effective_mass_kg[k];
      s.radius_sum_m = rsum;
      s.dt_s = dt;
      const double arm_a = ps.radius_m[a] - 0.5 * s.overlap_m, arm_b = ps.radius_m[b] - 0.5 * s.overlap_m;
      s.relative_velocity = ps.velocity_m_per_s[a] - ps.velocity_m_per_s[b] -
                            cross(ps.angular_velocity_rad_per_s[a] * arm_a + ps.angular_velocity_rad_per_s[b] * arm_b, s.normal);
      Vec3 spring = before.pairs.spring_m[k];
      const physics::ContactForce f = std::visit([&](const auto& l) { return l(s, spring); }, law);
      const Vec3 total = f.normal_n + f.tangential_n;
      const Vec3 nxf = cross(s.normal, f.tangential_n);
      const double limit = std::visit([](const auto& l) { return l.params.friction; }, law) *
                           std::max(dot(f.normal_n, s.normal), 0.0);
      if (norm(f.tangential_n) >= limit * (1 - 1e-12) && limit > 0) ++sliding;
      // (the tolerance: the nearbyint image above is computed differently from the kernel's)
      const auto near = [](const Vec3& x, const Vec3& y) { return norm(x - y) <= 1e-12 * (norm(y) + 1e-30); };
      EXPECT_TRUE(near(c.pairs.force_on_i_n[k], total)) << k;
      EXPECT_TRUE(near(c.pairs.spring_m[k], spring)) << k;
      EXPECT_TRUE(near(c.pairs.torque_on_i_n_m[k], nxf * (-arm_a))) << k;
      EXPECT_TRUE(near(c.pairs.torque_on_j_n_m[k], nxf * (-arm_b))) << k;
      expected_worst = std::max(expected_worst, s.overlap_m / std::min(ps.radius_m[a], ps.radius_m[b]));
    }
    EXPECT_NEAR(worst, expected_worst, 1e-12);
    EXPECT_GT(touching, 1000);  // the case has what it is meant to have
    if (std::visit([](const auto& l) { return l.params.friction; }, law) > 0) {
      EXPECT_GT(sliding, 20);
    }
  }
}

TEST(LaneKernels, TheChosenKernelRunsOnThisCpu) {
  EXPECT_TRUE(cpu_runs(KernelIsa::scalar));
  EXPECT_TRUE(cpu_runs(KernelIsa::portable));
  EXPECT_TRUE(cpu_runs(best_kernel()));
}

}  // namespace
}  // namespace gouge

namespace gouge {
namespace {

// A 10 x 5 x 10 mm box, periodic along x only (as the shear cell).
Box periodic_x_box() {
  Box box;
  box.lo = {0, 0, 0};
  box.hi = {0.01, 0.005, 0.01};
  box.periodic = {true, false, false};
  return box;
}

// The integrator's view of these particles in the box of periodic_x_box (10 x 5 mm across).
IntegrationData integration_data_of(std::vector<Vec3>& x, std::vector<Vec3>& v, std::vector<Vec3>& w,
                                    const std::vector<Vec3>& f, const std::vector<Vec3>& t,
                                    const std::vector<double>& im, const std::vector<double>& ii, double dt) {
  IntegrationData d;
  d.count = x.size();
  d.position = reinterpret_cast<double*>(x.data());
  d.velocity = reinterpret_cast<double*>(v.data());
  d.angular_velocity = reinterpret_cast<double*>(w.data());
  d.force = reinterpret_cast<const double*>(f.data());
  d.torque = reinterpret_cast<const double*>(t.data());
  d.inverse_mass = im.data();
  d.inverse_inertia = ii.data();
  d.dt_s = dt;
  d.length_x_m = 0.01;
  d.length_y_m = 0.005;
  return d;
}

// The Verlet list's displacement check on every instruction set against the minimum image of
// core/, particle by particle: with one particle over the limit (anywhere, across the periodic
// boundary too) the answer is yes, with none it is no.
TEST(LaneKernels, DisplacementCheckFindsTheOneParticleThatMoved) {
  const Box box = periodic_x_box();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double limit = 2.5e-5;
  for (std::size_t n : {1u, 5u, 8u, 13u, 3000u}) {
    std::vector<Vec3> ref(n), x(n);
    for (std::size_t p = 0; p < n; ++p) {
      ref[p] = {u(rng) * 0.01, u(rng) * 0.005, u(rng) * 0.01};
      if (p % 7 == 0) ref[p].x = p % 2 ? 1e-7 : 0.01 - 1e-7;  // at the periodic boundary
      Vec3 step{u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5};
      x[p] = ref[p] + step * (0.9 * limit / norm(step));  // within the limit
      x[p].x = std::fmod(x[p].x + 0.01, 0.01);
    }
    for (KernelIsa isa : {KernelIsa::scalar, KernelIsa::portable, KernelIsa::avx2, KernelIsa::avx512}) {
      if (!cpu_runs(isa)) continue;
      SCOPED_TRACE(name_of(isa) + ", " + std::to_string(n) + " particles");
      EXPECT_FALSE(any_moved(x, ref, 0, n, box, limit * limit, isa));
      for (std::size_t moved : {std::size_t(0), n / 2, n - 1}) {
        std::vector<Vec3> y = x;
        y[moved] = ref[moved] + Vec3{-1.1 * limit, 0, 0};  // across x = 0 when ref is near it
        y[moved].x = std::fmod(y[moved].x + 0.01, 0.01);
        ASSERT_GT(norm(minimum_image(box, ref[moved], y[moved])), limit);
        EXPECT_TRUE(any_moved(y, ref, 0, n, box, limit * limit, isa)) << moved;
        // the last particles are outside `count`: not looked at
        if (moved == n - 1 && n > 1) {
          EXPECT_FALSE(any_moved(y, ref, 0, n - 1, box, limit * limit, isa));
        }
      }
    }
  }
}

}  // namespace
}  // namespace gouge

namespace gouge {
namespace {

// The integrator's half steps on every instruction set give the scalar bits, and the scalar
// one is velocity Verlet as written out here (with the wrap into a periodic box).
TEST(LaneKernels, IntegratorHalfStepsAreVelocityVerletOnEveryInstructionSet) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t n : {1u, 6u, 8u, 9u, 1003u}) {
    std::vector<Vec3> x(n), v(n), w(n), f(n), t(n);
    std::vector<double> im(n), ii(n);
    for (std::size_t p = 0; p < n; ++p) {
      x[p] = {u(rng) * 0.01, u(rng) * 0.005, u(rng) * 0.01};
      if (p % 5 == 0) x[p].x = p % 2 ? 1e-9 : 0.01 - 1e-9;  // at x = 0 or x = Lx
      v[p] = {20 * (u(rng) - 0.5), 20 * (u(rng) - 0.5), u(rng) - 0.5};
      if (p % 5 == 0) v[p].x = p % 2 ? -5.0 : 5.0;  // towards that boundary
      w[p] = {u(rng), u(rng), u(rng)};
      f[p] = {u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5};
      t[p] = {u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5};
      im[p] = 1e7 * (0.5 + u(rng));
      ii[p] = 1e14 * (0.5 + u(rng));
    }
    const double dt = 5e-8, lx = 0.01;
    auto run = [&](KernelIsa isa, bool drift) {
      std::vector<Vec3> xs = x, vs = v, ws = w;
      IntegrationData d = integration_data_of(xs, vs, ws, f, t, im, ii, dt);
      d.half_gravity_kick[2] = -9.81 * 0.5 * dt;
      integrate(d, drift, isa);
      return std::vector<std::vector<Vec3>>{xs, vs, ws};
    };
    for (bool drift : {true, false}) {
      const auto reference = run(KernelIsa::scalar, drift);
      int wrapped = 0;
      for (std::size_t p = 0; p < n; ++p) {
        const Vec3 v1 = v[p] + (f[p] * (0.5 * dt * im[p]) + Vec3{0, 0, -9.81 * 0.5 * dt});
        EXPECT_EQ(reference[1][p], v1);
        EXPECT_EQ(reference[2][p], w[p] + t[p] * (0.5 * dt * ii[p]));
        Vec3 x1 = drift ? x[p] + v1 * dt : x[p];
        if (x1.x >= lx) x1.x -= lx, ++wrapped;
        if (x1.x < 0) x1.x += lx, ++wrapped;
        EXPECT_EQ(reference[0][p], x1);
      }
      if (drift && n > 5) {
        EXPECT_GT(wrapped, 0);
      }
      for (KernelIsa isa : {KernelIsa::portable, KernelIsa::avx2, KernelIsa::avx512}) {
        if (!cpu_runs(isa)) continue;
        const auto lanes = run(isa, drift);
        for (int a = 0; a < 3; ++a) EXPECT_TRUE(same_bits(lanes[a], reference[a])) << name_of(isa) << " " << n;
      }
    }
  }
}

}  // namespace
}  // namespace gouge

namespace gouge {
namespace {

// The displacement check made one step ahead (any_will_move) against the check made after the
// step (integrate's drift, then any_moved), on every instruction set: for particles that land
// anywhere from 0.5 to 1.5 times the limit from their reference, across the periodic boundary
// too, the ahead check says yes whenever the check after the drift does, and no when every
// particle lands inside the limit.
TEST(LaneKernels, DisplacementCheckAheadAgreesWithTheCheckAfterTheDrift) {
  const Box box = periodic_x_box();
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double limit = 2.5e-5, dt = 5e-8;
  int said_yes = 0, said_no = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const std::size_t n = 1 + trial % 19;
    std::vector<Vec3> x(n), v(n), f(n), ref(n), w(n), t(n);
    std::vector<double> im(n), ii(n, 1.0);
    const double reach = 0.5 + u(rng);  // where the farthest particle lands, in limits
    for (std::size_t p = 0; p < n; ++p) {
      x[p] = {u(rng) * 0.01, u(rng) * 0.005, u(rng) * 0.01};
      if (p % 3 == 0) x[p].x = p % 2 ? 1e-7 : 0.01 - 1e-7;
      v[p] = {20 * (u(rng) - 0.5), 20 * (u(rng) - 0.5), u(rng) - 0.5};
      f[p] = {u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5};
      im[p] = 1e7 * (0.5 + u(rng));
      // the reference at `reach` (the last particle) or less from where the drift takes x
      const Vec3 v1 = v[p] + f[p] * (0.5 * dt * im[p]);
      Vec3 dir{u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5};
      const double here = p + 1 == n ? reach : reach * u(rng);
      ref[p] = x[p] + v1 * dt - dir * (here * limit / norm(dir));
      ref[p].x = std::fmod(ref[p].x + 0.02, 0.01);
    }
    const IntegrationData d = integration_data_of(x, v, w, f, t, im, ii, dt);
    for (KernelIsa isa : {KernelIsa::scalar, KernelIsa::portable, KernelIsa::avx2, KernelIsa::avx512}) {
      if (!cpu_runs(isa)) continue;
      SCOPED_TRACE(name_of(isa) + ", trial " + std::to_string(trial));
      const double ahead_limit = limit * (1.0 - 1e-9);
      const bool ahead = any_will_move(d, ref, box, ahead_limit * ahead_limit, isa);
      std::vector<Vec3> xs = x, vs = v, ws = w;
      integrate(integration_data_of(xs, vs, ws, f, t, im, ii, dt), true, isa);
      const bool moved = any_moved(xs, ref, 0, n, box, limit * limit, isa);
      if (moved) {
        EXPECT_TRUE(ahead);
      }
      if (reach < 0.999) {
        EXPECT_FALSE(ahead);
      }
      if (reach > 1.001) {
        EXPECT_TRUE(ahead);
      }
      (ahead ? said_yes : said_no)++;
    }
  }
  EXPECT_GT(said_yes, 100);
  EXPECT_GT(said_no, 100);
}

// The integrator's own displacement checks (a reference given): the drift's answer is
// any_moved's on the positions it left, the second kick's is any_will_move's on the velocities
// it left, on every instruction set, and the particles get the same bits as without a check.
TEST(LaneKernels, IntegratorChecksOnTheWayGiveTheSeparateChecksAnswers) {
  const Box box = periodic_x_box();
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double limit = 2.5e-5, dt = 5e-8;
  int said_yes[2] = {0, 0}, said_no[2] = {0, 0};
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = 1 + trial % 21;
    std::vector<Vec3> x(n), v(n), f(n), ref(n), w(n), t(n);
    std::vector<double> im(n), ii(n, 2.0);
    for (std::size_t p = 0; p < n; ++p) {
      x[p] = {u(rng) * 0.01, u(rng) * 0.005, u(rng) * 0.01};
      if (p % 3 == 0) x[p].x = p % 2 ? 1e-7 : 0.01 - 1e-7;
      v[p] = {20 * (u(rng) - 0.5), 20 * (u(rng) - 0.5), u(rng) - 0.5};
      w[p] = {u(rng), u(rng), u(rng)};
      f[p] = {u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5};
      t[p] = {u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5};
      im[p] = 1e7 * (0.5 + u(rng));
      // the reference from 0 to 1.2 limits from where a step's drift takes x, across x = 0 too
      Vec3 dir{u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5};
      ref[p] = x[p] + v[p] * dt - dir * (1.2 * u(rng) * limit / norm(dir));
      ref[p].x = std::fmod(ref[p].x + 0.02, 0.01);
    }
    for (KernelIsa isa : {KernelIsa::scalar, KernelIsa::portable, KernelIsa::avx2, KernelIsa::avx512}) {
      if (!cpu_runs(isa)) continue;
      SCOPED_TRACE(name_of(isa) + ", trial " + std::to_string(trial));
      for (const bool drift : {true, false}) {
        std::vector<Vec3> xa = x, va = v, wa = w, xb = x, vb = v, wb = w;
        IntegrationData plain = integration_data_of(xa, va, wa, f, t, im, ii, dt);
        plain.half_gravity_kick[2] = -9.81 * 0.5 * dt;
        EXPECT_FALSE(integrate(plain, drift, isa));  // (no reference: no check)
        IntegrationData checked = integration_data_of(xb, vb, wb, f, t, im, ii, dt);
        checked.half_gravity_kick[2] = plain.half_gravity_kick[2];
        checked.reference = reinterpret_cast<const double*>(ref.data());
        checked.limit2 = limit * limit;
        const bool answer = integrate(checked, drift, isa);
        ASSERT_EQ(xa, xb);
        ASSERT_EQ(va, vb);
        ASSERT_EQ(wa, wb);
        const bool separate = drift ? any_moved(xa, ref, 0, n, box, limit * limit, isa)
                                    : any_will_move(plain, ref, box, limit * limit, isa);
        EXPECT_EQ(answer, separate);
        (answer ? said_yes : said_no)[drift]++;
      }
    }
  }
  for (int drift = 0; drift < 2; ++drift) {
    EXPECT_GT(said_yes[drift], 100) << drift;
    EXPECT_GT(said_no[drift], 100) << drift;
  }
}

// The check of slots [first, end) looks at those slots only.
TEST(LaneKernels, DisplacementCheckOfARangeLooksAtThatRangeOnly) {
  Box box;
  box.hi = {1, 1, 1};
  std::vector<Vec3> ref(20, Vec3{0.5, 0.5, 0.5}), x = ref;
  x[3].z += 0.1;  // moved, outside [4, 20)
  for (KernelIsa isa : {KernelIsa::scalar, KernelIsa::portable, KernelIsa::avx2, KernelIsa::avx512}) {
    if (!cpu_runs(isa)) continue;
    EXPECT_FALSE(any_moved(x, ref, 4, 20, box, 0.01 * 0.01, isa)) << name_of(isa);
    EXPECT_TRUE(any_moved(x, ref, 3, 20, box, 0.01 * 0.01, isa)) << name_of(isa);
    EXPECT_FALSE(any_moved(x, ref, 3, 3, box, 0.01 * 0.01, isa)) << name_of(isa);
  }
}

// Each particle's sum of its pairs' results, in the order of its partners' ids (as j, then as
// i), written out here as a plain loop: every instruction set must give its bits, for the
// particles asked for and no other.
TEST(LaneKernels, PerParticleSumsAreThePairsInPartnerOrderOnEveryInstructionSet) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const std::size_t n = 300;
  PairCase c = random_pairs(1, 3);  // (a valid box and law data; the pairs are made below)
  ParticleStore& ps = c.particles;
  ps = ParticleStore{};
  for (std::size_t p = 0; p < n; ++p) {
    ps.id.push_back(static_cast<std::int64_t>(p));
    ps.position_m.push_back({0.001 * static_cast<double>(p % 10), 0.001, 0.001});
    ps.velocity_m_per_s.push_back({});
    ps.angular_velocity_rad_per_s.push_back({});
    ps.radius_m.push_back(2.5e-4);
    ps.mass_kg.push_back(1e-7);
  }
  // pairs by (i, j), i < j, 0 to 12 partners each (the last particles have none as i)
  PairList& pl = c.pairs;
  pl = PairList{};
  pl.first_of_i.push_back(0);
  std::vector<std::vector<std::int32_t>> as_j(n);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      if (rng() % 100 >= 4) continue;
      as_j[b].push_back(static_cast<std::int32_t>(pl.i.size()));
      pl.i.push_back(static_cast<std::int32_t>(a));
      pl.j.push_back(static_cast<std::int32_t>(b));
      pl.force_on_i_n.push_back({u(rng), u(rng) * 1e3, u(rng) * 1e-3});
      pl.torque_on_i_n_m.push_back({u(rng), u(rng), u(rng)});
      pl.torque_on_j_n_m.push_back({u(rng), u(rng), u(rng)});
    }
    pl.first_of_i.push_back(static_cast<std::int32_t>(pl.i.size()));
  }
  pl.first_of_j.push_back(0);
  for (std::size_t p = 0; p < n; ++p) {
    for (const std::int32_t k : as_j[p]) pl.pairs_of_j.push_back(k);  // (by id of i: made in that order)
    pl.first_of_j.push_back(static_cast<std::int32_t>(pl.pairs_of_j.size()));
  }
  pl.effective_radius_m.assign(pl.size(), 1e-4);
  pl.effective_mass_kg.assign(pl.size(), 1e-7);
  pl.spring_m.assign(pl.size(), Vec3{});
  // every other particle, backwards, and the last one (no pairs as i)
  std::vector<std::int32_t> asked;
  for (std::size_t p = n; p-- > 0;)
    if (p % 2 == 0 || p == n - 1) asked.push_back(static_cast<std::int32_t>(p));
  std::vector<Vec3> force(n, Vec3{7, 7, 7}), torque(n, Vec3{7, 7, 7});
  for (const std::int32_t p : asked) {
    Vec3 f{}, t{};
    for (const std::int32_t k : as_j[p]) {
      f -= pl.force_on_i_n[k];
      t += pl.torque_on_j_n_m[k];
    }
    for (std::int32_t k = pl.first_of_i[p]; k < pl.first_of_i[p + 1]; ++k) {
      f += pl.force_on_i_n[k];
      t += pl.torque_on_i_n_m[k];
    }
    force[p] = f;
    torque[p] = t;
  }
  const ContactLaw law = laws()[0];
  for (KernelIsa isa : {KernelIsa::scalar, KernelIsa::portable, KernelIsa::avx2, KernelIsa::avx512}) {
    if (!cpu_runs(isa)) continue;
    SCOPED_TRACE(name_of(isa));
    ps.force_n.assign(n, Vec3{7, 7, 7});
    ps.torque_n_m.assign(n, Vec3{7, 7, 7});
    const PairPass pass(law, 5e-8, c.box, ps, pl, isa);
    pass.sum(asked.data(), asked.size(), ps);
    EXPECT_TRUE(same_bits(ps.force_n, force));
    EXPECT_TRUE(same_bits(ps.torque_n_m, torque));
  }
}


}  // namespace
}  // namespace gouge
