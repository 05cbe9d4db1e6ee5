// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// RTKLIB .pos solution files (FORMATS.md §3.5) as antenna positions.
///
/// Layout. The column-label header line ("%  GPST  latitude(deg) longitude(deg) ...", first
/// label GPST, UTC or JST) says everything: the time system, the position form and where each
/// column is. Columns are found by their labels, so extra columns (age, ratio, the velocities
/// that demo5 writes) may sit anywhere. Fields are separated by runs of spaces, tabs or commas.
/// A label line applies to the data lines below it; a file without one cannot be interpreted
/// (InputError), and data lines above it are rejected ("data before the column-label line").
///
/// Forms. llh: latitude(deg) longitude(deg) height(m), or latitude(d'") longitude(d'") as
/// "d m s" each (the sign on the degrees, -0 included), ellipsoidal heights (a header saying
/// "geodetic" heights sets PositionLog::heights_above_geoid). xyz: x/y/z-ecef(m), WGS84.
/// enu: e/n/u-baseline(m) from the origin, which is PositionReadOptions::enu_origin_ecef_m when
/// given, else the file's "% ref pos" (llh in degrees or d m s, or ECEF; numbers may run
/// together: "40.086179918-105.206044414 1575.6355"); neither is an InputError.
///
/// Time. "yyyy/mm/dd hh:mm:ss.sss" or "week tow" (0 <= week <= 3000, 0 <= tow < 604800). RTKLIB
/// converts the epoch to the labelled system before printing either form, so both are read on
/// it: GPST as is, UTC through the leap-second table, JST as UTC + 9 h. Records are on GPST.
///
/// Covariance. sd columns are metres: sqrt of each variance and, off the diagonal, the signed
/// square root sign(c) sqrt(|c|) of each covariance c, so c = sign(v) v^2. llh columns are
/// sdn sde sdu sdne sdeu sdun (the d'" header misprints sdun as "sdue"), in the local ENU frame
/// at the solution; enu columns are sde sdn sdu sden sdnu sdue, in ENU at the origin; xyz columns
/// sdx sdy sdz sdxy sdyz sdzx are ECEF. ENU covariances are rotated into ECEF. Variances below
/// sigma_floor_m^2 are raised to it (variances_floored); a covariance that still has an
/// eigenvalue below it (not positive definite, as RTKLIB's rounded or zeroed columns often make
/// it, or more certain in some direction than the floor allows) is rebuilt with those
/// eigenvalues raised (covariances_repaired). So every record's covariance has all its
/// eigenvalues >= sigma_floor_m^2.
///
/// Rejected data lines, counted by reason with their line numbers, never fatal: "wrong column
/// count", "unparsable number", "bad time", "quality out of range" (Q outside 1..7),
/// "latitude out of range", "longitude out of range", "position out of range" (further than
/// 100 km from the ellipsoid), "covariance out of range" (not finite, or a term above 1e8 m^2:
/// a 10 km sd), "bad satellite count", "data before the column-label line".
/// data_lines == records.size() + rejected.total().

#include <string>
#include <string_view>

#include "attcal/io/position_record.hpp"

namespace attcal::io {

/// Reads the text of an RTKLIB .pos file; `source` names it in messages and in the log. Throws
/// InputError ("source:line: what") only when the file cannot be interpreted: no column-label
/// line, labels without a position form, Q or sd columns, an enu file without an origin, or
/// invalid options.
PositionLog parse_rtklib_pos(std::string_view text, const std::string& source, const PositionReadOptions& options = {});

/// Reads an RTKLIB .pos file from disk (as parse_rtklib_pos; InputError also when unreadable).
PositionLog read_rtklib_pos(const std::string& path, const PositionReadOptions& options = {});

}  // namespace attcal::io
