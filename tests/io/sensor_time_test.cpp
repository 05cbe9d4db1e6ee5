// SPDX-License-Identifier: MIT
// Sample times: logger tags in their forms (FORMATS.md §4), the time source, dates of
// time-of-day sentences and midnight, and the line accounting of odd lines.
#include <gtest/gtest.h>

#include <random>

#include "attcal/core/error.hpp"
#include "attcal/io/sensor_correct.hpp"
#include "attcal/io/sensor_log.hpp"
#include "sensor_test_support.hpp"

namespace attcal::io {
namespace {

using testing::deg;
using testing::nmea;

SensorLog read(const std::string& text, const SensorReadOptions& o = {}) {
  SensorLog log = parse_sensor_log(text, "test", o);
  EXPECT_LINES_ACCOUNTED(log);
  return log;
}

std::string iso(const attitude::AttitudeSample& s, int decimals = 3) { return format_iso(s.time, decimals); }

const std::string kHdt = nmea("HEHDT,143.7,T");

TEST(SensorLoggerTag, Forms) {
  const SensorLog log = read("2014-08-01T00:00:00.814000Z " + kHdt + "\n" +      // OpenRVDAS
                             "gyr1 2017-11-10T01:00:06.739Z " + kHdt + "\n" +    // logger id
                             "ins_seapath_position 2014-12-11T22:09:32.8229Z " + kHdt + "\n" +
                             "NAV 2025/06/18 14:00:00.828 GYRO " + kHdt + "\n" +  // WHOI
                             "2013/07/23 20:00:02.077 " + kHdt + "\n" +
                             "2013-07-23 20:00:02.5 " + kHdt + "\n" +
                             "2018-12-06T00:00:00Z\t" + kHdt + "\n" +             // tab, no decimals
                             "2018-12-06T00:00:00.123456789123Z " + kHdt + "\n"); // beyond the ns
  ASSERT_EQ(log.samples.size(), 8u);
  EXPECT_EQ(iso(log.samples[0], 6), "2014-08-01T00:00:00.814000");
  EXPECT_EQ(iso(log.samples[1]), "2017-11-10T01:00:06.739");
  EXPECT_EQ(iso(log.samples[2], 4), "2014-12-11T22:09:32.8229");
  EXPECT_EQ(iso(log.samples[3]), "2025-06-18T14:00:00.828");
  EXPECT_EQ(iso(log.samples[4]), "2013-07-23T20:00:02.077");
  EXPECT_EQ(iso(log.samples[5]), "2013-07-23T20:00:02.500");
  EXPECT_EQ(iso(log.samples[6]), "2018-12-06T00:00:00.000");
  EXPECT_EQ(iso(log.samples[7], 9), "2018-12-06T00:00:00.123456789");
  for (const auto& s : log.samples) EXPECT_NEAR(deg(s.heading_rad), 143.7, 1e-12);
}

TEST(SensorLoggerTag, TaggedTss1KeepsItsColumns) {
  SensorReadOptions o;
  o.format = SensorFormat::tss1;
  const SensorLog log = read("MRU 2013/07/23 20:00:02.077 POSMV :090048  0013F-0067  0035\n"
                             "2014-08-01T00:00:00.1Z :1A4770 -0016H 0429 -0680\n",
                             o);
  ASSERT_EQ(log.samples.size(), 2u);
  EXPECT_EQ(iso(log.samples[0]), "2013-07-23T20:00:02.077");
  EXPECT_NEAR(deg(log.samples[0].roll_rad), -0.67, 1e-12);
  EXPECT_NEAR(deg(log.samples[0].pitch_rad), 0.35, 1e-12);
  EXPECT_NEAR(deg(log.samples[1].roll_rad), 4.29, 1e-12);
}

TEST(SensorLoggerTag, BadTagsAreCounted) {
  const SensorLog log = read("2014-13-01T00:00:00Z " + kHdt + "\n" + "2014-02-30T00:00:00Z " + kHdt + "\n" +
                             "2014-08-01T25:00:00Z " + kHdt + "\n" + "2014-08-01T00:00:00.Z " + kHdt + "\n" +
                             "2014/08/01 " + kHdt + "\n");
  EXPECT_TRUE(log.samples.empty());
  EXPECT_EQ(log.rejected.count("bad time tag"), 5u);
}

TEST(SensorTimeSource, AutomaticUsesTheSentenceTimeWhereThereIsOne) {
  const std::string pashr = nmea("PASHR,120000.250,74.52,T,-1.63,1.51,0.14,0.020,0.020,0.012,2,1");
  const std::string text = "2014-08-01T12:00:00.400Z " + pashr + "\n2014-08-01T12:00:00.450Z " + kHdt + "\n";
  SensorReadOptions o;
  const SensorLog automatic = read(text, o);
  ASSERT_EQ(automatic.samples.size(), 2u);
  EXPECT_EQ(iso(automatic.samples[0]), "2014-08-01T12:00:00.250");  // the PASHR's own time
  EXPECT_EQ(iso(automatic.samples[1]), "2014-08-01T12:00:00.450");  // the tag
  o.time_source = TimeSource::logger;
  const SensorLog logger = read(text, o);
  ASSERT_EQ(logger.samples.size(), 2u);
  EXPECT_EQ(iso(logger.samples[0]), "2014-08-01T12:00:00.400");
  o.time_source = TimeSource::sentence;
  const SensorLog sentence = read(text, o);
  ASSERT_EQ(sentence.samples.size(), 1u);
  EXPECT_EQ(iso(sentence.samples[0]), "2014-08-01T12:00:00.250");
  EXPECT_EQ(sentence.rejected.count("no time"), 1u);
}

TEST(SensorTimeSource, UntaggedSentencesWithoutOwnTimeHaveNone) {
  SensorReadOptions o;
  o.time_source = TimeSource::logger;
  const SensorLog log = read(kHdt + "\n" + nmea("PASHR,120000.25,74.52,T,-1.63,1.51,0.14,0.020,0.020,0.012,2,1") + "\n", o);
  EXPECT_TRUE(log.samples.empty());
  EXPECT_EQ(log.rejected.count("no time"), 2u);
}

TEST(SensorTimeSource, StampsCarryTheConfiguredScale) {
  SensorReadOptions o;
  o.time_scale = TimeScale::gpst;
  const SensorLog log = read("2014-08-01T00:00:00.5Z " + kHdt + "\n", o);
  ASSERT_EQ(log.samples.size(), 1u);
  EXPECT_EQ(log.samples[0].time.scale(), TimeScale::gpst);
}

TEST(SensorDate, TagJustAfterMidnightDatesASentenceJustBefore) {
  const SensorLog log =
      read("2014-08-02T00:00:00.100Z " + nmea("PASHR,235959.900,74.52,T,-1.63,1.51,,,,,") + "\n" +
           "2014-08-01T23:59:59.950Z " + nmea("PASHR,000000.050,74.52,T,-1.63,1.51,,,,,") + "\n");
  ASSERT_EQ(log.samples.size(), 2u);
  EXPECT_EQ(iso(log.samples[0]), "2014-08-01T23:59:59.900");
  EXPECT_EQ(iso(log.samples[1]), "2014-08-02T00:00:00.050");
}

TEST(SensorDate, UntaggedTimeOfDayRollsOverAtMidnight) {
  SensorReadOptions o;
  o.has_date = true;
  o.year = 2014;
  o.month = 12;
  o.day = 31;
  const SensorLog log = read(nmea("PASHR,235959.50,74.52,T,-1.63,1.51,,,,,") + "\n" +
                                 nmea("PASHR,235959.40,74.52,T,-1.63,1.51,,,,,") + "\n" +  // a small step back
                                 nmea("PASHR,000000.00,74.52,T,-1.63,1.51,,,,,") + "\n" +
                                 nmea("PASHR,000000.50,74.52,T,-1.63,1.51,,,,,") + "\n",
                             o);
  ASSERT_EQ(log.samples.size(), 4u);
  EXPECT_EQ(iso(log.samples[0], 2), "2014-12-31T23:59:59.50");
  EXPECT_EQ(iso(log.samples[1], 2), "2014-12-31T23:59:59.40");
  EXPECT_EQ(iso(log.samples[2], 2), "2015-01-01T00:00:00.00");
  EXPECT_EQ(iso(log.samples[3], 2), "2015-01-01T00:00:00.50");
}

TEST(SensorDate, WithoutADateTheReferenceGivesTheNearestDay) {
  // The GNSS data begin on 2015-01-01 00:00:10 GPST (= 23:59:53 UTC on 2014-12-31, 17 leap
  // seconds then): a UTC log starting at 23:59:59.50 belongs to 2014-12-31 and rolls over.
  SensorReadOptions o;
  o.date_reference = Time::from_calendar({2015, 1, 1, 0, 0, 10.0}, TimeScale::gpst);
  const SensorLog log = read(nmea("PASHR,235959.50,74.52,T,-1.63,1.51,,,,,") + "\n" +
                                 nmea("PASHR,000000.50,74.52,T,-1.63,1.51,,,,,") + "\n",
                             o);
  ASSERT_EQ(log.samples.size(), 2u);
  EXPECT_EQ(iso(log.samples[0], 2), "2014-12-31T23:59:59.50");
  EXPECT_EQ(iso(log.samples[1], 2), "2015-01-01T00:00:00.50");
  // A reference 11 h away still picks the day; tagged lines keep dating from their tags.
  o.date_reference = Time::from_calendar({2014, 12, 31, 13, 0, 0.0}, TimeScale::utc);
  EXPECT_EQ(iso(read(nmea("PASHR,235959.50,74.52,T,-1.63,1.51,,,,,") + "\n", o).samples.at(0), 2),
            "2014-12-31T23:59:59.50");
  o.date_reference = Time::from_calendar({2015, 1, 1, 11, 0, 0.0}, TimeScale::utc);
  EXPECT_EQ(iso(read(nmea("PASHR,235959.50,74.52,T,-1.63,1.51,,,,,") + "\n", o).samples.at(0), 2),
            "2014-12-31T23:59:59.50");
  EXPECT_EQ(iso(read(nmea("PASHR,110000.00,74.52,T,-1.63,1.51,,,,,") + "\n", o).samples.at(0), 2),
            "2015-01-01T11:00:00.00");
}

TEST(SensorDate, InvalidDateOptionIsAnInputError) {
  SensorReadOptions o;
  o.has_date = true;
  o.year = 2014;
  o.month = 2;
  o.day = 30;
  EXPECT_THROW(parse_sensor_log(kHdt, "test", o), InputError);
  o.month = 13;
  EXPECT_THROW(parse_sensor_log(kHdt, "test", o), InputError);
  o.month = 2;
  o.day = 1;
  o.year = 9014;  // beyond what a Time represents
  EXPECT_THROW(parse_sensor_log(kHdt, "test", o), InputError);
}

TEST(SensorLines, BlankCrLfUncheckedAndGarbage) {
  const SensorLog log = read("2014-08-01T00:00:00Z $HEHDT,218.19,T\r\n"  // no checksum
                             "\r\n"
                             "   \n"
                             "2014-08-01T00:00:01Z " + kHdt + "\r\n"
                             "some text\n"
                             "2014-08-01T00:00:02Z $HEHDT,218.19,T*1\n"
                             "2014-08-01T00:00:03Z $HEHDT,218.19,T*1d\n"  // lower case, wrong
                             "2014-08-01T00:00:04Z " + nmea("HEHDT,21x.19,T") + "\n" +
                             "2014-08-01T00:00:05Z " + nmea("PSXN,23,0.30") + "\n" +
                             "2014-08-01T00:00:06Z " + nmea("PSXN,23,0.30,95.00,298.57,0.13") + "\n"
                             "2014-08-01T00:00:07Z " + nmea("PSXN,23,-90.5,1.00,298.57,0.13") + "\n"
                             "2014-08-01T00:00:08Z " + kHdt);  // no final line end
  EXPECT_EQ(log.lines_read, 12u);
  ASSERT_EQ(log.samples.size(), 3u);
  EXPECT_EQ(log.unchecked, 1u);
  EXPECT_EQ(log.samples[2].line, 12u);
  EXPECT_EQ(log.rejected.count("blank line"), 2u);
  EXPECT_EQ(log.rejected.count("not an NMEA sentence"), 1u);
  EXPECT_EQ(log.rejected.count("malformed checksum"), 1u);
  EXPECT_EQ(log.rejected.count("bad checksum"), 1u);
  EXPECT_EQ(log.rejected.count("malformed field"), 1u);
  EXPECT_EQ(log.rejected.count("truncated"), 1u);
  EXPECT_EQ(log.rejected.count("pitch out of range"), 1u);
  EXPECT_EQ(log.rejected.count("roll out of range"), 1u);
}

TEST(SensorLines, RandomDamageIsAlwaysAccountedFor) {
  // Valid sentences with random bytes changed, dropped or inserted, and random lines.
  const std::string seeds[] = {"2014-08-01T00:00:00.951000Z " + nmea("PSXN,23,0.58,-1.09,218.83,0.78"),
                               "gyr1 2017-11-10T01:00:06.739Z " + nmea("HEHDT,143.7,T"),
                               nmea("PASHR,183944.821,74.52,T,-1.63,1.51,0.14,0.020,0.020,0.012,2,1"),
                               "MRU 2013/07/23 20:00:02.077 POSMV :090048  0013F-0067  0035"};
  std::mt19937 rng(7);
  const std::string alphabet = "$*,.:-+ 0123456789ABCDEFTZPSXNHD\t/";
  std::uniform_int_distribution<std::size_t> pick(0, alphabet.size() - 1);
  for (SensorFormat format : {SensorFormat::nmea, SensorFormat::tss1}) {
    std::string text;
    for (int i = 0; i < 4000; ++i) {
      std::string line = seeds[static_cast<std::size_t>(i) % 4];
      const int damage = i % 5;
      for (int k = 0; k < damage; ++k) {
        std::uniform_int_distribution<std::size_t> at(0, line.size() - 1);
        switch (k % 3) {
          case 0: line[at(rng)] = alphabet[pick(rng)]; break;
          case 1: line.erase(at(rng), 1); break;
          default: line.insert(at(rng), 1, alphabet[pick(rng)]); break;
        }
      }
      text += line + "\n";
    }
    SensorReadOptions o;
    o.format = format;
    o.has_date = true;
    o.year = 2014;
    o.month = 8;
    o.day = 1;
    const SensorLog log = read(text, o);
    EXPECT_EQ(log.lines_read, 4000u);
    EXPECT_FALSE(log.samples.empty());
    for (const auto& s : log.samples) {
      if (s.has_heading()) {
        EXPECT_GE(s.heading_rad, 0.0);
        EXPECT_LT(s.heading_rad, 2.0 * kPi);
      }
      if (s.has_roll()) {
        EXPECT_LE(std::abs(s.roll_rad), kPi / 2);
      }
    }
    EXPECT_EQ(correct_sensor_log(text, o, {}), text);
  }
}

TEST(SensorQuality, Psxn20InvalidVoidsTheAffectedAnglesOfTheFollowingPsxn23) {
  const std::string t = "2014-08-01T00:00:00Z ";
  const SensorLog log = read(t + nmea("PSXN,20,0,0,0,2") + "\n" +   // roll/pitch invalid
                             t + nmea("PSXN,23,0.30,-0.97,298.57,0.13") + "\n" +
                             t + nmea("PSXN,23,0.31,-0.98,298.58,0.13") + "\n" +
                             t + nmea("PSXN,20,0,0,2,0") + "\n" +   // heading invalid
                             t + nmea("PSXN,23,0.32,-0.99,298.59,0.13") + "\n" +
                             t + nmea("PSXN,20,0,0,2,2") + "\n" +   // all invalid
                             t + nmea("PSXN,23,0.33,-1.00,298.60,0.13") + "\n" +
                             t + nmea("PSXN,20,0,0,0,0") + "\n" +
                             t + kHdt + "\n" +                        // not qualified by PSXN,20
                             t + nmea("PSXN,23,0.34,-1.01,298.61,0.13") + "\n" +
                             t + nmea("PSXN,20,0,0,9,0") + "\n");
  ASSERT_EQ(log.samples.size(), 5u);
  EXPECT_TRUE(log.samples[0].has_heading());
  EXPECT_FALSE(log.samples[0].has_roll());
  EXPECT_FALSE(log.samples[0].has_pitch());
  EXPECT_FALSE(log.samples[1].has_roll());
  EXPECT_FALSE(log.samples[2].has_heading());
  EXPECT_NEAR(deg(log.samples[2].roll_rad), 0.32, 1e-12);
  EXPECT_TRUE(log.samples[3].has_heading());  // the HDT
  EXPECT_NEAR(deg(log.samples[4].roll_rad), 0.34, 1e-12);
  EXPECT_EQ(log.angles_voided, 3u);
  EXPECT_EQ(log.rejected.count("voided by quality"), 1u);
  EXPECT_EQ(log.rejected.count("quality without attitude"), 1u);  // the all-invalid one voided its only 23
  EXPECT_EQ(log.rejected.count("malformed field"), 1u);           // quality 9
}

}  // namespace
}  // namespace attcal::io
