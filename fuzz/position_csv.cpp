// SPDX-License-Identifier: MIT
// attcal's position CSV (position_csv.hpp): with sd columns required, and with an assumed sigma
// for files without them.
#include "attcal/io/position_csv.hpp"

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace attcal;
  const std::string_view text = fuzz::as_text(data, size);
  io::PositionReadOptions strict;
  io::PositionReadOptions assumed;
  assumed.assumed_sigma_m = 0.01;
  for (const io::PositionReadOptions& o : {strict, assumed}) {
    fuzz::accepting_input_error([&] { fuzz::check_position_log(io::parse_position_csv(text, "fuzz.csv", o), text, o); });
  }
  return 0;
}
