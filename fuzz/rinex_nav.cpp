// SPDX-License-Identifier: MIT
// RINEX navigation files (gnss/rinex_nav_reader.hpp). A header that cannot be interpreted is the
// documented InputError; malformed records are skipped and counted. Checked: the lines counted
// are lines of the text, every reported line among them.
#include "attcal/gnss/rinex_nav_reader.hpp"

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace attcal;
  const std::string_view text = fuzz::as_text(data, size);
  fuzz::accepting_input_error([&] {
    const gnss::NavData nav = gnss::parse_rinex_nav(text, "fuzz.nav");
    const std::size_t lines = fuzz::count_lines(text);
    fuzz::check(nav.lines <= lines, "lines counted are lines of the text");
    fuzz::check_tally_lines(nav.report.rejected, lines);
  });
  return 0;
}
