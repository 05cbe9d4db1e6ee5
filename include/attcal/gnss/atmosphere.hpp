// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Broadcast ionosphere and standard troposphere delays of a signal, in metres.
///
/// Klobuchar [GPS 20.3.3.5.2.5, Figure 20-4], with angles in semicircles: the Earth-centred
/// angle psi = 0.0137 / (E + 0.11) - 0.022; the ionospheric point phi_i = phi_u + psi cos A
/// (limited to +-0.416), lambda_i = lambda_u + psi sin A / cos phi_i; the geomagnetic latitude
/// phi_m = phi_i + 0.064 cos(lambda_i - 1.617); local time t = 4.32e4 lambda_i + GPS time of
/// week (mod 86400 s); obliquity F = 1 + 16 (0.53 - E)^3; AMP = sum alpha_n phi_m^n (>= 0),
/// PER = sum beta_n phi_m^n (>= 72000 s), x = 2 pi (t - 50400) / PER; the L1 delay is
/// F (5e-9 + AMP (1 - x^2/2 + x^4/24)) s for |x| < 1.57, else F 5e-9 s. Other carriers f get
/// (f_L1 / f)^2 times it (the delay is dispersive, 40.3 TEC / f^2).
///
/// Saastamoinen [Saastamoinen 1972, with the gravity factor of Davis et al. 1985] on a standard
/// atmosphere at the receiver's height h (m): P = 1013.25 (1 - 2.2557e-5 h)^5.2568 hPa,
/// T = 288.15 - 6.5e-3 h K, relative humidity 70 % with e = rh 6.108 exp((17.15 T - 4684) /
/// (T - 38.45)) hPa; zenith delays Zh = 0.0022768 P / (1 - 0.00266 cos 2 phi - 0.00028 h/1000)
/// and Zw = 0.002277 (1255 / T + 0.05) e, each mapped by 1 / cos z (z the zenith angle).

#include "attcal/gnss/navigation.hpp"
#include "attcal/time/time.hpp"

namespace attcal::gnss {

/// Klobuchar L1 ionospheric delay (m) for a receiver at geodetic latitude and longitude (rad),
/// a satellite at azimuth and elevation (rad), at GPST t.
double klobuchar_delay_m(const KlobucharCoefficients& k, double lat_rad, double lon_rad, double azimuth_rad,
                         double elevation_rad, const Time& t);

/// Saastamoinen slant delay (m) at geodetic latitude (rad) and ellipsoidal height (m, the
/// standard atmosphere is evaluated in [-100, 10000] m) for a satellite at elevation (rad);
/// 0 below the horizon.
double saastamoinen_delay_m(double lat_rad, double height_m, double elevation_rad);

}  // namespace attcal::gnss
