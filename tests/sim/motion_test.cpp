// SPDX-License-Identifier: MIT
// The vessel's motion stays inside the trial's limits (5-12 kn, turns at most 3 deg/s) and the
// sea-state motion has the configured periods, checked on the truth and on the written files.
#include <gtest/gtest.h>

#include <cmath>

#include "attcal/core/angle.hpp"
#include "attcal/geodesy/local_level.hpp"
#include "attcal/sim/route.hpp"
#include "attcal/sim/sea_state.hpp"
#include "attcal/sim/simulate.hpp"
#include "attcal/sim/trajectory.hpp"
#include "sim/sim_test_support.hpp"

namespace attcal::sim {
namespace {

TEST(SimRoute, TurnsTheShorterWayAtTheConfiguredRate) {
  RouteConfig r;
  r.turn_rate_deg_s = 2.0;
  r.legs = {{350.0, 6.0, 10.0, 0.0}, {30.0, 12.0, 10.0, 0.0}, {270.0, 8.0, 0.0, 100.0}};
  const Route route(r);
  ASSERT_EQ(route.segments().size(), 5u);
  // 350 -> 30: 40 degrees to starboard in 20 s, through north.
  EXPECT_NEAR(route.segments()[1].t1_s - route.segments()[1].t0_s, 20.0, 1e-12);
  EXPECT_NEAR(rad_to_deg(route.course_rad(20.0)), 10.0, 1e-9);
  EXPECT_NEAR(rad_to_deg(route.course_rate_rad_s(15.0)), 2.0, 1e-12);
  EXPECT_NEAR(route.speed_mps(20.0), 9.0 * kMetresPerSecondPerKnot, 1e-12);
  // 30 -> 270: 120 degrees to port.
  EXPECT_NEAR(rad_to_deg(route.course_rate_rad_s(45.0)), -2.0, 1e-12);
  // A leg by length: 100 m at 8 kn.
  EXPECT_NEAR(route.plan_end_s(), 10.0 + 20.0 + 10.0 + 60.0 + 100.0 / (8.0 * kMetresPerSecondPerKnot), 1e-9);
  // After the plan the last leg goes on.
  EXPECT_NEAR(rad_to_deg(route.course_rad(1e4)), 270.0, 1e-9);
}

TEST(SimMotion, DefaultTrialStaysWithinSpeedAndTurnRateLimits) {
  const Scenario sc;
  const Trajectory tr(sc);
  for (double t = 0.0; t <= sc.trial.duration_s; t += 0.05) {
    const double kn = tr.route().speed_mps(t) / kMetresPerSecondPerKnot;
    ASSERT_GE(kn, 5.0) << t;
    ASSERT_LE(kn, 12.0) << t;
    ASSERT_LE(std::abs(rad_to_deg(tr.route().course_rate_rad_s(t))), 3.0) << t;
    ASSERT_LE(std::abs(rad_to_deg(tr.heading_rate_rad_s(t))), 3.0) << t;
  }
}

TEST(SimMotion, WrittenTrackMovesAtRouteSpeedAndTurnsAtMostThreeDegreesPerSecond) {
  const Scenario sc = testing::noiseless(600.0);
  const std::string dir = testing::fresh_dir();
  simulate(sc, dir);
  const auto a1 = testing::read_pos(dir + "/gnss/A1.pos");
  const auto truth = testing::read_csv_rows(dir + "/truth.csv");
  ASSERT_EQ(a1.size(), truth.size());
  double previous_course = 0.0;
  for (std::size_t k = 1; k < a1.size(); ++k) {
    const auto ecef = [](const testing::PosLine& p) {
      return geodesy::ecef_from_geodetic({deg_to_rad(p.lat_deg), deg_to_rad(p.lon_deg), p.height_m});
    };
    const geodesy::LocalLevelFrame ll(ecef(a1[k - 1]));
    const Eigen::Vector3d step = ll.to_ll(ecef(a1[k]));  // 1 s apart
    const double kn = step.head<2>().norm() / kMetresPerSecondPerKnot;
    EXPECT_GE(kn, 5.0 - 1e-3) << k;
    EXPECT_LE(kn, 12.0 + 1e-3) << k;
    EXPECT_NEAR(step.z(), 0.0, 1e-3);
    // Mean speed over the second agrees with the truth file's speeds at both ends.
    const double mean_truth = 0.5 * (std::stod(truth[k - 1][5]) + std::stod(truth[k][5]));
    EXPECT_NEAR(kn, mean_truth, 0.02) << k;
    const double course = std::atan2(step.x(), step.y());
    if (k > 1) {
      EXPECT_LE(std::abs(rad_to_deg(wrap_pi(course - previous_course))), 3.0) << k;
    }
    previous_course = course;
  }
}

TEST(SimMotion, SeaStateHasTheConfiguredPeriods) {
  MotionConfig m;
  m.roll = {{3.0, 8.0, 10.0}};
  m.pitch = {{1.5, 6.0, 0.0}, {0.5, 12.0, 45.0}};
  m.yaw = {{0.7, 10.0, 30.0}};
  const SeaState s(m);
  for (double t = 0.0; t < 60.0; t += 0.37) {
    EXPECT_NEAR(s.roll_rad(t + 8.0), s.roll_rad(t), 1e-12);
    EXPECT_NEAR(s.pitch_rad(t + 12.0), s.pitch_rad(t), 1e-12);
    EXPECT_NEAR(s.yaw_rad(t + 10.0), s.yaw_rad(t), 1e-12);
  }
  // Not periodic at a wrong period; the amplitude is the configured one.
  EXPECT_GT(std::abs(s.roll_rad(2.0 + 4.0) - s.roll_rad(2.0)), deg_to_rad(0.5));
  EXPECT_NEAR(rad_to_deg(s.roll_rad((90.0 - 10.0) / 360.0 * 8.0)), 3.0, 1e-12);
}

TEST(SimMotion, TruthFileRollRepeatsWithItsPeriod) {
  Scenario sc = testing::noiseless(120.0);
  sc.trial.gnss_rate_hz = 10.0;
  sc.motion.roll = {{4.0, 7.5, 0.0}};
  sc.motion.pitch.clear();
  sc.motion.yaw = {{1.0, 9.0, 0.0}};
  const std::string dir = testing::fresh_dir();
  simulate(sc, dir);
  const auto rows = testing::read_csv_rows(dir + "/truth.csv");
  const std::size_t lag = 75;  // 7.5 s at 10 Hz
  double max_roll = 0.0;
  for (std::size_t k = 0; k + lag < rows.size(); ++k) {
    EXPECT_NEAR(std::stod(rows[k + lag][3]), std::stod(rows[k][3]), 1e-8);
    max_roll = std::max(max_roll, std::abs(std::stod(rows[k][3])));
    // Heading is course + yaw.
    const double yaw = wrap_180_deg(std::stod(rows[k][1]) - std::stod(rows[k][4]));
    EXPECT_NEAR(yaw, std::sin(2.0 * kPi * static_cast<double>(k) * 0.1 / 9.0), 1e-8);
  }
  EXPECT_NEAR(max_roll, 4.0, 1e-3);
}

}  // namespace
}  // namespace attcal::sim
