// SPDX-License-Identifier: MIT
#include "attcal/time/leap_seconds.hpp"

#include <gtest/gtest.h>

#include "attcal/core/error.hpp"

namespace attcal {
namespace {

TEST(LeapSeconds, EighteenSince2017) {
  const Time utc = Time::from_calendar({2017, 1, 1, 0, 0, 0.0}, TimeScale::utc);
  EXPECT_EQ(LeapSecondTable::builtin().gpst_minus_utc_s(utc), 18);
  EXPECT_EQ(LeapSecondTable::builtin().gpst_minus_utc_s(utc.plus_seconds(-1e-9)), 17);
  const Time gpst = to_gpst(utc);
  EXPECT_EQ(gpst.scale(), TimeScale::gpst);
  EXPECT_DOUBLE_EQ(seconds_between(gpst, Time::from_calendar({2017, 1, 1, 0, 0, 18.0}, TimeScale::gpst)), 0.0);
}

TEST(LeapSeconds, SixteenIn2014AndZeroAtTheEpoch) {
  const Time utc = Time::from_calendar({2014, 8, 1, 0, 0, 0.814}, TimeScale::utc);
  EXPECT_EQ(LeapSecondTable::builtin().gpst_minus_utc_s(utc), 16);
  EXPECT_EQ(LeapSecondTable::builtin().gpst_minus_utc_s(Time(0, TimeScale::gpst)), 0);
}

TEST(LeapSeconds, RoundTripsBothWaysAroundEachLeap) {
  for (const auto& e : LeapSecondTable::builtin().entries()) {
    for (double ds : {-2.0, -0.5, 0.0, 0.5, 2.0}) {
      const Time utc = e.utc_effective.plus_seconds(ds);
      const Time back = to_utc(to_gpst(utc));
      EXPECT_EQ(back, utc) << format_iso(utc);
    }
  }
}

TEST(LeapSeconds, GpstJustBeforeTheLeapStillHasTheOldValue) {
  // 2017-01-01T00:00:00 UTC is 2017-01-01T00:00:18 GPST; one second earlier in GPST the
  // offset is still 17 s.
  const Time gpst = Time::from_calendar({2017, 1, 1, 0, 0, 17.0}, TimeScale::gpst);
  EXPECT_EQ(LeapSecondTable::builtin().gpst_minus_utc_s(gpst), 17);
}

TEST(LeapSeconds, ParseErrorsNameTheLine) {
  try {
    LeapSecondTable::parse("# header\n2017-01-01 18\n2015-07-01 17\n", "leaps.txt");
    FAIL() << "decreasing dates accepted";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "leaps.txt:3: dates must increase");
  }
  EXPECT_THROW(LeapSecondTable::parse("2017-01-01 x\n", "l"), InputError);
  EXPECT_THROW(LeapSecondTable::parse("# nothing\n", "l"), InputError);
}

}  // namespace
}  // namespace attcal
