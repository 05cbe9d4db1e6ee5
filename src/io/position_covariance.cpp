// SPDX-License-Identifier: MIT
#include "io/position_covariance.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>

namespace attcal::io::detail {
namespace {

// True when cov - floor_m2 I is positive semi-definite: all seven principal minors >= 0.
bool smallest_eigenvalue_at_least(const Eigen::Matrix3d& cov, double floor_m2) {
  const double a = cov(0, 0) - floor_m2, d = cov(1, 1) - floor_m2, f = cov(2, 2) - floor_m2;
  const double b = cov(0, 1), c = cov(0, 2), e = cov(1, 2);
  if (a < 0.0 || d < 0.0 || f < 0.0) return false;
  const double m_ad = a * d - b * b, m_af = a * f - c * c, m_df = d * f - e * e;
  if (m_ad < 0.0 || m_af < 0.0 || m_df < 0.0) return false;
  const double det = a * m_df - b * (b * f - c * e) + c * (b * e - c * d);
  return det >= 0.0;
}

}  // namespace

CovarianceFloor floor_covariance(Eigen::Matrix3d& cov, double floor_m2) {
  CovarianceFloor out;
  for (int i = 0; i < 3; ++i) {
    if (!(cov(i, i) >= floor_m2)) {
      cov(i, i) = floor_m2;
      out.variances_floored = true;
    }
  }
  if (smallest_eigenvalue_at_least(cov, floor_m2)) return out;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(cov);
  const Eigen::Vector3d values = eigen.eigenvalues().cwiseMax(floor_m2);
  const Eigen::Matrix3d& vectors = eigen.eigenvectors();
  cov = vectors * values.asDiagonal() * vectors.transpose();
  cov = 0.5 * (cov + cov.transpose()).eval();
  out.eigenvalues_floored = true;
  return out;
}

}  // namespace attcal::io::detail
