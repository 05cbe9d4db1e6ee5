// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// RTKLIB .pos solution files in the llh form, as RTKLIB's outsolheads() and outpos() write them
/// (FORMATS.md §3.5): '%' header lines, the column-label line with the time system GPST, then
/// one line per epoch:
///   yyyy/mm/dd hh:mm:ss.sss  lat(%14.9f) lon(%14.9f) height(%10.4f) Q(%3d) ns(%3d)
///   sdn sde sdu sdne sdeu sdun (%8.4f) age(%6.2f) ratio(%6.1f)
/// fields separated by one space. sdn, sde, sdu are square roots of the ENU variances; the
/// off-diagonals are RTKLIB's signed square roots sqvar(c) = sign(c) sqrt(|c|) of the
/// covariances n-e, e-u and u-n. Lines end with '\n'.

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "attcal/geodesy/geodetic.hpp"
#include "attcal/time/time.hpp"

namespace attcal::sim {

/// What the header says of the file.
struct PosHeader {
  std::string antenna;  ///< antenna name, in the "inp file" line
  std::uint64_t seed = 0;
  Time first_gpst;      ///< first and last epoch of the trial (GPST)
  Time last_gpst;
};

/// One solution line.
struct PosRecord {
  Time time_gpst;
  geodesy::Geodetic position;  ///< WGS84, ellipsoidal height
  int quality = 1;             ///< Q: 1 fix, 2 float
  int satellites = 10;         ///< ns
  Eigen::Matrix3d cov_enu_m2 = Eigen::Matrix3d::Zero();  ///< ENU covariance at the position, m^2
  double age_s = 0.0;
  double ratio = 0.0;
};

/// The header lines, each ending in '\n', the label line last.
std::string format_pos_header(const PosHeader& header);
/// One solution line, ending in '\n'.
std::string format_pos_record(const PosRecord& record);
/// "yyyy/mm/dd hh:mm:ss.sss" (decimals 0-9) on the time's own calendar.
std::string format_rtklib_time(const Time& t, int decimals);
/// RTKLIB's sqvar(): sign(c) sqrt(|c|).
double signed_sqrt(double c);

}  // namespace attcal::sim
