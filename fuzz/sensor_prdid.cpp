// SPDX-License-Identifier: MIT
// $PRDID (sensor_log.hpp, src/io/prdid.cpp): each input line the fields after "$PRDID,".
#include "sensor_sentence.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  attcal::fuzz::run_sensor_sentences(attcal::fuzz::as_text(data, size), "PRDID");
  return 0;
}
