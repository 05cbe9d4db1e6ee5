// SPDX-License-Identifier: MIT
// Correction uncertainty: Student's t points against tables, the random part of correlated
// differences against the scatter of many independent means, the survey sensitivity J = dx/db
// against re-solving the Gauss-Helmert adjustment with perturbed BF coordinates, and the mean
// of J that the systematic part uses against means formed angle by angle.

#include "attcal/calibration/correction_uncertainty.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <utility>
#include <vector>

#include "attcal/attitude/gauss_helmert.hpp"
#include "attcal/calibration/sensor_diagnostics.hpp"
#include "attcal/core/angle.hpp"

namespace attcal::calibration {
namespace {

TEST(StudentT, MatchesTheTable) {
  // Two-sided 95 % points (any statistics table).
  EXPECT_NEAR(student_t_975(3.0), 3.182446, 2e-3 * 3.182446);
  EXPECT_NEAR(student_t_975(10.0), 2.228139, 1e-4);
  EXPECT_NEAR(student_t_975(30.0), 2.042272, 1e-5);
  EXPECT_NEAR(student_t_975(1e9), 1.959964, 1e-6);
  EXPECT_DOUBLE_EQ(student_t_975(std::numeric_limits<double>::infinity()), 1.959963984540054);
}

TEST(CorrectionUncertainty, RandomPartMatchesTheScatterOfMeansOfCorrelatedSeries) {
  // AR(1) differences, phi = 0.9 (tau_int = 19 epochs), 2000 epochs: the reported random part
  // must match the standard deviation of the mean over 400 independent series within the
  // sampling error of that standard deviation (about 1 / sqrt(2 * 400) = 3.5 %) plus the
  // estimator's own (its relative sd ~ sqrt(2 (2L+1) / n) / 2 ~ 6 %).
  const std::size_t n = 2000, trials = 400;
  const double phi = 0.9;
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<std::int64_t> index(n);
  for (std::size_t k = 0; k < n; ++k) index[k] = static_cast<std::int64_t>(k);
  double sum_sq_means = 0.0, sum_random = 0.0;
  for (std::size_t t = 0; t < trials; ++t) {
    std::vector<double> d(n);
    double v = g(rng) / std::sqrt(1.0 - phi * phi);
    for (double& x : d) {
      v = phi * v + g(rng);
      x = 3.0 + v;
    }
    const AngleUncertainty u = correction_uncertainty(d, index, 0.0);
    sum_sq_means += (u.correction_rad + 3.0) * (u.correction_rad + 3.0);
    sum_random += u.random_rad;
  }
  const double scatter = std::sqrt(sum_sq_means / trials);
  const double reported = sum_random / trials;
  EXPECT_NEAR(reported / scatter, 1.0, 0.12) << "reported " << reported << ", scatter " << scatter;
  // Treating them as independent (std / sqrt(n)) would be low by sqrt(19) = 4.4.
}

TEST(CorrectionUncertainty, CombinesInQuadratureAndCentresTheInterval) {
  const std::vector<double> d = {1.0, 3.0, 1.0, 3.0, 1.0, 3.0, 1.0, 3.0};
  std::vector<std::int64_t> index(d.size());
  for (std::size_t k = 0; k < d.size(); ++k) index[k] = static_cast<std::int64_t>(k);
  const AngleUncertainty u = correction_uncertainty(d, index, 0.5);
  EXPECT_DOUBLE_EQ(u.correction_rad, -2.0);
  EXPECT_DOUBLE_EQ(u.combined_rad, std::hypot(u.random_rad, 0.5));
  EXPECT_NEAR(0.5 * (u.ci95_low_rad + u.ci95_high_rad), -2.0, 1e-15);
  EXPECT_NEAR(u.ci95_high_rad - u.ci95_low_rad, 2.0 * u.coverage_factor * u.combined_rad, 1e-14);
  EXPECT_GE(u.coverage_factor, 1.959);
}

TEST(SurveySensitivity, IsTheDerivativeOfTheAdjustedAttitudeByTheBfCoordinates) {
  // Paper geometry, an attitude away from level, anisotropic correlated GNSS covariance; three,
  // four and six antennas (the adjustment's sizes fixed at compile time and a dynamic one); a
  // survey of sigma^2 I, as a trial builds it, and an anisotropic one correlated between antennas.
  const attitude::PaperAngles truth{deg_to_rad(-30.0), deg_to_rad(3.0), deg_to_rad(-5.0)};
  const Eigen::Matrix3d r = attitude::rotation_ll_to_bf(truth);
  Eigen::Matrix3Xd bf_all(3, 5);
  bf_all << 0.1993, 15.0519, 14.8971, 7.5, -3.0,  //
      14.3875, 0.1483, 14.2538, 20.0, 6.0,        //
      -0.0024, -0.1075, 0.8699, 1.5, -0.4;
  for (const auto& [baselines, isotropic_survey] : {std::pair<Eigen::Index, bool>{2, true}, {3, true}, {5, true},
                                                      {2, false}, {3, false}, {5, false}}) {
    attitude::EpochObservations obs;
    obs.bf_m = bf_all.leftCols(baselines);
    obs.ll_m = r.transpose() * obs.bf_m;
    const Eigen::Index rows = 3 * baselines;
    Eigen::MatrixXd c1 = Eigen::MatrixXd::Zero(3, 3);
    c1.diagonal() << 4e-6, 4e-6, 16e-6;
    obs.cov_ll_m2 = Eigen::MatrixXd::Zero(rows, rows);
    for (Eigen::Index i = 0; i < baselines; ++i) {
      for (Eigen::Index j = 0; j < baselines; ++j) obs.cov_ll_m2.block(3 * i, 3 * j, 3, 3) = c1;
      obs.cov_ll_m2.block(3 * i, 3 * i, 3, 3) += c1 * (1.0 + static_cast<double>(i));
    }
    obs.cov_bf_m2 = Eigen::MatrixXd::Identity(rows, rows) * 25e-6;
    if (!isotropic_survey) {
      for (Eigen::Index i = 0; i < baselines; ++i) {
        for (Eigen::Index j = 0; j < baselines; ++j) obs.cov_bf_m2.block(3 * i, 3 * j, 3, 3).diagonal().array() += 4e-6;
        obs.cov_bf_m2.block(3 * i, 3 * i, 3, 3).diagonal() += Eigen::Vector3d(0.0, 16e-6, 30e-6);
        obs.cov_bf_m2(3 * i, 3 * i + 1) = obs.cov_bf_m2(3 * i + 1, 3 * i) = 5e-6;
      }
    }
    const attitude::GaussHelmertSolution base = attitude::solve_gauss_helmert(obs);
    ASSERT_TRUE(base.ok());
    const Eigen::MatrixXd j = survey_sensitivity(base.bf_sensitivity);
    ASSERT_EQ(j.rows(), 3);
    ASSERT_EQ(j.cols(), rows);
    const double step = 1e-5;  // m
    for (Eigen::Index c = 0; c < rows; ++c) {
      attitude::EpochObservations plus = obs, minus = obs;
      plus.bf_m(c % 3, c / 3) += step;
      minus.bf_m(c % 3, c / 3) -= step;
      const Eigen::Vector3d xp = attitude::solve_gauss_helmert(plus).angles.vector();
      const Eigen::Vector3d xm = attitude::solve_gauss_helmert(minus).angles.vector();
      Eigen::Vector3d numeric = (xp - xm) / (2.0 * step);
      numeric[0] *= -1.0;  // marine heading
      // Each solve stops within about 1e-10 rad of its fixed point (its tolerance), which over the
      // 2e-5 m between them is up to a few 1e-5 rad/m; the central difference's own O(step^2)
      // is far smaller. 1e-4 rad/m (~ 0.2"/cm) bounds both.
      EXPECT_LT((j.col(c) - numeric).norm(), 1e-4) << baselines << " baselines, isotropic survey " << isotropic_survey
                                                    << ", column " << c << ": "
                                                    << j.col(c).transpose() << " against " << numeric.transpose();
    }
  }
}

TEST(SensitivityMean, IsEachAnglesMeanRowOverTheEpochsWhereItsDifferenceIsPresent) {
  // Against the means formed angle by angle: epochs with every difference present, epochs with
  // some absent, and one epoch without J, which makes the angles it has a difference for unknown.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.1, 0.1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Eigen::MatrixXd> j;
  std::vector<Eigen::Vector3d> d;
  for (int k = 0; k < 40; ++k) {
    j.push_back(Eigen::MatrixXd::NullaryExpr(3, 6, [&] { return u(rng); }));
    d.emplace_back(k % 3 == 0 ? nan : u(rng), k % 5 == 0 ? nan : u(rng), u(rng));
  }
  const double sigma_m = 0.004;
  SensitivityMean mean;
  for (std::size_t k = 0; k < j.size(); ++k) mean.add(j[k], d[k]);
  for (int a = 0; a < 3; ++a) {
    Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(6);
    int n = 0;
    for (std::size_t k = 0; k < j.size(); ++k) {
      if (std::isnan(d[k][a])) continue;
      sum += j[k].row(a);
      ++n;
    }
    // The same sums in the same order: equal but for the norm's rounding.
    EXPECT_NEAR(mean.systematic_sd(a, sigma_m), sigma_m * (sum / n).norm(), 1e-15) << "angle " << a;
  }
  mean.add(Eigen::MatrixXd(), Eigen::Vector3d(nan, u(rng), nan));
  EXPECT_FALSE(std::isnan(mean.systematic_sd(0, sigma_m)));
  EXPECT_TRUE(std::isnan(mean.systematic_sd(1, sigma_m)));
  EXPECT_FALSE(std::isnan(mean.systematic_sd(2, sigma_m)));
  EXPECT_TRUE(std::isnan(SensitivityMean().systematic_sd(0, sigma_m)));  // no epoch at all
}

}  // namespace
}  // namespace attcal::calibration
