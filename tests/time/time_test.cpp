// SPDX-License-Identifier: MIT
#include "attcal/time/time.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

namespace attcal {
namespace {

TEST(Time, GpsEpochIsZero) {
  const Time t = Time::from_calendar({1980, 1, 6, 0, 0, 0.0}, TimeScale::gpst);
  EXPECT_EQ(t.ns(), 0);
}

TEST(Time, WeekAndTimeOfWeekMatchCalendar) {
  // RTKLIB header: "2015/12/14 17:24:57.0 GPST (week1875 149097.0s)".
  const Time a = Time::from_gps_week_tow(1875, 149097.0);
  const Time b = Time::from_calendar({2015, 12, 14, 17, 24, 57.0}, TimeScale::gpst);
  EXPECT_EQ(a, b);
  // "2026/06/07 17:00:18.0 GPST (week2422  61218.0s)".
  EXPECT_EQ(Time::from_gps_week_tow(2422, 61218.0), Time::from_calendar({2026, 6, 7, 17, 0, 18.0}, TimeScale::gpst));
}

TEST(Time, CalendarRoundTripAcrossYearsAndLeapDays) {
  for (const CalendarTime c : {CalendarTime{2000, 2, 29, 23, 59, 59.125}, CalendarTime{1999, 12, 31, 0, 0, 0.5},
                               CalendarTime{2024, 12, 31, 12, 30, 1.0}, CalendarTime{1980, 1, 1, 0, 0, 0.0}}) {
    const CalendarTime r = Time::from_calendar(c, TimeScale::utc).calendar();
    EXPECT_EQ(r.year, c.year);
    EXPECT_EQ(r.month, c.month);
    EXPECT_EQ(r.day, c.day);
    EXPECT_EQ(r.hour, c.hour);
    EXPECT_EQ(r.minute, c.minute);
    EXPECT_DOUBLE_EQ(r.second, c.second);
  }
}

TEST(Time, BeforeTheEpochFloorsToThePreviousDay) {
  const Time t = Time::from_calendar({1980, 1, 5, 23, 0, 0.0}, TimeScale::gpst);
  EXPECT_EQ(t.day_number(), -1);
  EXPECT_EQ(t.ns_of_day(), 23LL * 3600 * Time::kNsPerSecond);
}

TEST(Time, FormatsIsoWithRoundingIntoTheNextMinute) {
  const Time t = Time::from_calendar({2014, 8, 1, 0, 0, 59.9996}, TimeScale::utc);
  EXPECT_EQ(format_iso(t, 3), "2014-08-01T00:01:00.000");
  EXPECT_EQ(format_iso(t, 4), "2014-08-01T00:00:59.9996");
  EXPECT_EQ(format_iso(t, 0), "2014-08-01T00:01:00");
}

TEST(Time, IsoFormatterReusedGivesEachTimeItsOwnText) {
  // A formatter kept over a table's rows (its minute's text kept from the row before) against
  // each time's calendar, rounded to the decimals and formatted field by field: steps of 0.1 s,
  // 7.3 s and 59.99 s across minutes, hours, a day, a year's end and the GPS epoch, forwards and
  // back, for every number of decimals.
  const auto reference = [](const Time& t, int decimals) {
    std::int64_t unit = 1;
    for (int i = decimals; i < 9; ++i) unit *= 10;
    const std::int64_t ns = t.ns() + unit / 2;
    const std::int64_t rounded = (ns >= 0 ? ns / unit : -((-ns + unit - 1) / unit)) * unit;
    const Time r(rounded, t.scale());
    const CalendarTime c = r.calendar();
    std::string text = fmt::format("{:04}-{:02}-{:02}T{:02}:{:02}:{:02}", c.year, c.month, c.day, c.hour, c.minute,
                                   static_cast<int>(c.second));
    if (decimals > 0) text += fmt::format(".{:0{}}", r.ns_of_day() % Time::kNsPerSecond / unit, decimals);
    return text;
  };
  const Time starts[] = {Time::from_calendar({2018, 12, 31, 23, 58, 30.0}, TimeScale::gpst),
                         Time::from_calendar({1980, 1, 6, 0, 0, 0.3}, TimeScale::gpst)};
  for (int decimals = 0; decimals <= 9; ++decimals) {
    for (const Time& start : starts) {
      for (const std::int64_t step_ns : {100'000'000LL, 7'300'000'001LL, 59'990'000'000LL, -100'000'000LL, -7'300'000'001LL}) {
        IsoTimeFormatter iso(decimals);
        for (int k = 0; k < 400; ++k) {
          const Time t(start.ns() + k * step_ns + 499'999, TimeScale::gpst);
          ASSERT_EQ(iso(t), reference(t, decimals)) << decimals << " decimals, step " << step_ns << " ns, row " << k;
        }
      }
    }
  }
}

TEST(Time, IsoYearsOutsideTheRepresentableRangeAreRejected) {
  // A damaged digit turns 2014 into 9014: 7000 years of nanoseconds overflow int64.
  Time t;
  EXPECT_FALSE(parse_iso("9014-08-01T00:00:00.814Z", TimeScale::utc, t));
  EXPECT_FALSE(parse_iso("1066-10-14", TimeScale::utc, t));
  EXPECT_TRUE(parse_iso("2200-12-31T23:59:59Z", TimeScale::utc, t));
  EXPECT_TRUE(parse_iso("1900-01-01", TimeScale::utc, t));
  EXPECT_EQ(format_iso(t, 0), "1900-01-01T00:00:00");
}

TEST(Time, ParsesIsoWithAnyDecimals) {
  Time t;
  ASSERT_TRUE(parse_iso("2014-08-01T00:00:00.814000Z", TimeScale::utc, t));
  EXPECT_EQ(t.ns_of_day(), 814'000'000);
  ASSERT_TRUE(parse_iso("2018-12-06T23:59:59.0117Z", TimeScale::utc, t));
  EXPECT_EQ(t.ns_of_day(), (86399LL) * Time::kNsPerSecond + 11'700'000);
  ASSERT_TRUE(parse_iso("2017-11-10 01:00:06.739", TimeScale::utc, t));
  EXPECT_EQ(format_iso(t), "2017-11-10T01:00:06.739");
  ASSERT_TRUE(parse_iso("2020-02-29", TimeScale::gpst, t));
  EXPECT_EQ(t.ns_of_day(), 0);
}

TEST(Time, RejectsMalformedIso) {
  Time t;
  for (const char* s : {"", "2014-13-01", "2014-02-30", "2014-08-01T25:00:00", "2014-08-01T00:00:00.",
                        "2014-08-01T00:00:00.1x", "2014/08/01", "2014-08-01T00:00",
                        // signed fields (found by fuzzing: "-1" seconds read as one second back)
                        "2014-08-01T00:00:-1.951Z", "2014-08-01T-1:00:00", "2014-08-01T00:-1:00", "2014-08--1"}) {
    EXPECT_FALSE(parse_iso(s, TimeScale::utc, t)) << s;
  }
}

TEST(Time, DifferenceAndShift) {
  const Time a = Time::from_calendar({2020, 1, 1, 0, 0, 0.0}, TimeScale::gpst);
  const Time b = a.plus_seconds(-0.25);
  EXPECT_DOUBLE_EQ(seconds_between(a, b), 0.25);
  EXPECT_TRUE(earlier(b, a));
}

}  // namespace
}  // namespace attcal
