// SPDX-License-Identifier: MIT
// $--ZDA (nmea_positions.hpp): each input line the fields after "$GPZDA,", followed by a valid
// GGA and GST of its time of day; no date option, so the fixes take their dates from the ZDAs
// (a log without a valid one is an InputError).
#include "nmea_position_sentences.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace attcal::fuzz;
  run_position_sentences(as_text(data, size), {}, [](std::string_view fields) {
    const std::string_view time = first_field(fields);
    return nmea_line("GPZDA," + std::string(fields)) + '\n' + fixed_gga(time) + fixed_gst(time);
  });
  return 0;
}
