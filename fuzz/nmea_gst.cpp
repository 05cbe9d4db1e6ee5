// SPDX-License-Identifier: MIT
// $--GST (nmea_positions.hpp): each input line the fields after "$GPGST,", preceded by a valid
// GGA of its time of day, so that the error statistics become the fix's covariance.
#include "nmea_position_sentences.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace attcal::fuzz;
  run_position_sentences(as_text(data, size), dated_options(), [](std::string_view fields) {
    return fixed_gga(first_field(fields)) + nmea_line("GPGST," + std::string(fields)) + '\n';
  });
  return 0;
}
