// SPDX-License-Identifier: MIT
#include "attcal/io/logger_clock.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "attcal/io/nmea_sentence.hpp"
#include "attcal/io/text_file.hpp"
#include "attcal/time/leap_seconds.hpp"
#include "line_fields.hpp"
#include "logger_tag.hpp"

namespace attcal::io {
namespace {

// A UTC date and time of day, validated (the calendar round trip rejects 31 June).
std::optional<Time> utc_time(int year, int month, int day, double seconds_of_day) {
  if (year < Time::kMinYear || year > Time::kMaxYear || month < 1 || month > 12 || day < 1 || day > 31) {
    return std::nullopt;
  }
  const Time midnight = Time::from_calendar({year, month, day, 0, 0, 0.0}, TimeScale::utc);
  const CalendarTime back = midnight.calendar();
  if (back.year != year || back.month != month || back.day != day) return std::nullopt;
  return midnight.plus_seconds(seconds_of_day);
}

// $--ZDA,hhmmss.ss,dd,mm,yyyy[,zh,zm]
std::optional<Time> zda_time(const NmeaSentence& s) {
  const auto tod = parse_nmea_time_of_day(s.field(1));
  int day = 0, month = 0, year = 0;
  if (!tod || !detail::parse_field_int(s.field(2), day) || !detail::parse_field_int(s.field(3), month) ||
      !detail::parse_field_int(s.field(4), year)) {
    return std::nullopt;
  }
  return utc_time(year, month, day, *tod);
}

// $--RMC,hhmmss.ss,A,lat,N,lon,E,sog,cog,ddmmyy,...
std::optional<Time> rmc_time(const NmeaSentence& s) {
  const auto tod = parse_nmea_time_of_day(s.field(1));
  const std::string_view date = s.field(9);
  if (!tod || date.size() != 6) return std::nullopt;
  int ddmmyy = 0;
  if (!detail::parse_field_int(date, ddmmyy) || ddmmyy < 0) return std::nullopt;
  const int yy = ddmmyy % 100;
  return utc_time(yy >= 80 ? 1900 + yy : 2000 + yy, (ddmmyy / 100) % 100, ddmmyy / 10000, *tod);
}

// What is wrong with a sentence `d` seconds behind the logger; empty when nothing.
std::string verdict(double d) {
  if (std::abs(d) <= kClockTolerance_s) return {};
  const double k_weeks = std::round(d / kGpsRollover_s);
  if (k_weeks != 0.0 && std::abs(d - k_weeks * kGpsRollover_s) <= kClockTolerance_s) {
    const double k = std::abs(k_weeks);
    return fmt::format("{}1024 weeks {} (GPS week-number rollover)", k == 1.0 ? "" : fmt::format("{} x ", k),
                       k_weeks > 0 ? "early" : "late");
  }
  const double k_days = std::round(d / 86400.0);
  if (k_days != 0.0 && std::abs(d - k_days * 86400.0) <= kClockTolerance_s) {
    const double k = std::abs(k_days);
    return fmt::format("date {} day{} {}", k, k == 1.0 ? "" : "s", k_days > 0 ? "early" : "late");
  }
  return fmt::format("disagrees with the logger by more than {} s", kClockTolerance_s);
}

class ClockChecker {
 public:
  ClockChecker(const std::string& source, TimeScale scale) : tags_(scale) { out_.source = source; }

  void line(std::string_view line, std::size_t n) {
    ++out_.lines_read;
    if (detail::is_blank_line(line)) return out_.rejected.add("blank line", n);
    const detail::TaggedLine tagged = tags_.split(line, '$');
    if (tagged.bad_tag) return out_.rejected.add("bad time tag", n);
    const NmeaFrameError e = NmeaSentence::parse(tagged.record, s_);
    if (e != NmeaFrameError::none) return out_.rejected.add(to_string(e), n);
    const std::string_view type = s_.type();
    const bool zda = type == "ZDA";
    if (!zda && type != "RMC") return out_.rejected.add("not a ZDA or RMC sentence", n);
    if (!tagged.has_tag) return out_.rejected.add("no time tag", n);
    const std::optional<Time> t = zda ? zda_time(s_) : rmc_time(s_);
    if (!t) return out_.rejected.add(zda ? "bad ZDA" : "bad RMC", n);
    ++out_.lines_compared;
    const double d = seconds_between(to_utc(tagged.tag), *t);
    Kind& k = zda ? zda_ : rmc_;
    ++k.compared;
    const std::string why = verdict(d);
    if (why.empty()) {
      k.offsets.push_back(d);
    } else {
      out_.untrusted.add(fmt::format("{}: {}", type, why), n);
    }
  }

  LoggerClockCheck end() {
    for (auto [kind, name] : {std::pair{&zda_, "ZDA"}, std::pair{&rmc_, "RMC"}}) {
      if (kind->compared == 0) continue;
      ClockSentences c;
      c.type = name;
      c.compared = kind->compared;
      std::vector<double>& d = kind->offsets;
      c.consistent = d.size();
      if (!d.empty()) {
        std::sort(d.begin(), d.end());
        const std::size_t m = d.size() / 2;
        c.median_s = d.size() % 2 == 1 ? d[m] : 0.5 * (d[m - 1] + d[m]);
        c.min_s = d.front();
        c.max_s = d.back();
      }
      out_.sentences.push_back(c);
    }
    return std::move(out_);
  }

 private:
  struct Kind {
    std::size_t compared = 0;
    std::vector<double> offsets;  // of the consistent ones
  };

  detail::LoggerTagReader tags_;
  NmeaSentence s_;
  Kind zda_, rmc_;
  LoggerClockCheck out_;
};

}  // namespace

LoggerClockCheck check_logger_clock(std::string_view text, const std::string& source, TimeScale logger_scale) {
  ClockChecker checker(source, logger_scale);
  LineCursor cursor(text);
  std::string_view line;
  while (cursor.next(line)) checker.line(line, cursor.number());
  return checker.end();
}

LoggerClockCheck read_logger_clock(const std::string& path, TimeScale logger_scale) {
  ClockChecker checker(path, logger_scale);
  FileLines lines(path);
  std::string_view line;
  while (lines.next(line)) checker.line(line, lines.number());
  return checker.end();
}

}  // namespace attcal::io
