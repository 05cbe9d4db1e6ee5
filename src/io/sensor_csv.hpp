// SPDX-License-Identifier: MIT
#pragma once
// The attcal sensor CSV (docs/formats/sensor-csv.md): a header naming the columns, then one
// row per sample. Columns: time_utc or time_gpst (ISO 8601 date and time, any decimals, an
// optional Z), and any of heading_deg, pitch_deg, roll_deg in the marine convention (heading
// clockwise from true north, pitch bow up, roll starboard down). Other columns are ignored;
// empty cells are absent angles. Comma separated, no quoting; spaces around cells are ignored.

#include <cstddef>
#include <string>
#include <string_view>

#include "sensor_record.hpp"

namespace attcal::io::detail {

class SensorCsvLayout {
 public:
  /// Reads the header line. Throws InputError(source, line_number, ...) without a time column,
  /// without any angle column, or with a column named twice.
  static SensorCsvLayout from_header(std::string_view header, const std::string& source, std::size_t line_number);

  /// Decodes a data row into r: kind attitude with its full time, or a rejection reason.
  void decode_row(std::string_view row, SensorRecord& r) const;

 private:
  static constexpr std::size_t kAbsent = static_cast<std::size_t>(-1);
  std::size_t columns_ = 0;
  std::size_t time_ = kAbsent, heading_ = kAbsent, pitch_ = kAbsent, roll_ = kAbsent;
  TimeScale scale_ = TimeScale::utc;
};

}  // namespace attcal::io::detail
