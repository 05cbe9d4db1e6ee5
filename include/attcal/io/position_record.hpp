// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// What every antenna-position reader produces (RTKLIB .pos, NMEA GGA+GST, CSV): per epoch an
/// ECEF position with its 3x3 covariance, on GPS time, with the solution quality; and the
/// accounting of every line read.

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "attcal/core/tally.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "attcal/time/time.hpp"

namespace attcal::io {

/// Solution quality, RTKLIB's Q numbering (FORMATS.md §3.5); NMEA GGA qualities are mapped onto
/// it (4 -> fixed, 5 -> floating, 2 -> dgps, 1 -> single, 6 -> dead_reckoning).
enum class PositionQuality { fixed = 1, floating = 2, sbas = 3, dgps = 4, single = 5, ppp = 6, dead_reckoning = 7 };

std::string_view to_string(PositionQuality q);

struct PositionRecord {
  Time time;                    ///< epoch, GPST
  Eigen::Vector3d ecef_m;       ///< WGS84 ECEF position, metres
  Eigen::Matrix3d cov_ecef_m2;  ///< its covariance, ECEF, m^2 (symmetric, positive definite)
  PositionQuality quality = PositionQuality::single;
  int satellites = -1;          ///< -1 when the source does not say
  std::size_t line = 0;         ///< 1-based line in the source file
  /// The latitude, longitude and height ecef_m was computed from, where the source gave them
  /// (RTKLIB llh, NMEA GGA, CSV lat/lon): the local-level frame there needs no conversion back.
  /// Code that moves ecef_m resets it.
  std::optional<geodesy::Geodetic> geodetic;
};

/// A record's geodetic coordinates: those it was read as, else those of its ECEF point.
inline geodesy::Geodetic geodetic_of(const PositionRecord& r) {
  return r.geodetic ? *r.geodetic : geodesy::geodetic_from_ecef(r.ecef_m);
}

struct PositionLog {
  std::string source;                  ///< file name as given
  std::vector<PositionRecord> records; ///< in file order
  std::size_t data_lines = 0;          ///< lines that were data candidates (not header/comment/blank)
  RejectionTally rejected;             ///< data lines not turned into records, by reason
  std::size_t variances_floored = 0;   ///< records with a variance below sigma_floor_m^2 (raised to it)
  /// Records whose covariance, after the variance floor, still had an eigenvalue below
  /// sigma_floor_m^2 (not positive definite, or nearly so): those eigenvalues were raised to it.
  std::size_t covariances_repaired = 0;
  /// Lines that completed other records instead of being data themselves (NMEA GST and ZDA);
  /// every line is blank, header, auxiliary or data, and data_lines == records + rejected.
  std::size_t auxiliary_lines = 0;
  /// True when the heights were above the geoid rather than the ellipsoid (RTKLIB "geodetic"
  /// heights, NMEA GGA without a geoid separation): every ECEF position is then displaced along
  /// the vertical by the geoid undulation, alike for antennas metres apart, so baselines are
  /// unaffected at the millimetre level.
  bool heights_above_geoid = false;
};

/// Options shared by the position readers.
struct PositionReadOptions {
  /// Variances below sigma_floor_m^2 (RTKLIB writes 0.0000 for fixed solutions and reference
  /// files) are raised to it, and the record is counted in variances_floored. Metres.
  double sigma_floor_m = 0.001;
  /// Date (UTC) for NMEA time-of-day sentences when the file has no ZDA. Calendar date only.
  bool has_date = false;
  int year = 0, month = 0, day = 0;
  /// Origin of an RTKLIB e/n/u-baseline file (WGS84 ECEF, metres). When set it is used instead
  /// of the file's "% ref pos"; it is needed for moving-base output, which has none.
  std::optional<Eigen::Vector3d> enu_origin_ecef_m;
  /// Standard deviation (metres, each axis) given to positions of a CSV without sd columns;
  /// 0 means such a CSV is an error.
  double assumed_sigma_m = 0.0;
};

}  // namespace attcal::io
