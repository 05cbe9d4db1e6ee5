// SPDX-License-Identifier: MIT
// The direct (TRIAD, eq. 3-7) and closed-form (Wahba) solutions: exact on noiseless data
// at any attitude and for Table 1's surveyed coordinates, which put antenna 2 off the BF y axis.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/SVD>

#include "attcal/attitude/closed_form.hpp"
#include "attcal/attitude/direct_solution.hpp"
#include "attitude_fixture.hpp"
#include "support/attitude_matchers.hpp"

namespace attcal::attitude {
namespace {

using testing::isotropic;
using testing::noiseless_epoch;
using testing::table1_bf;

// Noiseless data: both solutions are exact up to rounding, ~1e-16 rad ~ 2e-11"; the tolerance
// leaves five orders of magnitude for the conditioning of the Euler angles at |p| = 80 deg
// (1 / cos 80 deg = 5.8).
constexpr double kExactArcsec = 1e-6;

/// Random attitudes over the whole range used at sea and beyond: any heading, pitch within
/// +-80 deg, roll within +-90 deg, and the edges named in the tests below.
std::vector<PaperAngles> attitudes() {
  std::vector<PaperAngles> out;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> heading(-kPi, kPi), pitch(deg_to_rad(-80.0), deg_to_rad(80.0)),
      roll(deg_to_rad(-90.0), deg_to_rad(90.0));
  for (int i = 0; i < 500; ++i) out.push_back({heading(rng), pitch(rng), roll(rng)});
  for (double h_deg : {0.0, 1e-7, -1e-7, 180.0, -179.9999999, 179.9999999}) {
    for (double p_deg : {-80.0, 0.0, 80.0}) out.push_back({deg_to_rad(h_deg), deg_to_rad(p_deg), deg_to_rad(-45.0)});
  }
  return out;
}

void expect_attitude(const PaperAngles& got, const Eigen::Matrix3d& got_r, const PaperAngles& want) {
  EXPECT_ANGLE_NEAR(got.h_rad, want.h_rad, kExactArcsec);
  EXPECT_ANGLE_NEAR(got.p_rad, want.p_rad, kExactArcsec);
  EXPECT_ANGLE_NEAR(got.r_rad, want.r_rad, kExactArcsec);
  EXPECT_ROTATION_NEAR(got_r, rotation_ll_to_bf(want), kExactArcsec);
}

TEST(DirectSolution, ExactOnNoiselessDataWithTable1Geometry) {
  const Eigen::Matrix3Xd bf = table1_bf(4);
  for (const PaperAngles& a : attitudes()) {
    const DirectSolution s = solve_direct(noiseless_epoch(a, bf, isotropic(9, 1e-3), isotropic(9, 1e-3)));
    ASSERT_TRUE(s.ok()) << to_string(s.rejection);
    expect_attitude(s.angles, s.r_ll_to_bf, a);
  }
}

TEST(DirectSolution, UsesAntennas1To3Only) {
  const PaperAngles a{deg_to_rad(-30.0), deg_to_rad(1.0), deg_to_rad(2.0)};
  EpochObservations obs = noiseless_epoch(a, table1_bf(4), isotropic(9, 1e-3), isotropic(9, 1e-3));
  obs.ll_m.col(2) = Eigen::Vector3d(1e3, -2e3, std::numeric_limits<double>::quiet_NaN());
  obs.cov_ll_m2.setConstant(std::numeric_limits<double>::quiet_NaN());
  const DirectSolution s = solve_direct(obs);
  ASSERT_TRUE(s.ok()) << to_string(s.rejection);
  expect_attitude(s.angles, s.r_ll_to_bf, a);
}

TEST(DirectSolution, AntennaTwoOnTheYAxisGivesThePapersEquations) {
  // With b2 = (0, L12, 0), eq. 4-5 give h = -atan2(x2, y2), p = atan2(z2, sqrt(x2^2 + y2^2))
  // from u2 = l2 (the sign of eq. 5 corrected, method.md item 1).
  Eigen::Matrix3Xd bf(3, 2);
  bf.col(0) = Eigen::Vector3d(0.0, 14.3875, 0.0);
  bf.col(1) = Eigen::Vector3d(15.0519, 0.1483, 0.0);
  const PaperAngles a{deg_to_rad(25.0), deg_to_rad(-3.0), deg_to_rad(4.0)};
  const EpochObservations obs = noiseless_epoch(a, bf, isotropic(6, 1e-3), isotropic(6, 1e-3));
  const Eigen::Vector3d u2 = obs.ll_m.col(0);
  const DirectSolution s = solve_direct(obs);
  ASSERT_TRUE(s.ok());
  EXPECT_ANGLE_NEAR(s.angles.h_rad, -std::atan2(u2.x(), u2.y()), kExactArcsec);
  EXPECT_ANGLE_NEAR(s.angles.p_rad, std::atan2(u2.z(), std::hypot(u2.x(), u2.y())), kExactArcsec);
  // Eq. 6-7: u3'' = R1(p) R3(h) u3 satisfies b3 = R2(r) u3''; b3's z = 0 gives the third row
  // 0 = sin r x3'' + cos r z3'', so r = -atan2(z3'', x3'') with antenna 3 to starboard.
  const Eigen::Vector3d u3 = r1(s.angles.p_rad) * r3(s.angles.h_rad) * obs.ll_m.col(1);
  EXPECT_ANGLE_NEAR(s.angles.r_rad, -std::atan2(u3.z(), u3.x()), kExactArcsec);
  EXPECT_ANGLE_NEAR(s.angles.r_rad, a.r_rad, kExactArcsec);
}

TEST(ClosedForm, ExactOnNoiselessDataWithTable1Geometry) {
  for (int antennas : {3, 4, 5, 6}) {
    const Eigen::Matrix3Xd bf = table1_bf(antennas);
    const Eigen::Index rows = 3 * (antennas - 1);
    for (const PaperAngles& a : attitudes()) {
      const ClosedFormSolution s = solve_closed_form(noiseless_epoch(a, bf, isotropic(rows, 2e-3), isotropic(rows, 5e-3)));
      ASSERT_TRUE(s.ok()) << to_string(s.rejection);
      expect_attitude(s.angles, s.r_ll_to_bf, a);
    }
  }
}

TEST(ClosedForm, IsAProperRotationForThreeCoplanarAntennas) {
  // Three antennas span a plane: the profile matrix has rank 2 and only the determinant
  // correction makes U V^T a rotation rather than a reflection.
  std::mt19937 rng(11);
  const Eigen::Matrix3Xd bf = table1_bf(3);
  for (int i = 0; i < 200; ++i) {
    const PaperAngles a{0.01 * i, -0.2 + 0.002 * i, 0.3 - 0.003 * i};
    EpochObservations obs = noiseless_epoch(a, bf, isotropic(6, 1e-3), isotropic(6, 1e-3));
    obs.ll_m += testing::draw(rng, isotropic(6, 1e-3)).reshaped(3, 2);
    const ClosedFormSolution s = solve_closed_form(obs);
    ASSERT_TRUE(s.ok());
    EXPECT_NEAR(s.r_ll_to_bf.determinant(), 1.0, 1e-12);
    EXPECT_LT((s.r_ll_to_bf * s.r_ll_to_bf.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  }
}

// The rotation of Wahba's problem from the full SVD of the profile matrix (Markley 1988), with the
// weights of closed_form.hpp: the reference for the solver's eigen-decomposition of B^T B.
Eigen::Matrix3d wahba_by_svd(const EpochObservations& obs) {
  Eigen::Matrix3d profile = Eigen::Matrix3d::Zero();
  for (Eigen::Index k = 0; k < obs.baselines(); ++k) {
    const double w = 3.0 / (obs.cov_ll_m2.block<3, 3>(3 * k, 3 * k).trace() + obs.cov_bf_m2.block<3, 3>(3 * k, 3 * k).trace());
    profile += w * obs.bf_m.col(k) * obs.ll_m.col(k).transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(profile, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d u = svd.matrixU();
  if (u.determinant() * svd.matrixV().determinant() < 0.0) u.col(2) = -u.col(2);
  return u * svd.matrixV().transpose();
}

TEST(ClosedForm, AgreesWithTheSvdDownToTheGeometryLimitAndForEqualSingularValues) {
  // Noisy data, so that B is not a scaled rotation. Arrays: Table 1's four antennas and a
  // square one (s_1 = s_2, where any basis of the plane serves), solved from B^T B (bound 1e-11
  // rad, five times the ~2e-12 its eigenvectors may lose at the threshold, wahba.hpp); a narrow
  // one (width over length 2e-3, twice the geometry check's limit, so B's s_2 / s_1 ~ 4e-6),
  // which goes to the SVD (bound 1e-12 rad, rounding).
  std::mt19937 rng(23);
  Eigen::Matrix3Xd narrow(3, 3), square(3, 3);
  narrow << 0.0, 0.07, 0.0, 10.0, 20.0, 30.0, 0.0, 0.0, 0.08;
  square << 10.0, 0.0, 10.0, 0.0, 10.0, 10.0, 0.0, 0.0, 0.0;
  const std::pair<Eigen::Matrix3Xd, double> arrays[] = {{table1_bf(4), 1e-11}, {narrow, 1e-12}, {square, 1e-11}};
  for (const auto& [bf, bound_rad] : arrays) {
    for (int i = 0; i < 200; ++i) {
      const PaperAngles a{0.031 * i - 3.0, 0.004 * i - 0.4, 0.3 - 0.003 * i};
      EpochObservations obs = noiseless_epoch(a, bf, isotropic(9, 1e-3), isotropic(9, 1e-3));
      obs.ll_m += testing::draw(rng, isotropic(9, 1e-3)).reshaped(3, 3);
      const ClosedFormSolution s = solve_closed_form(obs);
      ASSERT_TRUE(s.ok()) << to_string(s.rejection);
      const Eigen::AngleAxisd between(s.r_ll_to_bf * wahba_by_svd(obs).transpose());
      EXPECT_LT(between.angle(), bound_rad) << "attitude " << i;
    }
  }
}

TEST(ClosedForm, MinimisesTheWeightedSumOfSquares) {
  // Wahba's objective at the solution is below its value at any nearby rotation.
  std::mt19937 rng(5);
  const Eigen::Matrix3Xd bf = table1_bf(4);
  const PaperAngles a{deg_to_rad(200.0), deg_to_rad(5.0), deg_to_rad(-8.0)};
  Eigen::MatrixXd cov_ll = isotropic(9, 2e-3);
  cov_ll.block<3, 3>(6, 6) *= 9.0;  // antenna 4 three times noisier: a third of the weight
  EpochObservations obs = noiseless_epoch(a, bf, cov_ll, isotropic(9, 1e-3));
  obs.ll_m += testing::draw(rng, isotropic(9, 5e-3)).reshaped(3, 3);
  const ClosedFormSolution s = solve_closed_form(obs);
  ASSERT_TRUE(s.ok());
  auto objective = [&](const Eigen::Matrix3d& r) {
    double j = 0.0;
    for (Eigen::Index k = 0; k < 3; ++k) {
      const double w = 3.0 / (obs.cov_ll_m2.block<3, 3>(3 * k, 3 * k).trace() + obs.cov_bf_m2.block<3, 3>(3 * k, 3 * k).trace());
      j += w * (obs.bf_m.col(k) - r * obs.ll_m.col(k)).squaredNorm();
    }
    return j;
  };
  const double best = objective(s.r_ll_to_bf);
  for (int axis = 0; axis < 3; ++axis) {
    for (double step : {-1e-5, 1e-5}) {
      const Eigen::Matrix3d perturbed =
          s.r_ll_to_bf * Eigen::AngleAxisd(step, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
      EXPECT_GT(objective(perturbed), best);
    }
  }
}

}  // namespace
}  // namespace attcal::attitude
