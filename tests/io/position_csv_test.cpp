// SPDX-License-Identifier: MIT
// The position CSV (docs/formats/position-csv.md).
#include "attcal/io/position_csv.hpp"

#include <gtest/gtest.h>

#include "attcal/core/error.hpp"
#include "attcal/io/rtklib_pos.hpp"
#include "attcal/time/leap_seconds.hpp"
#include "io/position_test_support.hpp"

namespace attcal::io {
namespace {

using testing::enu_covariance;
using testing::reference_ecef;

// Throws; returns the error for inspection.
InputError csv_error(const std::string& text, const PositionReadOptions& o = {}) {
  try {
    parse_position_csv(text, "f.csv", o);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected InputError for:\n" << text;
  return InputError("none");
}

TEST(PositionCsv, LlhWithEnuSds) {
  const std::string text =
      "# antenna A1, exported\n"
      "time_gpst,lat_deg,lon_deg,height_m,sd_e_m,sd_n_m,sd_u_m,quality,satellites\n"
      "2024-06-24T08:20:00.000,35.134699011,136.977575483,104.8619,0.0024,0.0030,0.0069,fixed,42\r\n"
      "\n"
      "2024-06-24T08:20:01.000, 35.134699008 ,136.977575479,104.8634,0.0024,0.0030,0.0069,float,41\n"
      "2024-06-24T08:20:02.000,35.134699008,136.977575479,104.8634,0.0024,0.0030,0.0069,5,\n";
  const PositionLog log = parse_position_csv(text, "a1.csv");
  EXPECT_ALL_LINES_ACCOUNTED_FOR(log);
  ASSERT_EQ(log.records.size(), 3u);
  EXPECT_EQ(log.records[2].satellites, -1);  // an empty satellites field: not known
  EXPECT_EQ(log.records[2].quality, PositionQuality::single);
  const PositionRecord& r = log.records[0];
  EXPECT_EQ(r.time, Time::from_gps_week_tow(2320, 116400.0));
  EXPECT_LT((r.ecef_m - reference_ecef(35.134699011, 136.977575483, 104.8619)).norm(), 1e-4);
  testing::expect_geodetic_kept(r, 35.134699011, 136.977575483, 104.8619);
  const Eigen::Matrix3d enu = enu_covariance(r.cov_ecef_m2, 35.134699011, 136.977575483);
  EXPECT_NEAR(enu(0, 0), 0.0024 * 0.0024, 1e-15);
  EXPECT_NEAR(enu(1, 1), 0.0030 * 0.0030, 1e-15);
  EXPECT_NEAR(enu(2, 2), 0.0069 * 0.0069, 1e-15);
  EXPECT_NEAR(enu(0, 1), 0.0, 1e-15);
  EXPECT_EQ(r.quality, PositionQuality::fixed);
  EXPECT_EQ(r.satellites, 42);
  EXPECT_EQ(r.line, 3u);
  EXPECT_EQ(log.records[1].quality, PositionQuality::floating);
}

TEST(PositionCsv, XyzOnUtcWithEcefSds) {
  const std::string text =
      "x_m,y_m,z_m,time_utc,sd_x_m,sd_y_m,sd_z_m\n"
      "-3817681.3786,3562839.9780,3650158.3752,2024-06-24T08:19:42.000Z,0.0043,0.0047,0.0035\n";
  const PositionLog log = parse_position_csv("\xEF\xBB\xBF" + text, "x.csv");
  ASSERT_EQ(log.records.size(), 1u);
  EXPECT_EQ(log.records[0].time, Time::from_gps_week_tow(2320, 116400.0));  // UTC + 18 s
  EXPECT_EQ(log.records[0].ecef_m, Eigen::Vector3d(-3817681.3786, 3562839.9780, 3650158.3752));
  EXPECT_EQ(log.records[0].cov_ecef_m2,
            Eigen::Vector3d(0.0043 * 0.0043, 0.0047 * 0.0047, 0.0035 * 0.0035).asDiagonal().toDenseMatrix());
  EXPECT_EQ(log.records[0].quality, PositionQuality::fixed);  // no quality column
  EXPECT_EQ(log.records[0].satellites, -1);
  EXPECT_FALSE(log.records[0].geodetic.has_value());  // read as ECEF
}

TEST(PositionCsv, SdColumnsMayBeAbsentOnlyWithAnAssumedSigma) {
  const std::string text = "time_gpst,lat_deg,lon_deg,height_m\n2024-06-24T08:20:00,35.1,136.9,100\n";
  const InputError e = csv_error(text);
  EXPECT_EQ(e.line(), 1u);
  EXPECT_NE(e.message().find("no sd columns"), std::string::npos) << e.what();
  PositionReadOptions o;
  o.assumed_sigma_m = 0.02;
  const PositionLog log = parse_position_csv(text, "f.csv", o);
  ASSERT_EQ(log.records.size(), 1u);
  const Eigen::Matrix3d c = log.records[0].cov_ecef_m2;
  EXPECT_LT((c - 4e-4 * Eigen::Matrix3d::Identity()).norm(), 1e-15);
  testing::expect_geodetic_kept(log.records[0], 35.1, 136.9, 100.0);  // with its ECEF covariance
}

TEST(PositionCsv, HeaderErrorsAreAtTheHeaderLine) {
  const char* bad[] = {
      "time_gpst,lat_deg,lon_deg,height_m,sd_e_m,sd_n_m,sd_u_m,speed\n",            // unknown column
      "time_gpst,lat_deg,lon_deg,height_m,sd_e_m,sd_n_m,sd_u_m,lat_deg\n",          // repeated
      "time_gpst,time_utc,lat_deg,lon_deg,height_m,sd_e_m,sd_n_m,sd_u_m\n",         // two times
      "lat_deg,lon_deg,height_m,sd_e_m,sd_n_m,sd_u_m\n",                            // no time
      "time_gpst,lat_deg,lon_deg,sd_e_m,sd_n_m,sd_u_m\n",                           // incomplete group
      "time_gpst,lat_deg,lon_deg,height_m,x_m,y_m,z_m,sd_e_m,sd_n_m,sd_u_m\n",      // two positions
      "time_gpst,x_m,y_m,z_m,sd_e_m,sd_n_m,sd_u_m,sd_x_m,sd_y_m,sd_z_m\n",          // two sd groups
      "time_gpst,x_m,y_m,z_m,sd_x_m,sd_y_m\n",                                      // incomplete sds
  };
  for (const char* header : bad) EXPECT_EQ(csv_error(header).line(), 1u) << header;
  EXPECT_EQ(std::string(csv_error("time_gpst,foo\n").what()), "f.csv:1: unknown column 'foo'");
  // Regression (tests/bad_input csv_binary): a binary first line is shown escaped and cut short.
  EXPECT_EQ(std::string(csv_error("time_gpst,\x01\xff" + std::string(40, 'a') + "\n").what()),
            "f.csv:1: unknown column '\\x01\\xff" + std::string(30, 'a') + "...'");
  EXPECT_THROW(parse_position_csv("# only a comment\n", "f.csv"), InputError);
}

TEST(PositionCsv, BadRowsAreCountedByReason) {
  const std::string text =
      "time_gpst,lat_deg,lon_deg,height_m,sd_e_m,sd_n_m,sd_u_m,quality\n"
      "2024-06-24T08:20:00.000,35.1,136.9,100,0.01,0.01,0.02,fixed\n"
      "2024-06-24T08:20:01.000,35.1,136.9,100,0.01,0.01,0.02\n"             // wrong column count
      "2024-06-24 08:20:0x.000,35.1,136.9,100,0.01,0.01,0.02,fixed\n"       // bad time
      "2024-06-24T08:20:03.000Z,35.1,136.9,100,0.01,0.01,0.02,fixed\n"      // Z on GPST
      "2024-06-24T08:20:04.000,91.0,136.9,100,0.01,0.01,0.02,fixed\n"       // latitude
      "2024-06-24T08:20:05.000,35.1,136.9,nan,0.01,0.01,0.02,fixed\n"       // unparsable
      "2024-06-24T08:20:06.000,35.1,136.9,100,-0.01,0.01,0.02,fixed\n"      // negative sd
      "2024-06-24T08:20:07.000,35.1,136.9,100,0.01,0.01,0.02,great\n"       // quality
      "2024-06-24T08:20:08.000,35.1,136.9,1e9,0.01,0.01,0.02,fixed\n"       // far from the Earth
      "2024-06-24T08:20:09.000,35.1,136.9,100,0,0,0,dead reckoning\n";      // floored
  const PositionLog log = parse_position_csv(text, "rows.csv");
  EXPECT_ALL_LINES_ACCOUNTED_FOR(log);
  EXPECT_EQ(log.data_lines, 10u);
  ASSERT_EQ(log.records.size(), 2u);
  EXPECT_EQ(log.rejected.count("wrong column count"), 1u);
  EXPECT_EQ(log.rejected.count("bad time"), 2u);
  EXPECT_EQ(log.rejected.count("latitude out of range"), 1u);
  EXPECT_EQ(log.rejected.count("unparsable number"), 1u);
  EXPECT_EQ(log.rejected.count("negative sd"), 1u);
  EXPECT_EQ(log.rejected.count("bad quality"), 1u);
  EXPECT_EQ(log.rejected.count("position out of range"), 1u);
  EXPECT_EQ(log.variances_floored, 1u);
  EXPECT_EQ(log.records[1].quality, PositionQuality::dead_reckoning);
}

TEST(PositionCsv, AgreesWithTheRtklibReaderOnTheSameEpoch) {
  const PositionLog pos = read_rtklib_pos(testing::shared_path("data/gnss-real/rtklib-reference/mat_kin_cont.pos"));
  const std::string text =
      "time_gpst,x_m,y_m,z_m,sd_x_m,sd_y_m,sd_z_m,quality,satellites\n"
      "2024-06-24T08:20:00.000,-3817681.3786,3562839.9780,3650158.3752,0.0043,0.0047,0.0035,1,42\n";
  const PositionLog csv = parse_position_csv(text, "same.csv");
  ASSERT_EQ(csv.records.size(), 1u);
  EXPECT_EQ(csv.records[0].time, pos.records[0].time);
  EXPECT_EQ(csv.records[0].ecef_m, pos.records[0].ecef_m);
  EXPECT_EQ(csv.records[0].quality, pos.records[0].quality);
}

}  // namespace
}  // namespace attcal::io
