// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The local-level (LL) frame of method.md: x east, y north, z up along the WGS84 ellipsoid
/// normal, origin at a point (antenna 1 at the current epoch). The vessel moves, so attcal builds
/// a new LL frame at antenna 1 for every epoch; a frame fixed at one origin tilts by the
/// deflection of the normal, about 32" per kilometre travelled, which biases heading and pitch.

#include <Eigen/Core>

#include "attcal/geodesy/geodetic.hpp"

namespace attcal::geodesy {

class LocalLevelFrame {
 public:
  /// The LL frame with its origin at an ECEF point (metres).
  explicit LocalLevelFrame(const Eigen::Vector3d& origin_ecef_m);
  /// The same where the origin's geodetic coordinates are known (a position read as latitude,
  /// longitude and height, origin_ecef_m computed from them): no conversion back from ECEF.
  LocalLevelFrame(const Eigen::Vector3d& origin_ecef_m, const Geodetic& origin);

  const Eigen::Vector3d& origin_ecef_m() const { return origin_; }
  const Geodetic& origin_geodetic() const { return origin_geo_; }
  /// v_ll = R v_ecef.
  const Eigen::Matrix3d& ll_from_ecef() const { return r_; }

  /// LL coordinates (metres) of an ECEF point (metres).
  Eigen::Vector3d to_ll(const Eigen::Vector3d& point_ecef_m) const { return r_ * (point_ecef_m - origin_); }
  /// An ECEF vector or difference (metres) resolved in LL.
  Eigen::Vector3d vector_to_ll(const Eigen::Vector3d& v_ecef) const { return r_ * v_ecef; }
  /// An ECEF 3x3 covariance resolved in LL.
  Eigen::Matrix3d covariance_to_ll(const Eigen::Matrix3d& cov_ecef) const {
    return r_ * cov_ecef * r_.transpose();
  }

 private:
  Eigen::Vector3d origin_;
  Geodetic origin_geo_;
  Eigen::Matrix3d r_;
};

}  // namespace attcal::geodesy
