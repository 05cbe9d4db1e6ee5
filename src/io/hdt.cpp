// SPDX-License-Identifier: MIT
#include "hdt.hpp"

namespace attcal::io::detail {

void decode_hdt(const NmeaSentence& s, SensorRecord& r) {
  r.kind = RecordKind::attitude;
  if (s.size() < 2) {
    r.reject = kTruncated;
    return;
  }
  if (!read_angle_field(s.field(1), r.heading_deg, r.heading_text)) {
    r.reject = kMalformedField;
    return;
  }
  check_attitude_ranges(r);
}

}  // namespace attcal::io::detail
