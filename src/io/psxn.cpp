// SPDX-License-Identifier: MIT
#include "psxn.hpp"

namespace attcal::io::detail {
namespace {

// A quality field "0", "1" or "2"; -1 when malformed.
int quality_value(std::string_view f) {
  return f.size() == 1 && f[0] >= '0' && f[0] <= '2' ? f[0] - '0' : -1;
}

void decode_quality(const NmeaSentence& s, SensorRecord& r) {
  r.kind = RecordKind::quality;
  if (s.size() < 6) {
    r.reject = kTruncated;
    return;
  }
  const int head = quality_value(s.field(4));
  const int roll_pitch = quality_value(s.field(5));
  if (quality_value(s.field(2)) < 0 || quality_value(s.field(3)) < 0 || head < 0 || roll_pitch < 0) {
    r.reject = kMalformedField;
    return;
  }
  r.heading_void = head == 2;
  r.roll_pitch_void = roll_pitch == 2;
}

void decode_attitude(const NmeaSentence& s, SensorRecord& r) {
  r.kind = RecordKind::attitude;
  r.takes_quality = true;
  if (s.size() < 5) {
    r.reject = kTruncated;
    return;
  }
  if (!read_angle_field(s.field(2), r.roll_deg, r.roll_text) ||
      !read_angle_field(s.field(3), r.pitch_deg, r.pitch_text) ||
      !read_angle_field(s.field(4), r.heading_deg, r.heading_text)) {
    r.reject = kMalformedField;
    return;
  }
  check_attitude_ranges(r);
}

}  // namespace

void decode_psxn(const NmeaSentence& s, SensorRecord& r) {
  const std::string_view id = s.field(1);
  if (id == "23") {
    decode_attitude(s, r);
  } else if (id == "20") {
    decode_quality(s, r);
  } else {
    r.reject = kNotAttitude;
  }
}

}  // namespace attcal::io::detail
