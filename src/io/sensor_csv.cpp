// SPDX-License-Identifier: MIT
#include "sensor_csv.hpp"

#include <array>

#include "attcal/core/error.hpp"

namespace attcal::io::detail {
namespace {

constexpr std::size_t kMaxColumns = 64;

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// Splits on commas into at most kMaxColumns trimmed cells; returns the number of cells, or
// kMaxColumns + 1 when there are more.
std::size_t split_cells(std::string_view line, std::array<std::string_view, kMaxColumns>& cells) {
  std::size_t count = 0, start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    if (count == kMaxColumns) return kMaxColumns + 1;
    cells[count++] = trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return count;
    start = comma + 1;
  }
}

}  // namespace

SensorCsvLayout SensorCsvLayout::from_header(std::string_view header, const std::string& source,
                                             std::size_t line_number) {
  if (header.substr(0, 3) == "\xEF\xBB\xBF") header.remove_prefix(3);  // UTF-8 byte order mark
  std::array<std::string_view, kMaxColumns> cells;
  SensorCsvLayout l;
  l.columns_ = split_cells(header, cells);
  if (l.columns_ > kMaxColumns) throw InputError(source, line_number, "sensor CSV header has too many columns");
  auto take = [&](std::size_t& slot, std::size_t i) {
    if (slot != kAbsent) throw InputError(source, line_number, "sensor CSV column '" + std::string(cells[i]) + "' given twice");
    slot = i;
  };
  for (std::size_t i = 0; i < l.columns_; ++i) {
    const std::string_view name = cells[i];
    if (name == "time_utc" || name == "time_gpst") {
      if (l.time_ != kAbsent) throw InputError(source, line_number, "sensor CSV has two time columns");
      l.time_ = i;
      l.scale_ = name == "time_utc" ? TimeScale::utc : TimeScale::gpst;
    } else if (name == "heading_deg") {
      take(l.heading_, i);
    } else if (name == "pitch_deg") {
      take(l.pitch_, i);
    } else if (name == "roll_deg") {
      take(l.roll_, i);
    }
  }
  if (l.time_ == kAbsent) throw InputError(source, line_number, "sensor CSV header has no time_utc or time_gpst column");
  if (l.heading_ == kAbsent && l.pitch_ == kAbsent && l.roll_ == kAbsent) {
    throw InputError(source, line_number, "sensor CSV header has none of heading_deg, pitch_deg, roll_deg");
  }
  return l;
}

void SensorCsvLayout::decode_row(std::string_view row, SensorRecord& r) const {
  std::array<std::string_view, kMaxColumns> cells;
  r.kind = RecordKind::attitude;
  if (split_cells(row, cells) != columns_) {
    r.reject = "wrong number of columns";
    return;
  }
  const std::string_view time = cells[time_];
  if (time.empty()) {
    r.reject = "no time";
    return;
  }
  if (time.size() <= 10 || !parse_iso(time, scale_, r.time)) {
    r.reject = "malformed time";
    return;
  }
  r.own_time = OwnTime::full;
  const std::string_view none;
  if (!read_angle_field(heading_ == kAbsent ? none : cells[heading_], r.heading_deg, r.heading_text) ||
      !read_angle_field(pitch_ == kAbsent ? none : cells[pitch_], r.pitch_deg, r.pitch_text) ||
      !read_angle_field(roll_ == kAbsent ? none : cells[roll_], r.roll_deg, r.roll_text)) {
    r.reject = kMalformedField;
    return;
  }
  check_attitude_ranges(r);
}

}  // namespace attcal::io::detail
