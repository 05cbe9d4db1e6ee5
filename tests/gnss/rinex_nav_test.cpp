// SPDX-License-Identifier: MIT
// RINEX navigation readers: the real mixed RINEX 3.04 and GPS RINEX 2.10 files read completely
// (record counts from the files' line structure, fields as printed), and malformed records.
#include <gtest/gtest.h>

#include <string>

#include "attcal/core/error.hpp"
#include "attcal/gnss/rinex_nav_reader.hpp"
#include "gnss/rinex_text.hpp"

namespace attcal::gnss {
namespace {

using testing::header_line;
using testing::shared_path;

std::size_t count_system(const NavData& nav, System s) {
  std::size_t n = 0;
  for (const auto& k : nav.kepler) n += k.sat.system == s ? 1 : 0;
  return n;
}

TEST(RinexNav3, MosaicMixedFileReadCompletely) {
  const NavData nav = read_rinex_nav(shared_path("data/gnss-real/mosaic-x5-1m-static/base.nav"));
  // 996 record lines after the 10 header lines: GPS, Galileo, BeiDou, QZSS records of 8 lines
  // and GLONASS records of 4 (counted by each record's first letter with grep).
  EXPECT_EQ(count_system(nav, System::gps), 13u);
  EXPECT_EQ(count_system(nav, System::galileo), 67u);
  EXPECT_EQ(count_system(nav, System::beidou), 32u);
  EXPECT_EQ(count_system(nav, System::qzss), 3u);
  EXPECT_EQ(nav.glonass.size(), 19u);
  EXPECT_EQ(nav.lines, 1006u);
  EXPECT_EQ(nav.report.rejected.total(), 0u);
  ASSERT_TRUE(nav.gps_klobuchar);
  EXPECT_DOUBLE_EQ(nav.gps_klobuchar->alpha[0], 1.8626E-08);
  EXPECT_DOUBLE_EQ(nav.gps_klobuchar->beta[3], -2.6214E+05);
  ASSERT_TRUE(nav.galileo_nequick);
  EXPECT_DOUBLE_EQ((*nav.galileo_nequick)[0], 1.6175E+02);
  EXPECT_EQ(nav.leap_seconds, 18);
  ASSERT_EQ(nav.time_corrections.size(), 3u);
  EXPECT_EQ(nav.time_corrections[2].type, "GAGP");
  EXPECT_DOUBLE_EQ(nav.time_corrections[2].a0, -3.6961864680E-09);

  // The first record, G05 of 2024-06-24 10:00:00, field by field as printed.
  const KeplerEphemeris& g = nav.kepler.front();
  EXPECT_EQ(to_string(g.sat), "G05");
  EXPECT_EQ(format_iso(g.toc, 0), "2024-06-24T10:00:00");
  EXPECT_DOUBLE_EQ(g.af0, -1.774230040610E-04);
  EXPECT_DOUBLE_EQ(g.af1, -1.364242052659E-12);
  EXPECT_DOUBLE_EQ(g.iode, 72.0);
  EXPECT_DOUBLE_EQ(g.crs, -9.821875000000E+01);
  EXPECT_DOUBLE_EQ(g.sqrt_a, 5.153635631561E+03);
  EXPECT_DOUBLE_EQ(g.toe_seconds, 1.224000000000E+05);
  EXPECT_EQ(g.week, 2320);
  EXPECT_EQ(g.toe, g.toc);  // 122400 s of week 2320 is Monday 10:00
  EXPECT_DOUBLE_EQ(g.idot, -2.610823036973E-10);
  EXPECT_DOUBLE_EQ(g.accuracy_m, 2.0);
  EXPECT_EQ(g.health, 0);
  EXPECT_DOUBLE_EQ(g.group_delay_s[0], -1.071020960808E-08);
  EXPECT_DOUBLE_EQ(g.iodc, 72.0);
  EXPECT_DOUBLE_EQ(g.transmission_seconds, 1.152180000000E+05);
  EXPECT_DOUBLE_EQ(g.fit_interval_h, 4.0);
  EXPECT_EQ(g.line, 11u);

  // Galileo: I/NAV (data sources 517) and F/NAV (258) records, both BGDs.
  std::size_t inav = 0, fnav = 0;
  for (const auto& k : nav.kepler) {
    if (k.sat.system != System::galileo) continue;
    EXPECT_TRUE(k.galileo_data_sources == 517 || k.galileo_data_sources == 258) << k.line;
    (k.galileo_fnav() ? fnav : inav) += 1;
  }
  EXPECT_EQ(inav, 39u);
  EXPECT_EQ(fnav, 28u);

  // BeiDou: the epoch is on BDT, 14 s behind GPST; the toe in BDT seconds of the BDT week.
  const KeplerEphemeris* c01 = nullptr;
  for (const auto& k : nav.kepler) {
    if (to_string(k.sat) == "C01" && k.line == 727) c01 = &k;
  }
  ASSERT_NE(c01, nullptr);
  EXPECT_EQ(format_iso(c01->toc, 0), "2024-06-24T08:00:14");
  EXPECT_EQ(c01->toe, c01->toc);
  EXPECT_EQ(c01->week, 964);
  EXPECT_TRUE(c01->beidou_geo());
  EXPECT_DOUBLE_EQ(c01->group_delay_s[0], -4.9e-9);
  EXPECT_DOUBLE_EQ(c01->group_delay_s[1], -1.0e-8);

  // GLONASS R01 of 08:15:00 UTC: km in the file, metres here; tb on GPST = UTC + 18 s.
  const GlonassEphemeris& r = nav.glonass.front();
  EXPECT_EQ(to_string(r.sat), "R01");
  EXPECT_EQ(format_iso(r.toe, 0), "2024-06-24T08:15:18");
  EXPECT_DOUBLE_EQ(r.minus_tau_n, 8.934084326029E-05);
  EXPECT_DOUBLE_EQ(r.gamma_n, 9.094947017729E-13);
  EXPECT_DOUBLE_EQ(r.position_m.x(), -1.373688769531E+04 * 1e3);
  EXPECT_DOUBLE_EQ(r.velocity_mps.y(), -2.458472251892E+00 * 1e3);
  EXPECT_DOUBLE_EQ(r.acceleration_mps2.z(), -1.862645149231E-09 * 1e3);
  EXPECT_EQ(r.frequency_number, 1);
  EXPECT_EQ(r.health, 0);
}

TEST(RinexNav2, GeonetGpsFilesReadCompletely) {
  struct Facts {
    const char* file;
    std::size_t records;  // (lines - 12 header lines) / 8
  };
  for (const Facts f : {Facts{"07590920.05n", 162}, Facts{"30400920.05n", 164}}) {
    const NavData nav = read_rinex_nav(shared_path(std::string("data/gnss-real/geonet-0759-3040-3km/") + f.file));
    EXPECT_EQ(nav.kepler.size(), f.records) << f.file;
    EXPECT_EQ(nav.report.rejected.total(), 0u);
    ASSERT_TRUE(nav.gps_klobuchar);
    EXPECT_DOUBLE_EQ(nav.gps_klobuchar->alpha[0], 1.1180e-08);
    EXPECT_DOUBLE_EQ(nav.gps_klobuchar->beta[0], 8.8060e+04);
    EXPECT_EQ(nav.leap_seconds, 13);
    ASSERT_EQ(nav.time_corrections.size(), 1u);
    EXPECT_DOUBLE_EQ(nav.time_corrections[0].a0, -2.793967723850e-09);
    EXPECT_EQ(nav.time_corrections[0].reference_week, 1061);
  }
  const NavData nav = read_rinex_nav(shared_path("data/gnss-real/geonet-0759-3040-3km/07590920.05n"));
  const KeplerEphemeris& g = nav.kepler.front();
  EXPECT_EQ(to_string(g.sat), "G01");
  EXPECT_EQ(format_iso(g.toc, 0), "2005-04-02T02:00:00");
  EXPECT_DOUBLE_EQ(g.crs, -5.218750000000e+01);  // runs into its neighbour: "1.4...D+02-5.2...D+01"
  EXPECT_DOUBLE_EQ(g.omega0, -2.493184817740e+00);
  EXPECT_EQ(g.week, 1316);
  EXPECT_EQ(g.toe, g.toc);
  EXPECT_DOUBLE_EQ(g.transmission_seconds, 5.195760000000e+05);
  EXPECT_DOUBLE_EQ(g.fit_interval_h, 4.0);  // blank: the 4 h default
}

TEST(RinexNav2, GlonassFile) {
  // RINEX 2.11 GLONASS navigation ("G" file), R01 of the mosaic file written in that layout:
  // I2,1X,I2.2,4(1X,I2),F5.1,3D19.12 and 3X,4D19.12.
  const std::string text =
      header_line("     2.11           G: GLONASS NAV DATA", "RINEX VERSION / TYPE") +
      header_line("", "END OF HEADER") +
      " 1 24  6 24  8 15  0.0 8.934084326029D-05 9.094947017729D-13 1.152000000000D+05\n"
      "   -1.373688769531D+04-1.554378509521D+00 9.313225746155D-10 0.000000000000D+00\n"
      "   -3.309238281250D+03-2.458472251892D+00 1.862645149231D-09 1.000000000000D+00\n"
      "    2.124241259766D+04-1.386628150940D+00-1.862645149231D-09 0.000000000000D+00\n";
  const NavData nav = parse_rinex_nav(text, "r.24g");
  ASSERT_EQ(nav.glonass.size(), 1u);
  EXPECT_TRUE(nav.kepler.empty());
  EXPECT_EQ(nav.report.rejected.total(), 0u);
  const GlonassEphemeris& g = nav.glonass[0];
  EXPECT_EQ(to_string(g.sat), "R01");
  EXPECT_EQ(format_iso(g.toe, 0), "2024-06-24T08:15:18");  // UTC + 18 s
  EXPECT_DOUBLE_EQ(g.minus_tau_n, 8.934084326029e-05);
  EXPECT_DOUBLE_EQ(g.position_m.z(), 2.124241259766e+04 * 1e3);
  EXPECT_DOUBLE_EQ(g.acceleration_mps2.x(), 9.313225746155e-10 * 1e3);
  EXPECT_EQ(g.frequency_number, 1);
}

std::string nav3_header() {
  return header_line("     3.04           N: GNSS NAV DATA    M: MIXED", "RINEX VERSION / TYPE") +
         header_line("", "END OF HEADER");
}

std::string gps_record(const char* epoch_values) {
  std::string s = std::string("G05 ") + epoch_values + "\n";
  // Every orbit line alike: the eccentricity (second field of line 2) 0.001 and sqrt(A) (its
  // fourth) 5153.6 m^1/2, a GPS orbit.
  for (int i = 0; i < 7; ++i) s += "     1.000000000000E+00 1.000000000000E-03 3.000000000000E+00 5.153600000000E+03\n";
  return s;
}

TEST(RinexNav3, MalformedRecordsAreSkippedAndNamed) {
  const std::string good = gps_record("2024 06 24 10 00 00-1.774230040610E-04-1.364242052659E-12 0.000000000000E+00");
  std::string bad_value = good;
  bad_value.replace(bad_value.find("1.000000000000E-03"), 18, "1.0000000x0000E-03");
  std::string eccentric = good;  // e = 0.9 on the second orbit line: no navigation orbit
  const std::size_t line2 = eccentric.find('\n', eccentric.find('\n') + 1) + 1;
  eccentric.replace(eccentric.find("1.000000000000E-03", line2), 18, "9.000000000000E-01");
  const std::string text = nav3_header() + good +                                        // 3-10
                           gps_record("2024 02 30 10 00 00 0.0 0.0 0.0") +                // 11: Feb 30
                           bad_value +                                                     // 19-26: line 20 bad
                           "X05 2024 06 24 10 00 00 0.0\n" +                              // 27
                           "G07 2024 06 24 10 00 00 0.000000000000E+00\n" +
                           "     1.000000000000E+00\n" +                                  // 29: 1 orbit line
                           eccentric +                                                    // 30-37
                           good.substr(0, good.size() - 2 * 81);                          // 2 lines short
  const NavData nav = parse_rinex_nav(text, "bad.nav");
  EXPECT_EQ(nav.kepler.size(), 1u);
  EXPECT_EQ(nav.report.rejected.count("malformed navigation record"), 3u);
  EXPECT_EQ(nav.report.rejected.count("unknown satellite system"), 1u);
  EXPECT_EQ(nav.report.rejected.count("truncated last record"), 1u);
  EXPECT_EQ(nav.report.rejected.count("implausible ephemeris"), 1u);
  EXPECT_EQ(nav.report.rejected.reasons().at("implausible ephemeris").examples.at(0), 30u);
  const auto& ex = nav.report.rejected.reasons().at("malformed navigation record").examples;
  ASSERT_EQ(ex.size(), 3u);
  EXPECT_EQ(ex[0], 11u);
  EXPECT_EQ(ex[1], 20u);
  EXPECT_EQ(ex[2], 28u);
  EXPECT_EQ(nav.report.messages[1], "bad.nav:20: malformed navigation record: G05: value '1.0000000x0000E-03'");
}

TEST(RinexNav, HeaderErrors) {
  auto message = [](const std::string& text) {
    try {
      parse_rinex_nav(text, "h.nav");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(header_line("     3.04           OBSERVATION DATA    M", "RINEX VERSION / TYPE")),
            "h.nav:1: not a navigation file (file type 'O')");
  EXPECT_EQ(message(header_line("     3.04           N: GNSS NAV DATA    M: MIXED", "RINEX VERSION / TYPE")),
            "h.nav:1: the file ends before END OF HEADER");
  EXPECT_EQ(message("x\n"), "h.nav:1: not a RINEX file: the first line is not RINEX VERSION / TYPE");
}

// A week or a time of ephemeris out of range is a malformed record, not a time that overflows
// (found by fuzzing: a week of 1 624 000 overflowed the nanoseconds of the toe).
TEST(RinexNav3, WeekAndToeOutOfRangeAreMalformed) {
  const std::string good = gps_record("2024 06 24 10 00 00 0.000000000000E+00 0.000000000000E+00 0.000000000000E+00");
  const std::size_t orbit3 = good.find('\n', good.find('\n', good.find('\n') + 1) + 1) + 1;  // toe: field 0
  const std::size_t orbit5 = good.find('\n', good.find('\n', orbit3) + 1) + 1;              // week: field 2
  std::string huge_week = good;
  huge_week.replace(orbit5 + 4 + 2 * 19, 19, " 1.624000000000E+06");
  std::string negative_week = good;
  negative_week.replace(orbit5 + 4 + 2 * 19, 19, "-1.000000000000E+00");
  std::string huge_toe = good;
  huge_toe.replace(orbit3 + 4, 19, " 1.000000000000E+12");
  const NavData nav = parse_rinex_nav(nav3_header() + huge_week + negative_week + huge_toe, "range.nav");
  EXPECT_TRUE(nav.kepler.empty());
  EXPECT_EQ(nav.report.rejected.count("malformed navigation record"), 3u);
  ASSERT_EQ(nav.report.messages.size(), 3u);
  EXPECT_EQ(nav.report.messages[0].rfind("range.nav:3: malformed navigation record: G05: week 1624000.0", 0), 0u)
      << nav.report.messages[0];
}

}  // namespace
}  // namespace attcal::gnss
