// SPDX-License-Identifier: MIT
// to_chars_fixed against std::to_chars' fixed form (correctly rounded, libstdc++'s Ryu printf):
// the same text for random values of every magnitude the fast path takes and beyond it, for the
// exact ties (half-way values, which round to even) and their neighbours, for carries into a new
// digit, signed zeros, non-finite values and a buffer too short.

#include "attcal/core/fixed_decimal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

namespace attcal {
namespace {

std::string reference(double v, int decimals) {
  char buf[400];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  EXPECT_EQ(r.ec, std::errc());
  return {buf, r.ptr};
}

std::string ours(double v, int decimals) {
  char buf[400];
  const std::to_chars_result r = to_chars_fixed(buf, buf + sizeof buf, v, decimals);
  EXPECT_EQ(r.ec, std::errc());
  return {buf, r.ptr};
}

// The value and its two neighbours, each at every number of decimals.
void expect_as_to_chars(double v) {
  for (const double x : {std::nextafter(v, -1e308), v, std::nextafter(v, 1e308)}) {
    for (int d = 0; d <= 15; ++d) {
      ASSERT_EQ(ours(x, d), reference(x, d)) << "value " << std::hexfloat << x << std::defaultfloat << ", " << d << " decimals";
    }
  }
}

TEST(FixedDecimal, IsStdToCharsForRandomValuesOfEveryMagnitude) {
  // Log-uniform from 1e-20 to 1e20 (the fast path ends where |v| 10^d reaches 2^52: 4.5e15 at no
  // decimal, 4.5 at 15), both signs, and uniform angles in degrees and arc seconds.
  std::mt19937_64 rng(20261225);
  std::uniform_real_distribution<double> exponent(-20.0, 20.0), degrees(-360.0, 360.0), arcsec(0.0, 5000.0);
  for (int i = 0; i < 100000; ++i) {
    const double v = std::pow(10.0, exponent(rng)) * (i % 2 == 0 ? 1.0 : -1.0);
    expect_as_to_chars(v);
    expect_as_to_chars(degrees(rng));
    expect_as_to_chars(arcsec(rng));
  }
}

TEST(FixedDecimal, RoundsExactTiesToEvenAsStdToChars) {
  // v = m / 2^(d+1) with m odd has v 10^d = m 5^d / 2 exactly: half-way between two integers.
  // Its neighbours are the nearest values off the tie on either side.
  for (int d = 0; d <= 15; ++d) {
    for (const long long m : {1LL, 3LL, 5LL, 7LL, 99LL, 12345LL, 1234567LL, 987654321LL}) {
      const double v = std::ldexp(static_cast<double>(m), -(d + 1));
      expect_as_to_chars(v);
      expect_as_to_chars(-v);
    }
  }
  EXPECT_EQ(ours(0.00390625, 7), "0.0039062");  // 39062.5: to the even 39062
  EXPECT_EQ(ours(0.01171875, 7), "0.0117188");  // 117187.5: to the even 117188
  EXPECT_EQ(ours(2.5, 0), "2");
  EXPECT_EQ(ours(-0.5, 0), "-0");
}

TEST(FixedDecimal, CarriesSignedZerosAndTheEndOfTheFastPath) {
  for (const double v : {0.99999999995, 9.99999995, 99.5, 359.99999999, 0.0, -0.0, 1e-300, -1e-300,
                         std::numeric_limits<double>::denorm_min(), std::ldexp(1.0, 52), std::ldexp(1.0, 52) - 0.5,
                         4503599627.3704955, 4.5035996273704955}) {
    expect_as_to_chars(v);
  }
  EXPECT_EQ(ours(0.99999999995, 7), "1.0000000");
  EXPECT_EQ(ours(-0.0, 3), "-0.000");
  EXPECT_EQ(ours(-1e-12, 7), "-0.0000000");
}

TEST(FixedDecimal, NonFiniteValuesAndDecimalsBeyondFifteenAreStdToChars) {
  const double inf = std::numeric_limits<double>::infinity();
  for (const double v : {inf, -inf, std::numeric_limits<double>::quiet_NaN(), 1e300}) {
    EXPECT_EQ(ours(v, 7), reference(v, 7));
  }
  EXPECT_EQ(ours(0.1, 20), reference(0.1, 20));
}

TEST(FixedDecimal, ReportsABufferTooShort) {
  char buf[9];
  const std::to_chars_result r = to_chars_fixed(buf, buf + sizeof buf, -12.25, 7);  // "-12.2500000": 11 chars
  EXPECT_EQ(r.ec, std::errc::value_too_large);
  EXPECT_EQ(r.ptr, buf + sizeof buf);
  const std::to_chars_result fits = to_chars_fixed(buf, buf + sizeof buf, 2.25, 6);  // "2.250000": 8 chars
  ASSERT_EQ(fits.ec, std::errc());
  EXPECT_EQ(std::string(buf, fits.ptr), "2.250000");
}

}  // namespace
}  // namespace attcal
