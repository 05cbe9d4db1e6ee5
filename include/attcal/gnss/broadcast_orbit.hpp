// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Satellite position and clock from one broadcast ephemeris at a given instant.
///
/// Keplerian systems (GPS, Galileo, BeiDou, QZSS, NavIC), [GPS 20.3.3.4.3 Table 20-IV], with
/// each system's mu and Omega_e (constants.hpp):
///   A = sqrt_a^2, n = sqrt(mu / A^3) + delta_n, tk = t - toe, Mk = M0 + n tk,
///   Mk = Ek - e sin Ek (solved by Newton), nu_k = atan2(sqrt(1 - e^2) sin Ek, cos Ek - e),
///   Phi = nu_k + omega, u = Phi + cus sin 2Phi + cuc cos 2Phi,
///   r = A (1 - e cos Ek) + crs sin 2Phi + crc cos 2Phi,
///   i = i0 + idot tk + cis sin 2Phi + cic cos 2Phi,
///   Omega_k = Omega0 + (Omega_dot - Omega_e) tk - Omega_e toe_seconds,
///   x = r cos u cos Omega_k - r sin u cos i sin Omega_k, y = r cos u sin Omega_k + r sin u cos i
///   cos Omega_k, z = r sin u sin i.
/// BeiDou GEO [BDS 5.2.4]: Omega_k = Omega0 + Omega_dot tk - Omega_e toe_seconds, the point
/// above computed with it is rotated: X = Rz(Omega_e tk) Rx(-5 deg) X_G.
/// Clock [GPS 20.3.3.3.3.1]: dt_sv = af0 + af1 (t - toc) + af2 (t - toc)^2 + F e sqrt_a sin Ek.
///
/// GLONASS [GLO A.3.1.2]: the state at tb is integrated to t with 4th-order Runge-Kutta (steps
/// of at most constants::kGlonassStepSeconds) in the rotating PZ-90 frame:
///   dv/dt = -mu r / |r|^3 - 3/2 J2 mu ae^2 / |r|^5 (x (1 - 5 z^2/r^2), y (1 - 5 z^2/r^2),
///           z (3 - 5 z^2/r^2)) + w^2 (x, y, 0) + 2 w (vy, -vx, 0) + a_ls,
/// with the broadcast luni-solar acceleration a_ls held constant; then PZ-90.11 -> ITRF2008
/// (constants.hpp). Clock: dt_sv = -tau_n + gamma_n (t - tb), which includes the relativistic
/// effect [GLO].
///
/// The instant t is true GPST (the satellite clock's reading minus dt_sv: emission.hpp solves
/// it); positions are ECEF at t (WGS 84 / ITRF; the systems' frames agree at the centimetre).

#include <Eigen/Core>

#include "attcal/gnss/navigation.hpp"
#include "attcal/time/time.hpp"

namespace attcal::gnss {

struct SatelliteState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  ///< ECEF at t, m
  double clock_s = 0.0;       ///< dt_sv, s: polynomial and relativistic term, no group delay
  double relativity_s = 0.0;  ///< the relativistic term inside clock_s (0 for GLONASS), s
};

/// State of a Keplerian-system satellite at GPST t.
SatelliteState kepler_state(const KeplerEphemeris& eph, const Time& t);

/// State of a GLONASS satellite at GPST t (position transformed to ITRF2008).
SatelliteState glonass_state(const GlonassEphemeris& eph, const Time& t);

/// Position (PZ-90, m), velocity (m/s) of a GLONASS satellite integrated from tb to t, before
/// the frame transformation.
struct GlonassPv {
  Eigen::Vector3d position_m;
  Eigen::Vector3d velocity_mps;
};
GlonassPv glonass_integrate(const GlonassEphemeris& eph, double seconds_from_tb);

/// PZ-90.11 -> ITRF2008 (constants.hpp), a point in metres.
Eigen::Vector3d itrf_from_pz90(const Eigen::Vector3d& pz90_m);

}  // namespace attcal::gnss
