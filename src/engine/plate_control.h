#pragma once
// How the top plate moves: x at the shear velocity, y fixed, z either at a set approach
// velocity or from the normal-stress servo. The bottom plate never moves.
#include <algorithm>
#include <cmath>

#include "core/simulation_config.h"

namespace gouge {

enum class VerticalControl { hold, approach, servo };

struct ServoParams {
  double target_force_n = 0.0;  // sigma_n * A
  // The layer acts as a spring of stiffness M A / H (modulus M, plate area A, thickness H):
  // a plate speed (F_z - F_target) H / (M A tau) brings the force to the target in about tau.
  double layer_modulus_times_area_n = 0.0;  // M A
  double time_constant_s = 0.0;             // tau
  double max_velocity_m_per_s = 2.0;
};

// The layer modulus M the servo assumes: loading.servo_layer_modulus_pa, or when that is 0
// a rough estimate for a sheared layer, 2 GPa x (sigma_n / 15 MPa)^(1/3) (only the servo's
// speed depends on it, not the stress it holds).
inline double servo_layer_modulus_pa(const LoadingConfig& loading) {
  return loading.servo_layer_modulus_pa > 0 ? loading.servo_layer_modulus_pa
                                            : 2e9 * std::cbrt(loading.normal_stress_pa / 15e6);
}

// The gain H / (M A tau) for the layer's current thickness: a thick layer is softer and needs
// a larger plate speed for the same force error.
inline double servo_gain_m_per_s_per_n(const ServoParams& p, double layer_thickness_m) {
  return layer_thickness_m / (p.layer_modulus_times_area_n * p.time_constant_s);
}

// v_z = clamp(gain (F_z - F_target), +-v_max): the plate backs off when pushed harder than the
// target and advances when pushed less.
inline double servo_velocity(const ServoParams& p, double plate_force_z_n,
                             double layer_thickness_m) {
  const double v =
      servo_gain_m_per_s_per_n(p, layer_thickness_m) * (plate_force_z_n - p.target_force_n);
  return std::clamp(v, -p.max_velocity_m_per_s, p.max_velocity_m_per_s);
}

struct TopPlateMotion {
  VerticalControl vertical = VerticalControl::hold;
  double approach_velocity_m_per_s = 0.0;  // downwards when > 0
  double shear_velocity_m_per_s = 0.0;     // along +x
};

// The fastest the top plate can move in the next step under `motion` (the servo's speed is
// not known before the plate forces are summed; its cap is).
inline double top_plate_speed_bound_m_per_s(const TopPlateMotion& motion, const ServoParams& servo) {
  double vertical = 0.0;
  switch (motion.vertical) {
    case VerticalControl::hold: break;
    case VerticalControl::approach: vertical = std::abs(motion.approach_velocity_m_per_s); break;
    case VerticalControl::servo: vertical = servo.max_velocity_m_per_s; break;
  }
  return std::hypot(motion.shear_velocity_m_per_s, vertical);
}

}  // namespace gouge
