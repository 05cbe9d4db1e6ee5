// SPDX-License-Identifier: MIT
// $PSXN (sensor_log.hpp, src/io/psxn.cpp): each input line the fields after "$PSXN,".
#include "sensor_sentence.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  attcal::fuzz::run_sensor_sentences(attcal::fuzz::as_text(data, size), "PSXN");
  return 0;
}
