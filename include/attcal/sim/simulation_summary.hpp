// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// What a simulation wrote and injected: the counts recorded in truth.json and returned by
/// simulate().

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "attcal/sim/sensor_model.hpp"
#include "attcal/time/time.hpp"

namespace attcal::sim {

/// One antenna's file and epochs.
struct AntennaOutcome {
  std::string name;
  std::string file;  ///< relative to the output folder: gnss/NAME.pos, or rinex/NAME.obs ([rinex])
  Eigen::Vector3d true_xyz_m = Eigen::Vector3d::Zero();    ///< BF coordinates of the truth
  Eigen::Vector3d survey_xyz_m = Eigen::Vector3d::Zero();  ///< as written to survey.toml
  std::size_t written = 0;       ///< solution lines
  std::size_t fixed = 0;         ///< of which Q = 1
  std::size_t float_epochs = 0;  ///< of which Q = 2
  std::size_t missing = 0;       ///< epochs with no line ([rinex]: tags whose reception falls before the start)
};

/// The sensor log's lines.
struct SensorOutcome {
  std::string file;              ///< relative to the output folder
  std::size_t stamps = 0;        ///< readings in the trial
  std::size_t in_dropouts = 0;   ///< of which not written (inside a dropout)
  std::size_t written = 0;       ///< lines written (stamps - in_dropouts), corrupted included
  std::size_t bad_checksum = 0;  ///< corrupted lines by kind (sensor_writer.hpp)
  std::size_t garbled = 0;
  std::size_t truncated = 0;
  std::vector<Dropout> dropouts;

  std::size_t corrupted() const { return bad_checksum + garbled + truncated; }
};

/// One injected cycle slip ([rinex]).
struct SlipOutcome {
  std::string antenna;  ///< its name
  Time time;            ///< the epoch's tag, GPST
  std::string satellite, signal;  ///< "G05", "G1C"
  int cycles = 0;
  bool lli = false;     ///< LLI bit 0 set (else silent)
};

/// The RINEX observation files of a [rinex] scenario.
struct RinexOutcome {
  bool written = false;
  std::string navigation;        ///< the navigation file, absolute
  std::vector<double> clock_bias_s, clock_drift;  ///< per antenna
  std::vector<std::size_t> observations;          ///< per antenna, satellite-signal observations written
  std::vector<SlipOutcome> slips;
};

struct SimulationSummary {
  std::size_t gnss_epochs = 0;
  Time first_epoch_gpst;
  Time last_epoch_gpst;
  int gpst_minus_utc_s = 0;
  std::vector<AntennaOutcome> antennas;
  SensorOutcome sensor;
  RinexOutcome rinex;
  std::vector<std::string> files;  ///< every file written, relative to the output folder
};

}  // namespace attcal::sim
