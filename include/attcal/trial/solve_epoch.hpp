// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The attitude of one assembled epoch: quality filter, observations in the LL frame at
/// antenna 1, the rigorous Gauss-Helmert adjustment, and (n >= 4) exclusion of an antenna that
/// data snooping rejects, followed by a new adjustment without it.

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "attcal/attitude/epoch_attitude.hpp"
#include "attcal/attitude/gauss_helmert.hpp"
#include "attcal/attitude/observations.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "attcal/io/survey.hpp"
#include "attcal/trial/epoch_assembly.hpp"

namespace attcal::trial {

/// The vessel's antennas: names and surveyed BF coordinates (metres, paper BF frame), antenna 1
/// first.
struct AntennaGeometry {
  std::vector<std::string> names;
  std::vector<Eigen::Vector3d> bf_m;
  double survey_sigma_m = 0.005;
};

struct SolveOptions {
  io::PositionQuality min_quality = io::PositionQuality::fixed;
  io::BaselineCovariance covariance = io::BaselineCovariance::correlated;
  attitude::GaussHelmertOptions adjustment;
  bool exclude_outliers = true;
};

/// Epoch status texts, the reasons counted in summary.json.
inline constexpr std::string_view kStatusOk = "ok";
inline constexpr std::string_view kAntenna1Missing = "antenna 1 missing";
inline constexpr std::string_view kAntenna1BelowQuality = "antenna 1 below min_quality";
inline constexpr std::string_view kTooFewAntennas = "fewer than 3 antennas at min_quality";
inline constexpr std::string_view kNotConverged = "adjustment did not converge";
inline constexpr std::string_view kAntenna1Outlier = "antenna 1 rejected by data snooping";

/// What a solved epoch's final adjustment gives beyond its EpochAttitude: the survey sensitivity
/// (calibration::survey_sensitivity: marine angles, rad/m, a column per BF coordinate of the
/// antennas used but antenna 1) and those antennas (indices into GnssEpoch::antenna, antenna 1
/// first), and antenna 1's geodetic position (the LL frame's origin), for the track.
struct FinalAdjustment {
  Eigen::MatrixXd survey_sensitivity;
  std::vector<std::size_t> antennas;
  geodesy::Geodetic antenna1;
};

/// The attitude of one epoch, or the reason it has none. When `adjusted` is given and the epoch
/// is solved, it receives what the final adjustment gives beyond the attitude.
attitude::EpochAttitude solve_epoch(const GnssEpoch& epoch, const AntennaGeometry& geometry,
                                    const SolveOptions& options, FinalAdjustment* adjusted = nullptr);

}  // namespace attcal::trial
