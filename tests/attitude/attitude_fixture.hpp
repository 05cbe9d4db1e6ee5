// SPDX-License-Identifier: MIT
#pragma once
// Test scenarios for the attitude estimators: Table 1's antennas (method.md), covariances with
// the correlations real baselines carry, noiseless epochs at a known attitude, and noise drawn
// from the full covariance.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <random>
#include <vector>

#include "attcal/attitude/conventions.hpp"
#include "attcal/attitude/observations.hpp"
#include "attcal/core/angle.hpp"

namespace attcal::attitude::testing {

/// BF coordinates (m) of antennas 2..n relative to antenna 1: Table 1 for n <= 4; further
/// antennas, for the larger arrays, on the frame's edges and above it.
inline Eigen::Matrix3Xd table1_bf(int antennas) {
  Eigen::Matrix<double, 3, 6> all;
  all << 0.1993, 15.0519, 14.8971, 7.4500, 7.6000, 0.0700,  //
      14.3875, 0.1483, 14.2538, 14.3100, 7.1000, 7.2500,    //
      -0.0024, -0.1075, 0.8699, 0.4100, 1.9500, -0.0500;
  return all.leftCols(antennas - 1);
}

/// A 3x3 covariance with standard deviation sd_m (m) per coordinate and random correlations in
/// [-0.5, 0.5] between horizontal coordinates, [-0.25, 0.25] with the vertical.
inline Eigen::Matrix3d correlated_covariance(std::mt19937& rng, double sd_m) {
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  Eigen::Matrix3d corr = Eigen::Matrix3d::Identity();
  corr(1, 0) = corr(0, 1) = u(rng);
  corr(2, 0) = corr(0, 2) = 0.5 * u(rng);
  corr(2, 1) = corr(1, 2) = 0.5 * u(rng);
  return sd_m * sd_m * corr;
}

/// Covariance of baselines formed from per-antenna positions with covariances
/// position_cov[0] (antenna 1) .. position_cov[n-1]: C(l_i, l_j) = C_1 + [i = j] C_i (method.md
/// item 6).
inline Eigen::MatrixXd baseline_covariance(const std::vector<Eigen::Matrix3d>& position_cov) {
  const Eigen::Index k = static_cast<Eigen::Index>(position_cov.size()) - 1;
  Eigen::MatrixXd c(3 * k, 3 * k);
  for (Eigen::Index i = 0; i < k; ++i) {
    for (Eigen::Index j = 0; j < k; ++j) {
      c.block<3, 3>(3 * i, 3 * j) = position_cov[0];
      if (i == j) c.block<3, 3>(3 * i, 3 * j) += position_cov[i + 1];
    }
  }
  return c;
}

/// A full correlated covariance for the LL baselines (positions with sd ll_sd_m, correlated
/// through antenna 1 and within antennas) and one for the BF survey (sd bf_sd_m, correlated
/// within antennas and, through a common 0.3 bf_sd_m error of the survey's origin, between them).
/// With isotropic_survey the survey has bf_sd_m on every axis, uncorrelated within antennas (the
/// common error kept): a covariance S (x) I_3, the form of a trial's sigma^2 I.
struct FullCovariance {
  Eigen::MatrixXd ll_m2;
  Eigen::MatrixXd bf_m2;
};
inline FullCovariance full_covariance(std::mt19937& rng, int antennas, double ll_sd_m, double bf_sd_m,
                                      bool isotropic_survey = false) {
  std::vector<Eigen::Matrix3d> position_cov;
  for (int a = 0; a < antennas; ++a) position_cov.push_back(correlated_covariance(rng, ll_sd_m));
  FullCovariance c;
  c.ll_m2 = baseline_covariance(position_cov);
  const Eigen::Index k = antennas - 1;
  const double common_sd = 0.3 * bf_sd_m;
  c.bf_m2 = Eigen::MatrixXd::Constant(3 * k, 3 * k, 0.0);
  for (Eigen::Index i = 0; i < k; ++i) {
    for (Eigen::Index j = 0; j < k; ++j) {
      c.bf_m2.block<3, 3>(3 * i, 3 * j) = common_sd * common_sd * Eigen::Matrix3d::Identity();
    }
    c.bf_m2.block<3, 3>(3 * i, 3 * i) +=
        isotropic_survey ? Eigen::Matrix3d(bf_sd_m * bf_sd_m * Eigen::Matrix3d::Identity())
                         : correlated_covariance(rng, bf_sd_m);
  }
  return c;
}

/// Noiseless epoch: b from bf_m, l = R(angles)^T b, with the given covariances.
inline EpochObservations noiseless_epoch(const PaperAngles& angles, const Eigen::Matrix3Xd& bf_m,
                                         const Eigen::MatrixXd& cov_ll_m2, const Eigen::MatrixXd& cov_bf_m2) {
  EpochObservations obs;
  obs.bf_m = bf_m;
  obs.ll_m = rotation_ll_to_bf(angles).transpose() * bf_m;
  obs.cov_ll_m2 = cov_ll_m2;
  obs.cov_bf_m2 = cov_bf_m2;
  return obs;
}

/// Isotropic, independent covariance sd_m^2 I of rows coordinates.
inline Eigen::MatrixXd isotropic(Eigen::Index rows, double sd_m) {
  return sd_m * sd_m * Eigen::MatrixXd::Identity(rows, rows);
}

/// A sample of N(0, c).
inline Eigen::VectorXd draw(std::mt19937& rng, const Eigen::MatrixXd& c) {
  std::normal_distribution<double> gauss;
  Eigen::VectorXd z(c.rows());
  for (Eigen::Index i = 0; i < z.size(); ++i) z[i] = gauss(rng);
  return c.llt().matrixL() * z;
}

/// truth with noise drawn from its own covariances added to l and b.
inline EpochObservations with_noise(const EpochObservations& truth, std::mt19937& rng) {
  EpochObservations obs = truth;
  const Eigen::Index k = truth.baselines();
  obs.ll_m += draw(rng, truth.cov_ll_m2).reshaped(3, k);
  obs.bf_m += draw(rng, truth.cov_bf_m2).reshaped(3, k);
  return obs;
}

/// Difference of two attitudes, angle by angle, heading and roll wrapped to (-pi, pi].
inline Eigen::Vector3d angle_error(const PaperAngles& estimate, const PaperAngles& truth) {
  return {wrap_pi(estimate.h_rad - truth.h_rad), estimate.p_rad - truth.p_rad, wrap_pi(estimate.r_rad - truth.r_rad)};
}

}  // namespace attcal::attitude::testing
