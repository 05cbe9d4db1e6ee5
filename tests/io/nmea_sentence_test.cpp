// SPDX-License-Identifier: MIT
#include "attcal/io/nmea_sentence.hpp"

#include <gtest/gtest.h>

namespace attcal::io {
namespace {

TEST(NmeaSentence, FramesFieldsAndIgnoresTalker) {
  NmeaSentence s;
  ASSERT_EQ(NmeaSentence::parse("$GPGGA,172814.0,3723.46587704,N,12202.26957864,W,2,6,1.2,18.893,M,-25.669,M,2.0,0031*4F\r\n", s),
            NmeaFrameError::none);
  EXPECT_EQ(s.address(), "GPGGA");
  EXPECT_EQ(s.type(), "GGA");
  EXPECT_EQ(s.size(), 15u);
  EXPECT_EQ(s.field(14), "0031");
  EXPECT_TRUE(s.checksum_present());
  EXPECT_EQ(s.field(99), "");
}

TEST(NmeaSentence, ProprietaryTypeIsTheWholeAddress) {
  NmeaSentence s;
  ASSERT_EQ(NmeaSentence::parse("$PSXN,23,0.58,-1.09,218.83,0.78*1F", s), NmeaFrameError::none);
  EXPECT_EQ(s.type(), "PSXN");
}

TEST(NmeaSentence, AcceptsLowerCaseChecksumAndKeepsEmptyFields) {
  NmeaSentence s;
  EXPECT_EQ(NmeaSentence::parse("$HEHDT,218.19,T*1c", s), NmeaFrameError::none);
  ASSERT_EQ(NmeaSentence::parse("$GPGGA,,,,,,0,00,20.0,,,,,,*7A", s), NmeaFrameError::none);
  EXPECT_EQ(s.size(), 15u);
  EXPECT_EQ(s.field(1), "");
}

TEST(NmeaSentence, RejectsPublishedWrongChecksums) {
  NmeaSentence s;
  EXPECT_EQ(NmeaSentence::parse("$GPZDA,172809.456,12,07,1996,00,00*45", s), NmeaFrameError::bad_checksum);
  EXPECT_EQ(NmeaSentence::parse("$GNGST,114319.60,5.2,0.4,0.3,62.5,0.3,0.4,1.1*68", s), NmeaFrameError::bad_checksum);
  EXPECT_EQ(NmeaSentence::parse("$GPZDA,172809.456,12,07,1996,00,00*5", s), NmeaFrameError::bad_checksum_format);
  EXPECT_EQ(NmeaSentence::parse("GPZDA,172809.456", s), NmeaFrameError::no_dollar);
}

TEST(NmeaSentence, UncheckedSentenceIsAcceptedAndMarked) {
  NmeaSentence s;
  ASSERT_EQ(NmeaSentence::parse("$HEHDT,218.19,T", s), NmeaFrameError::none);
  EXPECT_FALSE(s.checksum_present());
}

TEST(NmeaFields, Numbers) {
  EXPECT_DOUBLE_EQ(*parse_nmea_number("+0.31"), 0.31);
  EXPECT_DOUBLE_EQ(*parse_nmea_number("-000.83"), -0.83);
  EXPECT_FALSE(parse_nmea_number(""));
  EXPECT_FALSE(parse_nmea_number("1.2.3"));
  EXPECT_FALSE(parse_nmea_number("-"));
  EXPECT_FALSE(parse_nmea_number("nan"));
}

TEST(NmeaFields, TimeOfDay) {
  EXPECT_DOUBLE_EQ(*parse_nmea_time_of_day("172814.0"), 17 * 3600 + 28 * 60 + 14.0);
  EXPECT_DOUBLE_EQ(*parse_nmea_time_of_day("000000.16"), 0.16);
  EXPECT_FALSE(parse_nmea_time_of_day("246000"));
  EXPECT_FALSE(parse_nmea_time_of_day("17281"));
  // Seconds are two digits (found by fuzzing: "08030027", a $PHINF status word, read as 08:03:27).
  EXPECT_FALSE(parse_nmea_time_of_day("08030027"));
  EXPECT_FALSE(parse_nmea_time_of_day("1728145"));
  EXPECT_FALSE(parse_nmea_time_of_day("120005e1"));
  EXPECT_FALSE(parse_nmea_time_of_day("172814.0.1"));
  EXPECT_DOUBLE_EQ(*parse_nmea_time_of_day("235960.5"), 86400.5);  // a leap second
}

TEST(NmeaFields, LatitudeLongitude) {
  EXPECT_NEAR(*parse_nmea_latitude("3723.46587704", "N"), 37.0 + 23.46587704 / 60.0, 1e-12);
  EXPECT_NEAR(*parse_nmea_latitude("2200.110899", "S"), -(22.0 + 0.110899 / 60.0), 1e-12);
  EXPECT_NEAR(*parse_nmea_longitude("01756.359432", "W"), -(17.0 + 56.359432 / 60.0), 1e-12);
  EXPECT_FALSE(parse_nmea_latitude("9100.0", "N"));
  EXPECT_FALSE(parse_nmea_latitude("3723.4", "X"));
  EXPECT_FALSE(parse_nmea_longitude("3723.4", "E"));  // two degree digits for a longitude
  // Signs inside the digits (found by fuzzing: "-307" was read as -3 deg + 7 min, 2.88 deg S
  // for a field marked N).
  EXPECT_FALSE(parse_nmea_latitude("-307", "N"));
  EXPECT_FALSE(parse_nmea_latitude("37-3.4", "N"));
  EXPECT_FALSE(parse_nmea_latitude("37+3.4", "N"));
  EXPECT_FALSE(parse_nmea_longitude("-1756.3", "W"));
  EXPECT_FALSE(parse_nmea_longitude("01756.-3", "W"));
}

}  // namespace
}  // namespace attcal::io
