// SPDX-License-Identifier: MIT
#include "attcal/geodesy/local_level.hpp"

namespace attcal::geodesy {

LocalLevelFrame::LocalLevelFrame(const Eigen::Vector3d& origin_ecef_m)
    : origin_(origin_ecef_m),
      origin_geo_(geodetic_from_ecef(origin_ecef_m)),
      r_(enu_from_ecef(origin_geo_.lat_rad, origin_geo_.lon_rad)) {}

}  // namespace attcal::geodesy
