// SPDX-License-Identifier: MIT
#include "attcal/geodesy/local_level.hpp"

namespace attcal::geodesy {

LocalLevelFrame::LocalLevelFrame(const Eigen::Vector3d& origin_ecef_m)
    : LocalLevelFrame(origin_ecef_m, geodetic_from_ecef(origin_ecef_m)) {}

LocalLevelFrame::LocalLevelFrame(const Eigen::Vector3d& origin_ecef_m, const Geodetic& origin)
    : origin_(origin_ecef_m), origin_geo_(origin), r_(enu_from_ecef(origin.lat_rad, origin.lon_rad)) {}

}  // namespace attcal::geodesy
