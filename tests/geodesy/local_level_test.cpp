// SPDX-License-Identifier: MIT
#include "attcal/geodesy/local_level.hpp"

#include <gtest/gtest.h>

#include "attcal/core/angle.hpp"

namespace attcal::geodesy {
namespace {

TEST(LocalLevel, OriginMapsToZeroAndAxesPointEastNorthUp) {
  const Geodetic g{deg_to_rad(26.53), deg_to_rad(53.98), 5.0};  // Kish Island
  const LocalLevelFrame ll(ecef_from_geodetic(g));
  EXPECT_LT(ll.to_ll(ll.origin_ecef_m()).norm(), 1e-9);
  // A point 1 arc-second further north lies along +y, one further east along +x.
  const Eigen::Vector3d north = ll.to_ll(ecef_from_geodetic({g.lat_rad + arcsec_to_rad(1.0), g.lon_rad, 5.0}));
  EXPECT_GT(north.y(), 30.0);
  EXPECT_LT(std::abs(north.x()), 1e-6);
  const Eigen::Vector3d east = ll.to_ll(ecef_from_geodetic({g.lat_rad, g.lon_rad + arcsec_to_rad(1.0), 5.0}));
  EXPECT_GT(east.x(), 25.0);
  EXPECT_LT(std::abs(east.y()), 1e-3);
  const Eigen::Vector3d up = ll.to_ll(ecef_from_geodetic({g.lat_rad, g.lon_rad, 15.0}));
  EXPECT_NEAR(up.z(), 10.0, 1e-9);
}

TEST(LocalLevel, AFrameFromKnownGeodeticCoordinatesIsTheFrameFromTheEcefPoint) {
  // The point's geodetic coordinates come back from ECEF to ~1e-15 rad (GeographicLib's Reverse),
  // so the two rotations agree to a few units in the last place; the origin is the point given.
  for (const Geodetic& g : {Geodetic{deg_to_rad(26.53), deg_to_rad(53.98), 5.0}, Geodetic{deg_to_rad(-71.2), deg_to_rad(-179.9), 40.0},
                            Geodetic{deg_to_rad(89.99), deg_to_rad(10.0), -20.0}}) {
    const Eigen::Vector3d x = ecef_from_geodetic(g);
    const LocalLevelFrame from_ecef(x), given(x, g);
    EXPECT_EQ(given.origin_ecef_m(), x);
    EXPECT_EQ(given.origin_geodetic().lat_rad, g.lat_rad);
    EXPECT_EQ(given.origin_geodetic().lon_rad, g.lon_rad);
    EXPECT_EQ(given.origin_geodetic().height_m, g.height_m);
    EXPECT_LT((given.ll_from_ecef() - from_ecef.ll_from_ecef()).norm(), 1e-14);
  }
}

TEST(LocalLevel, FrameTiltsWithDistanceTravelled) {
  // The normal turns by about 1/R rad per metre: 10 km north is ~5.4' of tilt. A frame fixed at
  // the start would see a level 15 m baseline at the far end tilted by that angle.
  const Geodetic start{deg_to_rad(26.5), deg_to_rad(54.0), 0.0};
  const Geodetic end{start.lat_rad + 10000.0 / 6378137.0, start.lon_rad, 0.0};
  const LocalLevelFrame fixed(ecef_from_geodetic(start));
  const LocalLevelFrame moving(ecef_from_geodetic(end));
  const Eigen::Vector3d baseline_local(0.0, 15.0, 0.0);  // level, pointing north at `end`
  const Eigen::Vector3d ecef = moving.ll_from_ecef().transpose() * baseline_local;
  const Eigen::Vector3d seen_fixed = fixed.vector_to_ll(ecef);
  const double tilt_arcmin = rad_to_deg(std::atan2(seen_fixed.z(), seen_fixed.head<2>().norm())) * 60.0;
  EXPECT_NEAR(std::abs(tilt_arcmin), 5.4, 0.1);
  EXPECT_LT((moving.vector_to_ll(ecef) - baseline_local).norm(), 1e-12);
}

}  // namespace
}  // namespace attcal::geodesy
