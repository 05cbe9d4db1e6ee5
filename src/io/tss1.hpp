// SPDX-License-Identifier: MIT
#pragma once
// TSS1 motion record (FORMATS.md §2.2; examples/tss1.txt): exactly 25 characters, read by
// column, never by whitespace-separated token; no checksum, no time (the logger's tag gives
// it).
//   col 1 ':'   2-3 sway acc (hex)   4-7 heave acc (hex)   8 ' '   9 heave sign   10-13 heave cm
//   14 status   15 roll sign   16-19 roll 0.01 deg   20 ' '   21 pitch sign   22-25 pitch 0.01 deg
// Sign columns are ' ' (positive) or '-'. Seapath's ":000000" header (no accelerations) is
// accepted.
//
// Mapping to the marine convention: none needed. Roll + port up is starboard down, pitch +
// bow up; no heading (NaN). TSS1 roll is usually the TSS definition (Kongsberg EK80 help:
// "different from the Euler angles"): describe the sensor with RollDefinition::tss.
//
// Status (col 14): U/G/H/F (unaided, GNSS-, heading-, full-aided) are settled; a space (TSS
// 335B) carries no status and is accepted. Lower case u/g/h/f means settling ("data not yet
// stable"): such records are rejected as "sensor settling", because a calibration must not use
// a sensor that has not settled.

#include <string_view>

#include "sensor_record.hpp"

namespace attcal::io::detail {

/// Length of a TSS1 record without its line end.
inline constexpr std::size_t kTss1Length = 25;

/// Decodes a TSS1 record (the line without a logger tag and line end) into r.
void decode_tss1(std::string_view record, SensorRecord& r);

}  // namespace attcal::io::detail
