// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The satellite at the emission of a signal: the emission instant, position and clock, and the
/// Earth's rotation during the flight.
///
/// From a pseudorange [GPS 20.3.3.3.3.1]: the satellite's clock read t_sv = t_rx - P / c at
/// emission (t_rx the receiver's time tag: the receiver clock error cancels, to the metres of
/// P's own delays, which move the satellite by millimetres); the true emission instant solves
/// t = t_sv - dt_sv(t), two fixed-point steps (dt_sv changes by < 1e-12 s between them).
///
/// Light time, for a receiver at a known position and true reception instant t_r: the flight
/// time tau solves c tau = |R3(w tau) x_sat(t_r - tau) - x_rx|, where R3(w tau) turns the
/// satellite position from the ECEF frame at emission into the one at reception (the Sagnac
/// effect, up to 40 m). Iterated from tau = 0.075 s to |delta tau| < 1e-13 s (30 um).

#include <Eigen/Core>

#include "attcal/gnss/ephemeris_store.hpp"
#include "attcal/time/time.hpp"

namespace attcal::gnss {

/// The Earth rotation rate of a system's reference frame (constants.hpp), rad/s.
double earth_rotation_rate(System s);

/// R3(w tau) p: a position given in the ECEF frame at emission, in the frame tau seconds later.
Eigen::Vector3d rotate_for_flight(const Eigen::Vector3d& p, double omega_e, double tau_s);

struct Emission {
  Time time;             ///< true emission instant, GPST
  SatelliteState state;  ///< position in the ECEF frame at emission, clock
};

/// The emission of a signal received at time tag `receive_tag` (GPST, the receiver's clock)
/// with pseudorange P (m).
Emission emission_from_pseudorange(const Ephemeris& eph, const Time& receive_tag, double pseudorange_m);

struct LightTime {
  Time emission;                     ///< true emission instant, GPST
  Eigen::Vector3d position_m;        ///< satellite at emission, in the ECEF frame at reception, m
  double range_m = 0.0;              ///< |position_m - receiver|, m
  double flight_time_s = 0.0;        ///< range_m / c
  double clock_s = 0.0;              ///< dt_sv at emission (no group delay), s
  int iterations = 0;
};

/// The light-time solution for a receiver at `receiver_ecef_m` (m) at true GPST `reception`.
LightTime solve_light_time(const Ephemeris& eph, const Time& reception, const Eigen::Vector3d& receiver_ecef_m);

}  // namespace attcal::gnss
