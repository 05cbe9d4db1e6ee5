// SPDX-License-Identifier: MIT
// TSS1 sensor logs (sensor_log.hpp, src/io/tss1.cpp): fixed-width records after a logger tag,
// read on the tags, and with the TSS roll definition and the flips the survey file may set.
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace attcal;
  const std::string_view text = fuzz::as_text(data, size);
  io::SensorReadOptions o;
  o.format = io::SensorFormat::tss1;
  fuzz::parse_and_check_sensor_log(text, o);
  o.convention.roll = io::RollDefinition::tss;
  o.convention.flip_pitch = o.convention.flip_roll = true;
  fuzz::parse_and_check_sensor_log(text, o);
  return 0;
}
