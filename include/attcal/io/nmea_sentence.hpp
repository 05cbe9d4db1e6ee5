// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// NMEA 0183 framing (FORMATS.md §1), shared by every NMEA reader: '$', talker + type, comma
/// fields, '*' and a two-digit hex XOR checksum of everything between '$' and '*'. Lower-case
/// hex is accepted. Sentences without a checksum are accepted and marked unchecked.

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace attcal::io {

/// Why a line is not a usable NMEA sentence.
enum class NmeaFrameError {
  none,
  no_dollar,       ///< does not start with '$'
  bad_checksum,    ///< checksum present and wrong
  bad_checksum_format,  ///< '*' not followed by exactly two hex digits
  too_many_fields,
};

std::string_view to_string(NmeaFrameError e);

/// A framed sentence: views into the caller's line (valid while the line is).
class NmeaSentence {
 public:
  static constexpr std::size_t kMaxFields = 40;

  /// Frames a line (without or with trailing CR/LF). On failure returns the error.
  static NmeaFrameError parse(std::string_view line, NmeaSentence& out);

  /// The address field: "GPGGA", "PASHR", "PSXN", "HEHDT".
  std::string_view address() const { return fields_[0]; }
  /// The sentence type, ignoring a standard sentence's two-character talker: "GGA" for "GPGGA";
  /// proprietary sentences ('P' + maker) are returned whole: "PASHR", "PSXN", "PRDID".
  std::string_view type() const;
  /// Field i (0 = address). Empty view past the end.
  std::string_view field(std::size_t i) const { return i < count_ && i < kMaxFields ? fields_[i] : std::string_view{}; }
  /// Number of fields including the address.
  std::size_t size() const { return count_; }
  bool checksum_present() const { return checksum_present_; }

 private:
  std::array<std::string_view, kMaxFields> fields_{};
  std::size_t count_ = 0;
  bool checksum_present_ = false;
};

/// XOR of the characters of a sentence body (between '$' and '*').
unsigned nmea_checksum(std::string_view body);

/// Parses a decimal number field (accepts a leading '+', zero padding). nullopt when empty or
/// malformed.
std::optional<double> parse_nmea_number(std::string_view field);

/// Parses "hhmmss[.sss]" into seconds of day [0, 86401) (a leap second, 23:59:60.x, counts past
/// 86400). nullopt when malformed or out of range.
std::optional<double> parse_nmea_time_of_day(std::string_view field);

/// Parses NMEA latitude "ddmm.mmmm" with hemisphere "N"/"S" into degrees; longitude
/// "dddmm.mmmm" with "E"/"W". nullopt when malformed or out of range.
std::optional<double> parse_nmea_latitude(std::string_view value, std::string_view hemisphere);
std::optional<double> parse_nmea_longitude(std::string_view value, std::string_view hemisphere);

}  // namespace attcal::io
