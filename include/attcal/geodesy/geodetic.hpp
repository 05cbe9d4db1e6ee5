// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// WGS84 ECEF <-> geodetic coordinates, on GeographicLib's Geocentric (exact to round-off; see
/// GeographicLib's documentation for its error bound, a few nanometres on Earth).

#include <Eigen/Core>

namespace attcal::geodesy {

/// Geodetic coordinates on the WGS84 ellipsoid.
struct Geodetic {
  double lat_rad = 0.0;   ///< latitude, radians, [-pi/2, pi/2], positive north
  double lon_rad = 0.0;   ///< longitude, radians, positive east
  double height_m = 0.0;  ///< height above the ellipsoid, metres
};

/// ECEF (WGS84, metres) of a geodetic position.
Eigen::Vector3d ecef_from_geodetic(const Geodetic& g);

/// A geodetic position's ECEF point (WGS84, metres) and the rotation from its local
/// east-north-up frame into ECEF (v_ecef = ecef_from_enu v_enu: enu_from_ecef's transpose).
struct EcefAndEnu {
  Eigen::Vector3d ecef_m;
  Eigen::Matrix3d ecef_from_enu;
};

/// Both from one evaluation of the position's sines and cosines (GeographicLib's Forward with its
/// rotation): the ECEF point is ecef_from_geodetic's.
EcefAndEnu ecef_and_enu_from_geodetic(const Geodetic& g);

/// Geodetic position of an ECEF point (WGS84, metres).
Geodetic geodetic_from_ecef(const Eigen::Vector3d& ecef_m);

/// Rotation taking ECEF vectors to the local east-north-up frame at (lat, lon): v_enu = R v_ecef.
/// Rows are the unit east, north and up vectors resolved in ECEF; up is the ellipsoid normal.
Eigen::Matrix3d enu_from_ecef(double lat_rad, double lon_rad);

/// A 3x3 covariance re-expressed after a rotation: R C R^T (for v' = R v).
Eigen::Matrix3d rotate_covariance(const Eigen::Matrix3d& rotation, const Eigen::Matrix3d& cov);

}  // namespace attcal::geodesy
