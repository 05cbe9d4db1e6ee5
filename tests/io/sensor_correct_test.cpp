// SPDX-License-Identifier: MIT
// The log corrector: reading the corrected log gives the original samples plus the correction,
// every field is written as the sensor wrote it, and every other byte is kept.
#include <gtest/gtest.h>

#include <cctype>
#include <string>
#include <vector>

#include "attcal/io/sensor_correct.hpp"
#include "attcal/io/sensor_log.hpp"
#include "sensor_test_support.hpp"
#include "support/attitude_matchers.hpp"

namespace attcal::io {
namespace {

using testing::example_vectors;
using testing::nmea;
using testing::real_log;
using testing::with_logger_tags;

const AngleCorrection kCorrection{deg_to_rad(1.234), deg_to_rad(-0.456), deg_to_rad(0.789)};

// Reads both logs and checks sample by sample: corrected = original + correction, to half the
// last decimal the sensor writes (tol_arcsec).
void expect_round_trip(std::string_view text, const SensorReadOptions& o, const AngleCorrection& c,
                       double tol_arcsec) {
  CorrectionCounts counts;
  const std::string corrected = correct_sensor_log(text, o, c, &counts);
  const SensorLog before = parse_sensor_log(text, "before", o);
  const SensorLog after = parse_sensor_log(corrected, "after", o);
  EXPECT_LINES_ACCOUNTED(after);
  EXPECT_EQ(after.lines_read, before.lines_read);
  EXPECT_EQ(counts.lines, before.lines_read);
  EXPECT_EQ(counts.lines, counts.corrected + counts.unchanged + counts.uncorrectable);
  EXPECT_EQ(after.rejected.total(), before.rejected.total());
  ASSERT_EQ(after.samples.size(), before.samples.size());
  for (std::size_t i = 0; i < before.samples.size(); ++i) {
    const auto& b = before.samples[i];
    const auto& a = after.samples[i];
    EXPECT_EQ(a.time, b.time);
    EXPECT_EQ(a.line, b.line);
    EXPECT_EQ(a.has_heading(), b.has_heading());
    EXPECT_EQ(a.has_pitch(), b.has_pitch());
    EXPECT_EQ(a.has_roll(), b.has_roll());
    SCOPED_TRACE("line " + std::to_string(b.line));
    if (b.has_heading()) {
      EXPECT_ANGLE_NEAR(a.heading_rad, b.heading_rad + c.heading_rad, tol_arcsec);
    }
    if (b.has_pitch()) {
      EXPECT_ANGLE_NEAR(a.pitch_rad, b.pitch_rad + c.pitch_rad, tol_arcsec);
    }
    if (b.has_roll()) {
      EXPECT_ANGLE_NEAR(a.roll_rad, b.roll_rad + c.roll_rad, tol_arcsec);
    }
  }
}

constexpr double kHalfHundredthArcsec = 18.0;  // 0.005 deg
constexpr double kHalfTenthArcsec = 180.0;     // 0.05 deg

std::string lower_case_checksum(std::string s) {
  for (std::size_t i = s.rfind('*'); i < s.size(); ++i) s[i] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[i])));
  return s;
}

// The hex letters of a sentence's checksum are all of one case: 'a' lower, 'A' upper, 0 none.
char checksum_case(std::string_view line) {
  for (char c : line.substr(line.rfind('*') + 1)) {
    if (c >= 'a' && c <= 'f') return 'a';
    if (c >= 'A' && c <= 'F') return 'A';
  }
  return 0;
}

TEST(SensorCorrect, RewritesPsxnFieldsInPlaceWithTheChecksum) {
  CorrectionCounts counts;
  const std::string out = correct_sensor_log(
      "2014-08-01T00:00:00.951000Z $PSXN,23,0.58,-1.09,218.83,0.78*1F\n"
      "2014-08-01T00:00:00.931000Z $PSXN,20,1,0,0,0*3A\r\n",
      {}, {deg_to_rad(1.0), deg_to_rad(0.5), deg_to_rad(-0.25)}, &counts);
  EXPECT_EQ(out, "2014-08-01T00:00:00.951000Z " + nmea("PSXN,23,0.33,-0.59,219.83,0.78") + "\n" +
                     "2014-08-01T00:00:00.931000Z $PSXN,20,1,0,0,0*3A\r\n");
  EXPECT_EQ(counts.corrected, 1u);
  EXPECT_EQ(counts.unchanged, 1u);
}

TEST(SensorCorrect, KeepsSignsPaddingDecimalsAndChecksumCase) {
  const std::string text =
      "$PASHR,123816.80,312.95,T,-000.83,-000.42,-000.01,0.234,0.224,0.298,1,0*09\n"
      "$PASHR,002258.15,320.99,T,+032.46,-008.15,-012.239,0.454,0.095,1.070,1,0*39\n"
      "$HEHDT,218.19,T*1c\n"
      "$HEHDT,092.34,T*13\n"  // digits only: takes the case last seen, lower here
      "$HEHDT,359.50,T\n";    // no checksum: none added
  const std::string out = correct_sensor_log(text, {}, {deg_to_rad(1.0), deg_to_rad(0.5), deg_to_rad(1.0)});
  LineCursor cursor(out);
  std::string_view line;
  std::vector<std::string> lines;
  while (cursor.next(line)) lines.emplace_back(line);
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[0], nmea("PASHR,123816.80,313.95,T,000.17,000.08,-000.01,0.234,0.224,0.298,1,0"));
  EXPECT_EQ(lines[1], nmea("PASHR,002258.15,321.99,T,+033.46,-007.65,-012.239,0.454,0.095,1.070,1,0"));
  EXPECT_EQ(lines[2], lower_case_checksum(nmea("HEHDT,219.19,T")));
  EXPECT_EQ(lines[3], lower_case_checksum(nmea("HEHDT,093.34,T")));
  EXPECT_EQ(lines[4], "$HEHDT,0.50,T");  // wrapped, unpadded as written
}

TEST(SensorCorrect, Tss1StaysFixedWidthAndSettlingRecordsAreCorrectedToo) {
  SensorReadOptions o;
  o.format = SensorFormat::tss1;
  const std::string out = correct_sensor_log(
      "MRU 2013/07/23 20:00:02.077 POSMV :090048  0013F-0067  0035\r\n:053C22  0000f-0046 -0563\n",
      o, {0.0, deg_to_rad(-0.5), deg_to_rad(1.0)});
  EXPECT_EQ(out, "MRU 2013/07/23 20:00:02.077 POSMV :090048  0013F 0033 -0015\r\n:053C22  0000f 0054 -0613\n");
}

TEST(SensorCorrect, AngleBeyondTheReadersRangeIsLeftUnchangedAndCounted) {
  SensorReadOptions o;
  o.format = SensorFormat::tss1;
  CorrectionCounts counts;
  const std::string text = ":000000  0000F 8999  0000\n";
  EXPECT_EQ(correct_sensor_log(text, o, {0.0, 0.0, deg_to_rad(20.0)}, &counts), text);
  EXPECT_EQ(counts.uncorrectable, 1u);
  const std::string psxn = nmea("PSXN,23,0.30,89.50,298.57,0.13") + "\n";
  EXPECT_EQ(correct_sensor_log(psxn, {}, {0.0, deg_to_rad(1.0), 0.0}, &counts), psxn);
  EXPECT_EQ(counts.uncorrectable, 1u);
}

TEST(SensorCorrect, RejectedAndOtherLinesAreKeptByteForByte) {
  const std::string text =
      "$PRDID,-012.39,+002.14,366.91*7A\n"   // out of range
      "$GPROT,31.61,A*55\n"                  // bad checksum
      "$PASHR,LTN,3*3D\n"
      "\n"
      "garbage \t\r\n"
      "$PASHR,,,T,,,,,,,0,1*21";             // invalid frame, no final line end
  CorrectionCounts counts;
  EXPECT_EQ(correct_sensor_log(text, {}, kCorrection, &counts), text);
  EXPECT_EQ(counts.lines, 6u);
  EXPECT_EQ(counts.unchanged, 6u);
}

TEST(SensorCorrect, RoundTripOnTheVectors) {
  SensorReadOptions dated;
  dated.has_date = true;
  dated.year = 2014;
  dated.month = 8;
  dated.day = 1;
  expect_round_trip(example_vectors("pashr.txt"), dated, kCorrection, kHalfHundredthArcsec);
  for (const char* name : {"psxn.txt", "prdid.txt", "hdt.txt"}) {
    SCOPED_TRACE(name);
    expect_round_trip(with_logger_tags(example_vectors(name)), {}, kCorrection, kHalfHundredthArcsec);
  }
  // Its gyro heading has one decimal ($HEHDT,143.7).
  expect_round_trip(example_vectors("logger_timetagged.txt"), {}, kCorrection, kHalfTenthArcsec);
  SensorReadOptions tss;
  tss.format = SensorFormat::tss1;
  expect_round_trip(with_logger_tags(example_vectors("tss1.txt")), tss, kCorrection, kHalfHundredthArcsec);
}

TEST(SensorCorrect, RoundTripThroughTheSensorsConvention) {
  SensorReadOptions o;
  o.convention.flip_roll = true;
  o.convention.flip_heading = true;
  o.convention.heading_offset_rad = deg_to_rad(-2.5);
  o.convention.roll = RollDefinition::tss;
  // Rounding the TSS roll to 0.01 deg moves the Euler roll by up to 0.005 / cos(pitch) deg.
  expect_round_trip(read_text_file(real_log("nbp1406-palmer/NBP1406_seap-2014-08-01")), o, kCorrection, 20.0);
}

TEST(SensorCorrect, RoundTripOnRealLogs) {
  for (const char* path : {"nbp1406-palmer/NBP1406_seap-2014-08-01", "nbp1406-palmer/NBP1406_gyr1-2014-08-01",
                           "skq201822s-sikuliaq/SKQ201822S_ins_seapath_position-2018-12-06"}) {
    SCOPED_TRACE(path);
    const std::string text = read_text_file(real_log(path));
    expect_round_trip(text, {}, kCorrection, kHalfHundredthArcsec);
    // Lines without attitude stay byte for byte; checksums stay valid and in their case.
    const std::string out = correct_sensor_log(text, {}, kCorrection);
    LineCursor a(text), b(out);
    std::string_view la, lb;
    while (a.next(la) && b.next(lb)) {
      const bool attitude = la.find("PSXN,23") != std::string_view::npos || la.find("HDT,") != std::string_view::npos;
      if (!attitude) {
        EXPECT_EQ(la, lb);
      } else {
        EXPECT_EQ(la.substr(0, la.find('$')), lb.substr(0, lb.find('$')));  // the tag
        const char ca = checksum_case(la), cb = checksum_case(lb);
        if (ca != 0 && cb != 0) {
          EXPECT_EQ(ca, cb) << la << " -> " << lb;
        }
      }
    }
  }
}

TEST(SensorCorrect, ZeroCorrectionKeepsEveryByte) {
  for (const char* path : {"nbp1406-palmer/NBP1406_seap-2014-08-01", "nbp1406-palmer/NBP1406_gyr1-2014-08-01",
                           "skq201822s-sikuliaq/SKQ201822S_gyro_1-2018-12-06"}) {
    const std::string text = read_text_file(real_log(path));
    EXPECT_EQ(correct_sensor_log(text, {}, {}), text) << path;
  }
  const std::string edge = nmea("HEHDT,360.00,T") + "\n" + nmea("PSXN,23,-0.00,+0.00,000.00,0.13") + "\r\n";
  EXPECT_EQ(correct_sensor_log(edge, {}, {}), edge);
  // More decimals than a double keeps (found by fuzzing: the few ulps of the conversions' round
  // trip rewrote the field with a zero correction); 400 decimals overflowed the rounding's scale.
  const std::string long_decimals = nmea("PSXN,23,1.99,0.90,30.111111111111111111111111111111111106,0.00") + "\n" +
                                    nmea("PSXN,23,1.99,0." + std::string(400, '9') + ",30.11,0.00") + "\n";
  EXPECT_EQ(correct_sensor_log(long_decimals, {}, {}), long_decimals);
  expect_round_trip(with_logger_tags(long_decimals), {}, kCorrection, kHalfHundredthArcsec);
  SensorReadOptions tss;
  tss.format = SensorFormat::tss1;
  const std::string vectors = example_vectors("tss1.txt");
  EXPECT_EQ(correct_sensor_log(vectors, tss, {}), vectors);
}

TEST(SensorCorrect, RoundTripOnCsv) {
  SensorReadOptions o;
  o.format = SensorFormat::csv;
  const std::string text =
      "time_utc,heading_deg,pitch_deg,roll_deg,note\n"
      "2014-08-01T00:00:00.000Z,359.000,1.5,-0.25,a\n"
      "2014-08-01T00:00:01.000Z,,1.500,-0.250,b\n";
  expect_round_trip(text, o, kCorrection, kHalfTenthArcsec);  // pitch "1.5" has one decimal
  EXPECT_EQ(correct_sensor_log(text, o, {deg_to_rad(2.0), 0.0, 0.0}),
            "time_utc,heading_deg,pitch_deg,roll_deg,note\n"
            "2014-08-01T00:00:00.000Z,1.000,1.5,-0.25,a\n"
            "2014-08-01T00:00:01.000Z,,1.500,-0.250,b\n");
}

}  // namespace
}  // namespace attcal::io
