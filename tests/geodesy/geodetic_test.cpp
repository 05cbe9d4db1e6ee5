// SPDX-License-Identifier: MIT
#include "attcal/geodesy/geodetic.hpp"

#include <GeographicLib/Geocentric.hpp>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>
#include <vector>

#include "attcal/core/angle.hpp"

namespace attcal::geodesy {
namespace {

TEST(Geodetic, KnownPointsOnTheEllipsoid) {
  // Equator at Greenwich: x = a. North pole: z = b = a (1 - f).
  const double a = 6378137.0, f = 1.0 / 298.257223563;
  EXPECT_NEAR((ecef_from_geodetic({0.0, 0.0, 0.0}) - Eigen::Vector3d(a, 0, 0)).norm(), 0.0, 1e-9);
  EXPECT_NEAR((ecef_from_geodetic({kPi / 2, 0.0, 0.0}) - Eigen::Vector3d(0, 0, a * (1 - f))).norm(), 0.0, 1e-9);
  EXPECT_NEAR((ecef_from_geodetic({0.0, kPi / 2, 100.0}) - Eigen::Vector3d(0, a + 100.0, 0)).norm(), 0.0, 1e-9);
}

TEST(Geodetic, RoundTripOnAGridIncludingPoles) {
  for (double lat = -90.0; lat <= 90.0; lat += 15.0) {
    for (double lon = -180.0; lon < 180.0; lon += 30.0) {
      for (double h : {-100.0, 0.0, 35.0, 8000.0}) {
        const Geodetic g{deg_to_rad(lat), deg_to_rad(lon), h};
        const Eigen::Vector3d x = ecef_from_geodetic(g);
        const Eigen::Vector3d back = ecef_from_geodetic(geodetic_from_ecef(x));
        EXPECT_LT((back - x).norm(), 1e-8) << lat << " " << lon << " " << h;
        const Geodetic r = geodetic_from_ecef(x);
        EXPECT_NEAR(r.height_m, h, 1e-8);
        EXPECT_NEAR(r.lat_rad, g.lat_rad, 1e-14);
      }
    }
  }
}

TEST(Geodetic, EnuRotationMatchesGeographicLib) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> lat(-89.9, 89.9), lon(-180.0, 180.0);
  for (int i = 0; i < 50; ++i) {
    const double la = lat(rng), lo = lon(rng);
    std::vector<double> m(9);
    double x, y, z;
    GeographicLib::Geocentric::WGS84().Forward(la, lo, 0.0, x, y, z, m);
    // GeographicLib's M takes local (east, north, up) to geocentric: ours is its transpose.
    const Eigen::Matrix3d ecef_from_enu = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(m.data());
    EXPECT_LT((enu_from_ecef(deg_to_rad(la), deg_to_rad(lo)) - ecef_from_enu.transpose()).norm(), 1e-14);
  }
}

TEST(Geodetic, EcefAndEnuAreEcefFromGeodeticAndTheTransposedEnuRotation) {
  // The same point to the bit (GeographicLib's Forward either way); the rotation from sines and
  // cosines of degrees against ours of radians: a few units in the last place of 1.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> lat(-90.0, 90.0), lon(-180.0, 180.0), h(-100.0, 9000.0);
  for (int i = 0; i < 200; ++i) {
    const Geodetic g{deg_to_rad(lat(rng)), deg_to_rad(lon(rng)), h(rng)};
    const EcefAndEnu both = ecef_and_enu_from_geodetic(g);
    EXPECT_EQ(both.ecef_m, ecef_from_geodetic(g));
    EXPECT_LT((both.ecef_from_enu - enu_from_ecef(g.lat_rad, g.lon_rad).transpose()).norm(), 1e-15);
  }
}

TEST(Geodetic, UpIsTheEllipsoidNormal) {
  // Moving along "up" changes only the height.
  const Geodetic g{deg_to_rad(26.5), deg_to_rad(54.0), 10.0};
  const Eigen::Matrix3d r = enu_from_ecef(g.lat_rad, g.lon_rad);
  const Geodetic moved = geodetic_from_ecef(ecef_from_geodetic(g) + 50.0 * r.row(2).transpose());
  EXPECT_NEAR(moved.height_m, 60.0, 1e-8);
  EXPECT_NEAR(moved.lat_rad, g.lat_rad, 1e-15);
  EXPECT_NEAR(moved.lon_rad, g.lon_rad, 1e-15);
}

TEST(Geodetic, CovarianceRotationPreservesTraceAndMapsAxes) {
  Eigen::Matrix3d c = Eigen::Vector3d(1e-6, 4e-6, 9e-6).asDiagonal();
  c(0, 1) = c(1, 0) = 5e-7;
  const Eigen::Matrix3d r = enu_from_ecef(deg_to_rad(40.0), deg_to_rad(-105.0));
  const Eigen::Matrix3d cr = rotate_covariance(r, c);
  EXPECT_NEAR(cr.trace(), c.trace(), 1e-20);
  const Eigen::Matrix3d back = rotate_covariance(r.transpose(), cr);
  EXPECT_LT((back - c).norm(), 1e-20);
  // The variance along a direction u is u^T C u in either frame.
  const Eigen::Vector3d u = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  EXPECT_NEAR(u.dot(c * u), (r * u).dot(cr * (r * u)), 1e-20);
}

}  // namespace
}  // namespace attcal::geodesy
