// The brittle-beam bond (physics/brittle_beam_bond.h) against beam theory and the Mohr-Coulomb
// criterion, worked out here from E, nu, C, tan phi: each mode's stiffness and strength alone,
// mixed loads on the failure line, compression, objectivity under a rigid rotation, bit-exact
// swap symmetry, the periodic seam, an undamped two-body oscillation, and a cantilever chain
// bent and twisted at its tip. Also the quaternion helpers (physics/quaternion.h).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <numbers>
#include <random>

#include "bonded_chain.h"
#include "core/snapshot.h"
#include "physics/brittle_beam_bond.h"
#include "physics/quaternion.h"

namespace gouge {
namespace {

using physics::BondBreak;
using physics::BondForce;
using physics::BondReference;
using physics::BondState;
using physics::BrittleBeamParams;
using physics::Quaternion;

constexpr double kPi = std::numbers::pi;

Vec3 unit(const Vec3& v) { return v / norm(v); }
double relative(double value, double expected) { return std::abs(value / expected - 1.0); }

// The material of the bond tests and the beam of a pair of radius-1 mm spheres, by hand.
constexpr double kE = 1e10, kNu = 0.25, kC = 2e7, kTanPhi = 0.7;
struct Beam {
  double length, radius, area, second_moment, polar_moment, shear_modulus;
  double kr, ks, kb, kt;
  double fn_max, fs_max, mb_max, mt_max;
  explicit Beam(double l, double r) : length(l), radius(r) {
    area = kPi * r * r;
    second_moment = kPi * r * r * r * r / 4.0;
    polar_moment = kPi * r * r * r * r / 2.0;
    shear_modulus = kE / (2.0 * (1.0 + kNu));
    kr = kE * area / l;
    ks = shear_modulus * area / l;
    kb = kE * second_moment / l;
    kt = shear_modulus * polar_moment / l;
    fn_max = area * kC / kTanPhi;
    fs_max = area * kC;
    mb_max = kC / kTanPhi * second_moment / r;
    mt_max = kC * polar_moment / r;
  }
};

BrittleBeamParams params() {
  BrittleBeamParams p;
  p.youngs_modulus_pa = kE;
  p.poisson_ratio = kNu;
  p.cohesion_pa = kC;
  p.tan_friction_angle = kTanPhi;
  return p;
}

// A bonded pair along a slanted direction, both spheres already turned (so that nothing rests
// on the body frames being the space frame); deformations are applied to this state.
struct Pair {
  double radius_i = 1e-3, radius_j = 1e-3, rest = 2e-3;
  Vec3 n0 = unit({1.0, 2.0, -0.5});
  Vec3 p1 = unit(cross(n0, {0.0, 0.0, 1.0}));  // two directions across the bond
  Vec3 p2 = cross(n0, p1);
  Quaternion qi0 = physics::normalised(Quaternion{0.3, -0.5, 0.7, 0.2});
  Quaternion qj0 = physics::normalised(Quaternion{-0.6, 0.1, 0.4, 0.9});
  BondReference ref = physics::make_bond_reference(n0 * rest, qi0, qj0);
  Beam beam{rest, 0.5 * rest};

  BondState state(const Vec3& branch, const Quaternion& turn_i = {}, const Quaternion& turn_j = {}) const {
    return {branch, turn_i * qi0, turn_j * qj0, radius_i, radius_j};
  }
  BondForce force(const BondState& s, const BrittleBeamParams& p = params()) const {
    return physics::brittle_beam_bond_force(p, ref, s);
  }
  // the loads of each mode alone
  BondState stretched(double delta) const { return state(n0 * (rest + delta)); }
  BondState sheared(double gamma) const { return state((n0 * std::cos(gamma) + p1 * std::sin(gamma)) * rest); }
  BondState bent(double theta) const {
    return state(n0 * rest, physics::from_axis_angle(p1, -0.5 * theta), physics::from_axis_angle(p1, 0.5 * theta));
  }
  BondState twisted(double psi) const {
    return state(n0 * rest, physics::from_axis_angle(n0, -0.5 * psi), physics::from_axis_angle(n0, 0.5 * psi));
  }
};

double vec_error(const Vec3& a, const Vec3& b) { return norm(a - b); }

// ---------------------------------------------------------------------------------------------
// Quaternions

TEST(Quaternion, rotation_matches_rodrigues_and_composes) {
  const Vec3 axis = unit({0.2, -0.9, 0.4});
  const double angle = 1.1;
  const Vec3 v{0.3, 0.5, -2.0};
  const Vec3 rodrigues = v * std::cos(angle) + cross(axis, v) * std::sin(angle) + axis * (dot(axis, v) * (1 - std::cos(angle)));
  const Quaternion q = physics::from_axis_angle(axis, angle);
  EXPECT_LT(vec_error(physics::rotate(q, v), rodrigues), 1e-15 * norm(v));
  EXPECT_LT(vec_error(physics::rotate_inverse(q, physics::rotate(q, v)), v), 1e-15 * norm(v));
  const Quaternion r = physics::from_axis_angle(unit({1.0, 1.0, 0.0}), -0.7);
  EXPECT_LT(vec_error(physics::rotate(r * q, v), physics::rotate(r, physics::rotate(q, v))), 1e-15 * norm(v));
  // negation passes through exactly (the bond's swap symmetry rests on it)
  const Quaternion mq = -q;
  EXPECT_EQ(physics::rotate(mq, v), physics::rotate(q, v));
  EXPECT_EQ(physics::rotate(q, -v), -physics::rotate(q, v));
  const Quaternion ab = physics::conj(r * q), ba = physics::conj(q) * physics::conj(r);
  EXPECT_EQ(ab.w, ba.w);
  EXPECT_EQ(ab.x, ba.x);
  EXPECT_EQ(ab.y, ba.y);
  EXPECT_EQ(ab.z, ba.z);
}

TEST(Quaternion, integration_turns_exactly_by_omega_dt) {
  const Vec3 axis = unit({-0.3, 0.4, 0.8});
  const Vec3 omega = axis * 250.0;
  const Quaternion start = physics::normalised(Quaternion{0.5, 0.1, -0.3, 0.7});
  Quaternion q = start;
  const double dt = 1e-4;
  const int steps = 1000;  // 25 rad: several turns
  for (int k = 0; k < steps; ++k) q = physics::integrate_orientation(q, omega, dt);
  const Quaternion expected = physics::from_axis_angle(axis, 250.0 * dt * steps) * start;
  const Vec3 v{1.0, -2.0, 0.5};
  EXPECT_LT(vec_error(physics::rotate(q, v), physics::rotate(expected, v)), 1e-12 * norm(v));
  EXPECT_NEAR(physics::squared_norm(q), 1.0, 1e-15);
  // at rest it stays put
  const Quaternion still = physics::integrate_orientation(start, Vec3{}, dt);
  EXPECT_EQ(still.w, physics::normalised(start).w);
  EXPECT_EQ(still.z, physics::normalised(start).z);
}

// ---------------------------------------------------------------------------------------------
// Stiffness of each mode alone

TEST(BrittleBeamBond, normal_stiffness_is_EA_over_L_with_tension_positive) {
  const Pair pr;
  for (double sign : {1.0, -1.0}) {
    const double delta = sign * 1e-4 * pr.rest;
    const BondForce f = pr.force(pr.stretched(delta));
    EXPECT_LT(relative(f.normal_force_n / delta, pr.beam.kr), 1e-10) << sign;
    std::printf("k_r slope (%s): %.1e\n", sign > 0 ? "tension" : "compression", relative(f.normal_force_n / delta, pr.beam.kr));
    EXPECT_EQ(f.normal_force_n > 0, sign > 0);  // tension > 0
    // in tension i is pulled towards j (along +n0)
    EXPECT_LT(vec_error(f.force_i, pr.n0 * (pr.beam.kr * delta)), 1e-10 * pr.beam.kr * std::abs(delta));
    EXPECT_LT(norm(f.torque_i) + norm(f.torque_j), 1e-10 * pr.beam.kr * std::abs(delta) * pr.rest);
    EXPECT_LT(f.shear_force_n + f.bending_moment_nm / pr.rest + f.twisting_moment_nm / pr.rest, 1e-10 * pr.beam.kr * std::abs(delta));
    EXPECT_LT(relative(f.elastic_energy_j, 0.5 * pr.beam.kr * delta * delta), 1e-9);
  }
}

TEST(BrittleBeamBond, shear_stiffness_is_GA_over_L_and_the_shear_force_has_its_moment) {
  const Pair pr;
  const double gamma = 1e-5;
  const BondForce f = pr.force(pr.sheared(gamma));
  const double displacement = pr.rest * gamma;  // the arc j moved across the bond
  EXPECT_LT(relative(f.shear_force_n / displacement, pr.beam.ks), 1e-10);
  std::printf("k_s slope: %.1e\n", relative(f.shear_force_n / displacement, pr.beam.ks));
  // j moved towards +p1; the force on j pulls it back, so i is pulled towards +p1 too, at
  // right angles to the current bond
  const Vec3 across = pr.p1 * std::cos(gamma) - pr.n0 * std::sin(gamma);
  const double fs = pr.beam.ks * displacement;
  EXPECT_LT(vec_error(f.force_i, across * fs), 1e-9 * fs);
  // applied at the middle of the bond: (r/2) x F on both
  const Vec3 branch = (pr.n0 * std::cos(gamma) + pr.p1 * std::sin(gamma)) * pr.rest;
  const Vec3 couple = cross(branch * 0.5, across * fs);
  EXPECT_LT(vec_error(f.torque_i, couple), 1e-9 * norm(couple));
  EXPECT_LT(vec_error(f.torque_j, couple), 1e-9 * norm(couple));
  // angular momentum: the torques balance the moment of the force pair
  EXPECT_LT(norm(f.torque_i + f.torque_j + cross(branch * -1.0, f.force_i)), 1e-12 * norm(couple));
  EXPECT_LT(f.bending_moment_nm + f.twisting_moment_nm, 1e-9 * pr.beam.kb * gamma);
  EXPECT_LT(relative(f.elastic_energy_j, 0.5 * pr.beam.ks * displacement * displacement), 1e-9);
}

TEST(BrittleBeamBond, bending_stiffness_is_EI_over_L) {
  const Pair pr;
  const double theta = 1e-5;
  const BondForce f = pr.force(pr.bent(theta));
  EXPECT_LT(relative(f.bending_moment_nm / theta, pr.beam.kb), 1e-10);
  std::printf("k_b slope: %.1e\n", relative(f.bending_moment_nm / theta, pr.beam.kb));
  // j turned by +theta about p1 relative to i: j is turned back, i forward
  EXPECT_LT(vec_error(f.torque_i, pr.p1 * (pr.beam.kb * theta)), 1e-9 * pr.beam.kb * theta);
  EXPECT_LT(vec_error(f.torque_j, pr.p1 * (-pr.beam.kb * theta)), 1e-9 * pr.beam.kb * theta);
  EXPECT_LT(norm(f.force_i), 1e-9 * pr.beam.kb * theta / pr.rest);  // symmetric bending: no shear
  EXPECT_LT(f.twisting_moment_nm, 1e-9 * pr.beam.kb * theta);
  EXPECT_LT(relative(f.elastic_energy_j, 0.5 * pr.beam.kb * theta * theta), 1e-9);
}

TEST(BrittleBeamBond, twisting_stiffness_is_GJ_over_L) {
  const Pair pr;
  for (double psi : {1e-5, -1e-5}) {
    const BondForce f = pr.force(pr.twisted(psi));
    EXPECT_LT(relative(f.twisting_moment_nm / std::abs(psi), pr.beam.kt), 1e-10);
    std::printf("k_t slope: %.1e\n", relative(f.twisting_moment_nm / std::abs(psi), pr.beam.kt));
    EXPECT_LT(vec_error(f.torque_i, pr.n0 * (pr.beam.kt * psi)), 1e-9 * pr.beam.kt * std::abs(psi));
    EXPECT_LT(vec_error(f.torque_j, pr.n0 * (-pr.beam.kt * psi)), 1e-9 * pr.beam.kt * std::abs(psi));
    EXPECT_LT(norm(f.force_i) * pr.rest + f.bending_moment_nm, 1e-9 * pr.beam.kt * std::abs(psi));
    EXPECT_LT(relative(f.elastic_energy_j, 0.5 * pr.beam.kt * psi * psi), 1e-9);
  }
}

// A large twist is measured as the total angle, not its sine.
TEST(BrittleBeamBond, total_rotations_are_angles_not_sines) {
  const Pair pr;
  for (double angle : {0.5, 2.0, 3.0}) {
    EXPECT_LT(relative(pr.force(pr.twisted(angle)).twisting_moment_nm, pr.beam.kt * angle), 1e-12);
    EXPECT_LT(relative(pr.force(pr.bent(angle)).bending_moment_nm, pr.beam.kb * angle), 1e-12);
    EXPECT_LT(relative(pr.force(pr.sheared(angle)).shear_force_n, pr.beam.ks * pr.rest * angle), 1e-12);
  }
}

// ---------------------------------------------------------------------------------------------
// Strength

struct Flip {
  BondForce below, above;  // the last intact and the first broken load
  double load_below, load_above;
};

// Bisects the load at which the bond breaks, to adjacent doubles.
Flip bisect_break(const std::function<BondForce(double)>& at, double intact, double broken) {
  auto is_broken = [](const BondForce& f) { return f.broken_in_tension || f.broken_in_shear; };
  EXPECT_FALSE(is_broken(at(intact)));
  EXPECT_TRUE(is_broken(at(broken)));
  for (int k = 0; k < 2000; ++k) {
    const double mid = 0.5 * (intact + broken);
    if (mid == intact || mid == broken) break;
    (is_broken(at(mid)) ? broken : intact) = mid;
  }
  return {at(intact), at(broken), intact, broken};
}

TEST(BrittleBeamBond, each_mode_alone_breaks_at_its_strength) {
  const Pair pr;
  const Beam& b = pr.beam;
  {  // tension: A C / tan phi
    const Flip flip = bisect_break([&](double d) { return pr.force(pr.stretched(d)); }, 0.0, 2.0 * b.fn_max / b.kr);
    EXPECT_LT(relative(flip.above.normal_force_n, b.fn_max), 1e-9);
    EXPECT_LT(relative(flip.below.normal_force_n, b.fn_max), 1e-9);
    EXPECT_EQ(physics::break_mode(flip.below), BondBreak::intact);
    EXPECT_EQ(physics::break_mode(pr.force(pr.stretched(flip.load_above * (1 + 1e-9)))), BondBreak::tension);
    std::printf("tension break: F_n / (A C / tan phi) - 1 = %.2e\n", flip.above.normal_force_n / b.fn_max - 1);
  }
  {  // shear: A C
    const Flip flip = bisect_break([&](double g) { return pr.force(pr.sheared(g)); }, 0.0, 2.0 * b.fs_max / (b.ks * b.length));
    EXPECT_LT(relative(flip.above.shear_force_n, b.fs_max), 1e-9);
    EXPECT_EQ(physics::break_mode(flip.above), BondBreak::shear);
    std::printf("shear break: F_s / (A C) - 1 = %.2e\n", flip.above.shear_force_n / b.fs_max - 1);
  }
  {  // bending: (C / tan phi) I / R, in the normal term
    const Flip flip = bisect_break([&](double t) { return pr.force(pr.bent(t)); }, 0.0, 2.0 * b.mb_max / b.kb);
    EXPECT_LT(relative(flip.above.bending_moment_nm, b.mb_max), 1e-9);
    // (at the flip itself rounding's shear term of ~1e-14 may reach the Mohr-Coulomb line first,
    // S > 1 - N: with T = 1 the cut-off and the line meet where S = 0; just beyond, N > T)
    EXPECT_EQ(physics::break_mode(pr.force(pr.bent(flip.load_above * (1 + 1e-9)))), BondBreak::tension);
    std::printf("bending break: M_b / ((C / tan phi) I / R) - 1 = %.2e\n", flip.above.bending_moment_nm / b.mb_max - 1);
  }
  {  // twisting: C J / R, in the shear term
    const Flip flip = bisect_break([&](double t) { return pr.force(pr.twisted(t)); }, 0.0, 2.0 * b.mt_max / b.kt);
    EXPECT_LT(relative(flip.above.twisting_moment_nm, b.mt_max), 1e-9);
    EXPECT_EQ(physics::break_mode(flip.above), BondBreak::shear);
    std::printf("twisting break: M_t / (C J / R) - 1 = %.2e\n", flip.above.twisting_moment_nm / b.mt_max - 1);
  }
}

// Shear at a fixed normal force breaks on N + S = 1: tension weakens, compression strengthens.
TEST(BrittleBeamBond, mixed_loads_break_on_the_mohr_coulomb_line) {
  const Pair pr;
  const Beam& b = pr.beam;
  for (double normal_fraction : {0.3, 0.0, -0.5, -2.0}) {
    const double delta = normal_fraction * b.fn_max / b.kr;
    auto at = [&](double g) { return pr.force(pr.state((pr.n0 * std::cos(g) + pr.p1 * std::sin(g)) * (pr.rest + delta))); };
    const Flip flip = bisect_break(at, 0.0, 4.0 * b.fs_max / (b.ks * b.length));
    const BondForce& f = flip.above;
    // the criterion from the reported loads and the strengths by hand
    const double n_term = f.normal_force_n / b.fn_max, s_term = f.shear_force_n / b.fs_max;
    EXPECT_LT(std::abs(n_term + s_term - 1.0), 1e-9) << normal_fraction;
    EXPECT_LT(relative(f.shear_force_n, (1.0 - normal_fraction) * b.fs_max), 1e-9) << normal_fraction;
    EXPECT_EQ(physics::break_mode(f), BondBreak::shear);
    std::printf("F_n = %+.1f F_n,max: shear breaks at %.10f A C (N + S - 1 = %.1e)\n", normal_fraction,
                f.shear_force_n / b.fs_max, n_term + s_term - 1.0);
  }
  // all four together, scaled by one load factor: the four-term sum reaches 1
  auto at = [&](double s) {
    const Quaternion ti = physics::from_axis_angle(pr.p2, -0.25 * s) * physics::from_axis_angle(pr.n0, -0.4 * s);
    const Quaternion tj = physics::from_axis_angle(pr.p2, 0.25 * s) * physics::from_axis_angle(pr.n0, 0.4 * s);
    const Vec3 dir = unit(pr.n0 + pr.p1 * (0.3 * s));
    return pr.force(pr.state(dir * (pr.rest * (1.0 + 0.2 * s)), ti, tj));
  };
  const Flip flip = bisect_break(at, 0.0, 0.1);
  const BondForce& f = flip.above;
  const double sum = f.normal_force_n / b.fn_max + f.bending_moment_nm / b.mb_max + f.shear_force_n / b.fs_max +
                     f.twisting_moment_nm / b.mt_max;
  EXPECT_LT(std::abs(sum - 1.0), 1e-9);
  EXPECT_GT(f.bending_moment_nm, 0.01 * b.mb_max);
  EXPECT_GT(f.twisting_moment_nm, 0.01 * b.mt_max);
}

TEST(BrittleBeamBond, compression_never_breaks_and_makes_the_normal_term_negative) {
  const Pair pr;
  const Beam& b = pr.beam;
  for (double load : {1.0, 10.0, 100.0, 300.0}) {
    const BondForce f = pr.force(pr.stretched(-load * b.fn_max / b.kr));
    EXPECT_FALSE(f.broken_in_tension || f.broken_in_shear) << load;
    EXPECT_LT(relative(f.normal_term, -load), 1e-9);
    EXPECT_LT(f.shear_term, 1e-9);
  }
}

TEST(BrittleBeamBond, tension_cutoff_and_betas_weight_the_terms) {
  const Pair pr;
  const Beam& b = pr.beam;
  BrittleBeamParams p = params();
  p.tension_cutoff = 0.5;
  p.beta1 = 0.5;
  p.beta2 = 0.25;
  Flip flip = bisect_break([&](double d) { return pr.force(pr.stretched(d), p); }, 0.0, 2.0 * b.fn_max / b.kr);
  EXPECT_LT(relative(flip.above.normal_force_n, 0.5 * b.fn_max), 1e-9);
  EXPECT_EQ(physics::break_mode(flip.above), BondBreak::tension);
  flip = bisect_break([&](double t) { return pr.force(pr.bent(t), p); }, 0.0, 2.0 * b.mb_max / b.kb);
  EXPECT_LT(relative(flip.above.bending_moment_nm, b.mb_max), 1e-9);  // 0.5 M_b / M_b,max > 0.5
  flip = bisect_break([&](double t) { return pr.force(pr.twisted(t), p); }, 0.0, 8.0 * b.mt_max / b.kt);
  EXPECT_LT(relative(flip.above.twisting_moment_nm, 4.0 * b.mt_max), 1e-9);
  EXPECT_EQ(physics::break_mode(flip.above), BondBreak::shear);
}

TEST(BrittleBeamBond, smoothing_scales_forces_by_one_minus_b_to_the_fourth) {
  const Pair pr;
  BrittleBeamParams p = params();
  p.smoothing = true;
  const double delta = 0.6 * pr.beam.fn_max / pr.beam.kr;
  const BondForce smooth = pr.force(pr.stretched(delta), p), sharp = pr.force(pr.stretched(delta));
  const double b = 0.6;
  EXPECT_LT(vec_error(smooth.force_i, sharp.force_i * (1 - b * b * b * b)), 1e-9 * norm(sharp.force_i));
  EXPECT_EQ(smooth.normal_force_n, sharp.normal_force_n);  // the reported loads are the elastic ones
}

// ESyS-Particle 2.3.5's conventions, as options.
TEST(BrittleBeamBond, esys_conventions_are_options) {
  Pair pr;
  BrittleBeamParams p = params();
  p.esys_half_bending_moment = true;
  EXPECT_LT(relative(pr.force(pr.bent(1e-5), p).bending_moment_nm, 0.5 * pr.beam.kb * 1e-5), 1e-10);
  // bonded across a gap: pre-stressed in tension by k_r (L - r_i - r_j)
  p = params();
  p.esys_rest_length_is_radius_sum = true;
  pr.radius_i = 0.9e-3;
  pr.radius_j = 0.8e-3;
  const BondForce f = pr.force(pr.stretched(0.0), p);
  EXPECT_LT(relative(f.normal_force_n, pr.beam.kr * (pr.rest - 1.7e-3)), 1e-10);
  EXPECT_EQ(pr.force(pr.stretched(0.0)).normal_force_n, 0.0);
  // shear force at the point dividing the bond as the radii
  p = params();
  p.esys_shear_at_radius_ratio_point = true;
  const BondForce g = pr.force(pr.sheared(1e-5), p);
  const Vec3 branch = (pr.n0 * std::cos(1e-5) + pr.p1 * std::sin(1e-5)) * pr.rest;
  EXPECT_LT(vec_error(g.torque_i, cross(branch * (0.9 / 1.7), g.force_i)), 1e-12 * norm(g.torque_i));
  EXPECT_LT(vec_error(g.torque_j, cross(branch * (0.8 / 1.7), g.force_i)), 1e-12 * norm(g.torque_i));
  // the beam radius min(r_i, r_j)
  p = params();
  p.beam_radius = physics::BeamRadius::min_particle_radius;
  const Beam small(pr.rest, 0.8e-3);
  EXPECT_LT(relative(pr.force(pr.stretched(1e-7), p).normal_force_n, small.kr * 1e-7), 1e-8);
  const Flip flip = bisect_break([&](double t) { return pr.force(pr.twisted(t), p); }, 0.0, 2.0 * small.mt_max / small.kt);
  EXPECT_LT(relative(flip.above.twisting_moment_nm, small.mt_max), 1e-9);
}

// ---------------------------------------------------------------------------------------------
// Symmetries

TEST(BrittleBeamBond, rigid_rotation_by_ninety_degrees_gives_no_force) {
  const Pair pr;
  const Quaternion turn = physics::from_axis_angle(unit({0.3, -1.0, 0.6}), 0.5 * kPi);
  const BondForce f = pr.force(pr.state(physics::rotate(turn, pr.n0 * pr.rest), turn, turn));
  const double scale = pr.beam.kr * pr.rest;
  EXPECT_LT(norm(f.force_i), 1e-12 * scale);
  EXPECT_LT(norm(f.torque_i), 1e-12 * scale * pr.rest);
  EXPECT_LT(norm(f.torque_j), 1e-12 * scale * pr.rest);
  EXPECT_LT(f.bending_moment_nm + f.twisting_moment_nm, 1e-12 * scale * pr.rest);
  std::printf("rigid 90 deg turn: |F| = %.1e k_r L, |T_i| = %.1e k_r L^2\n", norm(f.force_i) / scale,
              norm(f.torque_i) / (scale * pr.rest));
  // and a deformed bond turned rigidly: the same loads, the vectors turned with it
  const Quaternion ti = physics::from_axis_angle(pr.p2, -2e-4) * physics::from_axis_angle(pr.n0, 3e-4);
  const Quaternion tj = physics::from_axis_angle(pr.p1, 1e-4);
  const Vec3 branch = unit(pr.n0 + pr.p1 * 1e-4) * (pr.rest * (1 + 1e-4));
  const BondForce a = pr.force(pr.state(branch, ti, tj));
  const BondForce r = pr.force(pr.state(physics::rotate(turn, branch), turn * ti, turn * tj));
  EXPECT_LT(vec_error(r.force_i, physics::rotate(turn, a.force_i)), 1e-10 * norm(a.force_i));
  EXPECT_LT(vec_error(r.torque_i, physics::rotate(turn, a.torque_i)), 1e-10 * norm(a.torque_i));
  EXPECT_LT(vec_error(r.torque_j, physics::rotate(turn, a.torque_j)), 1e-10 * norm(a.torque_j));
  EXPECT_LT(relative(r.normal_force_n, a.normal_force_n), 1e-12);
  EXPECT_LT(relative(r.shear_force_n, a.shear_force_n), 1e-10);
  EXPECT_LT(relative(r.bending_moment_nm, a.bending_moment_nm), 1e-10);
  EXPECT_LT(relative(r.twisting_moment_nm, a.twisting_moment_nm), 1e-10);
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }
void expect_same_bits(const Vec3& a, const Vec3& b) {
  EXPECT_EQ(bits(a.x), bits(b.x));
  EXPECT_EQ(bits(a.y), bits(b.y));
  EXPECT_EQ(bits(a.z), bits(b.z));
}
void expect_same_bits(const BondForce& a, const BondForce& b) {
  expect_same_bits(a.force_i, b.force_i);
  expect_same_bits(a.torque_i, b.torque_i);
  expect_same_bits(a.torque_j, b.torque_j);
  EXPECT_EQ(bits(a.normal_force_n), bits(b.normal_force_n));
  EXPECT_EQ(bits(a.shear_force_n), bits(b.shear_force_n));
  EXPECT_EQ(bits(a.bending_moment_nm), bits(b.bending_moment_nm));
  EXPECT_EQ(bits(a.twisting_moment_nm), bits(b.twisting_moment_nm));
  EXPECT_EQ(bits(a.normal_term), bits(b.normal_term));
  EXPECT_EQ(bits(a.shear_term), bits(b.shear_term));
  EXPECT_EQ(bits(a.elastic_energy_j), bits(b.elastic_energy_j));
  EXPECT_EQ(a.broken_in_tension, b.broken_in_tension);
  EXPECT_EQ(a.broken_in_shear, b.broken_in_shear);
}

// Random bonds of unequal spheres, deformed in every mode at once (some broken).
struct RandomBond {
  Vec3 x_a, x_b;              // positions now (in a periodic box for the seam test)
  Quaternion qa0, qb0, qa, qb;  // at creation and now
  double ra, rb;
  Vec3 branch0;               // x_b - x_a at creation
};
RandomBond random_bond(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto quat = [&] { return physics::normalised(Quaternion{u(rng), u(rng), u(rng), u(rng)}); };
  auto small_turn = [&](double size) { return physics::from_axis_angle(unit({u(rng), u(rng), u(rng)}), size * u(rng)); };
  RandomBond b;
  b.ra = 1e-3 * (1.0 + 0.5 * u(rng));
  b.rb = 1e-3 * (1.0 + 0.5 * u(rng));
  b.branch0 = unit({u(rng), u(rng), u(rng)}) * (b.ra + b.rb) * (1.0 + 0.01 * u(rng));
  b.qa0 = quat();
  b.qb0 = quat();
  const Quaternion rigid = quat();  // the pair has moved on as a whole, and deformed a little
  b.qa = small_turn(4e-3) * rigid * b.qa0;
  b.qb = small_turn(4e-3) * rigid * b.qb0;
  b.x_a = Vec3{u(rng), u(rng), u(rng)} * 0.01;
  b.x_b = b.x_a + physics::rotate(rigid, b.branch0) * (1.0 + 3e-3 * u(rng)) + Vec3{u(rng), u(rng), u(rng)} * 5e-6;
  return b;
}

TEST(BrittleBeamBond, swapping_the_particles_gives_the_mirrored_physics_bit_for_bit) {
  std::mt19937_64 rng(20240607);
  const BrittleBeamParams p = params();
  int broken = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const RandomBond b = random_bond(rng);
    const Vec3 branch_ab = b.x_b - b.x_a, branch_ba = b.x_a - b.x_b;
    // the kernel itself, called either way round with the reference made either way round
    const BondReference ref_ab = physics::make_bond_reference(b.branch0, b.qa0, b.qb0);
    const BondReference ref_ba = physics::make_bond_reference(-b.branch0, b.qb0, b.qa0);
    const BondForce ab = physics::brittle_beam_bond_force(p, ref_ab, BondState{branch_ab, b.qa, b.qb, b.ra, b.rb});
    const BondForce ba = physics::brittle_beam_bond_force(p, ref_ba, BondState{branch_ba, b.qb, b.qa, b.rb, b.ra});
    BondForce mirrored = ba;
    mirrored.force_i = -ba.force_i;
    mirrored.torque_i = ba.torque_j;
    mirrored.torque_j = ba.torque_i;
    expect_same_bits(ab, mirrored);
    broken += ab.broken_in_tension || ab.broken_in_shear;
    // and through the canonical order by id (ids 7 and 3: the reference is made as (3, 7))
    const BondForce by_id_ab = physics::brittle_beam_bond_force_between(p, ref_ba, 7, 3, BondState{branch_ab, b.qa, b.qb, b.ra, b.rb});
    const BondForce by_id_ba = physics::brittle_beam_bond_force_between(p, ref_ba, 3, 7, BondState{branch_ba, b.qb, b.qa, b.rb, b.ra});
    BondForce by_id_mirrored = by_id_ba;
    by_id_mirrored.force_i = -by_id_ba.force_i;
    by_id_mirrored.torque_i = by_id_ba.torque_j;
    by_id_mirrored.torque_j = by_id_ba.torque_i;
    expect_same_bits(by_id_ab, by_id_mirrored);
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(broken, 50);   // the random loads cover the criterion's both sides
  EXPECT_LT(broken, 1950);
}

// q and -q are the same orientation: either sign, now or at creation, gives the same bits.
TEST(BrittleBeamBond, the_sign_of_an_orientation_quaternion_does_not_matter) {
  std::mt19937_64 rng(5);
  const BrittleBeamParams p = params();
  for (int trial = 0; trial < 200; ++trial) {
    const RandomBond b = random_bond(rng);
    const BondState s{b.x_b - b.x_a, b.qa, b.qb, b.ra, b.rb};
    const BondForce f = physics::brittle_beam_bond_force(p, physics::make_bond_reference(b.branch0, b.qa0, b.qb0), s);
    for (int flips = 1; flips < 16; ++flips) {
      auto pick = [&](const Quaternion& q, int bit) { return (flips >> bit) & 1 ? -q : q; };
      const BondReference ref = physics::make_bond_reference(b.branch0, pick(b.qa0, 0), pick(b.qb0, 1));
      const BondForce g = physics::brittle_beam_bond_force(p, ref, BondState{s.branch_m, pick(b.qa, 2), pick(b.qb, 3), b.ra, b.rb});
      expect_same_bits(f, g);
    }
    if (::testing::Test::HasFailure()) break;
  }
}

TEST(BrittleBeamBond, a_bond_across_the_periodic_seam_acts_as_one_inside_the_box) {
  Box box;
  box.lo = {0.0, 0.0, 0.0};
  box.hi = {1.0, 0.5, 0.25};
  box.periodic = {true, true, false};
  const BrittleBeamParams p = params();
  // exactly representable positions: the image shift is exact, so the bits must agree
  const double r = 0x1p-10;
  const Vec3 bond0{0x1p-9, 0x1p-12, -0x1p-11};  // at creation
  const Vec3 moved{0x1p-20, -0x1p-22, 0x1p-21};
  const Quaternion qi0 = physics::normalised(Quaternion{0.5, 0.5, -0.5, 0.5}), qj0{};
  const Quaternion qi = physics::from_axis_angle(unit({1.0, 0.0, 1.0}), 1e-3) * qi0;
  const Quaternion qj = physics::from_axis_angle(unit({0.0, 1.0, 1.0}), -2e-3) * qj0;
  auto wrap = [&](Vec3 x) {
    for (int k = 0; k < 3; ++k)
      if (box.periodic[k]) x[k] -= box.length()[k] * std::floor((x[k] - box.lo[k]) / box.length()[k]);
    return x;
  };
  auto force = [&](const Vec3& xi) {
    const Vec3 xj0 = wrap(xi + bond0), xj = wrap(xi + bond0 + moved);
    const BondReference ref = physics::make_bond_reference(minimum_image(box, xi, xj0), qi0, qj0);
    return physics::brittle_beam_bond_force(p, ref, BondState{minimum_image(box, xi, xj), qi, qj, r, r});
  };
  const BondForce inside = force({0.5, 0.25, 0.125});
  const BondForce across_x = force({1.0 - 0x1p-11, 0.25, 0.125});
  const BondForce across_xy = force({1.0 - 0x1p-11, 0.5 - 0x1p-13, 0.125});
  EXPECT_GT(norm(inside.force_i), 0.0);
  expect_same_bits(inside, across_x);
  expect_same_bits(inside, across_xy);
  // arbitrary positions: the same to rounding of the coordinates
  const Vec3 odd{0.1234567, 0.3456789, 0.1};
  const BondForce a = force(odd), b = force(wrap(odd + Vec3{0.8765433 - 0x1p-12, 0.1543211, 0.0}));
  const BondForce inside_odd = force(Vec3{0.6, 0.2, 0.1});
  EXPECT_LT(vec_error(b.force_i, inside_odd.force_i), 1e-8 * norm(inside_odd.force_i));
  EXPECT_LT(vec_error(a.force_i, inside_odd.force_i), 1e-8 * norm(inside_odd.force_i));
}

// ---------------------------------------------------------------------------------------------
// Dynamics with the test integrator (tests/physics/bonded_chain.h)

TEST(BrittleBeamBond, undamped_axial_oscillation_keeps_energy_and_has_the_spring_period) {
  const double density = 2650.0;
  const double r1 = 1e-3, r2 = 1.5e-3;
  const double m1 = 4.0 / 3.0 * kPi * r1 * r1 * r1 * density, m2 = 4.0 / 3.0 * kPi * r2 * r2 * r2 * density;
  const Vec3 axis = unit({0.6, -0.3, 1.0});
  const double rest = r1 + r2;
  const Beam beam(rest, 0.5 * rest);
  testing::BondedSystem sys(params());
  testing::BondedBody a, b;
  a.radius_m = r1;
  a.mass_kg = m1;
  a.orientation = physics::normalised(Quaternion{1.0, 0.2, 0.0, -0.3});
  b.radius_m = r2;
  b.mass_kg = m2;
  b.position_m = axis * rest;
  sys.add(a);
  sys.add(b);
  sys.bond(0, 1);
  // stretched to 30 % of the tensile strength, at rest
  const double amplitude = 0.3 * beam.fn_max / beam.kr;
  sys.bodies()[0].position_m -= axis * (amplitude * m2 / (m1 + m2));
  sys.bodies()[1].position_m += axis * (amplitude * m1 / (m1 + m2));
  const double reduced = m1 * m2 / (m1 + m2);
  const double period = 2.0 * kPi * std::sqrt(reduced / beam.kr);
  const double dt = period / 5000.0;
  const double e0 = sys.kinetic_energy_j() + sys.elastic_energy_j();
  EXPECT_LT(relative(e0, 0.5 * beam.kr * amplitude * amplitude), 1e-6);
  double worst = 0.0;
  double prev = amplitude, first_crossing = -1.0, last_crossing = -1.0;
  int crossings = 0;
  for (int k = 1; k <= 100000; ++k) {
    sys.step(dt);
    const double e = sys.kinetic_energy_j() + sys.elastic_energy_j();
    worst = std::max(worst, std::abs(e / e0 - 1.0));
    const double stretch = norm(sys.bodies()[1].position_m - sys.bodies()[0].position_m) - rest;
    if (prev < 0.0 && stretch >= 0.0) {  // upward zero crossing, interpolated
      const double t = (k - 1 + prev / (prev - stretch)) * dt;
      if (crossings == 0) first_crossing = t;
      last_crossing = t;
      ++crossings;
    }
    prev = stretch;
  }
  ASSERT_GE(crossings, 10);
  const double measured = (last_crossing - first_crossing) / (crossings - 1);
  std::printf("axial oscillation: energy drift %.2e over 1e5 steps, period error %.2e (%d periods)\n", worst,
              measured / period - 1.0, crossings - 1);
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(relative(measured, period), 1e-3);
  // nothing but the axial mode was excited
  const double spin = norm(sys.bodies()[0].angular_velocity_rad_per_s) * rest / (amplitude * 2.0 * kPi / period);
  std::printf("axial oscillation: spin from rounding %.1e of the axial speed / L\n", spin);
  EXPECT_LT(spin, 1e-6);
}

// A straight chain of n + 1 equal spheres along x, the first clamped, loaded at the tip and
// relaxed with viscous damping until static. Each sphere starts with its own orientation.
struct Cantilever {
  static constexpr int bonds = 20;
  static constexpr double radius = 1e-3, density = 2650.0;
  double spacing = 2.0 * radius, length = bonds * spacing;
  Beam beam{spacing, radius};
  testing::BondedSystem sys;
  explicit Cantilever(const BrittleBeamParams& p) : sys(p) {
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k <= bonds; ++k) {
      testing::BondedBody b;
      b.radius_m = radius;
      b.mass_kg = 4.0 / 3.0 * kPi * radius * radius * radius * density;
      b.position_m = {k * spacing, 0.0, 0.0};
      b.orientation = physics::normalised(Quaternion{u(rng), u(rng), u(rng), u(rng)});
      b.clamped = k == 0;
      sys.add(b);
      if (k > 0) sys.bond(k - 1, k);
    }
  }
  testing::BondedBody& tip() { return sys.bodies().back(); }
  // Relaxes to rest; returns the largest relative change of `measure` over the last tenth.
  double relax(const std::function<double()>& measure) {
    const double m = sys.bodies()[1].mass_kg;
    const double mu = m / spacing;  // mass per length
    const double first_mode = 1.875 * 1.875 * std::sqrt(beam.kb * spacing / (mu * std::pow(length, 4)));
    const double fastest = std::sqrt(4.0 * (beam.kr + 4.0 * beam.ks) / m);
    const double dt = 0.2 / fastest;
    sys.set_damping_rate(2.0 * first_mode);  // critical for the first bending mode
    const int steps = static_cast<int>(25.0 / first_mode / dt);
    double reference = 0.0, change = 0.0;
    for (int k = 0; k < steps; ++k) {
      sys.step(dt);
      if (k == steps - steps / 10) reference = measure();
      if (k > steps - steps / 10) change = std::max(change, std::abs(measure() / reference - 1.0));
    }
    return change;
  }
};

TEST(BrittleBeamBond, cantilever_chain_bends_as_an_euler_bernoulli_beam) {
  Cantilever c(params());
  const double load = 1e-4;  // N, along y: a deflection of ~1e-5 of the length (linear)
  c.tip().external_force_n = {0.0, load, 0.0};
  const double change = c.relax([&] { return c.tip().position_m.y; });
  const double deflection = c.tip().position_m.y;
  const double bernoulli = load * std::pow(c.length, 3) / (3.0 * kE * c.beam.second_moment);
  // what the discrete chain should give exactly: + the shear deflection F L / (G A), - the
  // trapezoidal sum of the slopes F L l^2 / (12 E I)
  const double chain = bernoulli + load * c.length / (c.beam.shear_modulus * c.beam.area) -
                       load * c.length * c.spacing * c.spacing / (12.0 * kE * c.beam.second_moment);
  std::printf("cantilever (%d bonds): tip deflection / (F L^3 / 3 E I) - 1 = %.2e (chain theory %.2e, "
              "off it by %.1e), relaxed to %.1e\n", Cantilever::bonds, deflection / bernoulli - 1.0,
              chain / bernoulli - 1.0, deflection / chain - 1.0, change);
  EXPECT_LT(change, 1e-6);
  EXPECT_LT(relative(deflection, bernoulli), 0.02);
  EXPECT_LT(relative(deflection, chain), 1e-4);
  // the bond next to the clamp carries the moment F (L - l/2), and the shear force F
  const BondForce root = c.sys.evaluate(c.sys.bonds().front());
  EXPECT_LT(relative(root.bending_moment_nm, load * (c.length - 0.5 * c.spacing)), 1e-4);
  EXPECT_LT(relative(root.shear_force_n, load), 1e-4);
  EXPECT_NEAR(c.tip().position_m.z, 0.0, 1e-6 * deflection);
}

TEST(BrittleBeamBond, cantilever_chain_twists_by_TL_over_GJ) {
  Cantilever c(params());
  const double torque = 1e-4;  // N m about the chain axis
  c.tip().external_torque_nm = {torque, 0.0, 0.0};
  const Quaternion start = c.tip().orientation;
  auto twist = [&] {
    const Quaternion turn = c.tip().orientation * physics::conj(start);
    return 2.0 * std::atan2(turn.x, turn.w);
  };
  const double change = c.relax(twist);
  const double expected = torque * c.length / (c.beam.shear_modulus * c.beam.polar_moment);
  std::printf("cantilever (%d bonds): tip twist / (T L / G J) - 1 = %.2e, relaxed to %.1e\n", Cantilever::bonds,
              twist() / expected - 1.0, change);
  EXPECT_LT(change, 1e-6);
  EXPECT_LT(relative(twist(), expected), 0.02);
  EXPECT_LT(relative(twist(), expected), 1e-4);
  EXPECT_LT(norm(c.tip().position_m - Vec3{c.length, 0.0, 0.0}), 1e-6 * expected * c.length);
}

// With ESyS's half bending moment the chain bends (nearly) twice as far.
TEST(BrittleBeamBond, esys_half_bending_moment_doubles_the_cantilever_bending) {
  BrittleBeamParams p = params();
  p.esys_half_bending_moment = true;
  Cantilever c(p);
  const double load = 1e-4;
  c.tip().external_force_n = {0.0, load, 0.0};
  c.relax([&] { return c.tip().position_m.y; });
  const double bernoulli = load * std::pow(c.length, 3) / (3.0 * kE * c.beam.second_moment);
  const double ratio = c.tip().position_m.y / bernoulli;
  std::printf("cantilever with ESyS's M_b = k_b theta / 2: deflection %.4f x F L^3 / (3 E I)\n", ratio);
  EXPECT_NEAR(ratio, 2.0, 0.01);
}

}  // namespace
}  // namespace gouge
