// SPDX-License-Identifier: MIT
#pragma once
// Survey files for the plan tests: the paper's Table 1 antennas (method.md) with a chosen
// survey sigma, baseline covariance model and [plan] section; and the Monte-Carlo drawing of
// observations with the noise of the plan's model, built independently of the plan module.

#include <fmt/format.h>

#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

#include "attcal/attitude/conventions.hpp"
#include "attcal/attitude/observations.hpp"
#include "attcal/io/survey.hpp"

namespace attcal::plan::testing {

/// Table 1 (m, BF: x starboard, y forward, z up), antenna 1 first.
inline std::vector<Eigen::Vector3d> table1() {
  return {{0.0, 0.0, 0.0},
          {0.1993, 14.3875, -0.0024},
          {15.0519, 0.1483, -0.1075},
          {14.8971, 14.2538, 0.8699}};
}

/// A survey file's text with `antennas` (BF, m), BF sigma sigma_m, [gnss] covariance (a word)
/// and [plan] gnss_sigma_enu_m plus `plan_extra` lines.
inline std::string survey_text(const std::vector<Eigen::Vector3d>& antennas, double sigma_m,
                               const Eigen::Vector3d& gnss_sigma_enu_m,
                               const std::string& covariance, const std::string& plan_extra = "") {
  std::string s = fmt::format("[antennas]\nsigma_m = {:.17g}\n", sigma_m);
  for (std::size_t i = 0; i < antennas.size(); ++i) {
    s += fmt::format(
        "[[antennas.antenna]]\nname = \"A{}\"\nxyz_m = [{:.17g}, {:.17g}, {:.17g}]\npositions = "
        "\"A{}.pos\"\n",
        i + 1, antennas[i].x(), antennas[i].y(), antennas[i].z(), i + 1);
  }
  s += fmt::format("[gnss]\ncovariance = \"{}\"\n", covariance);
  s += fmt::format("[plan]\ngnss_sigma_enu_m = [{:.17g}, {:.17g}, {:.17g}]\n", gnss_sigma_enu_m.x(),
                   gnss_sigma_enu_m.y(), gnss_sigma_enu_m.z());
  return s + plan_extra;
}

/// Draws epochs at a true attitude with the noise of the plan's stochastic model, written out
/// here from plan_model.hpp's statement rather than taken from the plan module: each antenna's
/// position error e_a ~ N(0, diag(gnss_sigma_enu^2)) (LL), independent between antennas, so
/// l_i = R^T b_i + e_i - e_1 (correlated model) or, for the paper's block-diagonal model,
/// l_i = R^T b_i + d_i with d_i ~ N(0, C_1 + C_i) independent; b_i observed with N(0, sigma_m^2 I).
class EpochDrawer {
 public:
  EpochDrawer(const std::vector<Eigen::Vector3d>& bf_m, double sigma_m,
              const Eigen::Vector3d& gnss_sigma_enu_m, bool correlated,
              const attitude::PaperAngles& truth, unsigned seed)
      : sigma_m_(sigma_m), gnss_sigma_(gnss_sigma_enu_m), correlated_(correlated), rng_(seed) {
    const Eigen::Index m = static_cast<Eigen::Index>(bf_m.size()) - 1;
    const Eigen::Matrix3d rt = attitude::rotation_ll_to_bf(truth).transpose();
    bf_true_.resize(3, m);
    ll_true_.resize(3, m);
    for (Eigen::Index k = 0; k < m; ++k) {
      bf_true_.col(k) = bf_m[static_cast<std::size_t>(k + 1)] - bf_m[0];
      ll_true_.col(k) = rt * bf_true_.col(k);
    }
    const Eigen::Matrix3d c = gnss_sigma_.cwiseAbs2().asDiagonal();
    cov_ll_ = Eigen::MatrixXd::Zero(3 * m, 3 * m);
    for (Eigen::Index i = 0; i < m; ++i) {
      for (Eigen::Index j = 0; j < m; ++j) {
        if (correlated_ || i == j) cov_ll_.block<3, 3>(3 * i, 3 * j) = c;
      }
      cov_ll_.block<3, 3>(3 * i, 3 * i) += c;
    }
    cov_bf_ = Eigen::MatrixXd::Identity(3 * m, 3 * m) * sigma_m * sigma_m;
  }

  attitude::EpochObservations draw() {
    const Eigen::Index m = ll_true_.cols();
    attitude::EpochObservations obs;
    obs.ll_m = ll_true_;
    obs.bf_m = bf_true_;
    const Eigen::Vector3d e1 = position_error();
    for (Eigen::Index k = 0; k < m; ++k) {
      obs.ll_m.col(k) += correlated_ ? Eigen::Vector3d(position_error() - e1)
                                     : Eigen::Vector3d(position_error() + position_error());
      for (int a = 0; a < 3; ++a) obs.bf_m(a, k) += sigma_m_ * normal_(rng_);
    }
    obs.cov_ll_m2 = cov_ll_;
    obs.cov_bf_m2 = cov_bf_;
    return obs;
  }

  const Eigen::MatrixXd& cov_ll_m2() const { return cov_ll_; }
  const Eigen::Matrix3Xd& ll_true_m() const { return ll_true_; }

 private:
  Eigen::Vector3d position_error() {
    return {gnss_sigma_.x() * normal_(rng_), gnss_sigma_.y() * normal_(rng_),
            gnss_sigma_.z() * normal_(rng_)};
  }

  double sigma_m_;
  Eigen::Vector3d gnss_sigma_;
  bool correlated_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_;
  Eigen::Matrix3Xd ll_true_, bf_true_;
  Eigen::MatrixXd cov_ll_, cov_bf_;
};

}  // namespace attcal::plan::testing
