// SPDX-License-Identifier: MIT
// The survey file (survey.hpp, TOML). Unknown keys, wrong types and values out of range are the
// documented InputError; a survey that is accepted compares the sensor with a [reference] (then
// it has a [sensor] and no antennas) or with at least three named antennas, no name twice, at
// finite coordinates more than 1 mm apart, and a finite positive survey sigma.
#include "attcal/io/survey.hpp"

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace attcal;
  fuzz::accepting_input_error([&] {
    const io::Survey s = io::parse_survey(fuzz::as_text(data, size), "/fuzz/survey.toml");
    if (s.reference) {
      fuzz::check(s.antennas.empty() && s.sensor.has_value(), "a reference survey has a sensor and no antennas");
      return;
    }
    fuzz::check(s.antennas.size() >= 3, "at least three antennas");
    fuzz::check(std::isfinite(s.sigma_m) && s.sigma_m > 0.0, "the survey sigma is a positive number");
    for (std::size_t i = 0; i < s.antennas.size(); ++i) {
      const io::SurveyAntenna& a = s.antennas[i];
      fuzz::check(!a.name.empty() && !a.positions.empty(), "an antenna has a name and a position file");
      fuzz::check(a.xyz_m.allFinite(), "an antenna's coordinates are finite");
      for (std::size_t j = 0; j < i; ++j) {
        fuzz::check(a.name != s.antennas[j].name, "antenna names differ");
        fuzz::check((a.xyz_m - s.antennas[j].xyz_m).norm() > 1e-3, "antennas are more than 1 mm apart");
      }
    }
  });
  return 0;
}
