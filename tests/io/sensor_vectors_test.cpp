// SPDX-License-Identifier: MIT
// Every vector of ../shared/formats/examples/ for the sensor formats decodes to the value its
// source documents (FORMATS.md §2), the negative vectors included.
#include <gtest/gtest.h>

#include <cmath>

#include "attcal/io/sensor_log.hpp"
#include "sensor_test_support.hpp"

namespace attcal::io {
namespace {

using testing::deg;
using testing::example_vectors;
using testing::with_logger_tags;

constexpr double kTolDeg = 1e-9;

SensorReadOptions nmea_with_date() {
  SensorReadOptions o;
  o.has_date = true;
  o.year = 2014;
  o.month = 8;
  o.day = 1;
  return o;
}

double time_of_day_s(const attitude::AttitudeSample& s) { return static_cast<double>(s.time.ns_of_day()) * 1e-9; }

TEST(SensorVectors, Pashr) {
  const SensorLog log = parse_sensor_log(example_vectors("pashr.txt"), "pashr.txt", nmea_with_date());
  EXPECT_LINES_ACCOUNTED(log);
  EXPECT_EQ(log.lines_read, 8u);
  ASSERT_EQ(log.samples.size(), 6u);
  struct Expected {
    double tod_s, heading, roll, pitch;
  };
  const Expected expected[] = {
      {18 * 3600 + 39 * 60 + 44.821, 74.52, -1.63, 1.51},    // POS MV (UHDAS)
      {18 * 3600 + 39 * 60 + 45.321, 74.41, -1.74, 1.57},    // POS MV
      {16 * 3600 + 30 * 60 + 29.000, 158.09, -0.30, 0.31},   // NovAtel, '+' signs
      {12 * 3600 + 38 * 60 + 16.80, 312.95, -0.83, -0.42},   // SBG, zero padded
      {0 * 3600 + 22 * 60 + 58.15, 320.99, 32.46, -8.15},    // SBG WASSP
      {13 * 3600 + 5 * 60 + 33.620, 0.311, -80.467, -1.395}, // pynmea2, 3 decimals
  };
  for (std::size_t i = 0; i < 6; ++i) {
    const auto& s = log.samples[i];
    EXPECT_NEAR(time_of_day_s(s), expected[i].tod_s, 1e-9) << i;
    EXPECT_NEAR(deg(s.heading_rad), expected[i].heading, kTolDeg) << i;
    EXPECT_NEAR(deg(s.roll_rad), expected[i].roll, kTolDeg) << i;  // vessel frame: + starboard down
    EXPECT_NEAR(deg(s.pitch_rad), expected[i].pitch, kTolDeg) << i;
  }
  EXPECT_EQ(log.samples[0].line, 1u);
  EXPECT_EQ(log.samples[0].time.scale(), TimeScale::utc);
  EXPECT_EQ(log.rejected.count("invalid attitude frame"), 1u);   // $PASHR,,,T,,,,,,,0,1*21
  EXPECT_EQ(log.rejected.count("not an attitude sentence"), 1u); // $PASHR,LTN,3*3D
  EXPECT_EQ(log.rejected.reasons().at("invalid attitude frame").examples.front(), 5u);
  EXPECT_EQ(log.unchecked, 0u);
}

TEST(SensorVectors, PashrWithoutDateIsRejectedNoDate) {
  const SensorLog log = parse_sensor_log(example_vectors("pashr.txt"), "pashr.txt", {});
  EXPECT_LINES_ACCOUNTED(log);
  EXPECT_TRUE(log.samples.empty());
  EXPECT_EQ(log.rejected.count("no date"), 6u);
}

TEST(SensorVectors, Psxn) {
  const SensorLog log = parse_sensor_log(with_logger_tags(example_vectors("psxn.txt")), "psxn.txt", {});
  EXPECT_LINES_ACCOUNTED(log);
  EXPECT_EQ(log.lines_read, 7u);
  ASSERT_EQ(log.samples.size(), 2u);
  // $PSXN,23,0.30,-0.97,298.57: roll + port up = starboard down, unchanged.
  EXPECT_NEAR(deg(log.samples[0].roll_rad), 0.30, kTolDeg);
  EXPECT_NEAR(deg(log.samples[0].pitch_rad), -0.97, kTolDeg);
  EXPECT_NEAR(deg(log.samples[0].heading_rad), 298.57, kTolDeg);
  EXPECT_NEAR(deg(log.samples[1].roll_rad), 0.58, kTolDeg);
  EXPECT_NEAR(deg(log.samples[1].pitch_rad), -1.09, kTolDeg);
  EXPECT_NEAR(deg(log.samples[1].heading_rad), 218.83, kTolDeg);
  // Times are the logger tags (the vectors' own stamps are one second apart from 00:00:00).
  EXPECT_EQ(format_iso(log.samples[0].time, 3), "2014-08-01T00:00:01.000");
  EXPECT_EQ(format_iso(log.samples[1].time, 3), "2014-08-01T00:00:05.000");
  // 20,0,0,0,0 and 20,1,0,0,0 qualified a 23 (quality 1 = reduced is accepted); the last
  // 20,1,0,1,0 is followed by nothing.
  EXPECT_EQ(log.lines_used, 4u);
  EXPECT_EQ(log.rejected.count("not an attitude sentence"), 2u);  // 26 and 22
  EXPECT_EQ(log.rejected.count("quality without attitude"), 1u);
  EXPECT_EQ(log.angles_voided, 0u);
}

TEST(SensorVectors, OtherPsxnMessagesAreNotAttitude) {
  const SensorLog log = parse_sensor_log(with_logger_tags(testing::nmea("PSXN,21,1") + "\n" +
                                                          testing::nmea("PSXN,24,0.1,0.2,0.3,0.4") + "\n"),
                                         "psxn", {});
  EXPECT_LINES_ACCOUNTED(log);
  EXPECT_EQ(log.rejected.count("not an attitude sentence"), 2u);
}

TEST(SensorVectors, Prdid) {
  const SensorLog log = parse_sensor_log(with_logger_tags(example_vectors("prdid.txt")), "prdid.txt", {});
  EXPECT_LINES_ACCOUNTED(log);
  ASSERT_EQ(log.samples.size(), 2u);
  // Order pitch, roll, heading.
  EXPECT_NEAR(deg(log.samples[0].pitch_rad), -10.37, kTolDeg);
  EXPECT_NEAR(deg(log.samples[0].roll_rad), 2.34, kTolDeg);
  EXPECT_NEAR(deg(log.samples[0].heading_rad), 230.34, kTolDeg);
  EXPECT_NEAR(deg(log.samples[1].pitch_rad), -1.31, kTolDeg);
  EXPECT_NEAR(deg(log.samples[1].roll_rad), 7.81, kTolDeg);
  EXPECT_NEAR(deg(log.samples[1].heading_rad), 47.31, kTolDeg);
  EXPECT_EQ(log.rejected.count("heading out of range"), 1u);  // 366.91
  EXPECT_EQ(log.rejected.reasons().at("heading out of range").examples.front(), 3u);
}

TEST(SensorVectors, Hdt) {
  const SensorLog log = parse_sensor_log(with_logger_tags(example_vectors("hdt.txt")), "hdt.txt", {});
  EXPECT_LINES_ACCOUNTED(log);
  ASSERT_EQ(log.samples.size(), 5u);
  const double headings[] = {218.53, 218.19 /* lower-case checksum */, 191.94, 218.26, 5.021};
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_NEAR(deg(log.samples[i].heading_rad), headings[i], kTolDeg) << i;
    EXPECT_FALSE(log.samples[i].has_pitch());
    EXPECT_FALSE(log.samples[i].has_roll());
  }
  EXPECT_EQ(log.rejected.count("invalid attitude frame"), 1u);  // $GPHDT,,T*1B
}

TEST(SensorVectors, RotIsNotAttitudeAndBadChecksumsAreCaught) {
  const SensorLog log = parse_sensor_log(with_logger_tags(example_vectors("rot.txt")), "rot.txt", {});
  EXPECT_LINES_ACCOUNTED(log);
  EXPECT_TRUE(log.samples.empty());
  EXPECT_EQ(log.rejected.count("not an attitude sentence"), 3u);
  EXPECT_EQ(log.rejected.count("bad checksum"), 2u);  // SBG's published *55, twice
}

TEST(SensorVectors, IxbluePhtroIsCountedUnsupportedAndPhinfNotAttitude) {
  const SensorLog phtro = parse_sensor_log(with_logger_tags(example_vectors("phtro.txt")), "phtro.txt", {});
  EXPECT_LINES_ACCOUNTED(phtro);
  EXPECT_TRUE(phtro.samples.empty());
  EXPECT_EQ(phtro.rejected.count("unsupported attitude sentence"), 3u);
  const SensorLog phinf = parse_sensor_log(with_logger_tags(example_vectors("phinf.txt")), "phinf.txt", {});
  EXPECT_LINES_ACCOUNTED(phinf);
  EXPECT_EQ(phinf.rejected.count("not an attitude sentence"), 2u);
}

TEST(SensorVectors, Tss1) {
  SensorReadOptions o;
  o.format = SensorFormat::tss1;
  const SensorLog log = parse_sensor_log(with_logger_tags(example_vectors("tss1.txt")), "tss1.txt", o);
  EXPECT_LINES_ACCOUNTED(log);
  ASSERT_EQ(log.samples.size(), 3u);
  const double roll[] = {4.29, -3.25, -0.67}, pitch[] = {-6.80, 3.19, 0.35};
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(deg(log.samples[i].roll_rad), roll[i], kTolDeg) << i;
    EXPECT_NEAR(deg(log.samples[i].pitch_rad), pitch[i], kTolDeg) << i;
    EXPECT_FALSE(log.samples[i].has_heading());
  }
  EXPECT_EQ(log.rejected.count("sensor settling"), 1u);  // Coda Octopus 'f'
}

TEST(SensorVectors, Tss1WithCollapsedWhitespaceIsNotReadByToken) {
  SensorReadOptions o;
  o.format = SensorFormat::tss1;
  // The HTML copies of the NovAtel and POS MV vectors (FORMATS.md §2.2).
  const SensorLog log = parse_sensor_log(
      with_logger_tags(":00FFCA -0003F-0325 0319\n:090048 0013F-0067 0035\n"), "collapsed", o);
  EXPECT_LINES_ACCOUNTED(log);
  EXPECT_TRUE(log.samples.empty());
  EXPECT_EQ(log.rejected.count("truncated"), 2u);
}

TEST(SensorVectors, LoggerTimeTagged) {
  const SensorLog log = parse_sensor_log(example_vectors("logger_timetagged.txt"), "logger_timetagged.txt", {});
  EXPECT_LINES_ACCOUNTED(log);
  EXPECT_EQ(log.lines_read, 14u);
  ASSERT_EQ(log.samples.size(), 5u);
  EXPECT_EQ(format_iso(log.samples[0].time, 6), "2014-08-01T00:00:00.931000");  // $GPHDT,218.83
  EXPECT_NEAR(deg(log.samples[0].heading_rad), 218.83, kTolDeg);
  EXPECT_EQ(format_iso(log.samples[1].time, 6), "2014-08-01T00:00:00.951000");  // $PSXN,23
  EXPECT_NEAR(deg(log.samples[1].roll_rad), 0.58, kTolDeg);
  EXPECT_EQ(format_iso(log.samples[2].time, 3), "2017-11-10T01:00:06.739");  // gyr1 $HEHDT
  EXPECT_NEAR(deg(log.samples[2].heading_rad), 143.7, kTolDeg);
  EXPECT_EQ(format_iso(log.samples[3].time, 4), "2014-12-11T22:09:32.8229");  // ins_seapath_position
  EXPECT_EQ(format_iso(log.samples[4].time, 4), "2014-12-11T22:09:32.8825");
  EXPECT_NEAR(deg(log.samples[4].roll_rad), 1.28, kTolDeg);
  EXPECT_NEAR(deg(log.samples[4].pitch_rad), 1.93, kTolDeg);
  EXPECT_NEAR(deg(log.samples[4].heading_rad), 104.68, kTolDeg);
  EXPECT_EQ(log.lines_used, 7u);                            // 5 samples and 2 $PSXN,20
  EXPECT_EQ(log.rejected.count("not an attitude sentence"), 6u);  // ZDA GGA VTG PSXN,22 ROT GST
  EXPECT_EQ(log.rejected.count("no time"), 1u);  // "0000207 $GPHDT": a counter is not a time
}

}  // namespace
}  // namespace attcal::io
