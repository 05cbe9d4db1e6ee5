// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Splitting a text line into fields and reading numbers from them, without allocating: the
/// fast path of the position readers (std::from_chars, views into the caller's line).

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <string_view>

namespace attcal::io::detail {

/// The fields of one line, as views into it. Holds at most kMax; `overflow` says there were more.
class LineFields {
 public:
  static constexpr std::size_t kMax = 64;

  std::size_t size() const { return count_; }
  bool overflow() const { return overflow_; }
  std::string_view operator[](std::size_t i) const { return fields_[i]; }

  /// Fields separated by runs of space, tab or comma (RTKLIB's separators; a stray CR too);
  /// empty fields vanish.
  void split_runs(std::string_view line) {
    count_ = 0;
    overflow_ = false;
    const char* p = line.data();
    const char* const end = p + line.size();
    while (true) {
      while (p != end && is_run_separator(*p)) ++p;
      if (p == end) return;
      const char* start = p;
      while (p != end && !is_run_separator(*p)) ++p;
      if (count_ == kMax) {
        overflow_ = true;
        return;
      }
      fields_[count_++] = std::string_view(start, static_cast<std::size_t>(p - start));
    }
  }

  /// Fields separated by single commas, each trimmed of spaces and tabs; empty fields are kept.
  void split_commas(std::string_view line) {
    count_ = 0;
    overflow_ = false;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      if (count_ == kMax) {
        overflow_ = true;
        return;
      }
      fields_[count_++] = trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
      if (comma == std::string_view::npos) return;
      start = comma + 1;
    }
  }

  static std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
    return s;
  }

 private:
  static bool is_run_separator(char c) { return c == ' ' || c == '\t' || c == ',' || c == '\r'; }

  std::array<std::string_view, kMax> fields_{};
  std::size_t count_ = 0;
  bool overflow_ = false;
};

/// A whole field as a finite decimal number (a leading '+' allowed); false otherwise (empty,
/// trailing characters, nan, inf, out of the double range).
inline bool parse_field_double(std::string_view s, double& out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty() || s.front() == '+') return false;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc{} && p == s.data() + s.size() && std::isfinite(out);
}

/// A whole field as a decimal integer; false otherwise.
inline bool parse_field_int(std::string_view s, int& out) {
  if (s.empty()) return false;
  const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc{} && p == s.data() + s.size();
}

/// True when the line holds only spaces, tabs and carriage returns.
inline bool is_blank_line(std::string_view line) {
  for (char c : line) {
    if (c != ' ' && c != '\t' && c != '\r') return false;
  }
  return true;
}

}  // namespace attcal::io::detail
