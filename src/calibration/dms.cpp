// SPDX-License-Identifier: MIT
#include "attcal/calibration/dms.hpp"

#include <array>
#include <cassert>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>

#include "attcal/core/angle.hpp"

namespace attcal::calibration {
namespace {

constexpr std::string_view kDegreeSign = "\xC2\xB0";
// Far below the size at which the count of 1e-6" units would overflow a 64-bit integer.
constexpr double kMaxFormattedRad = 1e6;

bool is_blank(char c) { return c == ' ' || c == '\t'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }

void skip_blanks(std::string_view& s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
}

// Reads "digits[.digits]" from the front of s; `fraction` tells whether a '.' was present.
bool read_number(std::string_view& s, double& value, bool& fraction) {
  std::size_t i = 0;
  while (i < s.size() && is_digit(s[i])) ++i;
  const std::size_t whole_digits = i;
  fraction = i < s.size() && s[i] == '.';
  if (fraction) {
    ++i;
    const std::size_t first_fraction = i;
    while (i < s.size() && is_digit(s[i])) ++i;
    if (i == first_fraction) return false;
  }
  if (whole_digits == 0) return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + i, value);
  if (ec != std::errc{} || end != s.data() + i) return false;
  s.remove_prefix(i);
  return true;
}

// Index of the unit mark at the front of s (0 degrees, 1 minutes, 2 seconds), consuming it;
// -1 when there is none.
int read_unit(std::string_view& s) {
  if (s.substr(0, kDegreeSign.size()) == kDegreeSign) {
    s.remove_prefix(kDegreeSign.size());
    return 0;
  }
  if (!s.empty() && s.front() == '\'') {
    s.remove_prefix(1);
    return 1;
  }
  if (!s.empty() && s.front() == '"') {
    s.remove_prefix(1);
    return 2;
  }
  return -1;
}

}  // namespace

std::string format_dms(double angle_rad, int decimals) {
  assert(decimals >= 0 && decimals <= 6 && "format_dms: 0 to 6 decimals");
  if (!std::isfinite(angle_rad) || std::abs(angle_rad) > kMaxFormattedRad) return "n/a";
  std::int64_t per_second = 1;
  for (int i = 0; i < decimals; ++i) per_second *= 10;
  // Round once, in integer units of the last decimal, so that 59.999" carries into 1' 00.00".
  const double arcsec = rad_to_arcsec(angle_rad);
  const std::int64_t units = std::llround(std::abs(arcsec) * static_cast<double>(per_second));
  const char* sign = (arcsec < 0.0 && units != 0) ? "-" : "";
  const std::int64_t whole = units / per_second;
  const auto fraction = static_cast<long long>(units % per_second);
  const auto degrees = static_cast<long long>(whole / 3600);
  const auto minutes = static_cast<long long>(whole / 60 % 60);
  const auto seconds = static_cast<long long>(whole % 60);

  std::array<char, 64> head{};
  if (degrees > 0) {
    std::snprintf(head.data(), head.size(), "%s%lld%s %02lld' %02lld", sign, degrees, kDegreeSign.data(),
                  minutes, seconds);
  } else if (minutes > 0) {
    std::snprintf(head.data(), head.size(), "%s%lld' %02lld", sign, minutes, seconds);
  } else {
    std::snprintf(head.data(), head.size(), "%s%lld", sign, seconds);
  }
  std::string out = head.data();
  if (decimals > 0) {
    const std::string digits = std::to_string(fraction);
    out += '.';
    out.append(static_cast<std::size_t>(decimals) - digits.size(), '0');
    out += digits;
  }
  out += '"';
  return out;
}

bool parse_dms(std::string_view s, double& angle_rad) {
  skip_blanks(s);
  double sign = 1.0;
  if (!s.empty() && (s.front() == '-' || s.front() == '+')) {
    if (s.front() == '-') sign = -1.0;
    s.remove_prefix(1);
    skip_blanks(s);
  }
  constexpr std::array<double, 3> kArcsecPerUnit = {3600.0, 60.0, 1.0};
  double arcsec = 0.0;
  int previous_unit = -1;
  bool previous_had_fraction = false;
  while (!s.empty()) {
    if (previous_had_fraction) return false;  // only the last component may have a fraction
    double value = 0.0;
    if (!read_number(s, value, previous_had_fraction)) return false;
    skip_blanks(s);
    const int unit = read_unit(s);
    if (unit <= previous_unit) return false;  // no mark, or units out of order or repeated
    if (previous_unit >= 0 && value >= 60.0) return false;
    arcsec += value * kArcsecPerUnit[static_cast<std::size_t>(unit)];
    previous_unit = unit;
    skip_blanks(s);
  }
  if (previous_unit < 0) return false;
  angle_rad = sign * arcsec_to_rad(arcsec);
  return true;
}

}  // namespace attcal::calibration
