// SPDX-License-Identifier: MIT
#include "attcal/io/nmea_sentence.hpp"

#include <charconv>
#include <cmath>

namespace attcal::io {
namespace {

int hex_value(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

std::optional<double> parse_degrees_minutes(std::string_view v, std::size_t degree_digits, double limit) {
  const std::size_t dot = v.find('.');
  const std::size_t int_len = dot == std::string_view::npos ? v.size() : dot;
  if (int_len != degree_digits + 2) return std::nullopt;
  for (std::size_t i = 0; i < v.size(); ++i) {  // digits and the point: no sign in either part
    if (i != dot && (v[i] < '0' || v[i] > '9')) return std::nullopt;
  }
  int deg = 0;
  auto [p, ec] = std::from_chars(v.data(), v.data() + degree_digits, deg);
  if (ec != std::errc{} || p != v.data() + degree_digits) return std::nullopt;
  const auto minutes = parse_nmea_number(v.substr(degree_digits));
  if (!minutes || *minutes < 0.0 || *minutes >= 60.0) return std::nullopt;
  const double value = deg + *minutes / 60.0;
  if (value > limit) return std::nullopt;
  return value;
}

}  // namespace

std::string_view to_string(NmeaFrameError e) {
  switch (e) {
    case NmeaFrameError::none: return "ok";
    case NmeaFrameError::no_dollar: return "not an NMEA sentence";
    case NmeaFrameError::bad_checksum: return "bad checksum";
    case NmeaFrameError::bad_checksum_format: return "malformed checksum";
    case NmeaFrameError::too_many_fields: return "too many fields";
  }
  return "unknown";
}

unsigned nmea_checksum(std::string_view body) {
  unsigned x = 0;
  for (char c : body) x ^= static_cast<unsigned char>(c);
  return x;
}

NmeaFrameError NmeaSentence::parse(std::string_view line, NmeaSentence& out) {
  while (!line.empty() && (line.back() == '\r' || line.back() == '\n')) line.remove_suffix(1);
  if (line.empty() || line.front() != '$') return NmeaFrameError::no_dollar;
  std::string_view body = line.substr(1);
  out.checksum_present_ = false;
  if (const std::size_t star = body.rfind('*'); star != std::string_view::npos) {
    const std::string_view cs = body.substr(star + 1);
    body = body.substr(0, star);
    if (cs.size() != 2) return NmeaFrameError::bad_checksum_format;
    const int hi = hex_value(cs[0]), lo = hex_value(cs[1]);
    if (hi < 0 || lo < 0) return NmeaFrameError::bad_checksum_format;
    if (static_cast<unsigned>(hi * 16 + lo) != nmea_checksum(body)) return NmeaFrameError::bad_checksum;
    out.checksum_present_ = true;
  }
  out.count_ = 0;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = body.find(',', start);
    if (out.count_ == kMaxFields) return NmeaFrameError::too_many_fields;
    out.fields_[out.count_++] = body.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return NmeaFrameError::none;
}

std::string_view NmeaSentence::type() const {
  const std::string_view a = address();
  if (!a.empty() && a.front() == 'P') return a;
  return a.size() > 2 ? a.substr(2) : a;
}

std::optional<double> parse_nmea_number(std::string_view f) {
  if (f.empty()) return std::nullopt;
  if (f.front() == '+') f.remove_prefix(1);
  if (f.empty() || f.front() == '+' || (f.front() == '-' && f.size() == 1)) return std::nullopt;
  double v = 0.0;
  auto [p, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
  if (ec != std::errc{} || p != f.data() + f.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::optional<double> parse_nmea_time_of_day(std::string_view f) {
  if (f.size() < 6) return std::nullopt;
  if (f.size() > 6 && f[6] != '.') return std::nullopt;  // hhmmss, then nothing or '.' and digits
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (i != 6 && (f[i] < '0' || f[i] > '9')) return std::nullopt;
  }
  const int hh = (f[0] - '0') * 10 + (f[1] - '0');
  const int mm = (f[2] - '0') * 10 + (f[3] - '0');
  const auto ss = parse_nmea_number(f.substr(4));
  if (!ss || hh > 23 || mm > 59 || *ss < 0.0 || *ss >= 61.0) return std::nullopt;
  return hh * 3600.0 + mm * 60.0 + *ss;
}

std::optional<double> parse_nmea_latitude(std::string_view value, std::string_view hemisphere) {
  auto v = parse_degrees_minutes(value, 2, 90.0);
  if (!v) return std::nullopt;
  if (hemisphere == "N") return *v;
  if (hemisphere == "S") return -*v;
  return std::nullopt;
}

std::optional<double> parse_nmea_longitude(std::string_view value, std::string_view hemisphere) {
  auto v = parse_degrees_minutes(value, 3, 180.0);
  if (!v) return std::nullopt;
  if (hemisphere == "E") return *v;
  if (hemisphere == "W") return -*v;
  return std::nullopt;
}

}  // namespace attcal::io
