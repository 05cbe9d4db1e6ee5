// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Sea-state motion: roll, pitch and yaw of the vessel as sums of sinusoids (MotionConfig),
///   angle(t) = offset + sum_k A_k sin(2 pi t / T_k + phi_k),
/// t in seconds from the start of the trial, angles in radians, marine convention (roll
/// starboard down, pitch bow up, yaw clockwise, added to the course).

#include "attcal/sim/scenario.hpp"

namespace attcal::sim {

class SeaState {
 public:
  explicit SeaState(const MotionConfig& config);

  double roll_rad(double t_s) const;
  double pitch_rad(double t_s) const;
  double yaw_rad(double t_s) const;
  /// Rate of the yaw (rad/s), for the turn-rate check of the heading.
  double yaw_rate_rad_s(double t_s) const;

 private:
  struct Wave {
    double amplitude_rad;
    double omega_rad_s;
    double phase_rad;
  };
  static std::vector<Wave> waves(const std::vector<MotionComponent>& components);
  static double sum(const std::vector<Wave>& w, double t_s);

  double roll_offset_rad_;
  double pitch_offset_rad_;
  std::vector<Wave> roll_, pitch_, yaw_;
};

}  // namespace attcal::sim
