// SPDX-License-Identifier: MIT
#pragma once
// The per-sentence NMEA position targets (nmea_gga, nmea_gst, nmea_zda): each input line is the
// fields of one sentence, framed with a valid checksum, and the target adds the sentences it
// needs to become a record (a GGA with its GST at the same time of day, dated), so that every
// field of the fuzzed sentence is decoded and used as the reader uses it.
#include <functional>

#include "attcal/io/nmea_positions.hpp"
#include "fuzz_support.hpp"

namespace attcal::fuzz {

/// The first comma field of a line (the time of day of GGA, GST and ZDA).
inline std::string_view first_field(std::string_view fields) { return fields.substr(0, fields.find(',')); }

/// A GGA at a time of day: a fixed solution off Namibia (the NBP1406 log's position), 10 satellites.
inline std::string fixed_gga(std::string_view time) {
  return nmea_line("GPGGA," + std::string(time) + ",2200.112071,S,01756.360200,W,4,10,0.9,1.04,M,20.1,M,,") + '\n';
}

/// A GST at a time of day: 1-sigma ellipse 12 x 8 mm at 35 deg, 10/11/25 mm lat/lon/alt.
inline std::string fixed_gst(std::string_view time) {
  return nmea_line("GPGST," + std::string(time) + ",0.8,0.012,0.008,35.0,0.010,0.011,0.025") + '\n';
}

/// Builds the log line by line with `sentences` (fuzzed fields of one line -> NMEA text), then
/// reads it as the tool does and checks the log.
inline void run_position_sentences(std::string_view input, const io::PositionReadOptions& o,
                                   const std::function<std::string(std::string_view)>& sentences) {
  std::string text;
  io::LineCursor cursor(input);
  std::string_view line;
  while (cursor.next(line)) text += sentences(line.substr(0, line.find_first_of("*\r")));
  accepting_input_error([&] { check_position_log(io::parse_nmea_positions(text, "fuzz.nmea", o), text, o); });
}

/// The date of the NBP1406 log, for logs without a ZDA.
inline io::PositionReadOptions dated_options() {
  io::PositionReadOptions o;
  o.has_date = true;
  o.year = 2014, o.month = 8, o.day = 1;
  return o;
}

}  // namespace attcal::fuzz
