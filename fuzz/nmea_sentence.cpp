// SPDX-License-Identifier: MIT
// NMEA framing and the field parsers every NMEA reader shares (nmea_sentence.hpp), each line of
// the input framed and every field given to each parser. Checked against the format
// (FORMATS.md §1): a framed sentence's fields joined by commas are its body; a number is finite;
// a time of day is "hhmmss[.s...]" and its seconds of day; a latitude "ddmm[.m...]" and a
// longitude "dddmm[.m...]" with N/S, E/W are degrees + minutes / 60 with the hemisphere's sign.
#include <cmath>
#include <optional>

#include "fuzz_support.hpp"

namespace {

using namespace attcal;

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// "d...d[.d...]": exactly `whole` digits before the point, digits only after it.
bool has_layout(std::string_view s, std::size_t whole) {
  if (s.size() < whole) return false;
  for (std::size_t i = 0; i < whole; ++i) {
    if (!is_digit(s[i])) return false;
  }
  if (s.size() == whole) return true;
  if (s[whole] != '.') return false;
  for (std::size_t i = whole + 1; i < s.size(); ++i) {
    if (!is_digit(s[i])) return false;
  }
  return true;
}

int digits_value(std::string_view s) {
  int v = 0;
  for (char c : s) v = v * 10 + (c - '0');
  return v;
}

double decimal_value(std::string_view s) {  // "dd[.d...]", plain digits
  double v = 0.0;
  std::size_t i = 0;
  for (; i < s.size() && s[i] != '.'; ++i) v = v * 10 + (s[i] - '0');
  double unit = 0.1;
  for (++i; i < s.size(); ++i, unit /= 10) v += (s[i] - '0') * unit;
  return v;
}

// Relative agreement of a parsed value with the digit-by-digit reference (a few ulps of round-off).
bool close(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, std::abs(b)); }

void check_angle(std::string_view value, std::string_view hemisphere, std::size_t degree_digits,
                 const std::optional<double>& parsed, char positive, char negative, double limit) {
  if (!parsed) return;
  fuzz::check(has_layout(value, degree_digits + 2), "an accepted latitude/longitude has the ddmm.mmm layout");
  fuzz::check(hemisphere.size() == 1 && (hemisphere[0] == positive || hemisphere[0] == negative),
              "an accepted latitude/longitude has its hemisphere");
  const double deg = digits_value(value.substr(0, degree_digits)) + decimal_value(value.substr(degree_digits)) / 60.0;
  fuzz::check(close(std::abs(*parsed), deg), "latitude/longitude = degrees + minutes / 60");
  fuzz::check(*parsed == 0.0 || (*parsed < 0.0) == (hemisphere[0] == negative), "the hemisphere gives the sign");
  fuzz::check(std::abs(*parsed) <= limit, "latitude/longitude within its range");
}

void check_fields(const io::NmeaSentence& s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    const std::string_view f = s.field(i);
    if (const auto v = io::parse_nmea_number(f)) fuzz::check(std::isfinite(*v), "a number is finite");
    if (const auto t = io::parse_nmea_time_of_day(f)) {
      fuzz::check(has_layout(f, 6), "an accepted time of day is hhmmss[.sss]");
      const double expected = digits_value(f.substr(0, 2)) * 3600.0 + digits_value(f.substr(2, 2)) * 60.0 +
                              decimal_value(f.substr(4));
      fuzz::check(close(*t, expected), "time of day = hh * 3600 + mm * 60 + ss");
      // A leap second (23:59:60.x) counts past 86400.
      fuzz::check(*t >= 0.0 && *t < 86401.0, "time of day within [0, 86401)");
    }
    const std::string_view next = s.field(i + 1);
    check_angle(f, next, 2, io::parse_nmea_latitude(f, next), 'N', 'S', 90.0);
    check_angle(f, next, 3, io::parse_nmea_longitude(f, next), 'E', 'W', 180.0);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  io::LineCursor cursor(fuzz::as_text(data, size));
  std::string_view line;
  io::NmeaSentence s;
  while (cursor.next(line)) {
    if (io::NmeaSentence::parse(line, s) != io::NmeaFrameError::none) continue;
    std::string_view body = line.substr(1);
    while (!body.empty() && (body.back() == '\r' || body.back() == '\n')) body.remove_suffix(1);
    const std::size_t star = body.rfind('*');
    fuzz::check(s.checksum_present() == (star != std::string_view::npos), "a checksum is present when '*' is");
    body = body.substr(0, star);
    std::string joined(s.field(0));
    for (std::size_t i = 1; i < s.size(); ++i) joined.append(",").append(s.field(i));
    fuzz::check(s.size() >= 1 && s.size() <= io::NmeaSentence::kMaxFields && joined == body,
                "the fields joined by commas are the body");
    check_fields(s);
  }
  return 0;
}
