// SPDX-License-Identifier: MIT
// $PASHR (sensor_log.hpp, src/io/pashr.cpp): each input line the fields after "$PASHR,".
#include "sensor_sentence.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  attcal::fuzz::run_sensor_sentences(attcal::fuzz::as_text(data, size), "PASHR");
  return 0;
}
