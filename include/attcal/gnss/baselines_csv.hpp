// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The carrier-phase baselines of a BaselineRun (baseline_filter.hpp) as text: design.md's
/// baselines.csv, the cross-covariances of baselines that share an epoch, and one RTKLIB .pos per
/// baseline in the e/n/u-baseline form (FORMATS.md section 3.5) that io/rtklib_pos.hpp reads.
///
/// Frame: every baseline b_a (ECEF, m) and its covariance are turned into the local level ENU
/// frame at antenna 1's mean single-point position (BaselineRun::antenna1_mean_ecef_m), one
/// rotation R for the whole run: v_enu = R b_a, C_enu = R C_ecef R^T. Which estimate: the fixed
/// one (conditioned on the integers) for a baseline in BaselineEpoch::baseline_fixed, otherwise
/// the float one, with the matching joint covariance (fixed_covariance_m2 when the epoch fixed,
/// float_covariance_m2 otherwise). A baseline whose antenna had no observations at an epoch
/// (BaselineEpoch::present false) has no row there.
///
/// baselines.csv, one row per epoch and present baseline:
///   time_gpst,from,to,e_m,n_m,u_m,sd_e_m,sd_n_m,sd_u_m,fix,ratio,cov_en_m2,cov_eu_m2,cov_nu_m2,
///   phase_dd,ambiguities_fixed
/// time_gpst as format_iso() (GPST, 3 decimals); fix "fixed" or "float"; ratio the fixed set's
/// ratio when fixed, else the full set's (0 when no search ran); phase_dd and ambiguities_fixed
/// are the epoch's (all baselines). Distances in metres (%.5f), sd in metres and
/// covariances in m^2 to 5 significant digits (%.4e).
///
/// baselines_cross.csv (three or more antennas), one row per epoch and pair of present
/// baselines a < b: time_gpst,to_a,to_b, then the 3x3 block Cov(b_a, b_b) in ENU, m^2, row by
/// row: c_ee,c_en,c_eu,c_ne,c_nn,c_nu,c_ue,c_un,c_uu. With the per-row blocks of baselines.csv
/// it gives the joint covariance of all baselines of the epoch.
///
/// .pos: RTKLIB's outsolheads()/outpos() layout for e/n/u-baseline solutions, "% ref pos" the
/// ENU origin in ECEF (m), then per epoch with the baseline present
///   yyyy/mm/dd hh:mm:ss.sss e n u (%14.4f) Q(%3d) ns(%3d) sde sdn sdu sden sdnu sdue (%8.4f)
///   age(%6.2f) ratio(%6.1f)
/// Q = 1 fixed, 2 float; ns the epoch's phase DDs (capped at 999); sd columns as pos_writer.hpp:
/// square roots of the variances, signed square roots sign(c) sqrt(|c|) of the covariances.

#include <string>
#include <vector>

#include "attcal/gnss/baseline_filter.hpp"

namespace attcal::gnss {

struct BaselineOutputInfo {
  std::vector<std::string> names;   ///< per antenna (index 0 antenna 1), as written in from/to
  std::vector<std::string> inputs;  ///< the observation and navigation files
  double elevation_mask_deg = 15.0;
  std::string systems;              ///< e.g. "GPS Galileo BeiDou QZSS"
  bool kinematic = true;
  double static_start_s = 0.0;  ///< BaselineFilterOptions::static_start_s
  AmbiguityMode ambiguity_mode = AmbiguityMode::fix_and_hold;
};

/// The ENU rotation at antenna 1's mean single-point position: v_enu = R v_ecef.
Eigen::Matrix3d baseline_enu_rotation(const BaselineRun& run);

/// baselines.csv: the header line and every row, each ending in '\n'.
std::string format_baselines_csv(const BaselineRun& run, const BaselineOutputInfo& info);
/// baselines_cross.csv: the header line and every row (only the header with two antennas).
std::string format_baselines_cross_csv(const BaselineRun& run, const BaselineOutputInfo& info);
/// The .pos of the baseline to antenna index a (1..N-1).
std::string format_baseline_pos(const BaselineRun& run, const BaselineOutputInfo& info, int a);

}  // namespace attcal::gnss
