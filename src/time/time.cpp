// SPDX-License-Identifier: MIT
#include "attcal/time/time.hpp"

#include <fmt/compile.h>

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <limits>

namespace attcal {
namespace {

namespace chr = std::chrono;

// Days from 1970-01-01 to the GPS epoch 1980-01-06.
constexpr std::int64_t kGpsEpochDaysSinceUnix =
    chr::sys_days{chr::year{1980} / chr::January / 6}.time_since_epoch().count();

std::int64_t days_from_civil(int y, int m, int d) {
  const chr::sys_days days{chr::year{y} / chr::month{static_cast<unsigned>(m)} /
                           chr::day{static_cast<unsigned>(d)}};
  return days.time_since_epoch().count() - kGpsEpochDaysSinceUnix;
}

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  std::int64_t q = a / b;
  return (a % b != 0 && ((a < 0) != (b < 0))) ? q - 1 : q;
}

// A fixed-width field of decimal digits: no sign (from_chars would take "-1" for a minute).
bool parse_digits(std::string_view s, int& out) {
  if (s.empty()) return false;
  out = 0;
  for (const char c : s) {
    if (c < '0' || c > '9') return false;
    out = out * 10 + (c - '0');
  }
  return true;
}

}  // namespace

std::string_view to_string(TimeScale scale) { return scale == TimeScale::gpst ? "gpst" : "utc"; }

Time Time::from_calendar(const CalendarTime& c, TimeScale scale) {
  const std::int64_t days = days_from_civil(c.year, c.month, c.day);
  const std::int64_t whole = static_cast<std::int64_t>(std::floor(c.second));
  const auto frac_ns = static_cast<std::int64_t>(std::llround((c.second - static_cast<double>(whole)) * 1e9));
  const std::int64_t ns = days * kNsPerDay +
                          ((c.hour * 60LL + c.minute) * 60LL + whole) * kNsPerSecond + frac_ns;
  return Time(ns, scale);
}

Time Time::from_gps_week_tow(int week, double tow_s) {
  const auto tow_ns = static_cast<std::int64_t>(std::llround(tow_s * 1e9));
  return Time(static_cast<std::int64_t>(week) * 7 * kNsPerDay + tow_ns, TimeScale::gpst);
}

std::int64_t Time::day_number() const { return floor_div(ns_, kNsPerDay); }

std::int64_t Time::ns_of_day() const { return ns_ - day_number() * kNsPerDay; }

CalendarTime Time::calendar() const {
  const chr::sys_days days{chr::days{day_number() + kGpsEpochDaysSinceUnix}};
  const chr::year_month_day ymd{days};
  const std::int64_t in_day = ns_of_day();
  const std::int64_t sec = in_day / kNsPerSecond;
  CalendarTime c;
  c.year = static_cast<int>(ymd.year());
  c.month = static_cast<int>(static_cast<unsigned>(ymd.month()));
  c.day = static_cast<int>(static_cast<unsigned>(ymd.day()));
  c.hour = static_cast<int>(sec / 3600);
  c.minute = static_cast<int>((sec / 60) % 60);
  c.second = static_cast<double>(sec % 60) + static_cast<double>(in_day % kNsPerSecond) * 1e-9;
  return c;
}

Time Time::plus_seconds(double s) const {
  return Time(ns_ + static_cast<std::int64_t>(std::llround(s * 1e9)), scale_);
}

double seconds_between(const Time& a, const Time& b) {
  assert(a.scale() == b.scale() && "times on different scales: convert first");
  return static_cast<double>(a.ns() - b.ns()) * 1e-9;
}

bool earlier(const Time& a, const Time& b) {
  assert(a.scale() == b.scale() && "times on different scales: convert first");
  return a.ns() < b.ns();
}

std::string format_iso(const Time& t, int decimals) { return std::string(IsoTimeFormatter(decimals)(t)); }

IsoTimeFormatter::IsoTimeFormatter(int decimals)
    : decimals_(std::clamp(decimals, 0, 9)), unit_(1), minute_(std::numeric_limits<std::int64_t>::min()) {
  for (int i = decimals_; i < 9; ++i) unit_ *= 10;
}

std::string_view IsoTimeFormatter::operator()(const Time& t) {
  constexpr std::int64_t kNsPerMinute = 60 * Time::kNsPerSecond;
  // Round to the requested decimals first, so 59.9996 s never prints as 60.000.
  const std::int64_t rounded = floor_div(t.ns() + unit_ / 2, unit_) * unit_;
  const std::int64_t minute = floor_div(rounded, kNsPerMinute);
  if (minute != minute_) {
    const CalendarTime c = Time(minute * kNsPerMinute, t.scale()).calendar();
    // Formatted with a format compiled in (no parsing per call).
    prefix_ = static_cast<std::size_t>(
        fmt::format_to(text_, FMT_COMPILE("{:04}-{:02}-{:02}T{:02}:{:02}:"), c.year, c.month, c.day, c.hour, c.minute) -
        text_);
    minute_ = minute;
  }
  const std::int64_t in_minute = rounded - minute * kNsPerMinute;
  const std::int64_t second = in_minute / Time::kNsPerSecond;
  char* end = text_ + prefix_;
  *end++ = static_cast<char>('0' + second / 10);
  *end++ = static_cast<char>('0' + second % 10);
  if (decimals_ > 0) {
    *end++ = '.';
    std::int64_t frac = in_minute % Time::kNsPerSecond / unit_;
    for (int d = decimals_ - 1; d >= 0; --d) {
      end[d] = static_cast<char>('0' + frac % 10);
      frac /= 10;
    }
    end += decimals_;
  }
  return {text_, static_cast<std::size_t>(end - text_)};
}

bool parse_iso(std::string_view s, TimeScale scale, Time& out) {
  if (!s.empty() && (s.back() == 'Z' || s.back() == 'z')) s.remove_suffix(1);
  if (s.size() < 10 || s[4] != '-' || s[7] != '-') return false;
  CalendarTime c;
  if (!parse_digits(s.substr(0, 4), c.year) || !parse_digits(s.substr(5, 2), c.month) ||
      !parse_digits(s.substr(8, 2), c.day)) {
    return false;
  }
  if (c.year < Time::kMinYear || c.year > Time::kMaxYear || c.month < 1 || c.month > 12 || c.day < 1 || c.day > 31) {
    return false;
  }
  if (!chr::year_month_day{chr::year{c.year} / chr::month{static_cast<unsigned>(c.month)} /
                           chr::day{static_cast<unsigned>(c.day)}}
           .ok()) {
    return false;
  }
  if (s.size() > 10) {
    if ((s[10] != 'T' && s[10] != ' ') || s.size() < 19 || s[13] != ':' || s[16] != ':') return false;
    if (!parse_digits(s.substr(11, 2), c.hour) || !parse_digits(s.substr(14, 2), c.minute)) return false;
    int whole = 0;
    if (!parse_digits(s.substr(17, 2), whole)) return false;
    if (c.hour > 23 || c.minute > 59 || whole > 60) return false;
    std::int64_t frac_ns = 0;
    if (s.size() > 19) {
      if (s[19] != '.' || s.size() == 20) return false;
      std::int64_t scale_ns = Time::kNsPerSecond;
      for (std::size_t i = 20; i < s.size(); ++i) {
        const char ch = s[i];
        if (ch < '0' || ch > '9') return false;
        scale_ns /= 10;
        frac_ns += (ch - '0') * scale_ns;  // digits beyond the nanosecond add 0
      }
    }
    c.second = 0.0;
    Time t = Time::from_calendar(c, scale);
    out = Time(t.ns() + whole * Time::kNsPerSecond + frac_ns, scale);
    return true;
  }
  out = Time::from_calendar(c, scale);
  return true;
}

}  // namespace attcal
