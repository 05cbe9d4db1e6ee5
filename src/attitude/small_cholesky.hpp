// SPDX-License-Identifier: MIT
#pragma once
// Private to the attitude module. Cholesky factorisation and triangular solves written as plain
// loops over matrices of a size fixed at compile time (9 x 9 for four antennas). Eigen's
// decompositions route such sizes through its blocked, run-time-sized kernels, whose set-up
// costs more than the arithmetic; these loops unroll and vectorise instead. Dynamic sizes work
// the same, just without the unrolling.

#include <Eigen/Core>
#include <cmath>

namespace attcal::attitude::internal {

/// Overwrites the lower triangle of the symmetric matrix *a (only the lower triangle is read)
/// with L, A = L L^T, column by column (left-looking, inner loops down contiguous columns).
/// Returns false, leaving *a partly overwritten, when A is not numerically positive definite
/// (a pivot not positive or not finite).
template <typename Derived>
bool cholesky_in_place(Eigen::MatrixBase<Derived>* a) {
  Derived& m = a->derived();
  const Eigen::Index n = m.rows();
  for (Eigen::Index j = 0; j < n; ++j) {
    double pivot = m(j, j);
    for (Eigen::Index k = 0; k < j; ++k) pivot -= m(j, k) * m(j, k);
    if (!(pivot > 0.0) || !std::isfinite(pivot)) return false;
    const double l_jj = std::sqrt(pivot);
    m(j, j) = l_jj;
    for (Eigen::Index i = j + 1; i < n; ++i) {
      double s = m(i, j);
      for (Eigen::Index k = 0; k < j; ++k) s -= m(i, k) * m(j, k);
      m(i, j) = s / l_jj;
    }
  }
  return true;
}

/// Solves L X = B in place (*b becomes X) for the lower-triangular L of cholesky_in_place.
template <typename LDerived, typename BDerived>
void forward_substitute(const Eigen::MatrixBase<LDerived>& l, Eigen::MatrixBase<BDerived>* b) {
  BDerived& x = b->derived();
  const Eigen::Index n = l.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index k = 0; k < i; ++k) x.row(i) -= l(i, k) * x.row(k);
    x.row(i) /= l(i, i);
  }
}

/// Solves L^T X = Y in place (*y becomes X) for the lower-triangular L of cholesky_in_place.
template <typename LDerived, typename YDerived>
void backward_substitute(const Eigen::MatrixBase<LDerived>& l, Eigen::MatrixBase<YDerived>* y) {
  YDerived& x = y->derived();
  const Eigen::Index n = l.rows();
  for (Eigen::Index i = n - 1; i >= 0; --i) {
    for (Eigen::Index k = i + 1; k < n; ++k) x.row(i) -= l(k, i) * x.row(k);
    x.row(i) /= l(i, i);
  }
}

}  // namespace attcal::attitude::internal
