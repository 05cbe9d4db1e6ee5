// SPDX-License-Identifier: MIT
// The attcal sensor CSV (docs/formats/sensor-csv.md).
#include <gtest/gtest.h>

#include "attcal/core/error.hpp"
#include "attcal/io/sensor_log.hpp"
#include "sensor_test_support.hpp"

namespace attcal::io {
namespace {

using testing::deg;

SensorLog read_csv(std::string_view text) {
  SensorReadOptions o;
  o.format = SensorFormat::csv;
  SensorLog log = parse_sensor_log(text, "sensor.csv", o);
  EXPECT_LINES_ACCOUNTED(log);
  return log;
}

TEST(SensorCsv, ReadsColumnsByNameInTheMarineConvention) {
  const SensorLog log = read_csv(
      "# exported from the ship's INS\n"
      "roll_deg, heave_m ,time_utc,heading_deg,pitch_deg\n"
      "-1.63,0.14,2014-08-01T18:39:44.821Z,74.52,1.51\r\n"
      "\n"
      ",0.15,2014-08-01T18:39:45.321,,+1.57\n");
  ASSERT_EQ(log.samples.size(), 2u);
  EXPECT_EQ(format_iso(log.samples[0].time, 3), "2014-08-01T18:39:44.821");
  EXPECT_EQ(log.samples[0].time.scale(), TimeScale::utc);
  EXPECT_NEAR(deg(log.samples[0].heading_rad), 74.52, 1e-12);
  EXPECT_NEAR(deg(log.samples[0].pitch_rad), 1.51, 1e-12);
  EXPECT_NEAR(deg(log.samples[0].roll_rad), -1.63, 1e-12);
  EXPECT_FALSE(log.samples[1].has_heading());
  EXPECT_FALSE(log.samples[1].has_roll());
  EXPECT_NEAR(deg(log.samples[1].pitch_rad), 1.57, 1e-12);
  EXPECT_EQ(log.samples[1].line, 5u);
  EXPECT_EQ(log.lines_used, 3u);  // the header and two rows
  EXPECT_EQ(log.rejected.count("comment line"), 1u);
  EXPECT_EQ(log.rejected.count("blank line"), 1u);
}

TEST(SensorCsv, TimeGpstColumnGivesGpsTime) {
  const SensorLog log = read_csv("time_gpst,heading_deg\n2017-01-01T00:00:18.000,10.0\n");
  ASSERT_EQ(log.samples.size(), 1u);
  EXPECT_EQ(log.samples[0].time.scale(), TimeScale::gpst);
}

TEST(SensorCsv, BadRowsAreCounted) {
  const SensorLog log = read_csv(
      "time_utc,heading_deg,pitch_deg,roll_deg\n"
      "2014-08-01T00:00:00Z,10,1\n"
      "2014-08-01T00:00:00Z,10,1,2,3\n"
      ",10,1,2\n"
      "2014-08-01,10,1,2\n"
      "2014-08-01T00:00:00Z,1o,1,2\n"
      "2014-08-01T00:00:00Z,,,\n"
      "2014-08-01T00:00:00Z,361,1,2\n"
      "2014-08-01T00:00:00Z,10,1,2\n");
  ASSERT_EQ(log.samples.size(), 1u);
  EXPECT_EQ(log.rejected.count("wrong number of columns"), 2u);
  EXPECT_EQ(log.rejected.count("no time"), 1u);
  EXPECT_EQ(log.rejected.count("malformed time"), 1u);
  EXPECT_EQ(log.rejected.count("malformed field"), 1u);
  EXPECT_EQ(log.rejected.count("invalid attitude frame"), 1u);
  EXPECT_EQ(log.rejected.count("heading out of range"), 1u);
}

TEST(SensorCsv, UnusableHeaderIsAnInputErrorNamingTheLine) {
  SensorReadOptions o;
  o.format = SensorFormat::csv;
  try {
    parse_sensor_log("# comment\nheading_deg,pitch_deg\n", "sensor.csv", o);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "sensor.csv");
    EXPECT_EQ(e.line(), 2u);
  }
  EXPECT_THROW(parse_sensor_log("time_utc,time_gpst,roll_deg\n", "x", o), InputError);
  EXPECT_THROW(parse_sensor_log("time_utc,roll_deg,roll_deg\n", "x", o), InputError);
  EXPECT_THROW(parse_sensor_log("time_utc,heave_m\n", "x", o), InputError);
}

}  // namespace
}  // namespace attcal::io
