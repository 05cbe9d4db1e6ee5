// SPDX-License-Identifier: MIT
// Issue 6, item 5: the small-angle propagation of attitude errors to a sounding, against the
// brute-force geometry (the beam vector turned by the exact error rotation, the footprint's
// shift measured), the 95 % radius against closed forms, and the S-44 limits against the
// standard's formulas evaluated by hand.
//
// Tolerances. The linear propagation drops the second-order remainder of R(delta) b:
// |R b - b - delta x b| <= |delta|^2 r / 2 for a rotation by |delta| (the remainder of the
// exponential series, |b| = r), so each closed form must agree with the exact shift within
// r delta^2 / 2; with delta = 1e-3 rad (3.4') and r = 40 m that is 20 um against shifts of
// centimetres.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "attcal/calibration/sounding_uncertainty.hpp"

namespace attcal::calibration {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// The beam to a flat bottom at depth z, theta from the vertical to starboard, in the body frame
/// (x starboard, y forward, z up).
Eigen::Vector3d beam(double z, double theta) { return z / std::cos(theta) * Eigen::Vector3d(std::sin(theta), 0.0, -std::cos(theta)); }

/// The footprint's shift when the body frame is turned by an error: pitch bow up about +x
/// (starboard), roll starboard down about +y (forward), heading clockwise about -z (up).
Eigen::Vector3d exact_shift(double z, double theta, double d_heading, double d_pitch, double d_roll) {
  const Eigen::Matrix3d r = (Eigen::AngleAxisd(-d_heading, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(d_pitch, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(d_roll, Eigen::Vector3d::UnitY()))
                                .toRotationMatrix();
  const Eigen::Vector3d b = beam(z, theta);
  return r * b - b;
}

struct GeometryCase {
  double depth_m;
  double beam_deg;
};

class SmallAnglePropagation : public ::testing::TestWithParam<GeometryCase> {};

TEST_P(SmallAnglePropagation, EachAngleMatchesTheRotatedBeam) {
  const GeometryCase c = GetParam();
  const double delta = 1e-3;
  const double theta = c.beam_deg * kDeg;
  const double r = c.depth_m / std::cos(theta);
  const double tol = 0.5 * r * delta * delta;
  const SoundingGeometry g{c.depth_m, theta};

  // Roll: depth z tan(theta) d, across track z d.
  const SoundingError roll = propagate_to_sounding(g, {0.0, 0.0, delta});
  const Eigen::Vector3d sr = exact_shift(c.depth_m, theta, 0.0, 0.0, delta);
  EXPECT_NEAR(roll.depth_m, std::abs(sr.z()), tol);
  EXPECT_NEAR(roll.across_m, std::abs(sr.x()), tol);
  EXPECT_NEAR(roll.along_m, std::abs(sr.y()), tol);

  // Pitch: along track z d; depth only to second order.
  const SoundingError pitch = propagate_to_sounding(g, {0.0, delta, 0.0});
  const Eigen::Vector3d sp = exact_shift(c.depth_m, theta, 0.0, delta, 0.0);
  EXPECT_NEAR(pitch.along_m, std::abs(sp.y()), tol);
  EXPECT_DOUBLE_EQ(pitch.depth_m, 0.0);
  EXPECT_LE(std::abs(sp.z()), tol);
  EXPECT_NEAR(pitch.across_m, std::abs(sp.x()), tol);

  // Heading: along track z tan(theta) d; no depth error at all (a turn about the vertical).
  const SoundingError heading = propagate_to_sounding(g, {delta, 0.0, 0.0});
  const Eigen::Vector3d sh = exact_shift(c.depth_m, theta, delta, 0.0, 0.0);
  EXPECT_NEAR(heading.along_m, std::abs(sh.y()), tol);
  EXPECT_NEAR(sh.z(), 0.0, 1e-12 * r);
  EXPECT_DOUBLE_EQ(heading.depth_m, 0.0);
  EXPECT_NEAR(heading.across_m, std::abs(sh.x()), tol);
}

TEST_P(SmallAnglePropagation, PitchAndHeadingAddAlongTrackWithTheirSigns) {
  // Both along track: the exact shift of a joint error is z (d_pitch - tan(theta) d_heading); for
  // independent errors the sigmas add in quadrature, which the closed form does.
  const GeometryCase c = GetParam();
  const double theta = c.beam_deg * kDeg;
  const double r = c.depth_m / std::cos(theta);
  const double dp = 7e-4, dh = 5e-4;
  const double tol = 0.5 * r * (dp + dh) * (dp + dh);
  const Eigen::Vector3d s = exact_shift(c.depth_m, theta, dh, dp, 0.0);
  EXPECT_NEAR(s.y(), c.depth_m * (dp - std::tan(theta) * dh), tol);
  const SoundingError e = propagate_to_sounding({c.depth_m, theta}, {dh, dp, 0.0});
  EXPECT_NEAR(e.along_m, c.depth_m * std::hypot(dp, std::tan(theta) * dh), 1e-12 * r);
}

INSTANTIATE_TEST_SUITE_P(Geometries, SmallAnglePropagation,
                         ::testing::Values(GeometryCase{20.0, 60.0}, GeometryCase{20.0, 0.0}, GeometryCase{100.0, 45.0},
                                           GeometryCase{5.0, 75.0}),
                         [](const ::testing::TestParamInfo<GeometryCase>& test) {
                           std::string name = "z";
                           name += std::to_string(static_cast<int>(test.param.depth_m));
                           name += "_theta";
                           name += std::to_string(static_cast<int>(test.param.beam_deg));
                           return name;
                         });

TEST(SoundingUncertainty, NadirBeamHasNoRollDepthError) {
  const SoundingError e = propagate_to_sounding({20.0, 0.0}, {1e-3, 1e-3, 1e-3});
  EXPECT_DOUBLE_EQ(e.depth_m, 0.0);
  EXPECT_DOUBLE_EQ(e.tvu95_m, 0.0);
  EXPECT_NEAR(e.across_m, 0.02, 1e-15);
  EXPECT_NEAR(e.along_m, 0.02, 1e-15);
}

TEST(SoundingUncertainty, VerticalIsOneDimensional95Percent) {
  const SoundingError e = propagate_to_sounding({20.0, 60.0 * kDeg}, {0.0, 0.0, 1e-3});
  EXPECT_NEAR(e.tvu95_m, 1.959963984540054 * 20.0 * std::sqrt(3.0) * 1e-3, 1e-12);
}

TEST(HorizontalRadius95, ClosedFormsOfTheTwoLimits) {
  // Circular: P(R) = 1 - exp(-R^2 / (2 s^2)) = 0.95 -> R = s sqrt(-2 ln 0.05) = 2.447747 s.
  EXPECT_NEAR(horizontal_radius_95(1.0, 1.0), std::sqrt(-2.0 * std::log(0.05)), 1e-8);
  EXPECT_NEAR(horizontal_radius_95(0.3, 0.3), 0.3 * std::sqrt(-2.0 * std::log(0.05)), 1e-8);
  // One component: the one-dimensional 1.96.
  EXPECT_NEAR(horizontal_radius_95(2.0, 0.0), 2.0 * 1.959963984540054, 1e-12);
  EXPECT_NEAR(horizontal_radius_95(0.0, 2.0), 2.0 * 1.959963984540054, 1e-12);
  EXPECT_EQ(horizontal_radius_95(0.0, 0.0), 0.0);
  // In between, symmetric in its arguments and between the two bounds.
  const double r = horizontal_radius_95(1.0, 0.5);
  EXPECT_NEAR(r, horizontal_radius_95(0.5, 1.0), 1e-8);
  EXPECT_GT(r, 1.959963984540054);
  EXPECT_LT(r, 2.447747);
  // A nearly one-dimensional case approaches 1.96 continuously.
  EXPECT_NEAR(horizontal_radius_95(1.0, 1e-4), 1.959963984540054, 1e-6);
}

TEST(S44, LimitsAgreeWithTheStandardsFormulasAt20And100M) {
  // IHO S-44 Ed. 6.0.0, Table 1: TVU = sqrt(a^2 + (b d)^2), THU = c + f d, evaluated by hand.
  const auto& o = s44_orders();
  ASSERT_EQ(o.size(), 4u);
  EXPECT_STREQ(o[0].name, "Exclusive");
  EXPECT_STREQ(o[1].name, "Special");
  EXPECT_STREQ(o[2].name, "1a");
  EXPECT_STREQ(o[3].name, "2");
  // d = 20 m: sqrt(0.0225 + 0.0225), sqrt(0.0625 + 0.0225), sqrt(0.25 + 0.0676), sqrt(1 + 0.2116).
  EXPECT_NEAR(s44_tvu_m(o[0], 20.0), 0.212132, 1e-6);
  EXPECT_NEAR(s44_tvu_m(o[1], 20.0), 0.291548, 1e-6);
  EXPECT_NEAR(s44_tvu_m(o[2], 20.0), 0.563560, 1e-6);
  EXPECT_NEAR(s44_tvu_m(o[3], 20.0), 1.100727, 1e-6);
  EXPECT_DOUBLE_EQ(s44_thu_m(o[0], 20.0), 1.0);
  EXPECT_DOUBLE_EQ(s44_thu_m(o[1], 20.0), 2.0);
  EXPECT_DOUBLE_EQ(s44_thu_m(o[2], 20.0), 6.0);
  EXPECT_DOUBLE_EQ(s44_thu_m(o[3], 20.0), 22.0);
  // d = 100 m: sqrt(0.0225 + 0.5625) = 0.764853, sqrt(0.0625 + 0.5625) = 0.790569,
  // sqrt(0.25 + 1.69) = 1.392839, sqrt(1 + 5.29) = 2.507987; THU 1, 2, 10, 30.
  EXPECT_NEAR(s44_tvu_m(o[0], 100.0), 0.764853, 1e-6);
  EXPECT_NEAR(s44_tvu_m(o[1], 100.0), 0.790569, 1e-6);
  EXPECT_NEAR(s44_tvu_m(o[2], 100.0), 1.392839, 1e-6);
  EXPECT_NEAR(s44_tvu_m(o[3], 100.0), 2.507987, 1e-6);
  EXPECT_DOUBLE_EQ(s44_thu_m(o[2], 100.0), 10.0);
  EXPECT_DOUBLE_EQ(s44_thu_m(o[3], 100.0), 30.0);
}

TEST(AssessSoundings, InstalledUsesRmseCorrectedUsesStdAndCorrectionUncertainty) {
  Comparison c;
  c.heading.difference.rmse = 1e-3;
  c.heading.difference.std = 4e-4;
  c.pitch.difference.rmse = 5e-4;
  c.pitch.difference.std = 3e-4;
  c.roll.difference.rmse = 6e-4;
  c.roll.difference.std = 2e-4;
  CorrectionUncertainty u;
  u.heading.combined_rad = 3e-4;
  u.pitch.combined_rad = 4e-4;
  u.roll.combined_rad = std::numeric_limits<double>::quiet_NaN();  // unknown: std alone
  const SoundingGeometry g{20.0, 60.0 * kDeg};
  const SoundingAssessment a = assess_soundings(g, c, u);
  EXPECT_DOUBLE_EQ(a.installed_sigma.heading_rad, 1e-3);
  EXPECT_NEAR(a.corrected_sigma.heading_rad, 5e-4, 1e-15);
  EXPECT_NEAR(a.corrected_sigma.pitch_rad, 5e-4, 1e-15);
  EXPECT_DOUBLE_EQ(a.corrected_sigma.roll_rad, 2e-4);
  EXPECT_NEAR(a.installed.depth_m, 20.0 * std::sqrt(3.0) * 6e-4, 1e-12);
  EXPECT_NEAR(a.orders[1].installed_tvu_share, a.installed.tvu95_m / 0.291548, 1e-5);
  EXPECT_NEAR(a.orders[3].corrected_thu_share, a.corrected.thu95_m / 22.0, 1e-12);
}

TEST(SoundingUncertainty, RejectsGeometryOutsideItsRange) {
  EXPECT_THROW(propagate_to_sounding({0.0, 0.5}, {}), std::invalid_argument);
  EXPECT_THROW(propagate_to_sounding({20.0, 86.0 * kDeg}, {}), std::invalid_argument);
}

}  // namespace
}  // namespace attcal::calibration
