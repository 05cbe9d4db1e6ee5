// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The raw-GNSS output of a [rinex] scenario, epoch by epoch:
///   DIR/rinex/NAME.obs       RINEX 3.04 observations per antenna (rinex_obs_writer.hpp), from
///                            rinex_observation_model.hpp
///   DIR/rinex/reception.csv  the truth behind them: per epoch and antenna the tag (GPST), the
///                            receiver clock dt_r (s) and the antenna's true ECEF position (m)
///                            at the true reception instant tag - dt_r
/// The antennas move as in truth.csv (trajectory.hpp), evaluated at each receiver's own
/// reception instant: a second Trajectory is advanced through those instants in time order,
/// and each antenna's velocity (for the Doppler) is antenna 1's track velocity plus the
/// central difference over +-5 ms of its rotating lever arm. A tag whose reception instant
/// falls before the start of the trial (the first epoch of a receiver whose clock is ahead) is
/// not written; the antenna's `missing` counts it.
///
/// The trial must lie in the navigation file's window: at the first and the last epoch at
/// least 5 satellites must have a valid ephemeris above the mask at antenna 1's start
/// position, or the constructor throws InputError naming the file, the time and the span of
/// the file's ephemerides.

#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "attcal/gnss/navigation.hpp"
#include "attcal/sim/rinex_observation_model.hpp"
#include "attcal/sim/scenario.hpp"
#include "attcal/sim/simulation_summary.hpp"
#include "attcal/sim/timeline.hpp"
#include "attcal/sim/trajectory.hpp"

namespace attcal::sim {

class RinexOutput {
 public:
  /// Reads and checks the navigation file, opens the files and writes their headers; records
  /// them in summary.files and summary.rinex.
  RinexOutput(const Scenario& scenario, const Timeline& timeline, const std::filesystem::path& dir,
              SimulationSummary& summary);
  ~RinexOutput();

  /// Writes GNSS epoch k (in increasing order); per antenna 1 when written, 0 when not.
  std::vector<int> write_epoch(std::size_t k);
  /// Closes the files (InputError on a failed write) and records the slips in the summary.
  void finish();

 private:
  const Scenario& scenario_;
  const Timeline& timeline_;
  SimulationSummary& summary_;
  gnss::NavData nav_;
  std::unique_ptr<RinexObservationModel> model_;
  Trajectory track_;
  Eigen::Matrix3Xd bf_m_;
  std::vector<std::string> paths_;
  std::vector<std::ofstream> files_;
};

/// At least this many satellites in view at the first and last epoch.
inline constexpr int kMinSatellitesInView = 5;

}  // namespace attcal::sim
