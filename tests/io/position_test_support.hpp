// SPDX-License-Identifier: MIT
#pragma once
// Shared by the antenna-position reader tests: the format vectors and real data read by path,
// independent references from GeographicLib, and the line-accounting assertion.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <GeographicLib/Geocentric.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "attcal/core/angle.hpp"
#include "attcal/io/position_record.hpp"
#include "attcal/io/text_file.hpp"

namespace attcal::testing {

inline std::string shared_path(const std::string& relative) { return std::string(ATTCAL_SHARED_DIR) + "/" + relative; }

/// The lines of a text, line ends removed.
inline std::vector<std::string> lines_of(std::string_view text) {
  std::vector<std::string> out;
  io::LineCursor cursor(text);
  std::string_view line;
  while (cursor.next(line)) out.emplace_back(line);
  return out;
}

/// A vector file of formats/examples/ without its '#' commentary lines.
inline std::string example_text(const std::string& name) {
  std::string out;
  for (const std::string& line : lines_of(io::read_text_file(shared_path("formats/examples/" + name)))) {
    if (!line.empty() && line.front() == '#') continue;
    out += line;
    out += '\n';
  }
  return out;
}

/// Independent reference: GeographicLib's WGS84 ECEF of a geodetic position (degrees, metres).
inline Eigen::Vector3d reference_ecef(double lat_deg, double lon_deg, double height_m) {
  Eigen::Vector3d x;
  GeographicLib::Geocentric::WGS84().Forward(lat_deg, lon_deg, height_m, x.x(), x.y(), x.z());
  return x;
}

/// A record read as latitude, longitude and height keeps them (degrees and metres as printed,
/// converted to radians), and its ECEF point is theirs.
inline void expect_geodetic_kept(const io::PositionRecord& r, double lat_deg, double lon_deg, double height_m) {
  ASSERT_TRUE(r.geodetic.has_value());
  EXPECT_NEAR(rad_to_deg(r.geodetic->lat_rad), lat_deg, 1e-12);
  EXPECT_NEAR(rad_to_deg(r.geodetic->lon_rad), lon_deg, 1e-12);
  EXPECT_NEAR(r.geodetic->height_m, height_m, 1e-9);
  EXPECT_EQ(r.ecef_m, geodesy::ecef_from_geodetic(*r.geodetic));
}

/// Independent reference: GeographicLib's rotation M taking local ENU vectors at (lat, lon) to
/// ECEF (v_ecef = M v_enu).
inline Eigen::Matrix3d reference_ecef_from_enu(double lat_deg, double lon_deg) {
  std::vector<double> m(9);
  double x = 0.0, y = 0.0, z = 0.0;
  GeographicLib::Geocentric::WGS84().Forward(lat_deg, lon_deg, 0.0, x, y, z, m);
  Eigen::Matrix3d r;
  r << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
  return r;
}

/// A covariance in ECEF seen in the ENU frame at (lat, lon): M^T C M.
inline Eigen::Matrix3d enu_covariance(const Eigen::Matrix3d& cov_ecef, double lat_deg, double lon_deg) {
  const Eigen::Matrix3d m = reference_ecef_from_enu(lat_deg, lon_deg);
  return m.transpose() * cov_ecef * m;
}

/// Every data line is a record or a counted rejection.
inline ::testing::AssertionResult AllLinesAccountedFor(const io::PositionLog& log) {
  if (log.data_lines == log.records.size() + log.rejected.total()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << log.source << ": " << log.data_lines << " data lines but "
                                       << log.records.size() << " records + " << log.rejected.total()
                                       << " rejected";
}

}  // namespace attcal::testing

#define EXPECT_ALL_LINES_ACCOUNTED_FOR(log) EXPECT_TRUE(::attcal::testing::AllLinesAccountedFor(log))
