// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Applying a correction to a sensor log in the sensor's own terms (`attcal correct`): every
/// attitude record is rewritten so that reading the corrected log gives the original samples
/// plus the correction, in the marine convention. Each angle is converted back through the
/// sensor's convention (sensor_convention.hpp: flips, heading offset, TSS roll) and written in
/// its field as the sensor wrote it:
///   - the same number of decimals, an explicit '+' and a zero-padded integer part kept;
///   - TSS1 columns stay fixed width (sign column + four digits of 0.01 deg);
///   - a field whose value rounds to its old text is left as it was; empty fields stay empty;
///   - the NMEA checksum is recomputed in the case the sentence used (digits-only checksums take
///     the case last seen in the file, upper case at first); a sentence without one gets none.
/// The logger tag, the line ends and every other line are kept byte for byte. Records the reader
/// rejects (bad checksum, out of range, ...) are left unchanged; TSS1 records rejected only for
/// their settling status are corrected like the others.

#include <cstddef>
#include <string>
#include <string_view>

#include "attcal/io/sensor_log.hpp"

namespace attcal::io {

/// A correction in the marine convention (design.md: correction = -mean(sensor - gnss)),
/// radians, added to the readings: heading clockwise, pitch bow up, roll starboard down.
struct AngleCorrection {
  double heading_rad = 0.0;
  double pitch_rad = 0.0;
  double roll_rad = 0.0;
};

/// What the corrector did, per line.
struct CorrectionCounts {
  std::size_t lines = 0;      ///< every line of the text
  std::size_t corrected = 0;  ///< attitude records rewritten with the correction
  std::size_t unchanged = 0;  ///< other lines (and rejected records), copied byte for byte
  /// Attitude records left unchanged because a corrected angle cannot be written: beyond 90 deg
  /// of pitch or roll (the reader's range), a TSS roll without a convertible pitch.
  std::size_t uncorrectable = 0;
};

/// Returns the log text with `add_rad` applied to every attitude record, in the sensor's format
/// and sign convention (options.format and options.convention, as the reader uses them). Time
/// options are not used. Throws InputError (like parse_sensor_log, but naming no file: the
/// caller adds it) for a CSV without a usable header. `counts`, when given, receives the
/// per-line accounting.
std::string correct_sensor_log(std::string_view text, const SensorReadOptions& options,
                               const AngleCorrection& add_rad, CorrectionCounts* counts = nullptr);

}  // namespace attcal::io
