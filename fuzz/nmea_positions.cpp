// SPDX-License-Identifier: MIT
// NMEA positions, a whole file (nmea_positions.hpp: GGA + GST dated by ZDA): the bytes as they
// are, and with every '$' line's checksum made valid so that mutated fields reach the decoders.
// Dated by the file's ZDA, and by a date option for files without one.
#include "attcal/io/nmea_positions.hpp"

#include "fuzz_support.hpp"

namespace {

// Each line that starts with '$' (after spaces) with its checksum recomputed.
std::string with_valid_checksums(std::string_view text) {
  std::string out;
  attcal::io::LineCursor cursor(text);
  std::string_view line;
  while (cursor.next(line)) {
    const std::size_t dollar = line.find_first_not_of(" \t");
    if (dollar != std::string_view::npos && line[dollar] == '$') {
      std::string_view body = line.substr(dollar + 1);
      out += line.substr(0, dollar);
      out += attcal::fuzz::nmea_line(body.substr(0, body.find('*')));
    } else {
      out += line;
    }
    out += '\n';
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace attcal;
  const std::string_view raw = fuzz::as_text(data, size);
  const std::string repaired = with_valid_checksums(raw);
  io::PositionReadOptions by_zda;
  io::PositionReadOptions dated;
  dated.has_date = true;
  dated.year = 2014, dated.month = 8, dated.day = 1;
  for (const std::string_view text : {raw, std::string_view(repaired)}) {
    for (const io::PositionReadOptions& o : {by_zda, dated}) {
      fuzz::accepting_input_error(
          [&] { fuzz::check_position_log(io::parse_nmea_positions(text, "fuzz.nmea", o), text, o); });
    }
  }
  return 0;
}
