// SPDX-License-Identifier: MIT
// $--GGA (nmea_positions.hpp): each input line the fields after "$GPGGA,", followed by a valid
// GST of its time of day.
#include "nmea_position_sentences.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace attcal::fuzz;
  run_position_sentences(as_text(data, size), dated_options(), [](std::string_view fields) {
    return nmea_line("GPGGA," + std::string(fields)) + '\n' + fixed_gst(first_field(fields));
  });
  return 0;
}
