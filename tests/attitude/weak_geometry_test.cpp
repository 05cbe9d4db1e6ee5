// SPDX-License-Identifier: MIT
// Degenerate geometry the scale-free spread check lets through: a nearly collinear array and
// baselines shorter than their noise. The Gauss-Helmert adjustment rejects them from the
// conditioning of its normal matrix (GaussHelmertOptions::max_angle_sd_rad), where the closed
// form still returns a number, and a wrong one.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "attcal/attitude/closed_form.hpp"
#include "attcal/attitude/gauss_helmert.hpp"
#include "attcal/core/angle.hpp"
#include "attitude_fixture.hpp"

namespace attcal::attitude {
namespace {

using testing::angle_error;
using testing::isotropic;
using testing::noiseless_epoch;
using testing::table1_bf;
using testing::with_noise;

const PaperAngles kTruth{0.3, 0.02, -0.03};
constexpr double kSdLl = 2e-3, kSdBf = 5e-3;  // metres per coordinate
constexpr double kInf = std::numeric_limits<double>::infinity();

// Antenna 2 15 m forward, antenna 3 halfway along and `offset_m` to starboard: spread
// |g1 x g2| / (|g1|^2 + |g2|^2) = 15 offset / 281.25, above the 1e-3 floor for offset >= 19 mm.
EpochObservations line_with_offset(double offset_m) {
  Eigen::Matrix3Xd bf(3, 2);
  bf << 0.0, offset_m, 15.0, 7.5, 0.0, 0.0;
  return noiseless_epoch(kTruth, bf, isotropic(6, kSdLl), isotropic(6, kSdBf));
}

double largest_sd_rad(const GaussHelmertSolution& s) { return std::sqrt(s.covariance_rad2.diagonal().maxCoeff()); }

GaussHelmertOptions unbounded() {
  GaussHelmertOptions o;
  o.max_angle_sd_rad = kInf;
  return o;
}

TEST(WeakGeometry, NearlyCollinearArrayIsRejectedWhereTheClosedFormGivesANumber) {
  const EpochObservations truth = line_with_offset(0.05);  // 5 cm off a 15 m line: spread 2.7e-3
  // Without the bound the adjustment solves it and predicts its own uselessness: the angle
  // about the line is known to sigma / w_eff, sigma = sqrt(sd_ll^2 + sd_bf^2) = 5.4 mm per
  // coordinate of M and w_eff = sqrt(sum x^2 - (sum xy)^2 / sum y^2) = 4.5 cm: 0.12 rad, 6.9 deg.
  const GaussHelmertSolution free = solve_gauss_helmert(truth, unbounded());
  ASSERT_TRUE(free.ok());
  EXPECT_GT(largest_sd_rad(free), deg_to_rad(5.0));
  EXPECT_LT(largest_sd_rad(free), deg_to_rad(9.0));

  std::mt19937 rng(20240607);
  double worst_closed_form_deg = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const EpochObservations obs = with_noise(truth, rng);
    const ClosedFormSolution c = solve_closed_form(obs);
    ASSERT_TRUE(c.ok()) << to_string(c.rejection);  // the spread check passes it
    ASSERT_TRUE(std::isfinite(c.angles.h_rad) && std::isfinite(c.angles.p_rad) && std::isfinite(c.angles.r_rad));
    worst_closed_form_deg = std::max(worst_closed_form_deg, rad_to_deg(angle_error(c.angles, kTruth).cwiseAbs().maxCoeff()));

    const GaussHelmertSolution g = solve_gauss_helmert(obs);
    EXPECT_EQ(g.rejection, Rejection::weak_geometry) << to_string(g.rejection);
    EXPECT_FALSE(g.ok());
    EXPECT_TRUE(std::isnan(g.angles.h_rad) && std::isnan(g.angles.p_rad) && std::isnan(g.angles.r_rad));
    EXPECT_TRUE(g.covariance_rad2.array().isNaN().all());
  }
  // The number the closed form returned is off by degrees in some of the 20 epochs.
  EXPECT_GT(worst_closed_form_deg, 3.0);
}

TEST(WeakGeometry, NarrowButUsableArrayIsStillSolved) {
  // 1 m off the 15 m line: w_eff ~ 0.9 m, sd ~ 5.4 mm / 0.9 m = 0.34 deg, inside the 1 deg bound.
  std::mt19937 rng(7);
  const GaussHelmertSolution g = solve_gauss_helmert(with_noise(line_with_offset(1.0), rng));
  ASSERT_TRUE(g.ok()) << to_string(g.rejection);
  EXPECT_LT(largest_sd_rad(g), deg_to_rad(0.5));
  EXPECT_GT(largest_sd_rad(g), deg_to_rad(0.2));
}

TEST(WeakGeometry, BaselinesShorterThanTheirNoiseAreRejected) {
  // The paper's array scaled to 1/1000: baselines of 1.4-2.1 cm against 5.4 mm of noise. The
  // spread is scale free (unchanged, healthy), so only the conditioning can tell.
  const Eigen::Matrix3Xd bf = 1e-3 * table1_bf(4);
  const EpochObservations truth = noiseless_epoch(kTruth, bf, isotropic(9, kSdLl), isotropic(9, kSdBf));
  std::mt19937 rng(11);
  const EpochObservations obs = with_noise(truth, rng);
  EXPECT_TRUE(solve_closed_form(obs).ok());
  EXPECT_EQ(solve_gauss_helmert(obs).rejection, Rejection::weak_geometry);
  // The bound is what rejects it: the unbounded adjustment predicts an sd of a quarter radian or more.
  const GaussHelmertSolution free = solve_gauss_helmert(truth, unbounded());
  ASSERT_TRUE(free.ok());
  EXPECT_GT(largest_sd_rad(free), 0.25);
}

TEST(WeakGeometry, HealthyGeometryIsUnchangedByTheBound) {
  std::mt19937 rng(3);
  for (int antennas : {3, 4}) {
    const Eigen::Index rows = 3 * (antennas - 1);
    const EpochObservations obs =
        with_noise(noiseless_epoch(kTruth, table1_bf(antennas), isotropic(rows, kSdLl), isotropic(rows, kSdBf)), rng);
    const GaussHelmertSolution bounded = solve_gauss_helmert(obs);
    const GaussHelmertSolution free = solve_gauss_helmert(obs, unbounded());
    ASSERT_TRUE(bounded.ok());
    EXPECT_EQ(bounded.angles.vector(), free.angles.vector());
    EXPECT_EQ(bounded.covariance_rad2, free.covariance_rad2);
    EXPECT_EQ(bounded.iterations, free.iterations);
    EXPECT_LT(largest_sd_rad(bounded), deg_to_rad(0.1));  // the paper's array: arc minutes at most
  }
}

TEST(WeakGeometry, BoundMustBePositive) {
  GaussHelmertOptions o;
  std::string why;
  EXPECT_TRUE(o.IsValid(&why));
  for (double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN()}) {
    o.max_angle_sd_rad = bad;
    EXPECT_FALSE(o.IsValid(&why));
    EXPECT_NE(why.find("max_angle_sd_rad"), std::string::npos);
  }
  o.max_angle_sd_rad = kInf;
  EXPECT_TRUE(o.IsValid(nullptr));
}

}  // namespace
}  // namespace attcal::attitude
