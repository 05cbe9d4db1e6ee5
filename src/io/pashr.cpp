// SPDX-License-Identifier: MIT
#include "pashr.hpp"

#include <cmath>

namespace attcal::io::detail {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// ^\d{6}\.\d{2,3}$ (pynmea2 ASHRATT).
bool looks_like_attitude_time(std::string_view f) {
  if (f.size() != 9 && f.size() != 10) return false;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (i == 6 ? f[i] != '.' : !is_digit(f[i])) return false;
  }
  return true;
}

}  // namespace

void decode_pashr(const NmeaSentence& s, SensorRecord& r) {
  const std::string_view time = s.field(1);
  if (!looks_like_attitude_time(time) && s.field(3) != "T") {
    r.reject = kNotAttitude;
    return;
  }
  r.kind = RecordKind::attitude;
  if (s.size() < 6) {
    r.reject = kTruncated;
    return;
  }
  if (!time.empty()) {
    const auto tod = parse_nmea_time_of_day(time);
    if (!tod) {
      r.reject = "malformed time";
      return;
    }
    r.own_time = OwnTime::time_of_day;
    r.time_of_day_ns = static_cast<std::int64_t>(std::llround(*tod * 1e9));
  }
  if (!read_angle_field(s.field(2), r.heading_deg, r.heading_text) ||
      !read_angle_field(s.field(4), r.roll_deg, r.roll_text) ||
      !read_angle_field(s.field(5), r.pitch_deg, r.pitch_text)) {
    r.reject = kMalformedField;
    return;
  }
  check_attitude_ranges(r);
}

}  // namespace attcal::io::detail
