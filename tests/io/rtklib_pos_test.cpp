// SPDX-License-Identifier: MIT
// RTKLIB .pos reader against the FORMATS.md §3.5 vectors (independent references: GeographicLib
// for positions and the ENU rotation, the printed values for the covariance rule).
#include "attcal/io/rtklib_pos.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "attcal/core/error.hpp"
#include "attcal/time/leap_seconds.hpp"
#include "io/position_test_support.hpp"

namespace attcal::io {
namespace {

using testing::enu_covariance;
using testing::expect_geodetic_kept;
using testing::example_text;
using testing::reference_ecef;
using testing::reference_ecef_from_enu;

constexpr double kPositionTolM = 1e-4;  // 0.1 mm
constexpr double kCovTolM2 = 1e-9;

double signed_sq(double v) { return v < 0 ? -v * v : v * v; }

// The ENU covariance the sd columns sde sdn sdu (diagonal) and en, nu, ue (signed roots) print.
Eigen::Matrix3d printed_enu(double sde, double sdn, double sdu, double en, double nu, double ue) {
  Eigen::Matrix3d c;
  c << sde * sde, signed_sq(en), signed_sq(ue),  //
      signed_sq(en), sdn * sdn, signed_sq(nu),    //
      signed_sq(ue), signed_sq(nu), sdu * sdu;
  return c;
}

void expect_matrix_near(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b, double tol) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) EXPECT_NEAR(a(i, j), b(i, j), tol) << "element (" << i << "," << j << ")";
  }
}

TEST(RtklibPos, LlhCalendarGpstExample) {
  const PositionLog log = parse_rtklib_pos(example_text("rtklib_pos_llh_gpst.txt"), "llh.pos");
  EXPECT_ALL_LINES_ACCOUNTED_FOR(log);
  ASSERT_EQ(log.records.size(), 7u);
  EXPECT_EQ(log.rejected.total(), 0u);
  EXPECT_EQ(log.variances_floored, 0u);
  EXPECT_FALSE(log.heights_above_geoid);

  const PositionRecord& r = log.records[0];
  EXPECT_EQ(r.time, Time::from_gps_week_tow(2137, 422922.0));  // "% obs start ... (week2137 422922.0s)"
  EXPECT_EQ(format_iso(r.time), "2020-12-24T21:28:42.000");
  EXPECT_EQ(r.time.scale(), TimeScale::gpst);
  EXPECT_LT((r.ecef_m - reference_ecef(40.097025378, -105.147247371, 1578.8456)).norm(), kPositionTolM);
  EXPECT_EQ(r.quality, PositionQuality::floating);
  EXPECT_EQ(r.satellites, 11);
  expect_geodetic_kept(r, 40.097025378, -105.147247371, 1578.8456);

  // sdn sde sdu sdne sdeu sdun = 1.4193 1.3913 2.9108 -0.4639 0.9795 -1.1219, in ENU at the fix.
  const Eigen::Matrix3d enu = enu_covariance(r.cov_ecef_m2, 40.097025378, -105.147247371);
  EXPECT_NEAR(enu(0, 1), -0.21520321, kCovTolM2);  // sdne = -0.4639 -> -0.4639^2
  expect_matrix_near(enu, printed_enu(1.3913, 1.4193, 2.9108, -0.4639, -1.1219, 0.9795), kCovTolM2);
  EXPECT_EQ(r.cov_ecef_m2, r.cov_ecef_m2.transpose());

  EXPECT_EQ(log.records[4].quality, PositionQuality::fixed);
  EXPECT_EQ(log.records[4].time, Time::from_gps_week_tow(2137, 422922.0 + 68.0));
  EXPECT_EQ(log.records[4].line, 29u);  // of the text without its '#' lines
}

TEST(RtklibPos, WeekTowAgreesWithCalendar) {
  const PositionLog tow = parse_rtklib_pos(example_text("rtklib_pos_llh_weektow.txt"), "tow.pos");
  EXPECT_ALL_LINES_ACCOUNTED_FOR(tow);
  ASSERT_EQ(tow.records.size(), 5u);
  EXPECT_EQ(tow.records[0].time, Time::from_gps_week_tow(2137, 422922.0));
  EXPECT_EQ(format_iso(tow.records[4].time), "2020-12-24T21:28:46.000");
  EXPECT_LT((tow.records[0].ecef_m - reference_ecef(40.097024946, -105.147249402, 1578.7073)).norm(), kPositionTolM);
  // sdne = 0.5325 positive here, sdeu = -2.9836 negative.
  const Eigen::Matrix3d enu = enu_covariance(tow.records[0].cov_ecef_m2, 40.097024946, -105.147249402);
  expect_matrix_near(enu, printed_enu(7.1280, 1.8441, 3.4542, 0.5325, -0.3379, -2.9836), kCovTolM2);

  // The same file in the calendar form gives the same epochs.
  std::string calendar = example_text("rtklib_pos_llh_weektow.txt");
  calendar = std::regex_replace(calendar, std::regex("2137 42292([2-6])\\.000"), "2020/12/24 21:28:4$1.000");
  const PositionLog cal = parse_rtklib_pos(calendar, "cal.pos");
  ASSERT_EQ(cal.records.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(cal.records[i].time, tow.records[i].time);
}

TEST(RtklibPos, XyzExampleKeepsEcefCovariance) {
  const PositionLog log = parse_rtklib_pos(example_text("rtklib_pos_xyz.txt"), "xyz.pos");
  EXPECT_ALL_LINES_ACCOUNTED_FOR(log);
  ASSERT_EQ(log.records.size(), 3u);
  const PositionRecord& r = log.records[0];
  EXPECT_EQ(r.ecef_m, Eigen::Vector3d(-492867.5990, 5551484.5322, 3092902.6159));
  EXPECT_EQ(r.time, Time::from_gps_week_tow(2422, 61218.0));
  EXPECT_FALSE(r.geodetic.has_value());  // read as ECEF
  Eigen::Matrix3d printed;  // sdx sdy sdz sdxy sdyz sdzx = 2.2699 4.4585 3.1955 -1.8559 3.0407 -2.2454
  printed << 2.2699 * 2.2699, -1.8559 * 1.8559, -2.2454 * 2.2454,  //
      -1.8559 * 1.8559, 4.4585 * 4.4585, 3.0407 * 3.0407,          //
      -2.2454 * 2.2454, 3.0407 * 3.0407, 3.1955 * 3.1955;
  expect_matrix_near(r.cov_ecef_m2, printed, kCovTolM2);
  // Line 3 prints sdz = 0.0000 with non-zero sdyz and sdzx: floored, and then not positive
  // definite, so its eigenvalues are floored too.
  EXPECT_EQ(log.variances_floored, 1u);
  EXPECT_EQ(log.covariances_repaired, 1u);
  const Eigen::Matrix3d& c = log.records[2].cov_ecef_m2;
  EXPECT_GE(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(c).eigenvalues().minCoeff(), 1e-6 * (1 - 1e-9));
}

TEST(RtklibPos, EnuExampleIsRelativeToRunTogetherRefPos) {
  const PositionLog log = parse_rtklib_pos(example_text("rtklib_pos_enu.txt"), "enu.pos");
  EXPECT_ALL_LINES_ACCOUNTED_FOR(log);
  ASSERT_EQ(log.records.size(), 3u);
  // "% ref pos   : 40.086179918-105.206044414 1575.6355"
  const double lat0 = 40.086179918, lon0 = -105.206044414;
  const Eigen::Vector3d origin = reference_ecef(lat0, lon0, 1575.6355);
  const Eigen::Matrix3d m = reference_ecef_from_enu(lat0, lon0);
  const PositionRecord& r = log.records[0];
  EXPECT_LT((m.transpose() * (r.ecef_m - origin) - Eigen::Vector3d(-0.6970, 0.1185, -2.5211)).norm(), kPositionTolM);
  EXPECT_EQ(format_iso(r.time), "2015-12-14T17:24:57.000");
  // sde sdn sdu sden sdnu sdue = 1.3662 1.5742 3.4640 -0.5676 -0.4186 -0.8436, ENU at the origin.
  expect_matrix_near(enu_covariance(r.cov_ecef_m2, lat0, lon0),
                     printed_enu(1.3662, 1.5742, 3.4640, -0.5676, -0.4186, -0.8436), kCovTolM2);
}

TEST(RtklibPos, ZeroStdReferenceIsFlooredNotDivided) {
  const PositionLog log = parse_rtklib_pos(example_text("rtklib_pos_llh_matlab_zero_std.txt"), "ref.pos");
  EXPECT_ALL_LINES_ACCOUNTED_FOR(log);
  ASSERT_EQ(log.records.size(), 2u);
  EXPECT_EQ(log.variances_floored, 2u);
  EXPECT_EQ(log.covariances_repaired, 0u);
  expect_matrix_near(log.records[0].cov_ecef_m2, 1e-6 * Eigen::Matrix3d::Identity(), 1e-18);
  EXPECT_EQ(log.records[0].satellites, 1);
  EXPECT_LT((log.records[0].ecef_m - reference_ecef(35.165361090, 136.881408660, 41.3910)).norm(), kPositionTolM);
}

TEST(RtklibPos, SigmaFloorIsAnOption) {
  PositionReadOptions o;
  o.sigma_floor_m = 0.01;
  const PositionLog log = parse_rtklib_pos(example_text("rtklib_pos_llh_matlab_zero_std.txt"), "ref.pos", o);
  expect_matrix_near(log.records[0].cov_ecef_m2, 1e-4 * Eigen::Matrix3d::Identity(), 1e-16);
  o.sigma_floor_m = 0.0;
  EXPECT_THROW(parse_rtklib_pos(example_text("rtklib_pos_llh_matlab_zero_std.txt"), "ref.pos", o), InputError);
}

TEST(RtklibPos, UtcAndJstAreConvertedToGpst) {
  const std::string gpst = example_text("rtklib_pos_llh_gpst.txt");
  const Time t_gpst = parse_rtklib_pos(gpst, "g.pos").records[0].time;
  const std::string utc = std::regex_replace(gpst, std::regex("%  GPST  "), "%  UTC   ");
  const PositionLog u = parse_rtklib_pos(utc, "u.pos");
  ASSERT_EQ(u.records.size(), 7u);
  EXPECT_EQ(u.records[0].time.scale(), TimeScale::gpst);
  EXPECT_DOUBLE_EQ(seconds_between(u.records[0].time, t_gpst), 18.0);  // GPST - UTC since 2017
  const std::string jst = std::regex_replace(gpst, std::regex("%  GPST  "), "%  JST   ");
  EXPECT_DOUBLE_EQ(seconds_between(parse_rtklib_pos(jst, "j.pos").records[0].time, t_gpst), 18.0 - 9 * 3600.0);
  // Week/TOW under a UTC label is UTC too (RTKLIB converts before printing either form).
  const std::string tow = std::regex_replace(example_text("rtklib_pos_llh_weektow.txt"), std::regex("%  GPST"), "%  UTC ");
  EXPECT_EQ(parse_rtklib_pos(tow, "t.pos").records[0].time, Time::from_gps_week_tow(2137, 422922.0 + 18.0));
}

TEST(RtklibPos, TabAndCommaSeparators) {
  const std::string spaces = example_text("rtklib_pos_llh_gpst.txt");
  const PositionLog base = parse_rtklib_pos(spaces, "s.pos");
  for (const char* sep : {"\t", ","}) {
    const PositionLog log = parse_rtklib_pos(std::regex_replace(spaces, std::regex(" +"), sep), "sep.pos");
    ASSERT_EQ(log.records.size(), base.records.size()) << "separator '" << sep << "'";
    for (std::size_t i = 0; i < base.records.size(); ++i) {
      EXPECT_EQ(log.records[i].time, base.records[i].time);
      EXPECT_EQ(log.records[i].ecef_m, base.records[i].ecef_m);
      EXPECT_EQ(log.records[i].cov_ecef_m2, base.records[i].cov_ecef_m2);
    }
  }
}

TEST(RtklibPos, DmsVariantWithItsSdueLabel) {
  // RTKLIB's d'" header names the sixth sd column "sdue(m)" where it holds sdun.
  const std::string text =
      "%  GPST                  latitude(d'\")  longitude(d'\")  height(m)   Q  ns   sdn(m)   sde(m)   sdu(m)  "
      "sdne(m)  sdeu(m)  sdue(m) age(s)  ratio\n"
      "2020/12/24 21:28:42.000   40 05 49.29136 -105 08 50.09054  1578.8456   2  11   1.4193   1.3913   2.9108  "
      "-0.4639   0.9795  -1.1219   0.00    0.0\n"
      "2020/12/24 21:28:43.000   -0 30 00.00000   -0 15 00.00000    10.0000   1  11   1.0000   1.0000   1.0000   "
      "0.0000   0.0000   0.0000   0.00    0.0\n";
  const PositionLog log = parse_rtklib_pos(text, "dms.pos");
  EXPECT_ALL_LINES_ACCOUNTED_FOR(log);
  ASSERT_EQ(log.records.size(), 2u);
  const double lat = 40.0 + 5.0 / 60.0 + 49.29136 / 3600.0, lon = -(105.0 + 8.0 / 60.0 + 50.09054 / 3600.0);
  EXPECT_LT((log.records[0].ecef_m - reference_ecef(lat, lon, 1578.8456)).norm(), 1e-6);
  expect_matrix_near(enu_covariance(log.records[0].cov_ecef_m2, lat, lon),
                     printed_enu(1.3913, 1.4193, 2.9108, -0.4639, -1.1219, 0.9795), kCovTolM2);
  // The sign sits on the degrees, also when they are -0.
  EXPECT_LT((log.records[1].ecef_m - reference_ecef(-0.5, -0.25, 10.0)).norm(), 1e-6);
}

TEST(RtklibPos, RefPosForms) {
  const std::string body = example_text("rtklib_pos_enu.txt");
  const Eigen::Vector3d first = parse_rtklib_pos(body, "a.pos").records[0].ecef_m;
  const Eigen::Vector3d origin = reference_ecef(40.086179918, -105.206044414, 1575.6355);
  const std::string run_together = "% ref pos   : 40.086179918-105.206044414 1575.6355";
  auto with_ref = [&](const std::string& ref) {
    std::string t = body;
    t.replace(t.find(run_together), run_together.size(), ref);
    return parse_rtklib_pos(t, "b.pos").records[0].ecef_m;
  };
  EXPECT_LT((with_ref("% ref pos   :  40.086179918 -105.206044414  1575.6355") - first).norm(), 1e-9);
  char xyz[128];
  std::snprintf(xyz, sizeof xyz, "%% ref pos   :%14.4f %14.4f %14.4f", origin.x(), origin.y(), origin.z());
  EXPECT_LT((with_ref(xyz) - first).norm(), 1e-4);
  // d m s: 40 05 10.24770 -105 12 21.75989 (RTKLIB's outrpos with degf).
  EXPECT_LT((with_ref("% ref pos   : 40 05 10.24770 -105 12 21.75989  1575.6355") - first).norm(), 1e-3);
}

TEST(RtklibPos, EnuWithoutOriginIsAnInputErrorUnlessGiven) {
  std::string text = example_text("rtklib_pos_enu.txt");
  const std::string ref = "% ref pos   : 40.086179918-105.206044414 1575.6355\n";
  text.erase(text.find(ref), ref.size());
  try {
    parse_rtklib_pos(text, "mb.pos");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "mb.pos");
    EXPECT_EQ(e.line(), 24u);  // the column-label line (of the text without its '#' lines)
    EXPECT_NE(e.message().find("ref pos"), std::string::npos) << e.what();
  }
  PositionReadOptions o;
  o.enu_origin_ecef_m = reference_ecef(40.086179918, -105.206044414, 1575.6355);
  const PositionLog log = parse_rtklib_pos(text, "mb.pos", o);
  EXPECT_EQ(log.records.size(), 3u);
  EXPECT_LT((log.records[0].ecef_m - parse_rtklib_pos(example_text("rtklib_pos_enu.txt"), "a.pos").records[0].ecef_m).norm(),
            1e-6);
}

TEST(RtklibPos, UninterpretableFilesAreInputErrors) {
  // Data without a column-label line.
  const std::string data = "2020/12/24 21:28:42.000   40.097025378 -105.147247371  1578.8456   2  11   1.4193   1.3913   "
                           "2.9108  -0.4639   0.9795  -1.1219   0.00    0.0\n";
  try {
    parse_rtklib_pos("% program   : RTKPOST\n" + data, "nolabel.pos");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("no column-label header line"), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), 2u) << e.what();  // the first data line that needed the labels
  }
  // An empty file (or one of blank lines) says so, about the file as a whole.
  for (const char* empty : {"", "\n\r\n  \n"}) {
    try {
      parse_rtklib_pos(empty, "empty.pos");
      FAIL() << "expected InputError";
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), 0u);
      EXPECT_NE(e.message().find("empty file"), std::string::npos) << e.what();
    }
  }
  // A comment that starts with a time-system name is not a label line.
  EXPECT_THROW(parse_rtklib_pos("% UTC was used for the base log\n" + data, "comment.pos"), InputError);
  EXPECT_EQ(parse_rtklib_pos("% UTC was used for the base log\n" + example_text("rtklib_pos_llh_gpst.txt"), "c.pos")
                .records.size(),
            7u);
  // Labels without Q, without sds, without a position, or mixing forms: at the label line.
  for (const char* labels : {"%  GPST  latitude(deg) longitude(deg) height(m) ns sdn(m) sde(m) sdu(m)",
                             "%  GPST  latitude(deg) longitude(deg) height(m) Q ns",
                             "%  GPST  Q ns sdn(m) sde(m) sdu(m)",
                             "%  GPST  latitude(deg) longitude(deg) z-ecef(m) Q ns sdn(m) sde(m) sdu(m)",
                             "%  GPST  x-ecef(m) y-ecef(m) z-ecef(m) Q ns sdn(m) sde(m) sdu(m)"}) {
    try {
      parse_rtklib_pos(std::string("% comment\n") + labels + "\n", "bad.pos");
      ADD_FAILURE() << "expected InputError for " << labels;
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), 2u) << e.what();
    }
  }
}

TEST(RtklibPos, ColumnsAreFoundByLabel) {
  // Reordered columns with an extra one in the middle.
  const std::string text =
      "%  GPST  Q ns extra height(m) longitude(deg) latitude(deg) sdu(m) sde(m) sdn(m)\n"
      "2137 422922.000 1 9 77.7 1578.8456 -105.147247371 40.097025378 0.0300 0.0100 0.0200\n";
  const PositionLog log = parse_rtklib_pos(text, "order.pos");
  ASSERT_EQ(log.records.size(), 1u);
  EXPECT_EQ(log.records[0].satellites, 9);
  EXPECT_LT((log.records[0].ecef_m - reference_ecef(40.097025378, -105.147247371, 1578.8456)).norm(), kPositionTolM);
  const Eigen::Matrix3d enu = enu_covariance(log.records[0].cov_ecef_m2, 40.097025378, -105.147247371);
  expect_matrix_near(enu, Eigen::Vector3d(1e-4, 4e-4, 9e-4).asDiagonal().toDenseMatrix(), 1e-12);
}

TEST(RtklibPos, GeodeticHeightsAreFlagged) {
  std::string text = example_text("rtklib_pos_llh_gpst.txt");
  const std::string ellipsoidal = "height=WGS84/ellipsoidal";
  text.replace(text.find(ellipsoidal), ellipsoidal.size(), "height=WGS84/geodetic");
  EXPECT_TRUE(parse_rtklib_pos(text, "geodetic.pos").heights_above_geoid);
}

}  // namespace
}  // namespace attcal::io
