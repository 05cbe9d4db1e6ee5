// SPDX-License-Identifier: MIT
#include "attcal/geodesy/geodetic.hpp"

#include <GeographicLib/Geocentric.hpp>
#include <cmath>
#include <vector>

#include "attcal/core/angle.hpp"

namespace attcal::geodesy {

Eigen::Vector3d ecef_from_geodetic(const Geodetic& g) {
  Eigen::Vector3d x;
  GeographicLib::Geocentric::WGS84().Forward(rad_to_deg(g.lat_rad), rad_to_deg(g.lon_rad), g.height_m,
                                             x.x(), x.y(), x.z());
  return x;
}

EcefAndEnu ecef_and_enu_from_geodetic(const Geodetic& g) {
  // GeographicLib fills a rotation only into a vector of exactly 9 (row-major); one per thread,
  // so that a reader's records allocate nothing.
  thread_local std::vector<double> m(9);
  EcefAndEnu out;
  GeographicLib::Geocentric::WGS84().Forward(rad_to_deg(g.lat_rad), rad_to_deg(g.lon_rad), g.height_m, out.ecef_m.x(),
                                             out.ecef_m.y(), out.ecef_m.z(), m);
  out.ecef_from_enu = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m.data());
  return out;
}

Geodetic geodetic_from_ecef(const Eigen::Vector3d& ecef_m) {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  Geodetic g;
  GeographicLib::Geocentric::WGS84().Reverse(ecef_m.x(), ecef_m.y(), ecef_m.z(), lat_deg, lon_deg,
                                             g.height_m);
  g.lat_rad = deg_to_rad(lat_deg);
  g.lon_rad = deg_to_rad(lon_deg);
  return g;
}

Eigen::Matrix3d enu_from_ecef(double lat_rad, double lon_rad) {
  const double sl = std::sin(lat_rad), cl = std::cos(lat_rad);
  const double so = std::sin(lon_rad), co = std::cos(lon_rad);
  Eigen::Matrix3d r;
  r << -so, co, 0.0,              //
      -sl * co, -sl * so, cl,     //
      cl * co, cl * so, sl;
  return r;
}

Eigen::Matrix3d rotate_covariance(const Eigen::Matrix3d& rotation, const Eigen::Matrix3d& cov) {
  return rotation * cov * rotation.transpose();
}

}  // namespace attcal::geodesy
