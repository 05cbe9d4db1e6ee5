// SPDX-License-Identifier: MIT
// Inputs no estimator can solve get a named rejection from all three, and never a number.

#include "attcal/attitude/rejection.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "attcal/attitude/closed_form.hpp"
#include "attcal/attitude/direct_solution.hpp"
#include "attcal/attitude/gauss_helmert.hpp"
#include "attitude_fixture.hpp"

namespace attcal::attitude {
namespace {

using testing::isotropic;
using testing::noiseless_epoch;
using testing::table1_bf;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

EpochObservations good_epoch(int antennas = 4) {
  const Eigen::Index rows = 3 * (antennas - 1);
  return noiseless_epoch({deg_to_rad(-30.0), deg_to_rad(1.0), deg_to_rad(2.0)}, table1_bf(antennas),
                         isotropic(rows, 2e-3), isotropic(rows, 5e-3));
}

struct Outcome {
  Rejection direct, closed_form, gauss_helmert;
};

/// Runs all three estimators, checking that a rejected one carries no number.
Outcome solve_all(const EpochObservations& obs) {
  const DirectSolution d = solve_direct(obs);
  const ClosedFormSolution c = solve_closed_form(obs);
  const GaussHelmertSolution g = solve_gauss_helmert(obs);
  if (!d.ok()) {
    EXPECT_TRUE(std::isnan(d.angles.h_rad) && std::isnan(d.angles.p_rad) && std::isnan(d.angles.r_rad));
    EXPECT_TRUE(d.r_ll_to_bf.array().isNaN().all());
  }
  if (!c.ok()) {
    EXPECT_TRUE(std::isnan(c.angles.h_rad) && std::isnan(c.angles.p_rad) && std::isnan(c.angles.r_rad));
    EXPECT_TRUE(c.r_ll_to_bf.array().isNaN().all());
  }
  if (g.rejection != Rejection::none) {
    EXPECT_FALSE(g.ok());
    EXPECT_TRUE(std::isnan(g.angles.h_rad) && std::isnan(g.angles.p_rad) && std::isnan(g.angles.r_rad));
    EXPECT_TRUE(g.covariance_rad2.array().isNaN().all());
    EXPECT_EQ(g.residuals_m.size(), 0);
    EXPECT_FALSE(g.outlier.has_value());
  }
  return {d.rejection, c.rejection, g.rejection};
}

void expect_all(const EpochObservations& obs, Rejection expected) {
  const Outcome o = solve_all(obs);
  EXPECT_EQ(o.direct, expected) << to_string(o.direct);
  EXPECT_EQ(o.closed_form, expected) << to_string(o.closed_form);
  EXPECT_EQ(o.gauss_helmert, expected) << to_string(o.gauss_helmert);
}

TEST(Rejection, GoodEpochIsSolvedByAll) { expect_all(good_epoch(), Rejection::none); }

TEST(Rejection, TwoAntennasAreTooFew) {
  EpochObservations obs = good_epoch(3);
  obs.ll_m.conservativeResize(3, 1);
  obs.bf_m.conservativeResize(3, 1);
  obs.cov_ll_m2 = isotropic(3, 2e-3);
  obs.cov_bf_m2 = isotropic(3, 5e-3);
  expect_all(obs, Rejection::too_few_antennas);
  expect_all(EpochObservations{}, Rejection::too_few_antennas);
}

TEST(Rejection, CollinearAntennasAreDegenerate) {
  // All antennas on one line in BF (and so in LL): the rotation about it is unobservable.
  Eigen::Matrix3Xd bf(3, 3);
  bf << 0.1, 0.2, 0.3, 5.0, 10.0, 15.0, 0.01, 0.02, 0.03;
  expect_all(noiseless_epoch({0.3, 0.1, -0.2}, bf, isotropic(9, 2e-3), isotropic(9, 5e-3)),
             Rejection::degenerate_geometry);
}

TEST(Rejection, CollinearWithinNoiseIsDegenerate) {
  // The third antenna 1 mm off the line of the first two over 15 m (spread 7e-5 < 1e-3).
  Eigen::Matrix3Xd bf(3, 2);
  bf << 0.0, 0.001, 7.5, 15.0, 0.0, 0.0;
  expect_all(noiseless_epoch({0.3, 0.1, -0.2}, bf, isotropic(6, 2e-3), isotropic(6, 5e-3)),
             Rejection::degenerate_geometry);
}

TEST(Rejection, CollinearInOneFrameOnlyIsDegenerate) {
  EpochObservations obs = good_epoch();
  obs.ll_m.col(1) = 0.5 * obs.ll_m.col(0);
  obs.ll_m.col(2) = 2.0 * obs.ll_m.col(0);
  expect_all(obs, Rejection::degenerate_geometry);
}

TEST(Rejection, CoincidentAntennasAreDegenerate) {
  EpochObservations obs = good_epoch(3);
  obs.bf_m.col(1).setZero();
  obs.ll_m.col(1).setZero();
  expect_all(obs, Rejection::degenerate_geometry);
}

TEST(Rejection, NonFiniteCoordinatesOrCovariances) {
  for (int where = 0; where < 4; ++where) {
    for (double bad : {kNaN, kInf, -kInf}) {
      EpochObservations obs = good_epoch();
      if (where == 0) obs.ll_m(1, 0) = bad;
      if (where == 1) obs.bf_m(2, 1) = bad;
      if (where == 2) obs.cov_ll_m2(4, 4) = bad;
      if (where == 3) obs.cov_bf_m2(0, 0) = bad;
      const Outcome o = solve_all(obs);
      EXPECT_EQ(o.closed_form, Rejection::non_finite_input) << where;
      EXPECT_EQ(o.gauss_helmert, Rejection::non_finite_input) << where;
      // The direct solution reads only the coordinates of antennas 2 and 3.
      EXPECT_EQ(o.direct, where < 2 ? Rejection::non_finite_input : Rejection::none) << where;
    }
  }
}

TEST(Rejection, CovarianceNotPositiveDefinite) {
  EpochObservations negative = good_epoch();
  negative.cov_ll_m2(3, 3) = -1e-6;
  EpochObservations singular = good_epoch();
  singular.cov_bf_m2.block<3, 3>(3, 3).setZero();
  EpochObservations indefinite = good_epoch();
  indefinite.cov_ll_m2(0, 3) = indefinite.cov_ll_m2(3, 0) = 2.0 * indefinite.cov_ll_m2(0, 0);
  EpochObservations asymmetric = good_epoch();
  asymmetric.cov_ll_m2(0, 1) = 0.5 * asymmetric.cov_ll_m2(0, 0);
  for (const EpochObservations& obs : {negative, singular, indefinite, asymmetric}) {
    const Outcome o = solve_all(obs);
    EXPECT_EQ(o.closed_form, Rejection::bad_covariance);
    EXPECT_EQ(o.gauss_helmert, Rejection::bad_covariance);
    EXPECT_EQ(o.direct, Rejection::none);  // uses no covariance
  }
}

TEST(Rejection, SizesThatDisagree) {
  EpochObservations short_bf = good_epoch();
  short_bf.bf_m.conservativeResize(3, 2);
  expect_all(short_bf, Rejection::inconsistent_sizes);
  EpochObservations small_cov = good_epoch();
  small_cov.cov_bf_m2 = isotropic(6, 5e-3);
  const Outcome o = solve_all(small_cov);
  EXPECT_EQ(o.closed_form, Rejection::inconsistent_sizes);
  EXPECT_EQ(o.gauss_helmert, Rejection::inconsistent_sizes);
}

TEST(Rejection, EveryReasonHasItsOwnText) {
  EXPECT_EQ(to_string(Rejection::none), "ok");
  EXPECT_EQ(to_string(Rejection::too_few_antennas), "fewer than 3 antennas");
  EXPECT_EQ(to_string(Rejection::degenerate_geometry), "collinear or degenerate antenna geometry");
  const Rejection all[] = {Rejection::none, Rejection::too_few_antennas, Rejection::degenerate_geometry,
                           Rejection::non_finite_input, Rejection::bad_covariance, Rejection::inconsistent_sizes,
                           Rejection::weak_geometry};
  for (Rejection a : all) {
    for (Rejection b : all) {
      if (a != b) {
        EXPECT_NE(to_string(a), to_string(b));
      }
    }
  }
}

}  // namespace
}  // namespace attcal::attitude
