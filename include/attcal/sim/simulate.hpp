// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// A simulated sea trial written to a folder, ready for `attcal run DIR/survey.toml`:
///
///   DIR/survey.toml      the survey file (survey_writer.hpp), paths relative to DIR
///   DIR/gnss/NAME.pos    one RTKLIB llh .pos file per antenna, GPST (pos_writer.hpp); with
///                        [rinex] instead DIR/rinex/NAME.obs and DIR/rinex/reception.csv
///                        (rinex_output.hpp)
///   DIR/mru/mru.nmea     the attitude-sensor log (.tss for TSS1, .csv for CSV;
///                        sensor_writer.hpp)
///   DIR/truth.csv        the truth per GNSS epoch (truth_writer.hpp)
///   DIR/truth.json       every injected value and count
///
/// The same scenario (seed included) gives byte-identical files on every run and platform
/// (random.hpp). The work streams epoch by epoch: memory does not grow with the trial's length.

#include <string>

#include "attcal/sim/scenario.hpp"
#include "attcal/sim/simulation_summary.hpp"

namespace attcal::sim {

/// Simulates `scenario` into the folder out_dir (created if needed; files of the same names are
/// replaced). Throws InputError when the scenario is not valid (Scenario::IsValid), a file
/// cannot be written ("path: ...") or ([rinex]) the navigation file cannot be read or does not
/// cover the trial.
SimulationSummary simulate(const Scenario& scenario, const std::string& out_dir);

}  // namespace attcal::sim
