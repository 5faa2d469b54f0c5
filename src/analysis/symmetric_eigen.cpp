#include "analysis/symmetric_eigen.h"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace gouge::analysis {

SymmetricEigen symmetric_eigen(const Matrix3& m) {
  Eigen::Matrix3d a;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a(i, j) = 0.5 * (m[i][j] + m[j][i]);
  // The iterative solver (not computeDirect's closed form, which loses digits when two
  // eigenvalues are close, as for a nearly isotropic fabric).
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(a);
  SymmetricEigen out;
  for (int k = 0; k < 3; ++k) {
    const int c = 2 - k;  // Eigen sorts ascending
    out.values[k] = solver.eigenvalues()(c);
    Vec3 e{solver.eigenvectors()(0, c), solver.eigenvectors()(1, c), solver.eigenvectors()(2, c)};
    // A sign convention so that the output is reproducible: the largest component positive.
    int big = 0;
    for (int d = 1; d < 3; ++d)
      if (std::fabs(e[d]) > std::fabs(e[big])) big = d;
    if (e[big] < 0) e = -e;
    out.vectors[k] = e;
  }
  return out;
}

}  // namespace gouge::analysis
