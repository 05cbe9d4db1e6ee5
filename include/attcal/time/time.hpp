// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Time with its scale. Every time value in attcal says whether it is GPS time (GPST) or UTC;
/// arithmetic between different scales is a programming error (convert first with to_gpst /
/// to_utc, which use a leap-second table kept as data).
///
/// Representation: whole nanoseconds since 1980-01-06T00:00:00 read on the scale's own calendar
/// (for UTC: calendar seconds without leap seconds, as every NMEA or logger stamp counts them).
/// The GPS epoch 1980-01-06 is where GPST and UTC coincide.

#include <cstdint>
#include <string>
#include <string_view>

namespace attcal {

enum class TimeScale { gpst, utc };

/// "gpst" or "utc".
std::string_view to_string(TimeScale scale);

/// A broken-down calendar date and time of day, on the calendar of some scale.
struct CalendarTime {
  int year = 1980;
  int month = 1;   ///< 1..12
  int day = 6;     ///< 1..31
  int hour = 0;    ///< 0..23
  int minute = 0;  ///< 0..59
  double second = 0.0;  ///< [0, 60)

  bool operator==(const CalendarTime&) const = default;
};

class Time {
 public:
  static constexpr std::int64_t kNsPerSecond = 1'000'000'000;
  static constexpr std::int64_t kNsPerDay = 86'400 * kNsPerSecond;

  constexpr Time() = default;
  constexpr Time(std::int64_t ns_since_epoch, TimeScale scale) : ns_(ns_since_epoch), scale_(scale) {}

  /// Calendar years a Time represents (int64 nanoseconds since 1980 reach 1688-2272); readers
  /// reject dates outside them.
  static constexpr int kMinYear = 1900;
  static constexpr int kMaxYear = 2200;

  /// From a calendar date and time on the given scale's calendar. Fields are not range-checked
  /// here (a year outside [kMinYear, kMaxYear] overflows): readers validate what they parse and
  /// report it against the input line.
  static Time from_calendar(const CalendarTime& c, TimeScale scale);
  /// From GPS week (since 1980-01-06, no rollover) and time of week in seconds; GPST.
  static Time from_gps_week_tow(int week, double tow_s);

  constexpr std::int64_t ns() const { return ns_; }
  constexpr TimeScale scale() const { return scale_; }
  /// Seconds since the epoch of the scale (1980-01-06T00:00:00 on its calendar).
  constexpr double seconds() const { return static_cast<double>(ns_) * 1e-9; }

  CalendarTime calendar() const;
  /// Days since 1980-01-06 (floor) and nanoseconds into that day.
  std::int64_t day_number() const;
  std::int64_t ns_of_day() const;

  /// This time shifted by a duration in seconds (rounded to the nanosecond).
  Time plus_seconds(double s) const;

  friend constexpr bool operator==(const Time&, const Time&) = default;

 private:
  std::int64_t ns_ = 0;
  TimeScale scale_ = TimeScale::gpst;
};

/// a - b in seconds. Both must be on the same scale (asserted).
double seconds_between(const Time& a, const Time& b);
/// Strict ordering on one scale (asserted).
bool earlier(const Time& a, const Time& b);

/// "YYYY-MM-DDThh:mm:ss.sss" with the given number of decimals (0-9) and no zone suffix.
std::string format_iso(const Time& t, int decimals = 3);

/// format_iso for the times of a long table, which mostly share their minute with the row
/// before: the text up to the minute is kept from the last call and only the seconds are formatted
/// anew. The same text as format_iso, which is written with it.
class IsoTimeFormatter {
 public:
  /// decimals as format_iso's (clamped to 0-9).
  explicit IsoTimeFormatter(int decimals = 3);
  /// format_iso(t, decimals); the text stays valid until the next call.
  std::string_view operator()(const Time& t);

 private:
  int decimals_;
  std::int64_t unit_;  // ns per last decimal
  std::int64_t minute_;  // of the text kept, minutes since the scale's epoch
  std::size_t prefix_ = 0;  // "YYYY-MM-DDThh:mm:"
  char text_[48];
};

/// Parses "YYYY-MM-DD[Thh:mm:ss[.fff...]][Z]" (or a space for 'T'); the scale is given. Returns
/// false on malformed text.
bool parse_iso(std::string_view text, TimeScale scale, Time& out);

}  // namespace attcal
