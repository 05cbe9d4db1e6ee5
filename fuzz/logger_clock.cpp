// SPDX-License-Identifier: MIT
// The logger clock check (io/logger_clock.hpp) on logger-tagged NMEA, tags on UTC and on GPST.
// Checked: every line read, lines_read == lines_compared + rejected; the compared sentences are
// those of the ZDA and RMC summaries, each consistent or untrusted; a consistent summary's
// median lies between its minimum and maximum, within the tolerance.
#include "attcal/io/logger_clock.hpp"

#include "fuzz_support.hpp"

namespace {

using namespace attcal;

void check_clock(std::string_view text, TimeScale scale) {
  const io::LoggerClockCheck c = io::check_logger_clock(text, "fuzz.log", scale);
  const std::size_t lines = fuzz::count_lines(text);
  fuzz::check(c.lines_read == lines, "every line is read");
  fuzz::check(c.lines_read == c.lines_compared + c.rejected.total(), "lines_read == lines_compared + rejected");
  fuzz::check_tally_lines(c.rejected, lines);
  fuzz::check_tally_lines(c.untrusted, lines);
  std::size_t compared = 0, consistent = 0;
  for (const io::ClockSentences& s : c.sentences) {
    compared += s.compared;
    consistent += s.consistent;
    fuzz::check(s.consistent <= s.compared, "consistent sentences are compared ones");
    if (s.consistent == 0) continue;
    fuzz::check(s.min_s <= s.median_s && s.median_s <= s.max_s, "min <= median <= max");
    fuzz::check(std::abs(s.min_s) <= io::kClockTolerance_s && std::abs(s.max_s) <= io::kClockTolerance_s,
                "consistent sentences are within the tolerance");
  }
  fuzz::check(compared == c.lines_compared, "the compared lines are the summaries' sentences");
  fuzz::check(c.untrusted.total() == compared - consistent, "a compared sentence is consistent or untrusted");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::as_text(data, size);
  check_clock(text, TimeScale::utc);
  check_clock(text, TimeScale::gpst);
  return 0;
}
