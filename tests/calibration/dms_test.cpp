// SPDX-License-Identifier: MIT
#include "attcal/calibration/dms.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "attcal/core/angle.hpp"

namespace attcal::calibration {
namespace {

std::string arcsec(double value, int decimals = 2) { return format_dms(arcsec_to_rad(value), decimals); }

double parsed_arcsec(const std::string& text) {
  double rad = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(parse_dms(text, rad)) << text;
  return rad_to_arcsec(rad);
}

TEST(Dms, FormatsThePapersTableValues) {
  EXPECT_EQ(arcsec(7 * 60 + 24.60), "7' 24.60\"");
  EXPECT_EQ(arcsec(51.12), "51.12\"");
  EXPECT_EQ(arcsec(60 + 25.32), "1' 25.32\"");
  EXPECT_EQ(arcsec(27 * 60 + 19.80), "27' 19.80\"");
  EXPECT_EQ(arcsec(32 * 60 + 36.24), "32' 36.24\"");
  EXPECT_EQ(arcsec(2.18), "2.18\"");
}

TEST(Dms, DegreesFromOneDegreeWithTwoDigitMinutesAndSeconds) {
  EXPECT_EQ(arcsec(3600 + 2 * 60 + 3), "1\u00b0 02' 03.00\"");
  EXPECT_EQ(arcsec(359 * 3600 + 59 * 60 + 59.5), "359\u00b0 59' 59.50\"");
  EXPECT_EQ(arcsec(3600), "1\u00b0 00' 00.00\"");
}

TEST(Dms, SecondsTwoDigitsBelowMinutes) {
  EXPECT_EQ(arcsec(60 + 5), "1' 05.00\"");
  EXPECT_EQ(arcsec(5.3), "5.30\"");
  EXPECT_EQ(arcsec(0.0), "0.00\"");
}

TEST(Dms, NegativeValuesTakeALeadingMinus) {
  EXPECT_EQ(arcsec(-(7 * 60 + 24.60)), "-7' 24.60\"");
  EXPECT_EQ(arcsec(-51.12), "-51.12\"");
  EXPECT_EQ(arcsec(-(3600 + 1)), "-1\u00b0 00' 01.00\"");
  EXPECT_EQ(arcsec(-0.001), "0.00\"") << "what rounds to zero has no sign";
}

TEST(Dms, RoundingCarriesIntoTheNextUnit) {
  EXPECT_EQ(arcsec(59.996), "1' 00.00\"");
  EXPECT_EQ(arcsec(3599.996), "1\u00b0 00' 00.00\"");
  EXPECT_EQ(arcsec(59.994), "59.99\"");
}

TEST(Dms, Decimals) {
  EXPECT_EQ(arcsec(444.6, 0), "7' 25\"");
  EXPECT_EQ(arcsec(444.6, 1), "7' 24.6\"");
  EXPECT_EQ(arcsec(0.000125, 4), "0.0001\"");
  EXPECT_EQ(arcsec(1.5, 6), "1.500000\"");
}

TEST(Dms, NonFiniteIsNotAvailable) {
  EXPECT_EQ(format_dms(std::numeric_limits<double>::quiet_NaN()), "n/a");
  EXPECT_EQ(format_dms(std::numeric_limits<double>::infinity()), "n/a");
}

TEST(Dms, ParsesThePapersSpacingFreeForm) {
  EXPECT_NEAR(parsed_arcsec("7'24.60\""), 444.60, 1e-9);
  EXPECT_NEAR(parsed_arcsec("51.12\""), 51.12, 1e-9);
  EXPECT_NEAR(parsed_arcsec("1'25.32\""), 85.32, 1e-9);
  EXPECT_NEAR(parsed_arcsec("32'36.24\""), 1956.24, 1e-9);
  EXPECT_NEAR(parsed_arcsec(" - 1\u00b0 02' 03\" "), -3723.0, 1e-9);
  EXPECT_NEAR(parsed_arcsec("6'"), 360.0, 1e-9);
  EXPECT_NEAR(parsed_arcsec("2\u00b0"), 7200.0, 1e-9);
  EXPECT_NEAR(parsed_arcsec("+3.5'"), 210.0, 1e-9);
}

TEST(Dms, RejectsMalformedText) {
  double rad = 42.0;
  for (const char* bad : {"", " ", "-", "7", "7 24.60\"", "24.60\" 7'", "7' 7'", "7.5' 3\"", "1' 60\"",
                          "1\u00b0 60'", "7'24.\"", ".5\"", "1e2\"", "7' x\"", "nan\"", "5\"5"}) {
    EXPECT_FALSE(parse_dms(bad, rad)) << bad;
  }
  EXPECT_EQ(rad, 42.0) << "a failed parse leaves the value alone";
}

TEST(Dms, RoundTrips) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> value(-2.0 * 3600 * 360, 2.0 * 3600 * 360);
  for (int i = 0; i < 2000; ++i) {
    const double a = value(rng);
    const std::string text = arcsec(a);
    EXPECT_NEAR(parsed_arcsec(text), a, 0.005 + 1e-9) << text;
    EXPECT_EQ(arcsec(parsed_arcsec(text)), text);
  }
}

}  // namespace
}  // namespace attcal::calibration
