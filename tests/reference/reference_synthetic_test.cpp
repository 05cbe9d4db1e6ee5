// SPDX-License-Identifier: MIT
// The comparison with another sensor on logs written here from a known motion: the reference's
// latency_s is applied to its stamps, a lag between the two is estimated, offsets come out as
// put in, heading-only sentences beside full ones, repeated stamps and sentences without a
// checksum are accounted for, and angles one log lacks are not compared.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/io/nmea_sentence.hpp"
#include "attcal/io/sensor_log.hpp"
#include "attcal/trial/reference_run.hpp"

namespace attcal::trial {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// The motion (degrees) at t seconds.
double heading_at(double t) { return 100.0 + 3.0 * std::sin(kTwoPi * t / 30.0); }
double pitch_at(double t) { return 1.5 * std::sin(kTwoPi * t / 6.0 + 1.0); }
double roll_at(double t) { return 2.0 * std::sin(kTwoPi * t / 8.0); }

std::string tag(double t) {
  char s[48];
  const long ticks = std::lround(t * 1e4);  // 0.1 ms, as the Sikuliaq logger writes them
  const long whole = ticks / 10000;
  std::snprintf(s, sizeof s, "2014-08-01T00:%02ld:%02ld.%04ldZ ", whole / 60, whole % 60, ticks % 10000);
  return s;
}

std::string sentence(const std::string& body, bool checksum) {
  char cs[4];
  std::snprintf(cs, sizeof cs, "*%02X", io::nmea_checksum(body));
  return "$" + body + (checksum ? cs : "");
}

// A logger-tagged log: every `step` s from `first` for `duration` s, the motion at t (plus the
// offset on heading) in a $PSXN,23 stamped t + late; with `hdt`, a $HEHDT after each.
std::string log_text(double first, double duration, double step, double late, double heading_offset, bool hdt,
                     bool checksums) {
  std::string text;
  char body[96];
  for (int k = 0; first + k * step <= first + duration + 1e-9; ++k) {
    const double t = first + k * step;
    std::snprintf(body, sizeof body, "PSXN,23,%.3f,%.3f,%.3f,0.00", roll_at(t), pitch_at(t), heading_at(t) + heading_offset);
    text += tag(t + late) + sentence(body, checksums) + "\n";
    if (hdt) {
      std::snprintf(body, sizeof body, "HEHDT,%.3f,T", heading_at(t) + heading_offset);
      text += tag(t + late + 0.01) + sentence(body, checksums) + "\n";
    }
  }
  return text;
}

io::SensorSection options(double max_gap_s, double latency_s) {
  io::SensorSection s;
  s.max_gap_s = max_gap_s;
  s.latency_s = latency_s;
  return s;
}

TEST(ReferenceSynthetic, ReferenceLatencyIsAppliedAndTheLagEstimated) {
  // Sensor: 10 Hz, on time, with its $HEHDT. Reference: 1 Hz, 0.3 s late, heading 0.5 deg high,
  // no checksums, and its 40th line repeated (same stamp).
  const io::SensorLog sensor = io::parse_sensor_log(log_text(0.0, 300.0, 0.1, 0.0, 0.0, true, true), "s.log", {});
  std::string ref_text = log_text(5.0, 290.0, 1.0, 0.3, 0.5, false, false);
  const std::size_t at = [&] {
    std::size_t p = 0;
    for (int i = 0; i < 39; ++i) p = ref_text.find('\n', p) + 1;
    return p;
  }();
  ref_text.insert(at, ref_text.substr(at, ref_text.find('\n', at) + 1 - at));
  const io::SensorLog reference = io::parse_sensor_log(ref_text, "r.log", {});
  ASSERT_EQ(reference.lines_read, 292u);

  const ReferenceRun run = compare_with_reference(sensor, reference, options(0.15, 0.0), options(0.2, 0.3));
  for (int a = 0; a < 3; ++a) EXPECT_TRUE(run.angles.compared(a)) << a;
  EXPECT_EQ(run.sensor_lines.rejected.count(kHeadingOnlyBesideFull), 3001u);
  EXPECT_EQ(run.sensor_lines.used, 3001u);
  EXPECT_EQ(run.sensor_lines.used + run.sensor_lines.rejected.total(), run.sensor_lines.lines);
  EXPECT_EQ(run.reference_lines.rejected.count(calibration::kTimeNotIncreasing), 1u);
  EXPECT_EQ(run.reference_lines.unchecked, 292u);
  EXPECT_EQ(run.reference_lines.used + run.reference_lines.rejected.total(), 292u);
  EXPECT_EQ(run.epochs.reference, 291u);
  EXPECT_EQ(run.epochs.compared + run.epochs.rejected.total(), 291u);
  EXPECT_EQ(run.epochs.compared, 291u);

  // Printed to 0.001 deg, interpolated over 0.1 s: errors of a few thousandths of a degree.
  EXPECT_NEAR(rad_to_deg(run.comparison.heading.difference.mean), -0.5, 0.002);
  EXPECT_NEAR(rad_to_deg(run.comparison.pitch.difference.mean), 0.0, 0.002);
  EXPECT_NEAR(rad_to_deg(run.comparison.roll.difference.mean), 0.0, 0.002);
  EXPECT_LT(rad_to_deg(run.comparison.roll.difference.std), 0.005);
  ASSERT_TRUE(run.diagnostics.latency.ok) << run.diagnostics.latency.why;
  EXPECT_NEAR(run.diagnostics.latency.estimate_s, 0.0, 0.005);

  // Without the reference's latency its stamps are 0.3 s late against the sensor's: the sensor
  // is 0.3 s early (negative latency), and the differences carry the lag.
  const ReferenceRun unshifted = compare_with_reference(sensor, reference, options(0.15, 0.0), options(0.2, 0.0));
  ASSERT_TRUE(unshifted.diagnostics.latency.ok);
  EXPECT_NEAR(unshifted.diagnostics.latency.estimate_s, -0.3, 0.005);
  EXPECT_GT(rad_to_deg(unshifted.comparison.roll.difference.std), 0.3);
}

TEST(ReferenceSynthetic, OnlyTheAnglesBothCarryAreCompared) {
  // A gyrocompass (heading only) against an INS: heading compared, pitch and roll not.
  std::string gyro;
  char body[64];
  for (int k = 0; k <= 600; ++k) {
    const double t = 0.5 * k;
    std::snprintf(body, sizeof body, "HEHDT,%.2f,T", heading_at(t) + 0.25);
    gyro += tag(t) + sentence(body, true) + "\n";
  }
  const io::SensorLog sensor = io::parse_sensor_log(gyro, "gyro.log", {});
  const io::SensorLog ins = io::parse_sensor_log(log_text(10.0, 200.0, 1.0, 0.0, 0.0, true, true), "ins.log", {});
  const ReferenceRun run = compare_with_reference(sensor, ins, options(0.6, 0.0), options(0.2, 0.0));
  EXPECT_TRUE(run.angles.compared(0));
  EXPECT_FALSE(run.angles.compared(1));
  EXPECT_FALSE(run.angles.compared(2));
  EXPECT_EQ(run.angles.why_not(1), "the sensor has no pitch");
  EXPECT_EQ(run.comparison.pitch.difference.n, 0u);
  EXPECT_EQ(run.comparison.heading.difference.n, 201u);
  EXPECT_NEAR(rad_to_deg(run.comparison.heading.difference.mean), 0.25, 0.003);
  // The INS's $HEHDT beside its $PSXN,23: not epochs.
  EXPECT_EQ(run.reference_lines.rejected.count(kHeadingOnlyBesideFull), 201u);
  for (const calibration::EpochDifference& d : run.differences()) {
    ASSERT_TRUE(std::isnan(d.gnss.pitch_rad) && std::isnan(d.sensor.pitch_rad));
  }

  // Nothing in common: an error naming the reference.
  std::string message;
  try {
    const io::SensorLog heading_only = io::parse_sensor_log(gyro, "gyro2.log", {});
    std::string pitch_roll_text;
    for (int k = 0; k <= 100; ++k) {
      std::snprintf(body, sizeof body, "PRDID,%.2f,%.2f,", pitch_at(k), roll_at(k));
      pitch_roll_text += tag(k) + sentence(body, true) + "\n";
    }
    const io::SensorLog pitch_roll = io::parse_sensor_log(pitch_roll_text, "mru.log", {});
    compare_with_reference(heading_only, pitch_roll, options(0.6, 0.0), options(0.2, 0.0));
    ADD_FAILURE() << "no common angle accepted";
  } catch (const InputError& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("mru.log"), std::string::npos) << message;
  EXPECT_NE(message.find("the sensor gives heading, the reference pitch, roll"), std::string::npos) << message;
}

}  // namespace
}  // namespace attcal::trial
