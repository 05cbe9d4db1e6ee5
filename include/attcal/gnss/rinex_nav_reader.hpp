// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// RINEX navigation files: version 3.0x (mixed or single-system "N" files) and version 2.x
/// (GPS "N" and GLONASS "G" files; SBAS "H" records are counted, not used).
///
/// Layout [RNX 3.04 section 6 and its navigation tables; RNX 2.11 sections 6 and 8]: a header
/// of labelled records (ION ALPHA/BETA or IONOSPHERIC CORR, DELTA-UTC or TIME SYSTEM CORR,
/// LEAP SECONDS, ...), then records of an epoch line and broadcast-orbit lines, four D19.12
/// fields each (the exponent letter D or E): RINEX 3 "Snn yyyy mm dd hh mm ss" + 3 fields and
/// 4X + 4 fields; RINEX 2 "nn yy mm dd hh mm ss.s" + 3 fields and 3X + 4 fields. Orbit lines
/// per record: 7 for Keplerian systems, 3 for GLONASS (4 from RINEX 3.05) and SBAS. Blank fields
/// read as 0. Epochs are on each system's time (GLONASS on UTC), converted to GPST.
///
/// Bad input: a header that cannot be interpreted (not a navigation file, version, no END OF
/// HEADER) is an InputError naming file and line. A malformed record is skipped up to the next
/// record, counted and described in NavData::report: "malformed navigation record",
/// "truncated last record", "unknown satellite system", "line outside a record", "implausible
/// ephemeris" (an orbit radius outside 10 000-50 000 km or an eccentricity of 0.5 or more).

#include <string>
#include <string_view>

#include "attcal/gnss/navigation.hpp"

namespace attcal::gnss {

/// Reads a navigation text; `source` names it in messages.
NavData parse_rinex_nav(std::string_view text, const std::string& source);
/// Reads a navigation file (InputError also when it cannot be read).
NavData read_rinex_nav(const std::string& path);
/// Appends the records and accounting of `more` to `into`; header parameters `into` lacks are
/// taken from `more`.
void merge_nav(NavData& into, NavData&& more);

}  // namespace attcal::gnss
