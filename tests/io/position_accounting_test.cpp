// SPDX-License-Identifier: MIT
// The accounting invariant on damaged input: every data line is a record or a counted
// rejection, nothing throws, whatever the damage (truncation, garbage, NaN, huge values, mixed
// line ends). Randomised with a fixed seed.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "attcal/io/nmea_positions.hpp"
#include "attcal/io/position_csv.hpp"
#include "attcal/io/rtklib_pos.hpp"
#include "io/position_test_support.hpp"

namespace attcal::io {
namespace {

using testing::example_text;
using testing::lines_of;

// Damages some lines of a text (never those for which keep(line) holds) and mixes LF and CRLF.
template <typename Keep>
std::string damage(const std::string& text, unsigned seed, Keep keep) {
  std::mt19937 rng(seed);
  const std::string junk[] = {"nan", "inf", "-nan", "1e400", "1e300", "-1e308", "", "#", "\x01\xff", "9999999999999",
                              "  ", ",,,,", "$", "*", "0x1p3", "+-1", "--5", "1.2.3"};
  std::string out;
  for (int copy = 0; copy < 40; ++copy) {
    for (std::string line : lines_of(text)) {
      if (!keep(line)) {
        switch (rng() % 6) {
          case 0: line = line.substr(0, rng() % (line.size() + 1)); break;  // truncated
          case 1: {  // one field replaced by junk
            const std::size_t at = line.empty() ? 0 : rng() % line.size();
            const std::size_t len = std::min<std::size_t>(rng() % 12, line.size() - at);
            line.replace(at, len, junk[rng() % std::size(junk)]);
            break;
          }
          case 2: line.insert(rng() % (line.size() + 1), junk[rng() % std::size(junk)]); break;
          case 3: line = junk[rng() % std::size(junk)] + line; break;
          default: break;  // left intact
        }
      }
      out += line;
      out += rng() % 3 == 0 ? "\r\n" : "\n";
    }
  }
  return out + "garbage without a line end";
}

// Non-blank lines for which is_header does not hold.
template <typename IsHeader>
std::size_t count_candidates(const std::string& text, IsHeader is_header) {
  std::size_t n = 0;
  for (const std::string& line : lines_of(text)) {
    if (line.find_first_not_of(" \t\r") != std::string::npos && !is_header(line)) ++n;
  }
  return n;
}

bool rtklib_header(const std::string& line) {
  const std::size_t first = line.find_first_not_of(" \t\r");
  return first != std::string::npos && line[first] == '%';
}

TEST(PositionAccounting, RtklibPosUnderDamage) {
  for (const char* name : {"rtklib_pos_llh_gpst.txt", "rtklib_pos_xyz.txt", "rtklib_pos_enu.txt",
                           "rtklib_pos_llh_weektow.txt", "rtklib_pos_llh_matlab_zero_std.txt"}) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
      const std::string text = damage(example_text(name), seed, rtklib_header);
      const PositionLog log = parse_rtklib_pos(text, name);
      EXPECT_ALL_LINES_ACCOUNTED_FOR(log);
      EXPECT_EQ(log.data_lines, count_candidates(text, rtklib_header)) << name << " seed " << seed;
      EXPECT_GT(log.records.size(), 0u) << name;
      EXPECT_GT(log.rejected.total(), 0u) << name;
      for (const PositionRecord& r : log.records) {
        ASSERT_TRUE(r.ecef_m.allFinite() && r.cov_ecef_m2.allFinite()) << name << " line " << r.line;
        ASSERT_GE(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(r.cov_ecef_m2).eigenvalues().minCoeff(), 0.9e-6)
            << name << " line " << r.line;
      }
    }
  }
}

TEST(PositionAccounting, RejectionReasonsOfRtklibPos) {
  const std::string header =
      "%  GPST                  latitude(deg) longitude(deg)  height(m)   Q  ns   sdn(m)   sde(m)   sdu(m)  sdne(m)  "
      "sdeu(m)  sdun(m) age(s)  ratio\n";
  const std::string good = "2020/12/24 21:28:42.000 40.1 -105.1 1578.8 2 11 1.4 1.3 2.9 -0.4 0.9 -1.1 0.00 0.0\n";
  const std::string text = "2020/12/24 21:28:41.000 40.1 -105.1 1578.8 2 11 1.4 1.3 2.9 -0.4 0.9 -1.1 0.00 0.0\n" +
                           header + good +
                           "2020/12/24 21:28:43.000 40.1 -105.1 1578.8 2 11 1.4 1.3 2.9 -0.4 0.9 -1.1 0.00\n" +
                           "2020/12/24 21:28:44.000 40.1 -105.1 1578.8 2 11 1.4 1.3 2.9 -0.4 0.9 -1.1 0.00 0.0 7\n" +
                           "2020/12/24 21:28:45.000 40.1 -105.1 15x8.8 2 11 1.4 1.3 2.9 -0.4 0.9 -1.1 0.00 0.0\n" +
                           "2020/12/24 21:28:46.000 90.1 -105.1 1578.8 2 11 1.4 1.3 2.9 -0.4 0.9 -1.1 0.00 0.0\n" +
                           "2020/12/24 21:28:47.000 40.1 -185.1 1578.8 2 11 1.4 1.3 2.9 -0.4 0.9 -1.1 0.00 0.0\n" +
                           "2020/12/24 21:28:48.000 40.1 -105.1 1578.8 0 11 1.4 1.3 2.9 -0.4 0.9 -1.1 0.00 0.0\n" +
                           "2020/12/24 21:28:49.000 40.1 -105.1 1578.8 8 11 1.4 1.3 2.9 -0.4 0.9 -1.1 0.00 0.0\n" +
                           "2020/13/24 21:28:50.000 40.1 -105.1 1578.8 2 11 1.4 1.3 2.9 -0.4 0.9 -1.1 0.00 0.0\n" +
                           "2020/02/30 21:28:51.000 40.1 -105.1 1578.8 2 11 1.4 1.3 2.9 -0.4 0.9 -1.1 0.00 0.0\n" +
                           "2020/12/24 21:61:52.000 40.1 -105.1 1578.8 2 11 1.4 1.3 2.9 -0.4 0.9 -1.1 0.00 0.0\n" +
                           "3001 1.000 40.1 -105.1 1578.8 2 11 1.4 1.3 2.9 -0.4 0.9 -1.1 0.00 0.0\n" +
                           "2137 604800.000 40.1 -105.1 1578.8 2 11 1.4 1.3 2.9 -0.4 0.9 -1.1 0.00 0.0\n" +
                           "2020/12/24 21:28:53.000 40.1 -105.1 1e7 2 11 1.4 1.3 2.9 -0.4 0.9 -1.1 0.00 0.0\n" +
                           "2020/12/24 21:28:54.000 40.1 -105.1 1578.8 2 11 1e200 1.3 2.9 -0.4 0.9 -1.1 0.00 0.0\n" +
                           "2020/12/24 21:28:55.000 40.1 -105.1 1578.8 2 -1 1.4 1.3 2.9 -0.4 0.9 -1.1 0.00 0.0\n" +
                           "2020/12/24 21:28:56.000 nan -105.1 1578.8 2 11 1.4 1.3 2.9 -0.4 0.9 -1.1 0.00 0.0\n";
  const PositionLog log = parse_rtklib_pos(text, "reasons.pos");
  EXPECT_ALL_LINES_ACCOUNTED_FOR(log);
  EXPECT_EQ(log.records.size(), 1u);
  EXPECT_EQ(log.rejected.count("data before the column-label line"), 1u);
  EXPECT_EQ(log.rejected.count("wrong column count"), 2u);
  EXPECT_EQ(log.rejected.count("unparsable number"), 2u);
  EXPECT_EQ(log.rejected.count("latitude out of range"), 1u);
  EXPECT_EQ(log.rejected.count("longitude out of range"), 1u);
  EXPECT_EQ(log.rejected.count("quality out of range"), 2u);
  EXPECT_EQ(log.rejected.count("bad time"), 5u);
  EXPECT_EQ(log.rejected.count("position out of range"), 1u);
  EXPECT_EQ(log.rejected.count("covariance out of range"), 1u);
  EXPECT_EQ(log.rejected.count("bad satellite count"), 1u);
  EXPECT_EQ(log.rejected.reasons().at("wrong column count").examples, (std::vector<std::size_t>{4, 5}));
}

bool nmea_never_header(const std::string&) { return false; }

TEST(PositionAccounting, NmeaUnderDamage) {
  std::string epochs = "$GPZDA,172809.456,12,07,1996,00,00*57\n";
  for (const std::string& gga : lines_of(example_text("gga.txt"))) epochs += gga + "\n";
  for (const std::string& gst : lines_of(example_text("gst.txt"))) epochs += gst + "\n";
  epochs += "$GPGGA,220932.45,2207.733438,N,16242.262661,W,2,09,1.1,7.25,M,4.62,M,1.2,0001*6A\n"
            "$GPGST,220932.45,0.49,0.206,0.193,32,0.202,0.197,0.439*42\n";
  for (unsigned seed = 1; seed <= 10; ++seed) {
    const std::string text = damage(epochs, seed, [](const std::string& l) { return l.find("ZDA") != std::string::npos; });
    const PositionLog log = parse_nmea_positions(text, "damaged.nmea");
    EXPECT_ALL_LINES_ACCOUNTED_FOR(log);
    EXPECT_EQ(log.data_lines + log.auxiliary_lines, count_candidates(text, nmea_never_header)) << "seed " << seed;
    EXPECT_GT(log.records.size(), 0u);
  }
}

bool csv_header_or_comment(const std::string& line) {
  return line.starts_with("time_gpst") || line.starts_with("#");
}

TEST(PositionAccounting, CsvUnderDamage) {
  const std::string rows =
      "time_gpst,lat_deg,lon_deg,height_m,sd_e_m,sd_n_m,sd_u_m,quality,satellites\n"
      "2024-06-24T08:20:00.000,35.134699011,136.977575483,104.8619,0.0024,0.0030,0.0069,fixed,42\n"
      "2024-06-24T08:20:01.000,35.134699008,136.977575479,104.8634,0.0024,0.0030,0.0069,float,41\n"
      "2024-06-24T08:20:02.000,35.134699008,136.977575479,104.8634,0,0,0,1,41\n";
  for (unsigned seed = 1; seed <= 10; ++seed) {
    std::string text = damage(rows, seed, csv_header_or_comment);
    // Only the first header line is a header; the later copies are data lines.
    const std::size_t later_headers = 39;
    const PositionLog log = parse_position_csv(text, "damaged.csv");
    EXPECT_ALL_LINES_ACCOUNTED_FOR(log);
    EXPECT_EQ(log.data_lines, count_candidates(text, csv_header_or_comment) + later_headers) << "seed " << seed;
    EXPECT_GT(log.records.size(), 0u);
  }
}

}  // namespace
}  // namespace attcal::io
