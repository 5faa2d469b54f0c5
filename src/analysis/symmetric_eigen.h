#pragma once
// Eigen-decomposition of a symmetric 3x3 matrix (Eigen's SelfAdjointEigenSolver): the
// gyration and fabric tensors.
#include <array>

#include "core/vec3.h"

namespace gouge::analysis {

using Matrix3 = std::array<std::array<double, 3>, 3>;

struct SymmetricEigen {
  std::array<double, 3> values{};  // descending
  std::array<Vec3, 3> vectors{};   // unit, vectors[k] belongs to values[k]
};

SymmetricEigen symmetric_eigen(const Matrix3& m);

}  // namespace gouge::analysis
