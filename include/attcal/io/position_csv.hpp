// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Antenna positions from attcal's position CSV (docs/formats/position-csv.md): a header line
/// naming the columns, then one epoch per line.
///
/// Columns (any order, names exact): one time column, time_gpst or time_utc, ISO
/// "YYYY-MM-DDThh:mm:ss.sss" (time_utc may end in Z); one position group, lat_deg,lon_deg,height_m
/// (WGS84, ellipsoidal height) or x_m,y_m,z_m (WGS84 ECEF); optionally one sd group, sd_e_m,sd_n_m,
/// sd_u_m (1-sigma, local ENU at the position) or sd_x_m,sd_y_m,sd_z_m (1-sigma, ECEF), with
/// either position group; optionally quality (fixed, float, sbas, dgps, single, ppp,
/// dead reckoning, or RTKLIB's numbers 1..7; absent: fixed) and satellites (empty: unknown, -1).
/// Without an sd group every axis gets PositionReadOptions::assumed_sigma_m, which must then be
/// positive. Lines starting with '#' are comments, blank lines are skipped; fields are trimmed;
/// a UTF-8 byte-order mark is skipped.
///
/// Header problems are InputError at the header line: an unknown or repeated column, a missing
/// or second time column or position group, an incomplete group, no sd group without an assumed
/// sigma. Data lines are never fatal; rejected under "wrong column count", "bad time",
/// "unparsable number", "latitude out of range", "longitude out of range", "negative sd",
/// "bad quality", "bad satellite count", "position out of range", "covariance out of range".
/// Variances below sigma_floor_m^2 are raised to it. data_lines == records.size() +
/// rejected.total().

#include <string>
#include <string_view>

#include "attcal/io/position_record.hpp"

namespace attcal::io {

/// Reads the text of a position CSV; `source` names it in messages and in the log. Records are on
/// GPST (time_utc converted with the leap-second table), positions and covariances in ECEF.
PositionLog parse_position_csv(std::string_view text, const std::string& source, const PositionReadOptions& options = {});

/// Reads a position CSV from disk (as parse_position_csv; InputError also when unreadable).
PositionLog read_position_csv(const std::string& path, const PositionReadOptions& options = {});

}  // namespace attcal::io
