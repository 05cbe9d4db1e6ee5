// SPDX-License-Identifier: MIT
// The logger's clock against the logged ZDA and RMC times: consistent offsets measured, a GPS
// week-number rollover, a date a day off and a plain disagreement told apart, every line
// accounted for; on the real logs, the numbers of ../shared/data/sensor-real/README.md.
#include "attcal/io/logger_clock.hpp"

#include <gtest/gtest.h>

#include "sensor_test_support.hpp"

namespace attcal::io {
namespace {

using testing::nmea;
using testing::real_log;

std::size_t accounted(const LoggerClockCheck& c) { return c.lines_compared + c.rejected.total(); }

TEST(LoggerClock, TellsTheLiesApart) {
  const std::string text =
      "2014-08-01T00:00:00.124Z " + nmea("GPZDA,000000.00,01,08,2014,00,00") + "\n" +   // 1: +0.124 s
      "2014-08-01T00:00:01.110Z " + nmea("GPZDA,000001.00,01,08,2014,00,00") + "\n" +   // 2: +0.110 s
      "2014-08-01T00:00:02.130Z " + nmea("GPZDA,000002.00,01,08,2014,00,00") + "\n" +   // 3: +0.130 s
      "2014-08-01T00:00:03.124Z " + nmea("GPZDA,000003.00,16,12,1994,00,00") + "\n" +   // 4: 1024 weeks
      "2014-08-01T00:00:04.124Z " + nmea("GPZDA,000004.00,02,05,1975,00,00") + "\n" +   // 5: 2 x 1024 weeks
      "2014-08-01T00:00:05.300Z " + nmea("GPZDA,000005.00,31,07,2014,00,00") + "\n" +   // 6: a day early
      "2014-08-01T00:00:06.300Z " + nmea("GPZDA,000006.00,02,08,2014,00,00") + "\n" +   // 7: a day late
      "2014-08-01T00:00:07.000Z " + nmea("GPZDA,000037.00,01,08,2014,00,00") + "\n" +   // 8: 30 s behind the logger
      "2014-08-01T00:00:08.305Z " + nmea("GPRMC,000007.226,A,2200.1091,S,01756.3580,W,009.7,220.2,010814,,") +
      "\n" +                                                                              // 9: +1.079 s
      "2014-08-01T00:00:09.305Z " + nmea("GPRMC,000008.226,A,2200.1091,S,01756.3580,W,009.7,220.2,161294,,") +
      "\n" +                                                                              // 10: 1024 weeks
      nmea("GPZDA,000010.00,01,08,2014,00,00") + "\n" +                                   // 11: no tag
      "2014-08-01T00:00:11.000Z " + nmea("GPGGA,000010.00,2200.1091,S,01756.3580,W,1,06,1.3,33.6,M,-2.6,M,,") +
      "\n" +                                                                              // 12: not ZDA/RMC
      "2014-08-01T00:00:12.000Z " + nmea("GPZDA,000011.00,31,06,2014,00,00") + "\n" +   // 13: no 31 June
      "2014-08-01T00:00:13.000Z $GPZDA,000012.00,01,08,2014,00,00*00\n" +                 // 14: bad checksum
      "\n" +                                                                              // 15: blank
      "2014-08-01T00:00:14.316Z $GPZDA,000014,01,08,2014,7\n";                            // 16: no checksum, +0.316
  const LoggerClockCheck c = check_logger_clock(text, "t.log", TimeScale::utc);
  EXPECT_EQ(c.lines_read, 16u);
  EXPECT_EQ(accounted(c), 16u);
  EXPECT_EQ(c.lines_compared, 11u);
  EXPECT_EQ(c.rejected.count("no time tag"), 1u);
  EXPECT_EQ(c.rejected.count("not a ZDA or RMC sentence"), 1u);
  EXPECT_EQ(c.rejected.count("bad ZDA"), 1u);
  EXPECT_EQ(c.rejected.count("bad checksum"), 1u);
  EXPECT_EQ(c.rejected.count("blank line"), 1u);

  ASSERT_EQ(c.sentences.size(), 2u);
  const ClockSentences& zda = c.sentences[0];
  EXPECT_EQ(zda.type, "ZDA");
  EXPECT_EQ(zda.compared, 9u);
  EXPECT_EQ(zda.consistent, 4u);  // lines 1, 2, 3, 16
  EXPECT_NEAR(zda.median_s, 0.5 * (0.124 + 0.130), 1e-9);
  EXPECT_NEAR(zda.min_s, 0.110, 1e-9);
  EXPECT_NEAR(zda.max_s, 0.316, 1e-9);
  const ClockSentences& rmc = c.sentences[1];
  EXPECT_EQ(rmc.compared, 2u);
  EXPECT_EQ(rmc.consistent, 1u);
  EXPECT_NEAR(rmc.median_s, 1.079, 1e-9);

  EXPECT_EQ(c.untrusted.count("ZDA: 1024 weeks early (GPS week-number rollover)"), 1u);
  // 1975-05-02 is 2048 weeks (14 336 days) before 2014-08-01.
  EXPECT_EQ(c.untrusted.count("ZDA: 2 x 1024 weeks early (GPS week-number rollover)"), 1u);
  EXPECT_EQ(c.untrusted.count("ZDA: date 1 day early"), 1u);
  EXPECT_EQ(c.untrusted.count("ZDA: date 1 day late"), 1u);
  EXPECT_EQ(c.untrusted.count("ZDA: disagrees with the logger by more than 5 s"), 1u);
  EXPECT_EQ(c.untrusted.count("RMC: 1024 weeks early (GPS week-number rollover)"), 1u);
  EXPECT_EQ(c.untrusted.total(), 6u);
  EXPECT_EQ(c.untrusted.reasons().at("ZDA: date 1 day early").examples, std::vector<std::size_t>{6});
}

TEST(LoggerClock, TagsOnGpsTimeAreTakenToUtc) {
  // A logger keeping GPST (18 s ahead of UTC in 2019) and a receiver's ZDA on UTC, 0.1 s apart.
  const std::string text = "2019-04-07T00:00:18.100Z " + nmea("GPZDA,000000.00,07,04,2019,00,00") + "\n" +
                           // The second rollover: week 2048 shown as week 0, 1980-01-06.
                           "2019-04-07T00:00:19.100Z " + nmea("GPZDA,000001.00,06,01,1980,00,00") + "\n";
  const LoggerClockCheck gpst = check_logger_clock(text, "t.log", TimeScale::gpst);
  ASSERT_EQ(gpst.sentences.size(), 1u);
  EXPECT_EQ(gpst.sentences[0].consistent, 1u);
  EXPECT_NEAR(gpst.sentences[0].median_s, 0.1, 1e-9);
  EXPECT_EQ(gpst.untrusted.count("ZDA: 2 x 1024 weeks early (GPS week-number rollover)"), 1u);
  // Read as UTC, the same tags are 18.1 s ahead: not the receiver's time.
  const LoggerClockCheck utc = check_logger_clock(text, "t.log", TimeScale::utc);
  EXPECT_EQ(utc.sentences[0].consistent, 0u);
  // 18.1 s beyond 2 x 1024 weeks is outside the 5 s tolerance as well.
  EXPECT_EQ(utc.untrusted.count("ZDA: disagrees with the logger by more than 5 s"), 2u);
  EXPECT_EQ(utc.untrusted.total(), 2u);
}

TEST(LoggerClockReal, TrimbleDatesAre1024WeeksEarly) {
  // README: ZDA says 16,12,1994 and RMC 151294/161294 while the logger says 2014-08-01.
  const LoggerClockCheck c = read_logger_clock(real_log("nbp1406-palmer/NBP1406_PCOD-2014-08-01"), TimeScale::utc);
  EXPECT_EQ(c.lines_read, 5000u);
  EXPECT_EQ(accounted(c), 5000u);
  EXPECT_EQ(c.rejected.count("not a ZDA or RMC sentence"), 3000u);  // GGA, GLL, VTG
  EXPECT_EQ(c.lines_compared, 2000u);
  EXPECT_EQ(c.untrusted.count("ZDA: 1024 weeks early (GPS week-number rollover)"), 1000u);
  EXPECT_EQ(c.untrusted.count("RMC: 1024 weeks early (GPS week-number rollover)"), 1000u);
  EXPECT_EQ(c.untrusted.total(), 2000u);
  for (const ClockSentences& s : c.sentences) EXPECT_EQ(s.consistent, 0u) << s.type;
}

TEST(LoggerClockReal, CNavMidnightZdaCarriesYesterday) {
  // README: three ZDA for 000000.00 within 0.31 s, the middle one dated 05,12,2018.
  const LoggerClockCheck c = read_logger_clock(real_log("skq201822s-sikuliaq/SKQ201822S_gnss_cnav-2018-12-06"),
                                               TimeScale::utc);
  EXPECT_EQ(c.lines_read, 5000u);
  EXPECT_EQ(accounted(c), 5000u);
  EXPECT_EQ(c.untrusted.total(), 1u);
  ASSERT_EQ(c.untrusted.count("ZDA: date 1 day early"), 1u);
  EXPECT_EQ(c.untrusted.reasons().at("ZDA: date 1 day early").examples, std::vector<std::size_t>{5});
  ASSERT_EQ(c.sentences.size(), 2u);
  EXPECT_EQ(c.sentences[0].compared, 717u);
  EXPECT_EQ(c.sentences[0].consistent, 716u);
  EXPECT_EQ(c.sentences[1].compared, 714u);
  EXPECT_EQ(c.sentences[1].consistent, 714u);
}

struct Lateness {
  const char* path;
  double zda_min_s, zda_max_s;  // README, measured: logger stamp minus ZDA time
  double resolution_s;          // the README's last digit
  std::size_t zda;
};

class LoggerClockLateness : public ::testing::TestWithParam<Lateness> {};

TEST_P(LoggerClockLateness, MatchesTheMeasuredNumbers) {
  const Lateness& p = GetParam();
  const LoggerClockCheck c = read_logger_clock(real_log(p.path), TimeScale::utc);
  EXPECT_EQ(accounted(c), c.lines_read);
  EXPECT_EQ(c.untrusted.total(), 0u);
  ASSERT_FALSE(c.sentences.empty());
  const ClockSentences& zda = c.sentences[0];
  ASSERT_EQ(zda.type, "ZDA");
  EXPECT_EQ(zda.consistent, p.zda);
  EXPECT_NEAR(zda.min_s, p.zda_min_s, 0.5 * p.resolution_s);
  EXPECT_NEAR(zda.max_s, p.zda_max_s, 0.5 * p.resolution_s);
}

INSTANTIATE_TEST_SUITE_P(
    Readme, LoggerClockLateness,
    ::testing::Values(Lateness{"nbp1406-palmer/NBP1406_seap-2014-08-01", 0.110, 0.123, 0.001, 715},
                      Lateness{"nbp1406-palmer/NBP1406_s330-2014-08-01", 0.115, 0.116, 0.001, 625},
                      Lateness{"nbp1406-palmer/NBP1406_gp02-2014-08-01", 0.29, 0.32, 0.01, 1667},
                      Lateness{"skq201822s-sikuliaq/SKQ201822S_ins_seapath_position-2018-12-06", 0.034, 0.036, 0.001,
                               500}));

}  // namespace
}  // namespace attcal::io
