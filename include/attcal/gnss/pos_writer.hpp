// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Single-point solutions as an RTKLIB .pos file in the llh form (FORMATS.md section 3.5), the
/// layout RTKLIB's outsolheads() and outpos() write and io/rtklib_pos.hpp reads: '%' header
/// lines, the column-label line with the time system GPST, then per solution
///   yyyy/mm/dd hh:mm:ss.sss lat(%14.9f) lon(%14.9f) height(%10.4f) Q(%3d) ns(%3d)
///   sdn sde sdu sdne sdeu sdun (%8.4f) age(%6.2f) ratio(%6.1f)
/// with Q = 5 (single), ns the satellites used, and the sd columns from the solution's
/// covariance turned into the local ENU frame at the position: square roots of the variances,
/// and RTKLIB's signed square roots sign(c) sqrt(|c|) of the covariances n-e, e-u, u-n. The time
/// is the solution's (the tag less the receiver clock), GPST. Heights are ellipsoidal (WGS84).

#include <string>
#include <vector>

#include "attcal/gnss/spp.hpp"

namespace attcal::gnss {

struct PosFileInfo {
  std::vector<std::string> inputs;  ///< the observation and navigation files
  Time first, last;                 ///< first and last solution, GPST
  double elevation_mask_deg = 15.0;
  std::string systems;              ///< e.g. "GPS GLONASS Galileo BeiDou QZSS"
};

/// The header lines, each ending in '\n', the column-label line last.
std::string format_pos_header(const PosFileInfo& info);
/// One solution line, ending in '\n'. The solution must be valid.
std::string format_pos_line(const SppSolution& solution);

}  // namespace attcal::gnss
