#pragma once
// The inverse of a small symmetric positive-definite matrix from its Cholesky factor L (S = L Lᵀ)
// with fixed-size loops: S⁻¹ = L⁻ᵀ L⁻¹. Only L's lower triangle is read, so LLT::matrixLLT()
// can be passed as it is. Eigen's LLT::solve(Identity) runs its blocked general-size triangular
// kernels, about 5,300 instructions for a 7 × 7 S; this is about 650 (Callgrind, in a tracker
// step).

#include <Eigen/Core>

namespace motbench {

template <int N>
Eigen::Matrix<double, N, N> inverse_from_cholesky(const Eigen::Matrix<double, N, N>& L) {
  // Row-major copies and fully unrolled loops: the index bounds are compile-time constants.
  double l[N][N], m[N][N] = {}, inverse_diagonal[N];
#pragma GCC unroll 16
  for (int i = 0; i < N; ++i) {
#pragma GCC unroll 16
    for (int k = 0; k <= i; ++k) l[i][k] = L(i, k);
    inverse_diagonal[i] = 1 / l[i][i];
  }
  // m = L⁻¹ (lower triangular) by forward substitution.
#pragma GCC unroll 16
  for (int i = 0; i < N; ++i) {
    m[i][i] = inverse_diagonal[i];
#pragma GCC unroll 16
    for (int j = 0; j < i; ++j) {
      double s = 0;
#pragma GCC unroll 16
      for (int k = j; k < i; ++k) s += l[i][k] * m[k][j];
      m[i][j] = -s * inverse_diagonal[i];
    }
  }
  // S⁻¹(i, j) = Σ_k m(k, i) m(k, j) over k ≥ max(i, j), filled symmetrically.
  Eigen::Matrix<double, N, N> inverse;
#pragma GCC unroll 16
  for (int j = 0; j < N; ++j)
#pragma GCC unroll 16
    for (int i = j; i < N; ++i) {
      double s = 0;
#pragma GCC unroll 16
      for (int k = i; k < N; ++k) s += m[k][i] * m[k][j];
      inverse(i, j) = inverse(j, i) = s;
    }
  return inverse;
}

}  // namespace motbench
