// SPDX-License-Identifier: MIT
// Sign conventions of the sensor readers (FORMATS.md §5) and the per-sensor overrides.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "attcal/io/sensor_convention.hpp"
#include "attcal/io/sensor_log.hpp"
#include "sensor_test_support.hpp"

namespace attcal::io {
namespace {

using testing::deg;
using testing::nmea;

SensorLog read_one(const std::string& line, const SensorReadOptions& o = {}) {
  SensorLog log = parse_sensor_log("2014-08-01T00:00:00.000Z " + line + "\n", "one line", o);
  EXPECT_LINES_ACCOUNTED(log);
  return log;
}

// TSS roll of a Tate-Bryant attitude, from the rotation matrix alone: the angle between the
// body's starboard axis and the horizontal (FORMATS.md §5.2), in a north-east-down level frame.
double tss_roll_from_rotation_deg(double roll_deg, double pitch_deg, double heading_deg) {
  const Eigen::Matrix3d body_to_ned =
      (Eigen::AngleAxisd(deg_to_rad(heading_deg), Eigen::Vector3d::UnitZ()) *
       Eigen::AngleAxisd(deg_to_rad(pitch_deg), Eigen::Vector3d::UnitY()) *
       Eigen::AngleAxisd(deg_to_rad(roll_deg), Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  const Eigen::Vector3d starboard = body_to_ned.col(1);
  return rad_to_deg(std::asin(starboard.z()));  // + when the starboard axis points down
}

TEST(SensorConvention, PortUpIsStarboardDownSoPsxnRollKeepsItsSign) {
  // $PSXN,23 roll is "+ port up"; rolling port up puts the starboard side down, which is the
  // marine roll's positive sense (FORMATS.md §5.1, design.md): +2 stays +2.
  const SensorLog log = read_one(nmea("PSXN,23,2.00,0.00,90.00,0.00"));
  ASSERT_EQ(log.samples.size(), 1u);
  EXPECT_NEAR(deg(log.samples[0].roll_rad), 2.0, 1e-12);
  // A rotation of +2 deg about the forward axis (x fwd, y stbd, z down) moves the starboard
  // axis down: its down component is sin(2 deg) > 0.
  EXPECT_GT(tss_roll_from_rotation_deg(2.0, 0.0, 90.0), 0.0);
}

TEST(SensorConvention, PrdidAndTss1RollPortUpKeepTheirSign) {
  const SensorLog prdid = read_one(nmea("PRDID,0.00,2.00,0.00"));
  ASSERT_EQ(prdid.samples.size(), 1u);
  EXPECT_NEAR(deg(prdid.samples[0].roll_rad), 2.0, 1e-12);
  SensorReadOptions o;
  o.format = SensorFormat::tss1;
  const SensorLog tss = read_one(":000000  0000F 0200 -0100", o);
  ASSERT_EQ(tss.samples.size(), 1u);
  EXPECT_NEAR(deg(tss.samples[0].roll_rad), 2.0, 1e-12);
  EXPECT_NEAR(deg(tss.samples[0].pitch_rad), -1.0, 1e-12);
}

TEST(SensorConvention, TssRollFormulaAgreesWithTheRotationMatrix) {
  for (double heading : {0.0, 37.0, 218.0}) {
    for (double pitch : {-20.0, -5.0, 0.0, 10.0, 30.0}) {
      for (double roll : {-25.0, -10.0, 0.0, 5.0, 10.0, 40.0}) {
        const double tss = tss_roll_from_rotation_deg(roll, pitch, heading);
        EXPECT_NEAR(rad_to_deg(euler_to_tss_roll(deg_to_rad(roll), deg_to_rad(pitch))), tss, 1e-10);
        EXPECT_NEAR(rad_to_deg(tss_to_euler_roll(deg_to_rad(tss), deg_to_rad(pitch))), roll, 1e-10);
      }
    }
  }
}

TEST(SensorConvention, TssRollDiffersFromEulerByAboutFifteenHundredthsAtTenAndTen) {
  const double tss = tss_roll_from_rotation_deg(10.0, 10.0, 0.0);
  EXPECT_NEAR(10.0 - tss, 0.15, 0.005);  // FORMATS.md §5.2: ~0.15 deg
  EXPECT_NEAR(5.0 - tss_roll_from_rotation_deg(5.0, 5.0, 0.0), 0.02, 0.002);  // ~0.02 deg
  // A sensor reporting TSS roll, read with RollDefinition::tss, gives the Euler roll back.
  char csv[160];
  std::snprintf(csv, sizeof csv, "time_utc,pitch_deg,roll_deg\n2014-08-01T00:00:00Z,10,%.12f\n", tss);
  SensorReadOptions o;
  o.format = SensorFormat::csv;
  o.convention.roll = RollDefinition::tss;
  const SensorLog log = parse_sensor_log(csv, "tss.csv", o);
  ASSERT_EQ(log.samples.size(), 1u);
  EXPECT_NEAR(deg(log.samples[0].roll_rad), 10.0, 1e-9);
  EXPECT_NEAR(deg(log.samples[0].pitch_rad), 10.0, 1e-12);
  o.convention.roll = RollDefinition::euler;
  EXPECT_NEAR(deg(parse_sensor_log(csv, "tss.csv", o).samples[0].roll_rad), tss, 1e-9);
}

TEST(SensorConvention, ImpossibleTssRollIsRejected) {
  // |sin(roll_tss)| > cos(pitch): no attitude has it.
  SensorReadOptions o;
  o.format = SensorFormat::csv;
  o.convention.roll = RollDefinition::tss;
  const SensorLog log = parse_sensor_log("time_utc,pitch_deg,roll_deg\n2014-08-01T00:00:00Z,80,30\n", "x", o);
  EXPECT_LINES_ACCOUNTED(log);
  EXPECT_TRUE(log.samples.empty());
  EXPECT_EQ(log.rejected.count("TSS roll not convertible"), 1u);
}

TEST(SensorConvention, FlipsNegateAndTheOffsetIsAddedAfterThem) {
  SensorReadOptions o;
  o.convention.flip_roll = true;
  o.convention.flip_pitch = true;
  o.convention.flip_heading = true;
  o.convention.heading_offset_rad = deg_to_rad(15.0);
  const SensorLog log = read_one(nmea("PSXN,23,2.00,-3.00,10.00,0.00"), o);
  ASSERT_EQ(log.samples.size(), 1u);
  EXPECT_NEAR(deg(log.samples[0].roll_rad), -2.0, 1e-12);
  EXPECT_NEAR(deg(log.samples[0].pitch_rad), 3.0, 1e-12);
  EXPECT_NEAR(deg(log.samples[0].heading_rad), 5.0, 1e-12);  // -10 + 15
}

TEST(SensorConvention, HeadingOffsetWrapsToZeroToThreeSixty) {
  SensorReadOptions o;
  o.convention.heading_offset_rad = deg_to_rad(5.0);
  const SensorLog up = read_one(nmea("HEHDT,358.00,T"), o);
  ASSERT_EQ(up.samples.size(), 1u);
  EXPECT_NEAR(deg(up.samples[0].heading_rad), 3.0, 1e-12);
  o.convention.heading_offset_rad = deg_to_rad(-5.0);
  const SensorLog down = read_one(nmea("HEHDT,2.00,T"), o);
  EXPECT_NEAR(deg(down.samples[0].heading_rad), 357.0, 1e-12);
  const SensorLog full = read_one(nmea("HEHDT,360.00,T"));  // 360 is in range and reads as 0
  EXPECT_NEAR(deg(full.samples[0].heading_rad), 0.0, 1e-12);
}

TEST(SensorConvention, RemoveIsTheInverseOfApply) {
  std::mt19937 rng(20140801);
  std::uniform_real_distribution<double> h(0.0, 2.0 * kPi), a(-0.6, 0.6);
  for (int i = 0; i < 200; ++i) {
    SensorConvention c;
    c.flip_heading = i % 2 == 0;
    c.flip_pitch = i % 3 == 0;
    c.flip_roll = i % 5 == 0;
    c.heading_offset_rad = a(rng);
    c.roll = i % 7 < 3 ? RollDefinition::tss : RollDefinition::euler;
    const AttitudeAngles marine{h(rng), a(rng), a(rng)};
    const AttitudeAngles back = apply_sensor_convention(remove_sensor_convention(marine, c), c);
    EXPECT_NEAR(wrap_pi(back.heading_rad - marine.heading_rad), 0.0, 1e-12);
    EXPECT_NEAR(back.pitch_rad, marine.pitch_rad, 1e-12);
    EXPECT_NEAR(back.roll_rad, marine.roll_rad, 1e-12);
  }
}

TEST(SensorConvention, AbsentAnglesStayAbsent) {
  SensorConvention c;
  c.roll = RollDefinition::tss;
  c.heading_offset_rad = 0.1;
  const AttitudeAngles out = apply_sensor_convention(AttitudeAngles{}, c);
  EXPECT_TRUE(std::isnan(out.heading_rad));
  EXPECT_TRUE(std::isnan(out.pitch_rad));
  EXPECT_TRUE(std::isnan(out.roll_rad));
}

}  // namespace
}  // namespace attcal::io
