// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The truth of a simulated trial at its GNSS epochs: time, attitude, course and speed, and the
/// error-free ECEF positions of every antenna (trajectory.hpp). simulate() writes what it gets
/// from here; tests compare the files against it.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "attcal/attitude/conventions.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "attcal/sim/scenario.hpp"
#include "attcal/sim/timeline.hpp"
#include "attcal/sim/trajectory.hpp"

namespace attcal::sim {

struct EpochTruth {
  Time time_gpst;
  double t_s = 0.0;                    ///< seconds from the start
  attitude::MarineAttitude attitude;   ///< marine, radians
  double course_rad = 0.0;             ///< course over ground, clockwise from north
  double speed_mps = 0.0;              ///< speed over ground
  geodesy::Geodetic antenna1;          ///< antenna 1 (BF origin)
  Eigen::Matrix3Xd antenna_ecef_m;     ///< one column per antenna, true BF coordinates
};

/// Epoch after epoch of a validated scenario.
class TruthGenerator {
 public:
  explicit TruthGenerator(const Scenario& scenario);

  const Timeline& timeline() const { return timeline_; }
  const Trajectory& trajectory() const { return trajectory_; }
  /// The truth at GNSS epoch k; k must not decrease between calls.
  EpochTruth epoch(std::size_t k);

 private:
  Timeline timeline_;
  Trajectory trajectory_;
  Eigen::Matrix3Xd bf_m_;
};

/// The truth at every GNSS epoch of a validated scenario (for tests and short trials; simulate()
/// streams instead).
std::vector<EpochTruth> truth_epochs(const Scenario& scenario);

}  // namespace attcal::sim
