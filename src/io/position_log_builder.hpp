// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The part every position reader shares: checking the options, conditioning each covariance,
/// rejecting implausible positions, and the line accounting. Every data line ends in exactly one
/// call of add() or reject(), so data_lines == records.size() + rejected.total() by construction.

#include <Eigen/Core>
#include <cstddef>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "attcal/io/position_record.hpp"
#include "attcal/time/time.hpp"

namespace attcal::io::detail {

class PositionLogBuilder {
 public:
  /// Checks the options: sigma_floor_m positive, assumed_sigma_m non-negative, the date (when
  /// has_date) a calendar date, the e/n/u origin finite. Throws InputError(source, 0, ...).
  PositionLogBuilder(const std::string& source, const PositionReadOptions& options);

  /// Room for n records.
  void reserve(std::size_t n) { log_.records.reserve(n); }

  /// A data line that gives no record, counted under `reason` (short, lower case).
  void reject(std::string_view reason, std::size_t line) {
    ++log_.data_lines;
    log_.rejected.add(reason, line);
  }

  /// A line that completed other records (NMEA GST, ZDA) rather than being data.
  void count_auxiliary_line() { ++log_.auxiliary_lines; }

  /// Marks the log's heights as above the geoid (see PositionLog::heights_above_geoid).
  void mark_heights_above_geoid() { log_.heights_above_geoid = true; }

  /// A data line that gives a record: gpst (GPST), ecef_m (WGS84 ECEF, metres), and cov (m^2)
  /// resolved in a frame that ecef_from_frame rotates into ECEF (v_ecef = R v_frame). The
  /// covariance is floored (floor_covariance) in that frame, then rotated. Rejected instead,
  /// under "position out of range", when the ECEF radius is more than 100 km from the ellipsoid's
  /// range of radii, and under "covariance out of range" when a term is not finite or exceeds
  /// 1e8 m^2 (a 10 km standard deviation). The rotated covariance is made exactly symmetric.
  /// `geodetic`: what ecef_m was computed from, where the source gave it so.
  void add(const Time& gpst, const Eigen::Vector3d& ecef_m, Eigen::Matrix3d cov,
           const Eigen::Matrix3d& ecef_from_frame, PositionQuality quality, int satellites, std::size_t line,
           const std::optional<geodesy::Geodetic>& geodetic = std::nullopt);

  /// As add(), for a position given as latitude, longitude and height with its covariance in
  /// its own east-north-up frame: the ECEF point and that frame's rotation from one evaluation of
  /// the sines and cosines (geodesy::ecef_and_enu_from_geodetic), the geodetic coordinates kept
  /// in the record.
  void add_geodetic(const Time& gpst, const geodesy::Geodetic& position, const Eigen::Matrix3d& cov_enu,
                    PositionQuality quality, int satellites, std::size_t line);

  /// As add(), with the covariance already in ECEF.
  void add_ecef(const Time& gpst, const Eigen::Vector3d& ecef_m, Eigen::Matrix3d cov_ecef,
                PositionQuality quality, int satellites, std::size_t line,
                const std::optional<geodesy::Geodetic>& geodetic = std::nullopt);

  const std::string& source() const { return log_.source; }
  const PositionReadOptions& options() const { return options_; }

  /// Moves the records built so far to the end of `out` (a reader that hands its records out
  /// as it goes); the log keeps counting them in data_lines.
  void take_records(std::vector<PositionRecord>& out) {
    out.insert(out.end(), std::make_move_iterator(log_.records.begin()), std::make_move_iterator(log_.records.end()));
    log_.records.clear();
  }

  /// The log, moved out; the builder is spent.
  PositionLog finish() { return std::move(log_); }

 private:
  // Plausibility and floor; false after rejecting the line.
  bool condition(const Eigen::Vector3d& ecef_m, Eigen::Matrix3d& cov, std::size_t line);
  void push(const Time& gpst, const Eigen::Vector3d& ecef_m, const Eigen::Matrix3d& cov_ecef,
            PositionQuality quality, int satellites, std::size_t line, const std::optional<geodesy::Geodetic>& geodetic);

  PositionLog log_;
  PositionReadOptions options_;
  double floor_m2_;
};

}  // namespace attcal::io::detail
