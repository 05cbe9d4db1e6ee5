// SPDX-License-Identifier: MIT
// RTKLIB .pos (rtklib_pos.hpp): with the file's own "% ref pos" and with an e/n/u origin given.
#include "attcal/io/rtklib_pos.hpp"

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace attcal;
  const std::string_view text = fuzz::as_text(data, size);
  io::PositionReadOptions plain;
  io::PositionReadOptions with_origin;
  with_origin.enu_origin_ecef_m = Eigen::Vector3d(-1288398.0, 5294920.0, 3261950.0);
  for (const io::PositionReadOptions& o : {plain, with_origin}) {
    fuzz::accepting_input_error([&] { fuzz::check_position_log(io::parse_rtklib_pos(text, "fuzz.pos", o), text, o); });
  }
  return 0;
}
