// SPDX-License-Identifier: MIT
// `attcal correct` (sensor_correct.hpp) on logs of each format. Checked: every line accounted
// for; a zero correction gives the text back byte for byte; with a correction the output has the
// same lines, and reading it gives each sample of the input (same line, same time) either
// unchanged (left uncorrectable) or moved by the correction within the rounding of its field
// (at most half a degree, a field written without decimals).
#include <cmath>
#include <map>

#include "attcal/core/angle.hpp"
#include "attcal/io/sensor_correct.hpp"
#include "fuzz_support.hpp"

namespace {

using namespace attcal;

// a - b wrapped into (-pi, pi].
double angle_difference(double a, double b) { return wrap_pi(a - b); }

// Whether `after` is `before` moved by `add`, within the field rounding: both absent, or both
// present and differing by add within half a degree.
bool moved_by(double before, double after, double add) {
  if (std::isnan(before) || std::isnan(after)) return std::isnan(before) && std::isnan(after);
  return std::abs(angle_difference(after, before) - add) <= deg_to_rad(0.5) + 1e-12;
}

void check_correction(std::string_view text, const io::SensorReadOptions& o) {
  io::CorrectionCounts counts;
  const std::string same = io::correct_sensor_log(text, o, {}, &counts);
  fuzz::check(counts.lines == fuzz::count_lines(text), "every line is counted");
  fuzz::check(counts.corrected + counts.unchanged + counts.uncorrectable == counts.lines,
              "lines == corrected + unchanged + uncorrectable");
  fuzz::check(same == text, "a zero correction leaves the log as it was");

  const io::AngleCorrection add{deg_to_rad(0.3), deg_to_rad(-0.2), deg_to_rad(0.1)};
  const std::string corrected = io::correct_sensor_log(text, o, add, &counts);
  fuzz::check(fuzz::count_lines(corrected) == fuzz::count_lines(text), "the corrected log has the same lines");
  const io::SensorLog before = io::parse_sensor_log(text, "fuzz", o);
  const io::SensorLog after = io::parse_sensor_log(corrected, "fuzz", o);
  std::map<std::size_t, const attitude::AttitudeSample*> by_line;
  for (const attitude::AttitudeSample& s : after.samples) by_line[s.line] = &s;
  for (const attitude::AttitudeSample& b : before.samples) {
    const auto it = by_line.find(b.line);
    fuzz::check(it != by_line.end(), "a sample of the log is still read after correction");
    const attitude::AttitudeSample& a = *it->second;
    fuzz::check(a.time == b.time, "a corrected sample keeps its time");
    const bool unchanged = (a.heading_rad == b.heading_rad || (std::isnan(a.heading_rad) && std::isnan(b.heading_rad))) &&
                           (a.pitch_rad == b.pitch_rad || (std::isnan(a.pitch_rad) && std::isnan(b.pitch_rad))) &&
                           (a.roll_rad == b.roll_rad || (std::isnan(a.roll_rad) && std::isnan(b.roll_rad)));
    const bool moved = moved_by(b.heading_rad, a.heading_rad, add.heading_rad) &&
                       moved_by(b.pitch_rad, a.pitch_rad, add.pitch_rad) && moved_by(b.roll_rad, a.roll_rad, add.roll_rad);
    fuzz::check(unchanged || moved, "a corrected sample moves by the correction");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = fuzz::as_text(data, size);
  io::SensorReadOptions o;
  o.date_reference = Time::from_calendar({2014, 8, 1, 0, 0, 0.0}, TimeScale::gpst);
  for (const io::SensorFormat f : {io::SensorFormat::nmea, io::SensorFormat::tss1, io::SensorFormat::csv}) {
    o.format = f;
    fuzz::accepting_input_error([&] { check_correction(text, o); });
  }
  return 0;
}
