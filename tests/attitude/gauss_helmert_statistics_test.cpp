// SPDX-License-Identifier: MIT
// The adjustment's statistics against Monte-Carlo truth: the predicted covariance against the
// scatter of the estimates (NEES), the variance factor and global test against their
// distributions, and data snooping against planted blunders and the likelihood-ratio it stands
// for. Every band is a 99% band of the statistic's own distribution, computed here; the seeds
// are fixed, so a run is reproducible.

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "attcal/attitude/gauss_helmert.hpp"
#include "attcal/core/chi_square.hpp"
#include "attitude_fixture.hpp"
#include "brute_force.hpp"

namespace attcal::attitude {
namespace {

using testing::angle_error;
using testing::full_covariance;
using testing::noiseless_epoch;
using testing::table1_bf;
using testing::with_noise;

constexpr int kTrials = 2000;
constexpr double kBandLow = 0.005;  // two-sided 99% bands
constexpr double kBandHigh = 0.995;

const PaperAngles kTruth{deg_to_rad(-30.0), deg_to_rad(1.0), deg_to_rad(2.0)};

/// Quantile of the binomial distribution Bin(n, p): the smallest count c with P(X <= c) >= q.
int binomial_quantile(double q, int n, double p) {
  double cdf = 0.0;
  for (int c = 0; c <= n; ++c) {
    cdf += std::exp(std::lgamma(n + 1.0) - std::lgamma(c + 1.0) - std::lgamma(n - c + 1.0) + c * std::log(p) +
                    (n - c) * std::log1p(-p));
    if (cdf >= q) return c;
  }
  return n;
}

struct MonteCarlo {
  double mean_nees = 0.0;
  Eigen::Vector3d normalised_sum_sq = Eigen::Vector3d::Zero();  // sum_t e_j^2 / sigma_j^2
  double sum_vtpv = 0.0;
  double mean_variance_factor = 0.0;
  int global_rejections = 0;
  int outlier_flags = 0;
  int redundancy = 0;
};

/// kTrials epochs at kTruth with one full correlated covariance, noise drawn from it.
MonteCarlo run_monte_carlo(int antennas, unsigned seed) {
  std::mt19937 rng(seed);
  const testing::FullCovariance cov = full_covariance(rng, antennas, 2e-3, 5e-3);
  const EpochObservations truth = noiseless_epoch(kTruth, table1_bf(antennas), cov.ll_m2, cov.bf_m2);
  const GaussHelmertSolution at_truth = solve_gauss_helmert(truth);
  EXPECT_TRUE(at_truth.ok());
  const Eigen::Vector3d predicted_variance = at_truth.covariance_rad2.diagonal();
  MonteCarlo mc;
  for (int t = 0; t < kTrials; ++t) {
    const GaussHelmertSolution s = solve_gauss_helmert(with_noise(truth, rng));
    EXPECT_TRUE(s.ok());
    const Eigen::Vector3d e = angle_error(s.angles, kTruth);
    mc.mean_nees += e.dot(s.covariance_rad2.ldlt().solve(e)) / kTrials;
    mc.normalised_sum_sq += e.cwiseAbs2().cwiseQuotient(predicted_variance);
    mc.sum_vtpv += s.vtpv;
    mc.mean_variance_factor += s.variance_factor / kTrials;
    mc.global_rejections += s.global_test.passed ? 0 : 1;
    mc.outlier_flags += s.outlier.has_value() && s.outlier->rejected ? 1 : 0;
    mc.redundancy = s.redundancy;
  }
  return mc;
}

class GaussHelmertMonteCarlo : public ::testing::TestWithParam<int> {};

TEST_P(GaussHelmertMonteCarlo, PredictedCovarianceMatchesTheScatter) {
  const int antennas = GetParam();
  const MonteCarlo mc = run_monte_carlo(antennas, 2024u + static_cast<unsigned>(antennas));
  // NEES e^T C_x^-1 e ~ chi2(3) per trial: kTrials times its mean ~ chi2(3 kTrials).
  EXPECT_GT(mc.mean_nees, chi_square_quantile(kBandLow, 3.0 * kTrials) / kTrials);
  EXPECT_LT(mc.mean_nees, chi_square_quantile(kBandHigh, 3.0 * kTrials) / kTrials);
  // Per angle, against the variance predicted at the truth: sum e^2 / sigma^2 ~ chi2(kTrials).
  for (int j = 0; j < 3; ++j) {
    EXPECT_GT(mc.normalised_sum_sq[j], chi_square_quantile(kBandLow, kTrials)) << "angle " << j;
    EXPECT_LT(mc.normalised_sum_sq[j], chi_square_quantile(kBandHigh, kTrials)) << "angle " << j;
  }
}

TEST_P(GaussHelmertMonteCarlo, VarianceFactorAndGlobalTestFollowTheirDistributions) {
  const int antennas = GetParam();
  const MonteCarlo mc = run_monte_carlo(antennas, 7u + static_cast<unsigned>(antennas));
  const int r = mc.redundancy;
  ASSERT_EQ(r, 3 * (antennas - 1) - 3);
  // v^T C^-1 v ~ chi2(r) per trial, so the sum ~ chi2(r kTrials) and the mean variance factor
  // is that over r kTrials.
  const double dof = static_cast<double>(r) * kTrials;
  EXPECT_GT(mc.sum_vtpv, chi_square_quantile(kBandLow, dof));
  EXPECT_LT(mc.sum_vtpv, chi_square_quantile(kBandHigh, dof));
  EXPECT_GT(mc.mean_variance_factor, chi_square_quantile(kBandLow, dof) / dof);
  EXPECT_LT(mc.mean_variance_factor, chi_square_quantile(kBandHigh, dof) / dof);
  // The global test rejects a correct model with probability 0.05: Bin(kTrials, 0.05).
  const double alpha = GaussHelmertOptions{}.significance;
  EXPECT_GE(mc.global_rejections, binomial_quantile(kBandLow, kTrials, alpha));
  EXPECT_LE(mc.global_rejections, binomial_quantile(kBandHigh, kTrials, alpha));
  // Data snooping on clean data: each of the n tests flags with probability alpha0, so the
  // largest does with at most n alpha0 (Bonferroni), whatever their correlation.
  if (antennas >= 4) {
    const double alpha0 = GaussHelmertOptions{}.outlier_significance;
    EXPECT_LE(mc.outlier_flags, binomial_quantile(kBandHigh, kTrials, antennas * alpha0));
  }
}

INSTANTIATE_TEST_SUITE_P(Antennas, GaussHelmertMonteCarlo, ::testing::Values(3, 4, 5));

struct Blunder {
  int antenna;       // 0-based, as OutlierTest::antenna
  bool in_bf;        // the survey coordinate rather than the GNSS position
  Eigen::Vector3d offset_m;
};

/// obs with a blunder: a GNSS position error of antenna j shifts l_j (j >= 1) or, for antenna 1,
/// every l_i the other way (l_i = x_i - x_1); a survey error shifts b_j.
EpochObservations with_blunder(EpochObservations obs, const Blunder& b) {
  if (b.antenna == 0) {
    obs.ll_m.colwise() -= b.offset_m;
  } else if (b.in_bf) {
    obs.bf_m.col(b.antenna - 1) += b.offset_m;
  } else {
    obs.ll_m.col(b.antenna - 1) += b.offset_m;
  }
  return obs;
}

TEST(GaussHelmertDataSnooping, FindsAndNamesAFiveCentimetreBlunder) {
  // With 1.5 mm position noise and a 2 mm survey a 5 cm blunder is many times the minimal
  // detectable bias: in every antenna, in either frame and along every axis it is detected.
  // A horizontal one is also named. A vertical one is not: Table 1's antennas are nearly
  // coplanar, and four points fix a plane up to a single pattern of out-of-plane misfit, the
  // same whichever antenna carries the error, so all four statistics come out nearly equal (the
  // brute-force likelihood ratios agree: ~125 each for 5 cm on antenna 1).
  std::mt19937 rng(31);
  const testing::FullCovariance cov = full_covariance(rng, 4, 1.5e-3, 2e-3);
  const EpochObservations truth = noiseless_epoch(kTruth, table1_bf(4), cov.ll_m2, cov.bf_m2);
  for (int antenna = 0; antenna < 4; ++antenna) {
    for (bool in_bf : {false, true}) {
      if (antenna == 0 && in_bf) continue;  // antenna 1 is the BF origin, not an observation
      for (int axis = 0; axis < 3; ++axis) {
        const Blunder blunder{antenna, in_bf, 0.05 * Eigen::Vector3d::Unit(axis)};
        const GaussHelmertSolution s = solve_gauss_helmert(with_blunder(with_noise(truth, rng), blunder));
        ASSERT_TRUE(s.ok());
        ASSERT_TRUE(s.outlier.has_value());
        const std::string where = "antenna " + std::to_string(antenna + 1) + (in_bf ? " BF" : " LL") + " axis " +
                                  std::to_string(axis);
        EXPECT_FALSE(s.global_test.passed) << where;
        EXPECT_TRUE(s.outlier->rejected) << where;
        if (axis < 2) {
          EXPECT_EQ(s.outlier->antenna, antenna) << where;
        }
        EXPECT_DOUBLE_EQ(s.outlier->critical, chi_square_quantile(1.0 - 0.001, 3));
      }
    }
  }
}

TEST(GaussHelmertDataSnooping, StatisticIsTheDecreaseOfTheObjectiveUnderTheAlternative) {
  // T_j = min J(H0) - min J(H_j), with H_j freeing a bias in antenna j's conditions; computed
  // here by brute-force minimisation of both. The adjustment's T_j comes from the linearisation
  // at the H0 solution, so the two differ by the model's nonlinearity, of the order of
  // max |v| / min |l| (residual over baseline length) relative: ~1e-3 here.
  // Both forms of the survey's covariance: a general one, and S (x) I_3 (equal standard deviations
  // on the three axes, the form a trial builds).
  std::mt19937 rng(77);
  for (const bool isotropic_survey : {false, true}) {
    const testing::FullCovariance cov = full_covariance(rng, 4, 2e-3, 5e-3, isotropic_survey);
    const EpochObservations truth = noiseless_epoch(kTruth, table1_bf(4), cov.ll_m2, cov.bf_m2);
    for (int planted = 0; planted < 4; ++planted) {
      // An 8 mm blunder, a few sigma: the largest statistic belongs to a definite antenna.
      const EpochObservations obs = with_blunder(with_noise(truth, rng), {planted, false, Eigen::Vector3d(0.008, -0.004, 0.0)});
      const GaussHelmertSolution s = solve_gauss_helmert(obs);
      ASSERT_TRUE(s.ok() && s.outlier.has_value());
      const double j0 = testing::BruteForceAdjustment(obs).minimise(kTruth).objective;
      EXPECT_NEAR(j0, s.vtpv, 1e-6 * j0);
      int best = -1;
      double best_t = -1.0;
      for (int antenna = 0; antenna < 4; ++antenna) {
        const double t = j0 - testing::BruteForceAdjustment(obs, {antenna}).minimise(kTruth).objective;
        if (t > best_t) {
          best_t = t;
          best = antenna;
        }
      }
      const double nonlinearity = s.residuals_m.cwiseAbs().maxCoeff() / table1_bf(4).colwise().norm().minCoeff();
      EXPECT_EQ(s.outlier->antenna, best);
      EXPECT_NEAR(s.outlier->statistic, best_t, 10.0 * nonlinearity * best_t)
          << "planted on antenna " << planted + 1 << ", isotropic survey " << isotropic_survey;
    }
  }
}

TEST(GaussHelmertDataSnooping, NeedsFourAntennas) {
  std::mt19937 rng(5);
  const testing::FullCovariance cov = full_covariance(rng, 3, 2e-3, 5e-3);
  const GaussHelmertSolution s =
      solve_gauss_helmert(with_noise(noiseless_epoch(kTruth, table1_bf(3), cov.ll_m2, cov.bf_m2), rng));
  ASSERT_TRUE(s.ok());
  EXPECT_FALSE(s.outlier.has_value());
  EXPECT_EQ(s.redundancy, 3);
}

}  // namespace
}  // namespace attcal::attitude
