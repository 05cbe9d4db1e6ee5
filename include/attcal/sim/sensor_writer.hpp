// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Lines of the simulated attitude-sensor log, one per reading, in the formats of FORMATS.md,
/// and the corruptions injected into some of them.
///
///   pashr  $PASHR,hhmmss.sss,HHH.HH,T,RRR.RR,PPP.PP,0.00,sd_r,sd_p,sd_h,2,1*hh     (§2.1)
///          own time of day (the stamp's scale), roll + port up (POS MV), heave 0.
///   psxn   YYYY-MM-DDThh:mm:ss.ssssssZ $PSXN,23,roll,pitch,heading,0.00*hh         (§2.5, §4)
///          roll + port up, pitch + bow up, heading true, heave 0.
///   tss1   YYYY-MM-DDThh:mm:ss.ssssssZ :000000  0000FSRRRR SPPPP                   (§2.2)
///          the 25-column string (no accelerations, the Seapath variant; status F; heave 0),
///          roll + port up and pitch + bow up in 0.01 deg.
///   csv    time_utc,heading_deg,pitch_deg,roll_deg, stamps YYYY-MM-DDThh:mm:ss.sss
/// Roll + port up is the marine roll (+ starboard down) unchanged. Logger tags carry 'Z' only on
/// UTC; with GPST stamps the tag has no zone and the CSV column is time_gpst. Angles are
/// rounded half away from zero to the configured decimals (a heading that rounds to 360 is
/// written 0); NMEA checksums are the XOR of the characters between '$' and '*' (§1).

#include <string>
#include <string_view>

#include "attcal/attitude/conventions.hpp"
#include "attcal/sim/random.hpp"
#include "attcal/sim/scenario.hpp"
#include "attcal/time/time.hpp"

namespace attcal::sim {

/// A damage done to a written line.
enum class LineCorruption {
  none,
  bad_checksum,  ///< NMEA: one digit between '$' and '*' changed, the checksum kept
  garbled,       ///< TSS1, CSV: one digit of an angle replaced by 'X'
  truncated,     ///< cut short: NMEA and CSV lose at least their last angle field, TSS1 is
                 ///< left shorter than 25 columns
};

/// "none", "bad_checksum", "garbled", "truncated".
std::string_view to_string(LineCorruption c);

/// One line of the log: the logger tag (empty for PASHR and CSV) and the sentence or row.
struct SensorLine {
  std::string tag;
  std::string body;
  /// tag + ' ' + body, or the body alone.
  std::string text() const { return tag.empty() ? body : tag + ' ' + body; }
};

/// The log's path inside the output folder: mru/mru.nmea, mru/mru.tss or mru/mru.csv.
std::string sensor_file_name(SensorFormat format);
/// The first line of the file (CSV column names), or empty.
std::string sensor_file_header(const SensorConfig& config);
/// The line of a reading (marine, radians) stamped `stamp`.
SensorLine format_sensor_line(const SensorConfig& config, const Time& stamp, const attitude::MarineAttitude& reading);

/// The kind of corruption a format gets, from a uniform u in [0, 1): NMEA bad checksum or
/// truncated, TSS1 and CSV garbled or truncated, each half the time.
LineCorruption corruption_kind(SensorFormat format, double u);
/// Damages the body of a line as `kind`, the place drawn from rng.
void corrupt_line(SensorLine& line, SensorFormat format, LineCorruption kind, Random& rng);

/// The XOR checksum of the characters of an NMEA body (between '$' and '*').
unsigned nmea_xor(std::string_view body);

}  // namespace attcal::sim
