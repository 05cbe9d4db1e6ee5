// SPDX-License-Identifier: MIT
// The simulator's scenario file (scenario.hpp parse_scenario, which read_scenario calls with the
// file's text): malformed TOML, unknown keys, wrong types and values out of range are the
// documented InputError; anything else is a finding.
#include "attcal/sim/scenario.hpp"

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace attcal;
  fuzz::accepting_input_error([&] { sim::parse_scenario(fuzz::as_text(data, size), "/fuzz/scenario.toml"); });
  return 0;
}
