// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Predicted precision across headings and attitudes: for marine headings 0, step, 2 step, ..
/// (< 360 degrees) the precision with the vessel level, and the worst of the tilted attitudes
/// pitch in {-P, 0, P} x roll in {-R, 0, R} (P, R the [plan] amplitudes; the eight attitudes other
/// than level), each angle's sd taken at its own worst attitude. Then min, max, mean and RMS
/// of each sd over the headings.

#include <Eigen/Core>
#include <vector>

#include "attcal/io/survey.hpp"
#include "attcal/plan/plan_model.hpp"
#include "attcal/plan/predicted_precision.hpp"

namespace attcal::plan {

struct PrecisionRow {
  double heading_rad = 0.0;      ///< marine heading, radians, [0, 2 pi)
  Eigen::Vector3d level_sd_rad;  ///< sd of heading, pitch, roll with pitch = roll = 0, radians
  /// Largest sd of heading, pitch, roll over the tilted attitudes (each its own maximum),
  /// radians; equal to level_sd_rad when both amplitudes are 0.
  Eigen::Vector3d tilted_sd_rad;
};

/// Statistics of one column over the headings (radians).
struct SdSummary {
  Eigen::Vector3d min_rad, max_rad, mean_rad;
  /// sqrt(mean of sd^2): the sd of a trial that spends equal time on every heading.
  Eigen::Vector3d rms_rad;
};

struct PrecisionTable {
  double pitch_amplitude_rad = 0.0;  ///< P, radians
  double roll_amplitude_rad = 0.0;   ///< R, radians
  std::vector<PrecisionRow> rows;    ///< by heading, ascending
  SdSummary level;
  SdSummary tilted;
};

/// The table for `model` with the heading step and amplitudes of `section`. Throws InputError
/// "file:line: ..." at the survey's first antenna when the geometry gives no attitude (e.g.
/// collinear antennas).
PrecisionTable precision_table(const PlanModel& model, const io::PlanSection& section);

}  // namespace attcal::plan
