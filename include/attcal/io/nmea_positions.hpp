// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Antenna positions from NMEA 0183 $--GGA fixes with their $--GST error statistics
/// (FORMATS.md §1, §3.1, §3.2, §3.4). The talker (GP, GN, IN, ...) is ignored.
///
/// Position (GGA). Latitude and longitude; ellipsoidal height = altitude (field 9, metres above
/// the geoid) + geoid separation (field 11). An empty separation is taken as 0: the height is
/// then above the geoid, not the ellipsoid, and PositionLog::heights_above_geoid is set; the
/// geoid undulation is the same for antennas metres apart, so baselines are unaffected at the
/// millimetre level. Quality: 4 -> fixed, 5 -> floating, 2 -> dgps, 1 and 3 (PPS) -> single,
/// 6 -> dead_reckoning; 0 is rejected ("invalid fix"), 7 (manual) and 8 (simulator) too ("not a
/// measured fix").
///
/// Covariance (GST, 1-sigma metres, in the local ENU frame at the fix, rotated into ECEF). The
/// horizontal part is the error ellipse when its three fields are present: semi-major sd a along
/// the azimuth t (degrees clockwise from true north), semi-minor sd b across it,
/// C = a^2 u u^T + b^2 v v^T with u = (sin t, cos t), v = (cos t, -sin t) in (east, north);
/// otherwise diag(sd_lon^2, sd_lat^2). The vertical variance is sd_alt^2, uncorrelated with the
/// horizontal. A GGA takes the GST with the same time of day that lies between the GGA before and
/// the GGA after it (the nearest such one); none: rejected "no GST for this fix". Variances below
/// sigma_floor_m^2 are raised to it, as for every reader.
///
/// Date and time. NMEA times are UTC times of day; records are on GPST (leap-second table). The
/// date comes from the file's $--ZDA sentences: each valid ZDA sets the date from its line on,
/// and fixes before the first ZDA take the date that puts them within 12 h of it. A file without
/// a valid ZDA takes PositionReadOptions' date (has_date, year, month, day: the UTC date of its
/// first fix); with neither, InputError naming the file. After a date is set, a time of day
/// that drops by more than 12 h from the previous fix or ZDA starts the next day.
///
/// Accounting. Valid GST and ZDA lines are auxiliary_lines. Every other non-blank line is a data
/// line: a record, or rejected under its reason: "not an NMEA sentence", "bad checksum",
/// "malformed checksum", "too many fields", "not a GGA/GST/ZDA sentence" (RMC, VTG, GNS, ...),
/// "truncated sentence", "invalid fix", "not a measured fix", "quality out of range", "bad time",
/// "bad latitude", "bad longitude", "bad altitude", "bad geoid separation", "bad satellite
/// count", "no GST for this fix", "bad GST", "incomplete GST" (no horizontal or no vertical sd),
/// "bad ZDA", "position out of range", "covariance out of range".
/// data_lines == records.size() + rejected.total().

#include <string>
#include <string_view>

#include "attcal/io/position_record.hpp"

namespace attcal::io {

/// Reads NMEA text (GGA + GST, dated by ZDA or options); `source` names it in messages and in the
/// log. Throws InputError only when the fixes cannot be dated (no ZDA, no date option) or the
/// options are invalid; bad lines are counted, never fatal.
PositionLog parse_nmea_positions(std::string_view text, const std::string& source, const PositionReadOptions& options = {});

/// Reads an NMEA file from disk (as parse_nmea_positions; InputError also when unreadable).
PositionLog read_nmea_positions(const std::string& path, const PositionReadOptions& options = {});

}  // namespace attcal::io
