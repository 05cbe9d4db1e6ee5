// SPDX-License-Identifier: MIT
// The sensor CSV (docs/formats/sensor-csv.md, src/io/sensor_csv.cpp): header, rows with their own
// ISO time; a header without a usable time or angle column is the documented InputError.
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace attcal;
  io::SensorReadOptions o;
  o.format = io::SensorFormat::csv;
  fuzz::parse_and_check_sensor_log(fuzz::as_text(data, size), o);
  return 0;
}
