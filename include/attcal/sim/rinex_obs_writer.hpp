// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// RINEX 3.04 observation files of simulated antennas [RNX 3.04 section 5 and Tables A1-A3]:
///   header  RINEX VERSION / TYPE (3.04, OBSERVATION DATA, M), PGM / RUN BY / DATE, MARKER NAME
///           (the antenna's name), MARKER TYPE, OBSERVER / AGENCY, REC # / TYPE / VERS and
///           ANT # / TYPE (placeholders "SIMULATED"), APPROX POSITION XYZ (3F14.4),
///           ANTENNA: DELTA H/E/N (0), SYS / # / OBS TYPES (per system, C, L and D of each
///           signal in the scenario's order), INTERVAL, TIME OF FIRST OBS
///           (GPS), END OF HEADER;
///   epoch   "> yyyy mm dd hh mm ss.sssssss  0 nn" (the receiver's time tag), then per satellite
///           "Snn" and F14.3 + LLI + SSI per type (LLI 1 on a slipped phase, else blank; SSI
///           blank).
/// The date of PGM / RUN BY / DATE is the first epoch's, so that a scenario gives the same
/// bytes on every run.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "attcal/sim/rinex_observation_model.hpp"
#include "attcal/time/time.hpp"

namespace attcal::sim {

struct RinexObsHeaderInfo {
  std::string marker;                  ///< the antenna's name
  Eigen::Vector3d approx_ecef_m;       ///< ECEF, m
  std::vector<SimulatedSignal> signals;
  double interval_s = 1.0;
  Time first_obs;                      ///< GPST
};

std::string format_rinex_obs_header(const RinexObsHeaderInfo& info);

/// One epoch record: tag on the receiver's clock (GPST), the satellites in the given order.
std::string format_rinex_obs_epoch(const Time& tag, const std::vector<SimulatedSatellite>& satellites,
                                   const std::vector<SimulatedSignal>& signals);

}  // namespace attcal::sim
