// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Angles written in degrees, arc minutes and arc seconds the way the paper's tables write them
/// (Tables 2 and 3: `7' 24.60"`, `51.12"`, `27' 19.80"`), for reports.
///
/// Form, by magnitude after rounding to the requested decimals of an arc second:
///   below 1'      `SS.ss"`              e.g. `51.12"`, `0.50"`
///   1' to 1 deg   `M' SS.ss"`           e.g. `7' 24.60"`, `1' 05.00"` (seconds two digits)
///   1 deg or more `D° MM' SS.ss"`       e.g. `1° 02' 03.00"` (minutes and seconds two digits)
/// A negative angle takes a leading minus (`-7' 24.60"`); an angle that rounds to zero has none.
/// The degree sign is U+00B0 in UTF-8. Components always carry their unit mark, so a value is
/// never ambiguous between minutes and seconds.

#include <string>
#include <string_view>

namespace attcal::calibration {

/// Formats an angle (radians, any sign and size) as described above, with `decimals` (0..6)
/// decimals of an arc second. A non-finite angle, or one beyond 1e6 rad in size (no angle the
/// library produces), formats as "n/a".
std::string format_dms(double angle_rad, int decimals = 2);

/// Parses what format_dms writes, and the paper's spacing-free form (`7'24.60"`): an optional
/// sign, then degrees (°), minutes (') and seconds (") in that order, each optional but at least
/// one present, blanks allowed around them. Only the last component may have a fraction; below a
/// larger unit, minutes and seconds must be under 60. Returns false (and leaves angle_rad
/// unchanged) on anything else.
bool parse_dms(std::string_view text, double& angle_rad);

}  // namespace attcal::calibration
