// SPDX-License-Identifier: MIT
// A whole NMEA sensor log (sensor_log.hpp: $PASHR, $PSXN, $PRDID, $--HDT per line, logger tags),
// read with each time source: the sentence's time or the tag (automatic), the sentence's only
// (dated by a reference time), the logger's only.
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace attcal;
  const std::string_view text = fuzz::as_text(data, size);
  io::SensorReadOptions o;
  o.format = io::SensorFormat::nmea;
  fuzz::parse_and_check_sensor_log(text, o);
  o.time_source = io::TimeSource::sentence;
  o.date_reference = Time::from_calendar({2014, 8, 1, 0, 0, 0.0}, TimeScale::gpst);
  fuzz::parse_and_check_sensor_log(text, o);
  o.time_source = io::TimeSource::logger;
  o.time_scale = TimeScale::gpst;
  fuzz::parse_and_check_sensor_log(text, o);
  return 0;
}
