// SPDX-License-Identifier: MIT
// RINEX observation files (gnss/rinex_obs_reader.hpp), read epoch by epoch from memory as from a
// file. A header that cannot be interpreted is the documented InputError. Checked: every
// satellite's values lie in its epoch's values, no more of them than its system has codes;
// the epochs and satellite records counted are those delivered; lines counted are lines of the
// text, every reported line among them.
#include "attcal/gnss/rinex_obs_reader.hpp"

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace attcal;
  const std::string_view text = fuzz::as_text(data, size);
  fuzz::accepting_input_error([&] {
    gnss::RinexObsReader reader(text, "fuzz.obs");
    gnss::ObsEpoch epoch;
    std::size_t observation_epochs = 0, satellite_records = 0;
    while (reader.next(epoch)) {
      if (epoch.has_observations()) ++observation_epochs;
      if (epoch.flag != gnss::EpochFlag::cycle_slip && !epoch.has_observations()) continue;
      for (const gnss::SatelliteObservations& s : epoch.satellites) {
        fuzz::check(std::size_t{s.first} + s.count <= epoch.values.size(), "a satellite's values are in its epoch");
        fuzz::check(s.count <= reader.header().codes_of(s.sat.system).size(),
                    "a satellite has no more values than its system's codes");
        ++satellite_records;
      }
    }
    const gnss::ObsReadStats& st = reader.stats();
    const std::size_t lines = fuzz::count_lines(text);
    fuzz::check(st.observation_epochs == observation_epochs, "observation epochs counted as delivered");
    fuzz::check(st.satellite_records == satellite_records, "satellite records counted as delivered");
    fuzz::check(st.lines <= lines, "lines counted are lines of the text");
    fuzz::check_tally_lines(st.report.rejected, lines);
  });
  return 0;
}
