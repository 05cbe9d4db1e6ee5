// SPDX-License-Identifier: MIT
#pragma once
// Private to the attitude module. One epoch's observations copied into matrices whose sizes are
// fixed at compile time for 3, 4 and 5 antennas (K = 2, 3, 4 baselines; Eigen::Dynamic for more),
// after the input checks every estimator shares (rejection.hpp), and the dispatch that picks K.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cmath>
#include <type_traits>

#include "attcal/attitude/observations.hpp"
#include "attcal/attitude/rejection.hpp"
#include "small_cholesky.hpp"

namespace attcal::attitude::internal {

/// Rows of the stacked l's (or b's) for K baselines.
template <int K>
inline constexpr int kStackRows = K == Eigen::Dynamic ? Eigen::Dynamic : 3 * K;

/// The geometry check's threshold on geometry_spread: the antennas are taken as collinear when
/// the array is narrower than 1 mm per metre of its length. The attitude about the array's long
/// axis is then known to no better than the coordinate noise divided by 1e-3 times the length:
/// a degree for 1 mm noise on a 15 m array, useless for checking an attitude sensor.
inline constexpr double kMinGeometrySpread = 1e-3;

/// A covariance counts as symmetric when |C - C^T| stays below this fraction of its largest
/// diagonal element (rounding of a propagated covariance is ~1e-16 of it).
inline constexpr double kSymmetryTolerance = 1e-9;

/// Spread of the baselines g_k (columns): rho = sqrt(sum_{j<k} |g_j x g_k|^2) / sum_k |g_k|^2.
/// By the Cauchy-Binet formula the numerator is sqrt(s1^2 s2^2 + s1^2 s3^2 + s2^2 s3^2) and the
/// denominator s1^2 + s2^2 + s3^2 (s the singular values of [g_k]), so rho ~ s2 / s1, the array's
/// width over its length, for an elongated array; 0 for collinear baselines; 1/2 for a planar
/// square; at most 1/sqrt(3). Scale free, and cheap (no decomposition).
template <typename Derived>
double geometry_spread(const Eigen::MatrixBase<Derived>& g) {
  double length_sq = 0.0;
  double cross_sq = 0.0;
  for (Eigen::Index k = 0; k < g.cols(); ++k) {
    const Eigen::Vector3d gk = g.col(k);
    length_sq += gk.squaredNorm();
    for (Eigen::Index j = 0; j < k; ++j) cross_sq += gk.cross(Eigen::Vector3d(g.col(j))).squaredNorm();
  }
  return length_sq > 0.0 ? std::sqrt(cross_sq) / length_sq : 0.0;
}

/// True when both baseline sets span a plane (geometry_spread >= kMinGeometrySpread).
template <typename Derived>
bool geometry_ok(const Eigen::MatrixBase<Derived>& ll_m, const Eigen::MatrixBase<Derived>& bf_m) {
  return geometry_spread(ll_m) >= kMinGeometrySpread && geometry_spread(bf_m) >= kMinGeometrySpread;
}

/// Counts and sizes: ll_m and bf_m with the same number of columns, at least 2 of them, and
/// (with_covariance) both covariances 3(n-1) square.
Rejection check_shape(const EpochObservations& obs, bool with_covariance);

template <int K>
struct FixedEpoch {
  static constexpr int kRows = kStackRows<K>;
  Eigen::Matrix<double, 3, K> ll_m;
  Eigen::Matrix<double, 3, K> bf_m;
  Eigen::Matrix<double, kRows, kRows> cov_ll_m2;
  Eigen::Matrix<double, kRows, kRows> cov_bf_m2;

  Eigen::Index baselines() const { return ll_m.cols(); }
};

template <typename Matrix>
bool symmetric_positive_definite(const Matrix& c) {
  const double scale = c.diagonal().cwiseAbs().maxCoeff();
  if ((c - c.transpose()).cwiseAbs().maxCoeff() > kSymmetryTolerance * scale) return false;
  Matrix factor = c;
  return cholesky_in_place(&factor);
}

/// Copies obs (whose shape check_shape has passed) into *epoch and applies the remaining checks,
/// in the order of rejection.hpp: finite values, covariances, geometry.
template <int K>
Rejection load_epoch(const EpochObservations& obs, FixedEpoch<K>* epoch) {
  if (!obs.ll_m.allFinite() || !obs.bf_m.allFinite() || !obs.cov_ll_m2.allFinite() ||
      !obs.cov_bf_m2.allFinite()) {
    return Rejection::non_finite_input;
  }
  epoch->ll_m = obs.ll_m;
  epoch->bf_m = obs.bf_m;
  epoch->cov_ll_m2 = obs.cov_ll_m2;
  epoch->cov_bf_m2 = obs.cov_bf_m2;
  if (!symmetric_positive_definite(epoch->cov_ll_m2) || !symmetric_positive_definite(epoch->cov_bf_m2)) {
    return Rejection::bad_covariance;
  }
  if (!geometry_ok(epoch->ll_m, epoch->bf_m)) return Rejection::degenerate_geometry;
  return Rejection::none;
}

/// Calls f(std::integral_constant<int, K>{}) with K the number of baselines when it is 2, 3 or 4,
/// and with K = Eigen::Dynamic otherwise.
template <typename F>
decltype(auto) dispatch_on_baselines(Eigen::Index baselines, F&& f) {
  switch (baselines) {
    case 2:
      return f(std::integral_constant<int, 2>{});
    case 3:
      return f(std::integral_constant<int, 3>{});
    case 4:
      return f(std::integral_constant<int, 4>{});
    default:
      return f(std::integral_constant<int, Eigen::Dynamic>{});
  }
}

}  // namespace attcal::attitude::internal
