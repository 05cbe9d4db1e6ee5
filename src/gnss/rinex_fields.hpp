// SPDX-License-Identifier: MIT
#pragma once
// Fixed-column fields of RINEX records: views clipped to the line (RINEX writers drop trailing
// blanks), blank fields told apart from malformed ones, numbers read without allocating.

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace attcal::gnss::detail {

/// Columns [pos, pos + len) of a line (0-based), clipped to its length.
inline std::string_view column(std::string_view line, std::size_t pos, std::size_t len) {
  if (pos >= line.size()) return {};
  return line.substr(pos, len);
}

inline bool is_blank(std::string_view s) {
  for (char c : s) {
    if (c != ' ') return false;
  }
  return true;
}

inline std::string_view trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

inline std::string trimmed(std::string_view s) { return std::string(trim(s)); }

enum class Field { blank, ok, bad };

/// A fixed-point field "[-]ddd.ddd" (RINEX F14.3, F11.7, ...), surrounded by blanks. Digits are
/// accumulated as an integer and divided once by a power of ten: the correctly rounded value, as
/// strtod gives, for up to 18 significant digits (more fall back to from_chars).
inline Field parse_fixed(std::string_view s, double& out) {
  static constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9,
                                      1e10, 1e11, 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18};
  std::size_t i = 0;
  const std::size_t n = s.size();
  while (i < n && s[i] == ' ') ++i;
  if (i == n) return Field::blank;
  std::size_t end = n;
  while (end > i && s[end - 1] == ' ') --end;
  const std::size_t start = i;
  bool negative = false;
  if (s[i] == '-' || s[i] == '+') {
    negative = s[i] == '-';
    ++i;
  }
  std::uint64_t mantissa = 0;
  int digits = 0, decimals = 0;
  bool dot = false;
  for (; i < end; ++i) {
    const char c = s[i];
    if (c >= '0' && c <= '9') {
      mantissa = mantissa * 10 + static_cast<std::uint64_t>(c - '0');
      ++digits;
      if (dot) ++decimals;
    } else if (c == '.' && !dot) {
      dot = true;
    } else {
      return Field::bad;
    }
  }
  if (digits == 0) return Field::bad;
  if (digits > 18) {
    const char* b = s.data() + start + (s[start] == '+' ? 1 : 0);
    const auto [p, ec] = std::from_chars(b, s.data() + end, out);
    return ec == std::errc{} && p == s.data() + end && std::isfinite(out) ? Field::ok : Field::bad;
  }
  const double v = static_cast<double>(mantissa) / kPow10[decimals];
  out = negative ? -v : v;
  return Field::ok;
}

/// An integer field surrounded by blanks.
inline Field parse_int(std::string_view s, int& out) {
  s = trim(s);
  if (s.empty()) return Field::blank;
  if (s.front() == '+') s.remove_prefix(1);
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc{} && p == s.data() + s.size() ? Field::ok : Field::bad;
}

/// A FORTRAN floating-point field (RINEX navigation D19.12: "-1.774230040610E-04", the
/// exponent letter D, d, E or e), surrounded by blanks.
inline Field parse_fortran_double(std::string_view s, double& out) {
  s = trim(s);
  if (s.empty()) return Field::blank;
  char buf[40];
  if (s.size() >= sizeof buf) return Field::bad;
  std::size_t k = 0;
  for (char c : s) buf[k++] = (c == 'D' || c == 'd') ? 'E' : c;
  const char* b = buf;
  if (*b == '+') ++b;
  const auto [p, ec] = std::from_chars(b, buf + k, out);
  return ec == std::errc{} && p == buf + k && std::isfinite(out) ? Field::ok : Field::bad;
}

/// Seconds "ss.sssssss" (F11.7 and the like) as whole nanoseconds, exactly; false when
/// malformed or outside [0, 61).
inline bool parse_seconds_ns(std::string_view s, std::int64_t& ns) {
  s = trim(s);
  if (s.empty()) return false;
  std::int64_t whole = 0, frac = 0, scale = 1'000'000'000;
  std::size_t i = 0, digits = 0;
  for (; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i, ++digits) whole = whole * 10 + (s[i] - '0');
  if (digits == 0 || digits > 2) return false;
  if (i < s.size()) {
    if (s[i] != '.') return false;
    for (++i; i < s.size(); ++i) {
      if (s[i] < '0' || s[i] > '9') return false;
      scale /= 10;
      frac += (s[i] - '0') * scale;  // digits beyond the nanosecond add 0
    }
  }
  if (whole > 60) return false;
  ns = whole * 1'000'000'000 + frac;
  return true;
}

}  // namespace attcal::gnss::detail
