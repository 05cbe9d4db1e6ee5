// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// survey.toml for a simulated trial, in design.md's survey-file schema, so that attcal runs the
/// output folder as it is. Paths are relative to the survey file (the output folder).
///
///   [antennas] frame = "xstbd-yfwd-zup", sigma_m, one [[antennas.antenna]] per antenna (name,
///              xyz_m as surveyed, positions = "gnss/NAME.pos")
///   [gnss]     format = "rtklib-pos", min_quality = "fix", max_time_offset_s = 0.005
///              ([rinex] scenarios: format = "rinex", navigation = [the navigation file,
///              absolute], and observations = "rinex/NAME.obs" in place of positions)
///   [sensor]   file, format (nmea | tss1 | csv), time_scale, latency_s = declared_latency_s,
///              max_gap_s = 0.2, nominal_arcsec; roll_definition = "tss" only for a TSS-roll
///              sensor (the survey reader's key; Euler is its default)
///   [output]   dir = "out"

#include <string>
#include <vector>

#include "attcal/sim/scenario.hpp"
#include "attcal/sim/simulation_summary.hpp"

namespace attcal::sim {

/// The survey file's text for the antennas (names, surveyed coordinates, files) and the sensor
/// file of a simulation.
std::string format_survey(const Scenario& scenario, const std::vector<AntennaOutcome>& antennas,
                          const std::string& sensor_file);

/// A double as a TOML float: shortest round-trip digits, always with a '.' or an exponent.
std::string toml_float(double v);

}  // namespace attcal::sim
