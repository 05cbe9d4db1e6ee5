// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The vessel's true motion: the route (course, speed) and the sea state (roll, pitch, yaw)
/// combined into the attitude, and the track of antenna 1 integrated on the WGS84 ellipsoid.
///
/// Attitude (marine): heading = course + yaw, pitch and roll from the sea state.
/// Track: antenna 1 moves at the route's speed along the route's course over ground, at the
/// constant ellipsoidal height of TrialConfig. Each integration step (at most 0.05 s) moves the
/// ECEF position along the local-level velocity (east = v sin c, north = v cos c, at the middle
/// of the step) and puts the point back at that height; the step's error is (v dt)^2 / (2 R),
/// below 1e-8 m.
/// The other antennas follow from the library's conventions (method.md eq. 1-2): with
/// R = rotation_ll_to_bf(to_paper(attitude)) and b_i the BF coordinates, l_i = R^T b_i in the LL
/// frame at antenna 1 of that epoch, and x_i = x_1 + (LL -> ECEF) l_i.

#include <Eigen/Core>

#include "attcal/attitude/conventions.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "attcal/sim/route.hpp"
#include "attcal/sim/scenario.hpp"
#include "attcal/sim/sea_state.hpp"

namespace attcal::sim {

class Trajectory {
 public:
  /// Longest integration step, seconds.
  static constexpr double kMaxStepS = 0.05;

  /// The motion of a validated scenario, with antenna 1 at the start position.
  explicit Trajectory(const Scenario& scenario);

  /// True attitude at t (seconds from the start), marine convention, radians.
  attitude::MarineAttitude attitude(double t_s) const;
  /// Rate of change of the heading at t (rad/s, + clockwise): course rate plus yaw rate.
  double heading_rate_rad_s(double t_s) const;

  /// Integrates the track of antenna 1 forward to t (seconds from the start, not before the
  /// previous call) and returns its position.
  const geodesy::Geodetic& advance_to(double t_s);
  /// Time (s) and position of the last advance_to.
  double time_s() const { return t_s_; }
  const geodesy::Geodetic& antenna1() const { return position_; }

  const Route& route() const { return route_; }
  const SeaState& sea_state() const { return sea_; }

 private:
  Route route_;
  SeaState sea_;
  double height_m_;
  double t_s_ = 0.0;
  geodesy::Geodetic position_;
};

/// ECEF positions (metres) of antennas with BF coordinates `bf_m` (one per column) for antenna 1
/// at `antenna1_ecef_m` and the attitude `attitude` (marine): x_i = x_1 + E^T R^T b_i, with E the
/// ECEF -> LL rotation of the LL frame at antenna 1 (geodesy::LocalLevelFrame).
Eigen::Matrix3Xd antenna_positions_ecef(const Eigen::Vector3d& antenna1_ecef_m,
                                        const attitude::MarineAttitude& attitude,
                                        const Eigen::Matrix3Xd& bf_m);

}  // namespace attcal::sim
