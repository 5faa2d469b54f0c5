#pragma once
// Effective elastic quantities of a contact and the Rayleigh time. Between bodies 1 and 2:
//   1/Y* = (1 - nu1^2)/Y1 + (1 - nu2^2)/Y2
//   1/G* = 2 (2 - nu1)(1 + nu1)/Y1 + 2 (2 - nu2)(1 + nu2)/Y2
// (Hertz and Mindlin, as LIGGGHTS' hertz model writes them); a rigid body adds nothing.
#include <cmath>
#include <numbers>

namespace gouge::physics {

inline double youngs_modulus_pa(double shear_modulus_pa, double poisson_ratio) {
  return 2.0 * shear_modulus_pa * (1.0 + poisson_ratio);
}

// 1/Y* = (1 - nu1^2)/Y1 + (1 - nu2^2)/Y2, for two bodies of the same material.
inline double effective_youngs_modulus_pa(double youngs_pa, double poisson_ratio) {
  return youngs_pa / (2.0 * (1.0 - poisson_ratio * poisson_ratio));
}

// 1/G* = 2 (2 - nu)(1 + nu)/Y for each body, same material on both sides.
inline double effective_shear_modulus_pa(double youngs_pa, double poisson_ratio) {
  return youngs_pa / (4.0 * (2.0 - poisson_ratio) * (1.0 + poisson_ratio));
}

// A particle against a rigid flat wall (the side walls): only the particle's term.
inline double wall_effective_youngs_modulus_pa(double youngs_pa, double poisson_ratio) {
  return youngs_pa / (1.0 - poisson_ratio * poisson_ratio);
}
inline double wall_effective_shear_modulus_pa(double youngs_pa, double poisson_ratio) {
  return youngs_pa / (2.0 * (2.0 - poisson_ratio) * (1.0 + poisson_ratio));
}

inline double rayleigh_time_s(double radius_m, double density_kg_m3, double shear_modulus_pa,
                              double poisson_ratio) {
  return std::numbers::pi * radius_m * std::sqrt(density_kg_m3 / shear_modulus_pa) /
         (0.1631 * poisson_ratio + 0.8766);
}

inline double sphere_mass_kg(double radius_m, double density_kg_m3) {
  return 4.0 / 3.0 * std::numbers::pi * radius_m * radius_m * radius_m * density_kg_m3;
}

}  // namespace gouge::physics
