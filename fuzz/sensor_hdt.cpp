// SPDX-License-Identifier: MIT
// $HEHDT (sensor_log.hpp, src/io/hdt.cpp): each input line the fields after "$HEHDT,".
#include "sensor_sentence.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  attcal::fuzz::run_sensor_sentences(attcal::fuzz::as_text(data, size), "HEHDT");
  return 0;
}
