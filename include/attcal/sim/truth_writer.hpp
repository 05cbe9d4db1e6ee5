// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The truth files of a simulation.
///
/// truth.csv, one row per GNSS epoch:
///   time_gpst (YYYY-MM-DDThh:mm:ss.sss, GPST), heading_deg, pitch_deg, roll_deg (true attitude,
///   marine, 9 decimals), course_deg, speed_kn, lat_deg, lon_deg, height_m (antenna 1), then
///   q_NAME per antenna: 1 fixed, 2 float, 0 missing (no line in its .pos file).
/// truth.json: every injected value and every count (simulation_summary.hpp), with the
///   scenario's settings; see docs/scenario.md for the keys.

#include <string>
#include <vector>

#include "attcal/sim/scenario.hpp"
#include "attcal/sim/simulation_summary.hpp"
#include "attcal/sim/timeline.hpp"
#include "attcal/sim/truth.hpp"

namespace attcal::sim {

/// The column line of truth.csv, ending in '\n'.
std::string truth_csv_header(const std::vector<AntennaSpec>& antennas);
/// One row of truth.csv, ending in '\n'; quality[i] is antenna i's Q (0 when missing).
std::string format_truth_row(const EpochTruth& truth, const std::vector<int>& quality);
/// truth.json, ending in '\n'.
std::string format_truth_json(const Scenario& scenario, const Timeline& timeline, const SimulationSummary& summary);

}  // namespace attcal::sim
