// SPDX-License-Identifier: MIT
#include "attcal/attitude/conventions.hpp"

#include <gtest/gtest.h>

#include <random>

#include "support/attitude_matchers.hpp"
#include "attcal/core/angle.hpp"

namespace attcal::attitude {
namespace {

constexpr double kTightArcsec = 1e-6;

TEST(Conventions, RotationIsTheProductOfEquation2) {
  const PaperAngles a{0.3, -0.2, 0.1};
  const Eigen::Matrix3d expected = r2(a.r_rad) * r1(a.p_rad) * r3(a.h_rad);
  EXPECT_LT((rotation_ll_to_bf(a) - expected).norm(), 1e-15);
  EXPECT_LT((rotation_ll_to_bf(a) * rotation_ll_to_bf(a).transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_NEAR(rotation_ll_to_bf(a).determinant(), 1.0, 1e-15);
}

// The BF axes resolved in LL (columns of R^T) show what each sign means physically.
Eigen::Vector3d forward_in_ll(const PaperAngles& a) { return rotation_ll_to_bf(a).transpose() * Eigen::Vector3d::UnitY(); }
Eigen::Vector3d starboard_in_ll(const PaperAngles& a) { return rotation_ll_to_bf(a).transpose() * Eigen::Vector3d::UnitX(); }

TEST(Conventions, PositivePitchIsBowUp) {
  EXPECT_GT(forward_in_ll({0.0, deg_to_rad(5.0), 0.0}).z(), 0.0);
}

TEST(Conventions, PositiveRollIsStarboardDown) {
  EXPECT_LT(starboard_in_ll({0.0, 0.0, deg_to_rad(5.0)}).z(), 0.0);
}

TEST(Conventions, PaperHeadingIsCounterClockwiseMarineIsClockwise) {
  const PaperAngles a{deg_to_rad(30.0), 0.0, 0.0};
  const Eigen::Vector3d fwd = forward_in_ll(a);
  EXPECT_LT(fwd.x(), 0.0);  // bow turned west of north
  const MarineAttitude m = to_marine(a);
  EXPECT_NEAR(rad_to_deg(m.heading_rad), 330.0, 1e-12);
  // Marine heading is the azimuth of the bow, clockwise from north.
  EXPECT_NEAR(rad_to_deg(wrap_two_pi(std::atan2(fwd.x(), fwd.y()))), 330.0, 1e-12);
}

TEST(Conventions, MarineRoundTripAcrossNorth) {
  for (double heading_deg : {0.0, 0.001, 359.999, 180.0, 90.0, 270.0}) {
    const MarineAttitude m{deg_to_rad(heading_deg), deg_to_rad(1.0), deg_to_rad(-2.0)};
    const MarineAttitude back = to_marine(to_paper(m));
    EXPECT_ANGLE_NEAR(back.heading_rad, m.heading_rad, kTightArcsec);
    EXPECT_GE(back.heading_rad, 0.0);
    EXPECT_LT(back.heading_rad, 2.0 * kPi);
    EXPECT_DOUBLE_EQ(back.pitch_rad, m.pitch_rad);
    EXPECT_DOUBLE_EQ(back.roll_rad, m.roll_rad);
  }
}

TEST(Conventions, AnglesFromRotationRoundTrip) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> h(-kPi, kPi), p(-1.5, 1.5), r(-kPi, kPi);
  for (int i = 0; i < 2000; ++i) {
    const PaperAngles a{h(rng), p(rng), r(rng)};
    const PaperAngles b = paper_angles_from_rotation(rotation_ll_to_bf(a));
    EXPECT_ANGLE_NEAR(b.h_rad, a.h_rad, kTightArcsec);
    EXPECT_ANGLE_NEAR(b.p_rad, a.p_rad, kTightArcsec);
    EXPECT_ANGLE_NEAR(b.r_rad, a.r_rad, kTightArcsec);
  }
}

TEST(Conventions, PitchNearNinetyDegreesReproducesTheRotation) {
  for (double p_deg : {89.999999, 90.0, -90.0, -89.9999999}) {
    const PaperAngles a{deg_to_rad(20.0), deg_to_rad(p_deg), deg_to_rad(-35.0)};
    const Eigen::Matrix3d r = rotation_ll_to_bf(a);
    EXPECT_ROTATION_NEAR(rotation_ll_to_bf(paper_angles_from_rotation(r)), r, 1e-3) << p_deg;
  }
}

TEST(Conventions, QuaternionRoundTripAndSignInvariance) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int i = 0; i < 200; ++i) {
    const PaperAngles a{2.0 * u(rng), u(rng), 2.0 * u(rng)};
    const Eigen::Quaterniond q = quaternion_ll_to_bf(a);
    EXPECT_ROTATION_NEAR(q.toRotationMatrix(), rotation_ll_to_bf(a), kTightArcsec);
    const Eigen::Quaterniond minus_q(-q.w(), -q.x(), -q.y(), -q.z());
    const PaperAngles b = paper_angles_from_quaternion(minus_q);
    EXPECT_ANGLE_NEAR(b.h_rad, a.h_rad, kTightArcsec);
    EXPECT_ANGLE_NEAR(b.p_rad, a.p_rad, kTightArcsec);
    EXPECT_ANGLE_NEAR(b.r_rad, a.r_rad, kTightArcsec);
  }
}

TEST(Conventions, DerivativesMatchCentralDifferences) {
  const PaperAngles a{0.7, -0.3, 0.2};
  const RotationDerivatives d = rotation_and_derivatives(a);
  const double e = 1e-6;
  auto diff = [&](int k) {
    Eigen::Vector3d plus = a.vector(), minus = a.vector();
    plus[k] += e;
    minus[k] -= e;
    return Eigen::Matrix3d((rotation_ll_to_bf(PaperAngles::from_vector(plus)) -
                            rotation_ll_to_bf(PaperAngles::from_vector(minus))) / (2 * e));
  };
  // Central differences are accurate to O(e^2) ~ 1e-12 on entries of order one.
  EXPECT_LT((d.d_h - diff(0)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((d.d_p - diff(1)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((d.d_r - diff(2)).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Conventions, RotationAngleBetweenIsTheGeodesicDistance) {
  const Eigen::Matrix3d a = rotation_ll_to_bf({0.1, 0.2, 0.3});
  EXPECT_NEAR(rotation_angle_between(a, a), 0.0, 1e-15);
  EXPECT_NEAR(rotation_angle_between(a, r3(1e-7) * a), 1e-7, 1e-15);
  EXPECT_NEAR(rotation_angle_between(a, r1(kPi) * a), kPi, 1e-12);
}

}  // namespace
}  // namespace attcal::attitude
