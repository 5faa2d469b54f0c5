#pragma once
// The breakable "brittle beam" bond between two spheres (ESyS-Particle's BrittleBeamPrms, after
// Wang et al. 2006): the pair is joined by an elastic cylinder whose stiffnesses follow from
// E and nu by beam theory and whose strength is a Mohr-Coulomb pair (cohesion C, tan phi).
//
// Geometry of the beam, L = the rest length (the centre distance when the bond was made) and
// R = L / 2 (or the smaller particle radius):
//   A = pi R^2, I = pi R^4 / 4, J = pi R^4 / 2, G = E / (2 (1 + nu))
//   k_r = E A / L, k_s = G A / L, k_b = E I / L, k_t = G J / L
//   F_n,max = A C / tan phi, F_s,max = A C, M_b,max = (C / tan phi) I / R, M_t,max = C J / R
// Failure: N = F_n / F_n,max + beta1 M_b / M_b,max (F_n > 0 in tension) and
// S = F_s / F_s,max + beta2 M_t / M_t,max; the bond breaks in tension when N > T, otherwise
// in shear when S > 1 - N (compression makes N negative and so strengthens the bond in shear).
// With T = 1 the cut-off and the Mohr-Coulomb line meet where S = 0, so the label "tension"
// then marks loads without shear (pure stretching or bending); N and S are reported as well.
//
// Deformations are total, measured from the state at creation, not summed step by step:
//   e_i, e_j  the creation direction i -> j carried along by each particle's rotation since
//             creation; m = (e_i + e_j) / |e_i + e_j| the pair's mean reference direction.
//   normal    F_n = k_r (|r| - L) along the current direction n = r / |r|.
//   shear     the angle gamma between n and m; F_s = k_s L gamma, perpendicular to n, pulling
//             n back towards m. It acts at the middle of the bond, so each particle also feels
//             its moment (r / 2) x F about its centre.
//   bending   the angle between e_i and e_j (the swing of the relative rotation);
//             M_b = k_b theta_b about e_i x e_j.
//   twisting  the rest of the relative rotation P (j's rotation since creation relative to
//             i's): its angle about the bond axis, psi = 2 atan2(P.v . e_i, P.w);
//             M_t = k_t psi about m.
// For a chain of bonded spheres this is a discretised Timoshenko beam: the bending moment a
// bond carries is the beam's moment at the bond's middle, so a cantilever's tip deflection is
// F L^3 / (3 E I) up to the shear term F L / (G A) and a discretisation term of relative size
// 1 / (4 n^2) for n bonds (tests/physics/brittle_beam_bond_test.cpp).
//
// Where ESyS-Particle 2.3.5 differs from beam theory, beam theory is the default and ESyS's
// convention an option of the parameters:
//   - ESyS applies half the bending moment, M_b = k_b theta_b / 2; beam theory gives
//     M_b = (E I / L) theta_b for a segment of length L bent by theta_b, and with the half a
//     cantilever bends twice as far as F L^3 / (3 E I).
//   - ESyS takes the normal force's rest length as r_i + r_j, not the centre distance at
//     creation, so that a pair bonded across a gap starts pre-stressed.
//   - ESyS puts the shear force at the point that divides the bond in the ratio of the radii;
//     beam theory at the middle (the same for equal spheres).
// LAMMPS' bpm/rotational measures the same quantities; its optional smoothing, all forces times
// w = 1 - B^4 with B = N + S clamped to [0, 1], is an option here too (off by default, as ESyS).
//
// Swapping the two particles gives the mirrored results with the same bits: every formula is
// built from sums and products that are symmetric or change sign exactly under the swap
// (physics/quaternion.h), so a bond seen from either end, or by two ranks holding it, gives
// the same force (given no contraction into fused multiply-adds, as in gouge's builds). The
// engine orders each bond by id anyway (the smaller id is i: canonical_bond_order_swaps,
// brittle_beam_bond_force_between), which makes the order of evaluation the same everywhere.
//
// Real, Vec: double and Vec3 for one bond, or SIMD lanes: the kernel branches only through
// LaneMath::select; the angles use atan2, found by argument-dependent lookup for lane types.
#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/vec3.h"
#include "physics/lane_math.h"
#include "physics/quaternion.h"

namespace gouge::physics {

enum class BeamRadius : std::uint8_t {
  half_rest_length,     // R = L / 2 (ESyS meanR_scaling = True, its default)
  min_particle_radius,  // R = min(r_i, r_j) (ESyS meanR_scaling = False)
};

struct BrittleBeamParams {
  double youngs_modulus_pa = 0.0;
  double poisson_ratio = 0.0;
  double cohesion_pa = 0.0;         // C
  double tan_friction_angle = 1.0;  // tan phi
  double beta1 = 1.0;               // weight of the bending moment in the normal term N
  double beta2 = 1.0;               // weight of the twisting moment in the shear term S
  double tension_cutoff = 1.0;      // T: breaks in tension when N > T
  BeamRadius beam_radius = BeamRadius::half_rest_length;
  bool smoothing = false;  // LAMMPS: forces and moments times 1 - B^4, B = clamp(N + S, 0, 1)
  // ESyS-Particle 2.3.5 conventions (see above), off by default:
  bool esys_half_bending_moment = false;        // M_b = k_b theta_b / 2
  bool esys_rest_length_is_radius_sum = false;  // F_n = k_r (|r| - (r_i + r_j)), F_s = k_s (r_i + r_j) gamma
  bool esys_shear_at_radius_ratio_point = false;  // lever arms r r_i / (r_i + r_j), r r_j / (r_i + r_j)
};

// What the bond keeps from its creation (the history of this law); made by make_bond_reference.
// The same information as the bond direction in each body frame plus the relative orientation
// (q_i0* n0 q_i0, q_j0* n0 q_j0, q_i0* q_j0), kept as the two orientations so that each
// particle's rotation since creation, q q0*, is one product, the same for i and for j.
template <class Real, class Vec>
struct BasicBondReference {
  Real rest_length_m;                    // L: the centre distance at creation
  Vec direction;                         // the unit vector i -> j at creation (space frame)
  BasicQuaternion<Real> orientation_i;   // the orientations at creation
  BasicQuaternion<Real> orientation_j;
};

// One bond now.
template <class Real, class Vec>
struct BasicBondState {
  Vec branch_m;  // x_j - x_i, by minimum image: the kernel never sees positions
  BasicQuaternion<Real> orientation_i, orientation_j;
  Real radius_i_m, radius_j_m;
};

template <class Real, class Vec>
struct BasicBondForce {
  using Mask = typename LaneMath<Real>::Mask;
  Vec force_i;    // on i; j gets -force_i
  Vec torque_i;   // on i about its centre
  Vec torque_j;   // on j about its centre
  Real normal_force_n;       // F_n, > 0 in tension
  Real shear_force_n;        // |F_s|
  Real bending_moment_nm;    // |M_b|
  Real twisting_moment_nm;   // |M_t|
  Real normal_term;          // N
  Real shear_term;           // S
  Real elastic_energy_j;     // 1/2 (F_n^2/k_r + F_s^2/k_s + M_b^2/k_b + M_t^2/k_t), before smoothing
  Mask broken_in_tension;    // N > T
  Mask broken_in_shear;      // S > 1 - N and not N > T
};

// The beam's stiffnesses and strengths for one bond.
template <class Real>
struct BasicBeamConstants {
  Real normal_stiffness_n_per_m, shear_stiffness_n_per_m;    // k_r, k_s
  Real bending_stiffness_nm, twisting_stiffness_nm;          // k_b, k_t (per radian)
  Real normal_strength_n, shear_strength_n;                  // F_n,max, F_s,max
  Real bending_strength_nm, twisting_strength_nm;            // M_b,max, M_t,max
};

using BondReference = BasicBondReference<double, Vec3>;
using BondState = BasicBondState<double, Vec3>;
using BondForce = BasicBondForce<double, Vec3>;
using BeamConstants = BasicBeamConstants<double>;

enum class BondBreak : std::uint8_t { intact = 0, tension = 1, shear = 2 };

inline BondBreak break_mode(const BondForce& f) {
  return f.broken_in_tension ? BondBreak::tension : (f.broken_in_shear ? BondBreak::shear : BondBreak::intact);
}

// The angle of (x, y): std::atan2 for double, the lane type's own atan2 otherwise.
template <class Real>
GOUGE_LANE_INLINE Real bond_atan2(const Real& y, const Real& x) {
  using std::atan2;
  return atan2(y, x);
}

template <class Real>
GOUGE_LANE_INLINE BasicBeamConstants<Real> beam_constants(const BrittleBeamParams& p, const Real& rest_length_m,
                                                          const Real& radius_i_m, const Real& radius_j_m) {
  using M = LaneMath<Real>;
  const double pi = std::numbers::pi;
  const double shear_modulus = p.youngs_modulus_pa / (2.0 * (1.0 + p.poisson_ratio));
  const double tensile_strength = p.cohesion_pa / p.tan_friction_angle;  // C / tan phi
  Real r = 0.5 * rest_length_m;
  if (p.beam_radius == BeamRadius::min_particle_radius) r = M::select(radius_j_m < radius_i_m, radius_j_m, radius_i_m);
  const Real r2 = r * r;
  const Real area = pi * r2;
  const Real second_moment = 0.25 * pi * (r2 * r2);  // I
  const Real polar_moment = 0.5 * pi * (r2 * r2);    // J
  const Real inverse_length = Real(1.0) / rest_length_m;
  BasicBeamConstants<Real> c;
  c.normal_stiffness_n_per_m = p.youngs_modulus_pa * area * inverse_length;
  c.shear_stiffness_n_per_m = shear_modulus * area * inverse_length;
  c.bending_stiffness_nm = p.youngs_modulus_pa * second_moment * inverse_length;
  c.twisting_stiffness_nm = shear_modulus * polar_moment * inverse_length;
  c.normal_strength_n = tensile_strength * area;
  c.shear_strength_n = p.cohesion_pa * area;
  c.bending_strength_nm = tensile_strength * second_moment / r;
  c.twisting_strength_nm = p.cohesion_pa * polar_moment / r;
  return c;
}

// The reference of a bond made now between i and j (branch x_j - x_i by minimum image).
template <class Real, class Vec>
GOUGE_LANE_INLINE BasicBondReference<Real, Vec> make_bond_reference(const Vec& branch_m,
                                                                    const BasicQuaternion<Real>& orientation_i,
                                                                    const BasicQuaternion<Real>& orientation_j) {
  const Real length = LaneMath<Real>::sqrt(branch_m.x * branch_m.x + branch_m.y * branch_m.y + branch_m.z * branch_m.z);
  return {length, Vec{branch_m.x / length, branch_m.y / length, branch_m.z / length}, orientation_i, orientation_j};
}

// Whether a bond held as (a, b) is to be evaluated as (b, a): the smaller id is i.
inline bool canonical_bond_order_swaps(std::int64_t id_a, std::int64_t id_b) { return id_b < id_a; }

namespace bond_detail {

template <class Real, class Vec>
GOUGE_LANE_INLINE Vec scaled(const Vec& v, const Real& s) { return Vec{v.x * s, v.y * s, v.z * s}; }
template <class Vec>
GOUGE_LANE_INLINE Vec sum(const Vec& a, const Vec& b) { return Vec{a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class Vec>
GOUGE_LANE_INLINE Vec difference(const Vec& a, const Vec& b) { return Vec{a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class Vec>
GOUGE_LANE_INLINE auto dot3(const Vec& a, const Vec& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class Vec>
GOUGE_LANE_INLINE Vec cross3(const Vec& a, const Vec& b) {
  return Vec{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

}  // namespace bond_detail

template <class Real, class Vec>
GOUGE_LANE_INLINE BasicBondForce<Real, Vec> brittle_beam_bond_force(const BrittleBeamParams& p,
                                                                    const BasicBondReference<Real, Vec>& ref,
                                                                    const BasicBondState<Real, Vec>& s) {
  using M = LaneMath<Real>;
  using namespace bond_detail;
  const BasicBeamConstants<Real> c = beam_constants(p, ref.rest_length_m, s.radius_i_m, s.radius_j_m);
  Real rest = ref.rest_length_m;
  if (p.esys_rest_length_is_radius_sum) rest = s.radius_i_m + s.radius_j_m;

  // current direction
  const Real distance = M::sqrt(dot3(s.branch_m, s.branch_m));
  const Vec n = scaled(s.branch_m, Real(1.0) / distance);

  // each particle's rotation since creation, and the creation direction it carries
  const BasicQuaternion<Real> turn_i = s.orientation_i * conj(ref.orientation_i);
  const BasicQuaternion<Real> turn_j = s.orientation_j * conj(ref.orientation_j);
  const Vec e_i = rotate(turn_i, ref.direction);
  const Vec e_j = rotate(turn_j, ref.direction);
  const Vec e_sum = sum(e_i, e_j);
  const Vec m = scaled(e_sum, Real(1.0) / M::sqrt(dot3(e_sum, e_sum)));

  // normal
  const Real stretch = distance - rest;
  const Real fn = c.normal_stiffness_n_per_m * stretch;

  // shear: gamma = angle(m, n); t = m - (m.n) n has length sin(gamma) and points from n to m
  const Vec m_x_n = cross3(m, n);
  const Real sin_gamma = M::sqrt(dot3(m_x_n, m_x_n));
  const Real gamma = bond_atan2(sin_gamma, dot3(m, n));
  const Vec t = difference(m, scaled(n, dot3(m, n)));
  const Real gamma_over_sin = M::select(sin_gamma > 0.0, gamma / M::select(sin_gamma > 0.0, sin_gamma, Real(1.0)), Real(1.0));
  const Real shear_length = rest * gamma;  // the shear displacement L gamma
  const Real fs = c.shear_stiffness_n_per_m * shear_length;
  // force on j: +k_s L gamma t / |t|; on i the opposite
  const Vec shear_on_i = scaled(t, -(c.shear_stiffness_n_per_m * rest) * gamma_over_sin);

  // bending: theta_b = angle(e_i, e_j) about e_i x e_j (j's rotation relative to i's)
  const Vec bend_axis = cross3(e_i, e_j);
  const Real sin_theta = M::sqrt(dot3(bend_axis, bend_axis));
  const Real theta = bond_atan2(sin_theta, dot3(e_i, e_j));
  const Real theta_over_sin = M::select(sin_theta > 0.0, theta / M::select(sin_theta > 0.0, sin_theta, Real(1.0)), Real(1.0));
  const double bending_factor = p.esys_half_bending_moment ? 0.5 : 1.0;
  const Real kb = bending_factor * c.bending_stiffness_nm;
  const Real mb = kb * theta;

  // twisting: the angle of the relative rotation P = turn_j turn_i* about the bond axis;
  // P maps e_i to e_j, so P.v . e_i = P.v . e_j = P.v . (e_i + e_j) / 2 (swap-symmetric).
  BasicQuaternion<Real> rel = turn_j * conj(turn_i);
  const Real sign = M::select(rel.w < 0.0, Real(-1.0), Real(1.0));  // the shorter way round
  const Real along = 0.5 * (rel.x * e_sum.x + rel.y * e_sum.y + rel.z * e_sum.z);
  const Real psi = 2.0 * bond_atan2(sign * along, sign * rel.w);
  const Real mt_signed = c.twisting_stiffness_nm * psi;
  const Real mt = M::select(mt_signed < 0.0, -mt_signed, mt_signed);

  // the failure terms
  BasicBondForce<Real, Vec> f;
  f.normal_force_n = fn;
  f.shear_force_n = fs;
  f.bending_moment_nm = mb;
  f.twisting_moment_nm = mt;
  f.normal_term = fn / c.normal_strength_n + p.beta1 * (mb / c.bending_strength_nm);
  f.shear_term = fs / c.shear_strength_n + p.beta2 * (mt / c.twisting_strength_nm);
  f.broken_in_tension = f.normal_term > p.tension_cutoff;
  f.broken_in_shear = !f.broken_in_tension && (f.shear_term > Real(1.0) - f.normal_term);
  f.elastic_energy_j = 0.5 * (fn * stretch + fs * shear_length + mb * theta + mt_signed * psi);

  Real w = Real(1.0);
  if (p.smoothing) {
    const Real b = f.normal_term + f.shear_term;
    const Real clamped = M::select(b < 0.0, Real(0.0), M::select(b > 1.0, Real(1.0), b));
    const Real b2 = clamped * clamped;
    w = Real(1.0) - b2 * b2;
  }

  // forces and moments: F_i = F_n n + (shear on i); the shear force acts at the bond's point
  // x_i + a_i r (a_i = 1/2, or r_i / (r_i + r_j)), so i feels (a_i r) x F_i and j feels
  // (-a_j r) x (-F_i) = (a_j r) x F_i.
  const Vec force_i = sum(scaled(n, fn), shear_on_i);
  Real lever_i = Real(0.5), lever_j = Real(0.5);
  if (p.esys_shear_at_radius_ratio_point) {
    const Real inverse_sum = Real(1.0) / (s.radius_i_m + s.radius_j_m);
    lever_i = s.radius_i_m * inverse_sum;
    lever_j = s.radius_j_m * inverse_sum;
  }
  const Vec couple_i = cross3(scaled(s.branch_m, lever_i), shear_on_i);
  const Vec couple_j = cross3(scaled(s.branch_m, lever_j), shear_on_i);
  // on i: +M_b about e_i x e_j and +M_t about m (j's rotation relative to i's drags i along)
  const Vec moments = sum(scaled(bend_axis, kb * theta_over_sin), scaled(m, mt_signed));
  f.force_i = scaled(force_i, w);
  f.torque_i = scaled(sum(couple_i, moments), w);
  f.torque_j = scaled(difference(couple_j, moments), w);
  return f;
}

// For a bond held as (a, b) in either order, with its reference made in canonical order
// (the smaller id as i): evaluated in canonical order, the results handed back for a and b
// (force_i and torque_i are a's, torque_j is b's), with the same bits whichever way round.
inline BondForce brittle_beam_bond_force_between(const BrittleBeamParams& p, const BondReference& canonical_ref,
                                                 std::int64_t id_a, std::int64_t id_b, const BondState& ab) {
  if (!canonical_bond_order_swaps(id_a, id_b)) return brittle_beam_bond_force(p, canonical_ref, ab);
  const BondState ba{-ab.branch_m, ab.orientation_j, ab.orientation_i, ab.radius_j_m, ab.radius_i_m};
  BondForce f = brittle_beam_bond_force(p, canonical_ref, ba);
  f.force_i = -f.force_i;
  const Vec3 torque_b = f.torque_i;
  f.torque_i = f.torque_j;
  f.torque_j = torque_b;
  return f;
}

}  // namespace gouge::physics
