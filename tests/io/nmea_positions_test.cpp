// SPDX-License-Identifier: MIT
// NMEA GGA + GST (+ ZDA) reader against the FORMATS.md §3 vectors. Pairs that come from one
// source (Trimble's 172814.0, NCEI's 220932.45, OpenRVDAS's s330 ZDA + GGA) are read as they
// are; the other vectors get a companion sentence built here with its checksum.
#include "attcal/io/nmea_positions.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/time/leap_seconds.hpp"
#include "io/position_test_support.hpp"

namespace attcal::io {
namespace {

using testing::enu_covariance;
using testing::example_text;
using testing::lines_of;
using testing::reference_ecef;

constexpr double kPositionTolM = 1e-4;

// "$" + body + "*hh" with the XOR checksum computed here.
std::string sentence(const std::string& body) {
  unsigned x = 0;
  for (char c : body) x ^= static_cast<unsigned char>(c);
  char cs[8];
  std::snprintf(cs, sizeof cs, "*%02X", x);
  return "$" + body + cs;
}

std::string example_line(const std::string& file, std::size_t index) { return lines_of(example_text(file)).at(index); }

// A GST for time of day `hhmmss` with 1 cm horizontal, 2 cm vertical sds.
std::string companion_gst(const std::string& hhmmss) {
  return sentence("GPGST," + hhmmss + ",0.01,0.010,0.010,0.0,0.010,0.010,0.020");
}

// A GGA at a fixed position for time of day `hhmmss`, quality q.
std::string companion_gga(const std::string& hhmmss, int q = 4) {
  return sentence("GPGGA," + hhmmss + ",3723.46587704,N,12202.26957864,W," + std::to_string(q) +
                  ",12,1.0,18.893,M,-25.669,M,,");
}

PositionReadOptions dated(int y, int m, int d) {
  PositionReadOptions o;
  o.has_date = true;
  o.year = y;
  o.month = m;
  o.day = d;
  return o;
}

struct GgaVector {
  std::size_t index;
  const char* time;
  double lat_deg, lon_deg, height_m;
  PositionQuality quality;
  int satellites;
};

TEST(NmeaPositions, GgaExamples) {
  const GgaVector vectors[] = {
      {0, "172814.0", 37 + 23.46587704 / 60, -(122 + 2.26957864 / 60), 18.893 - 25.669, PositionQuality::dgps, 6},
      {1, "000000.16", -(22 + 0.110899 / 60), -(17 + 56.359432 / 60), -2.76 + 4.67, PositionQuality::single, 12},
      {2, "000000.70", -(22 + 0.112071 / 60), -(17 + 56.360200 / 60), 1.04, PositionQuality::single, 10},
      {3, "220932.45", 22 + 7.733438 / 60, -(162 + 42.262661 / 60), 7.25 + 4.62, PositionQuality::dgps, 9},
      {4, "203415.000", 63 + 25.6138 / 60, 10 + 21.4290 / 60, 72.5 + 41.5, PositionQuality::single, 8},
  };
  for (const GgaVector& v : vectors) {
    const std::string text = example_line("gga.txt", v.index) + "\r\n" + companion_gst(v.time) + "\r\n";
    const PositionLog log = parse_nmea_positions(text, "gga.nmea", dated(2020, 1, 1));
    EXPECT_ALL_LINES_ACCOUNTED_FOR(log);
    ASSERT_EQ(log.records.size(), 1u) << v.time;
    EXPECT_EQ(log.auxiliary_lines, 1u);
    const PositionRecord& r = log.records[0];
    EXPECT_LT((r.ecef_m - reference_ecef(v.lat_deg, v.lon_deg, v.height_m)).norm(), kPositionTolM) << v.time;
    EXPECT_EQ(r.quality, v.quality) << v.time;
    EXPECT_EQ(r.satellites, v.satellites) << v.time;
    EXPECT_EQ(r.line, 1u);
    testing::expect_geodetic_kept(r, v.lat_deg, v.lon_deg, v.height_m);
    // An empty geoid separation (vector 2) leaves the height above the geoid, and says so.
    EXPECT_EQ(log.heights_above_geoid, v.index == 2) << v.time;
  }
  // The invalid fix (quality 0, empty position).
  const PositionLog invalid = parse_nmea_positions(example_line("gga.txt", 5), "gga.nmea", dated(2020, 1, 1));
  EXPECT_EQ(invalid.rejected.count("invalid fix"), 1u);
  EXPECT_ALL_LINES_ACCOUNTED_FOR(invalid);
}

TEST(NmeaPositions, PublishedPairsWithTheirEllipse) {
  // Trimble's GGA and GST of 172814.0, and NCEI's of 220932.45.
  const std::string text = example_line("gga.txt", 0) + "\n" + example_line("gst.txt", 0) + "\n" +
                           example_line("gga.txt", 3) + "\n" + example_line("gst.txt", 1) + "\n";
  const PositionLog log = parse_nmea_positions(text, "pairs.nmea", dated(2020, 1, 1));
  EXPECT_ALL_LINES_ACCOUNTED_FOR(log);
  ASSERT_EQ(log.records.size(), 2u);
  EXPECT_EQ(log.auxiliary_lines, 2u);
  struct Ellipse {
    double major, minor, orientation_deg, sd_alt, lat, lon;
  };
  const Ellipse ellipses[] = {{0.023, 0.020, 273.6, 0.031, 37 + 23.46587704 / 60, -(122 + 2.26957864 / 60)},
                              {0.206, 0.193, 32.0, 0.439, 22 + 7.733438 / 60, -(162 + 42.262661 / 60)}};
  for (std::size_t i = 0; i < 2; ++i) {
    const Ellipse& e = ellipses[i];
    const Eigen::Matrix3d enu = enu_covariance(log.records[i].cov_ecef_m2, e.lat, e.lon);
    const double t = deg_to_rad(e.orientation_deg);
    // The variance along the semi-major azimuth is major^2, across it minor^2, vertical sd_alt^2.
    const Eigen::Vector3d along(std::sin(t), std::cos(t), 0.0), across(std::cos(t), -std::sin(t), 0.0);
    EXPECT_NEAR(along.dot(enu * along), e.major * e.major, 1e-12);
    EXPECT_NEAR(across.dot(enu * across), e.minor * e.minor, 1e-12);
    EXPECT_NEAR(along.dot(enu * across), 0.0, 1e-12);
    EXPECT_NEAR(enu(2, 2), e.sd_alt * e.sd_alt, 1e-12);
    EXPECT_NEAR(enu(0, 2), 0.0, 1e-12);
  }
  // NCEI's ellipse reproduces its own printed sd_lat 0.202 and sd_lon 0.197 (3 decimals).
  const Eigen::Matrix3d ncei = enu_covariance(log.records[1].cov_ecef_m2, ellipses[1].lat, ellipses[1].lon);
  EXPECT_NEAR(std::sqrt(ncei(1, 1)), 0.202, 0.001);
  EXPECT_NEAR(std::sqrt(ncei(0, 0)), 0.197, 0.001);
}

TEST(NmeaPositions, GstExamples) {
  // Vector 3 (NOAA, 294.98 deg) is self-consistent too: sd_lat 0.44, sd_lon 0.55 (2 decimals).
  {
    const PositionLog log = parse_nmea_positions(companion_gga("060000.00") + "\n" + example_line("gst.txt", 2),
                                                 "gst.nmea", dated(2020, 1, 1));
    ASSERT_EQ(log.records.size(), 1u);
    const Eigen::Matrix3d enu = enu_covariance(log.records[0].cov_ecef_m2, 37 + 23.46587704 / 60, -(122 + 2.26957864 / 60));
    EXPECT_NEAR(std::sqrt(enu(1, 1)), 0.44, 0.006);
    EXPECT_NEAR(std::sqrt(enu(0, 0)), 0.55, 0.006);
    EXPECT_NEAR(enu(2, 2), 1.34 * 1.34, 1e-12);
  }
  // Vector 4: empty RMS (SBG) is fine; vector 5: empty ellipse (u-blox) -> sd_lat, sd_lon.
  {
    const PositionLog log = parse_nmea_positions(companion_gga("172814.00") + "\n" + example_line("gst.txt", 3) + "\n" +
                                                     companion_gga("082356.00") + "\n" + example_line("gst.txt", 4),
                                                 "gst.nmea", dated(2020, 1, 1));
    EXPECT_ALL_LINES_ACCOUNTED_FOR(log);
    ASSERT_EQ(log.records.size(), 2u);
    const Eigen::Matrix3d enu = enu_covariance(log.records[1].cov_ecef_m2, 37 + 23.46587704 / 60, -(122 + 2.26957864 / 60));
    EXPECT_NEAR(enu(0, 0), 1.3 * 1.3, 1e-12);  // sd_lon
    EXPECT_NEAR(enu(1, 1), 1.7 * 1.7, 1e-12);  // sd_lat
    EXPECT_NEAR(enu(2, 2), 2.2 * 2.2, 1e-12);
    EXPECT_NEAR(enu(0, 1), 0.0, 1e-12);
  }
  // Vector 6: published with a wrong checksum: rejected and counted, and its fix has no GST.
  {
    const PositionLog log = parse_nmea_positions(companion_gga("114319.60") + "\n" + example_line("gst.txt", 5),
                                                 "gst.nmea", dated(2020, 1, 1));
    EXPECT_ALL_LINES_ACCOUNTED_FOR(log);
    EXPECT_EQ(log.records.size(), 0u);
    EXPECT_EQ(log.rejected.count("bad checksum"), 1u);
    EXPECT_EQ(log.rejected.count("no GST for this fix"), 1u);
    EXPECT_EQ(log.rejected.reasons().at("bad checksum").examples, std::vector<std::size_t>{2});
  }
}

TEST(NmeaPositions, ZdaGivesTheDateAndUtcBecomesGpst) {
  // go-nmea's ZDA 1996-07-12 17:28:09.456 before Trimble's 172814.0: GPST - UTC was 11 s.
  const std::string text = example_line("zda.txt", 0) + "\n" + example_line("gga.txt", 0) + "\n" + example_line("gst.txt", 0);
  const PositionLog log = parse_nmea_positions(text, "zda.nmea");
  ASSERT_EQ(log.records.size(), 1u);
  EXPECT_EQ(log.auxiliary_lines, 2u);
  EXPECT_EQ(log.records[0].time.scale(), TimeScale::gpst);
  EXPECT_EQ(format_iso(log.records[0].time), "1996-07-12T17:28:25.000");

  // OpenRVDAS s330 lines 1-2: $INZDA 000000.17 2014-08-01 (empty zone fields), $INGGA 000000.16.
  const std::string s330 = example_line("zda.txt", 2) + "\n" + example_line("gga.txt", 1) + "\n" + companion_gst("000000.16");
  const PositionLog rvdas = parse_nmea_positions(s330, "s330.nmea");
  ASSERT_EQ(rvdas.records.size(), 1u);
  EXPECT_EQ(format_iso(rvdas.records[0].time), "2014-08-01T00:00:16.160");  // GPST - UTC = 16 s in 2014

  // Every ZDA vector: four valid (one with an extra trailing field), one with a wrong checksum.
  const PositionLog zdas = parse_nmea_positions(example_text("zda.txt"), "zda.nmea");
  EXPECT_EQ(zdas.auxiliary_lines, 4u);
  EXPECT_EQ(zdas.rejected.count("bad checksum"), 1u);
  EXPECT_EQ(zdas.data_lines, 1u);
  EXPECT_ALL_LINES_ACCOUNTED_FOR(zdas);
}

TEST(NmeaPositions, LatestZdaAppliesAndEarlierFixesAreDatedFromTheFirst) {
  const std::string text = companion_gga("235959.00") + "\n" + companion_gst("235959.00") + "\n" +
                           sentence("GPZDA,000000.50,02,01,2020,00,00") + "\n" + companion_gga("000001.00") + "\n" +
                           companion_gst("000001.00") + "\n" + sentence("GPZDA,120000.00,10,03,2021,,") + "\n" +
                           companion_gga("120001.00") + "\n" + companion_gst("120001.00") + "\n";
  const PositionLog log = parse_nmea_positions(text, "days.nmea", dated(1999, 1, 1));  // the ZDAs win
  ASSERT_EQ(log.records.size(), 3u);
  EXPECT_EQ(format_iso(to_utc(log.records[0].time)), "2020-01-01T23:59:59.000");
  EXPECT_EQ(format_iso(to_utc(log.records[1].time)), "2020-01-02T00:00:01.000");
  EXPECT_EQ(format_iso(to_utc(log.records[2].time)), "2021-03-10T12:00:01.000");
}

TEST(NmeaPositions, MidnightRolloverWithTheGivenDate) {
  const std::string text = companion_gga("235959.50") + "\n" + companion_gst("235959.50") + "\n" +
                           companion_gga("000000.50") + "\n" + companion_gst("000000.50") + "\n" +
                           companion_gga("000000.40") + "\n" + companion_gst("000000.40") + "\n";
  const PositionLog log = parse_nmea_positions(text, "midnight.nmea", dated(2016, 12, 31));
  ASSERT_EQ(log.records.size(), 3u);
  EXPECT_EQ(format_iso(to_utc(log.records[0].time)), "2016-12-31T23:59:59.500");
  EXPECT_EQ(format_iso(to_utc(log.records[1].time)), "2017-01-01T00:00:00.500");
  EXPECT_EQ(format_iso(to_utc(log.records[2].time)), "2017-01-01T00:00:00.400");  // a small step back is not a day
  // Across the 2017 leap second: GPST - UTC was 17 s before, 18 s after.
  EXPECT_EQ(format_iso(log.records[0].time), "2017-01-01T00:00:16.500");
  EXPECT_EQ(format_iso(log.records[1].time), "2017-01-01T00:00:18.500");
}

TEST(NmeaPositions, NoDateIsAnInputErrorNamingTheFile) {
  const std::string text = companion_gga("120000.00") + "\n" + companion_gst("120000.00") + "\n";
  try {
    parse_nmea_positions(text, "undated.nmea");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "undated.nmea");
    EXPECT_NE(std::string(e.what()).find("undated.nmea: "), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("ZDA"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_nmea_positions(text, "bad-date.nmea", dated(2020, 2, 30)), InputError);
}

TEST(NmeaPositions, QualityMapping) {
  std::string text;
  const int qualities[] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 0};
  for (int i = 0; i < 10; ++i) {
    const std::string t = "1200" + std::to_string(10 + i) + ".00";
    text += companion_gga(t, qualities[i]) + "\n" + companion_gst(t) + "\n";
  }
  const PositionLog log = parse_nmea_positions(text, "q.nmea", dated(2020, 1, 1));
  EXPECT_ALL_LINES_ACCOUNTED_FOR(log);
  ASSERT_EQ(log.records.size(), 6u);
  const PositionQuality expected[] = {PositionQuality::single, PositionQuality::dgps,     PositionQuality::single,
                                      PositionQuality::fixed,  PositionQuality::floating, PositionQuality::dead_reckoning};
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(log.records[i].quality, expected[i]) << i;
  EXPECT_EQ(log.rejected.count("not a measured fix"), 2u);
  EXPECT_EQ(log.rejected.count("quality out of range"), 1u);
  EXPECT_EQ(log.rejected.count("invalid fix"), 1u);
}

TEST(NmeaPositions, GstIsTakenFromTheFixOwnEpoch) {
  // GST before its GGA is fine; a GST of the same time of day in another epoch block is not used.
  const std::string text = companion_gst("100000.00") + "\n" + companion_gga("100000.00") + "\n" +
                           companion_gga("100001.00") + "\n" + companion_gga("100002.00") + "\n" +
                           companion_gst("100001.00") + "\n";
  const PositionLog log = parse_nmea_positions(text, "order.nmea", dated(2020, 1, 1));
  EXPECT_ALL_LINES_ACCOUNTED_FOR(log);
  ASSERT_EQ(log.records.size(), 1u);
  EXPECT_EQ(log.records[0].line, 2u);
  EXPECT_EQ(log.rejected.count("no GST for this fix"), 2u);
  EXPECT_EQ(log.auxiliary_lines, 2u);  // the unused GST is still a valid auxiliary line
}

TEST(NmeaPositions, OtherSentencesAreCountedNotUsed) {
  const std::string text = example_text("gns.txt") + sentence("GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W") +
                           "\nnot nmea at all\n" + sentence("GPVTG,054.7,T,034.4,M,005.5,N,010.2,K") + "\n";
  const PositionLog log = parse_nmea_positions(text, "other.nmea");  // no fix, so no date needed
  EXPECT_ALL_LINES_ACCOUNTED_FOR(log);
  EXPECT_EQ(log.records.size(), 0u);
  EXPECT_EQ(log.rejected.count("not a GGA/GST/ZDA sentence"), 7u);
  EXPECT_EQ(log.rejected.count("not an NMEA sentence"), 1u);
}

}  // namespace
}  // namespace attcal::io
