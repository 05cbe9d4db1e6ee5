// SPDX-License-Identifier: MIT
#include "logger_tag.hpp"

#include <cstring>

namespace attcal::io::detail {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_space(char c) { return c == ' ' || c == '\t'; }

bool looks_like_date(std::string_view t) {
  return t.size() >= 10 && is_digit(t[0]) && is_digit(t[1]) && is_digit(t[2]) && is_digit(t[3]) &&
         (t[4] == '-' || t[4] == '/') && t[7] == t[4];
}

int two_digits(std::string_view s, std::size_t i) {
  return is_digit(s[i]) && is_digit(s[i + 1]) ? (s[i] - '0') * 10 + (s[i + 1] - '0') : -1;
}

// "hh:mm:ss[.f...][Z]" -> nanoseconds of the day.
bool parse_clock(std::string_view s, std::int64_t& ns) {
  if (!s.empty() && (s.back() == 'Z' || s.back() == 'z')) s.remove_suffix(1);
  if (s.size() < 8 || s[2] != ':' || s[5] != ':') return false;
  const int hh = two_digits(s, 0), mm = two_digits(s, 3), ss = two_digits(s, 6);
  if (hh < 0 || hh > 23 || mm < 0 || mm > 59 || ss < 0 || ss > 60) return false;
  std::int64_t frac = 0;
  if (s.size() > 8) {
    if (s[8] != '.' || s.size() == 9) return false;
    std::int64_t unit = Time::kNsPerSecond;
    for (std::size_t i = 9; i < s.size(); ++i) {
      if (!is_digit(s[i])) return false;
      unit /= 10;  // digits beyond the nanosecond add 0
      frac += (s[i] - '0') * unit;
    }
  }
  ns = ((hh * 60LL + mm) * 60LL + ss) * Time::kNsPerSecond + frac;
  return true;
}

}  // namespace

bool LoggerTagReader::day_start(std::string_view date, std::int64_t& ns) {
  if (cache_valid_ && std::memcmp(cached_date_, date.data(), sizeof cached_date_) == 0) {
    ns = cached_day_ns_;
    return true;
  }
  char iso[10];
  std::memcpy(iso, date.data(), sizeof iso);
  iso[4] = iso[7] = '-';
  Time t;
  if (!parse_iso(std::string_view(iso, sizeof iso), scale_, t)) return false;
  std::memcpy(cached_date_, date.data(), sizeof cached_date_);
  cached_day_ns_ = t.ns();
  cache_valid_ = true;
  ns = cached_day_ns_;
  return true;
}

bool LoggerTagReader::parse_tag(std::string_view date, std::string_view clock, TaggedLine& out) {
  std::int64_t day_ns = 0, clock_ns = 0;
  if (!day_start(date, day_ns) || !parse_clock(clock, clock_ns)) return false;
  out.tag = Time(day_ns + clock_ns, scale_);
  out.has_tag = true;
  return true;
}

TaggedLine LoggerTagReader::split(std::string_view line, char marker) {
  TaggedLine out;
  out.record = line;
  std::size_t pos = 0;
  const std::size_t n = line.size();
  bool expect_clock = false;  // the previous token was a date alone
  std::string_view date;
  while (pos < n) {
    while (pos < n && is_space(line[pos])) ++pos;
    if (pos == n) break;
    std::size_t end = pos;
    while (end < n && !is_space(line[end])) ++end;
    const std::string_view token = line.substr(pos, end - pos);
    if (token.front() == marker) {
      out.record = line.substr(pos);
      break;
    }
    if (expect_clock) {
      expect_clock = false;
      if (!parse_tag(date, token, out)) out.bad_tag = true;
    } else if (!out.has_tag && !out.bad_tag && looks_like_date(token)) {
      date = token.substr(0, 10);
      if (token.size() == 10) {
        expect_clock = true;
      } else if (token[10] != 'T' || !parse_tag(date, token.substr(11), out)) {
        out.bad_tag = true;
      }
    }
    pos = end;
  }
  if (expect_clock) out.bad_tag = true;
  return out;
}

}  // namespace attcal::io::detail
