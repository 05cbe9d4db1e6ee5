// SPDX-License-Identifier: MIT
#pragma once
// One decoded line of an attitude-sensor log, shared by the format decoders (pashr.hpp,
// psxn.hpp, prdid.hpp, hdt.hpp, tss1.hpp, sensor_csv.hpp), the log reader and the corrector.
// Angles are in degrees after the format's documented mapping (marine signs), NaN where
// absent; the text of each angle is kept so that the corrector can rewrite it in place.

#include <cmath>
#include <cstdint>
#include <limits>
#include <string_view>

#include "attcal/io/nmea_sentence.hpp"
#include "attcal/time/time.hpp"

namespace attcal::io::detail {

enum class RecordKind {
  attitude,  ///< carries angles
  quality,   ///< qualifies the following attitude records ($PSXN,20)
  layout,    ///< describes the following records (the CSV header)
  other,     ///< anything else: rejected under `reject`
};

/// What a record says about its own time.
enum class OwnTime {
  none,         ///< no time (PSXN, PRDID, HDT, TSS1)
  time_of_day,  ///< time of day only ($PASHR): time_of_day_ns
  full,         ///< date and time (CSV): time
};

struct SensorRecord {
  RecordKind kind = RecordKind::other;
  std::string_view reject;  ///< non-empty: why the line is not used

  double heading_deg = std::numeric_limits<double>::quiet_NaN();
  double pitch_deg = std::numeric_limits<double>::quiet_NaN();
  double roll_deg = std::numeric_limits<double>::quiet_NaN();
  /// The text of each angle in the line (empty when absent). For TSS1 it includes the sign
  /// column.
  std::string_view heading_text, pitch_text, roll_text;

  OwnTime own_time = OwnTime::none;
  std::int64_t time_of_day_ns = 0;
  Time time;

  bool checksum_present = true;  ///< false for an NMEA sentence without '*hh'
  /// The angles decoded but the record's own status rejects them (TSS1 settling).
  bool rejected_by_status = false;

  // Quality records: which angles the following attitude records may not be trusted for.
  bool heading_void = false;
  bool roll_pitch_void = false;
  /// Attitude records: whether quality records apply to it ($PSXN,23 after $PSXN,20).
  bool takes_quality = false;
};

/// Rejection reasons shared by the decoders.
inline constexpr std::string_view kNotAttitude = "not an attitude sentence";
inline constexpr std::string_view kTruncated = "truncated";
inline constexpr std::string_view kMalformedField = "malformed field";
inline constexpr std::string_view kInvalidFrame = "invalid attitude frame";

/// Reads an optional angle field: empty leaves the value NaN and returns true; a malformed
/// number returns false.
inline bool read_angle_field(std::string_view field, double& value_deg, std::string_view& text) {
  if (field.empty()) return true;
  const auto v = parse_nmea_number(field);
  if (!v) return false;
  value_deg = *v;
  text = field;
  return true;
}

/// Range checks of a decoded attitude record: heading in [0, 360], |pitch| and |roll| <= 90 deg;
/// a record without any angle is an invalid frame. Sets `reject`.
inline void check_attitude_ranges(SensorRecord& r) {
  if (std::isnan(r.heading_deg) && std::isnan(r.pitch_deg) && std::isnan(r.roll_deg)) {
    r.reject = kInvalidFrame;
  } else if (r.heading_deg < 0.0 || r.heading_deg > 360.0) {
    r.reject = "heading out of range";
  } else if (std::abs(r.pitch_deg) > 90.0) {
    r.reject = "pitch out of range";
  } else if (std::abs(r.roll_deg) > 90.0) {
    r.reject = "roll out of range";
  }
}

}  // namespace attcal::io::detail
