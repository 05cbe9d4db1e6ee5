// SPDX-License-Identifier: MIT
#include "prdid.hpp"

namespace attcal::io::detail {

void decode_prdid(const NmeaSentence& s, SensorRecord& r) {
  r.kind = RecordKind::attitude;
  if (s.size() < 4) {
    r.reject = kTruncated;
    return;
  }
  if (!read_angle_field(s.field(1), r.pitch_deg, r.pitch_text) ||
      !read_angle_field(s.field(2), r.roll_deg, r.roll_text) ||
      !read_angle_field(s.field(3), r.heading_deg, r.heading_text)) {
    r.reject = kMalformedField;
    return;
  }
  check_attitude_ranges(r);
}

}  // namespace attcal::io::detail
