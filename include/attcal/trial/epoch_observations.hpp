// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// From one epoch's antenna positions to the estimator's observations (method.md "Frames"):
/// the LL frame is built at antenna 1's position OF THIS EPOCH, l_i = R_ll(x_i - x_1), and the
/// BF coordinates are taken relative to antenna 1, b_i = xyz_i - xyz_1.

#include <Eigen/Core>
#include <span>

#include "attcal/attitude/observations.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "attcal/io/position_record.hpp"
#include "attcal/io/survey.hpp"
#include "attcal/trial/epoch_assembly.hpp"
#include "attcal/trial/solve_epoch.hpp"

namespace attcal::trial {

/// Observations of the antennas `records` (records[0] is antenna 1) with surveyed BF
/// coordinates `bf_m` (same order, metres, BF frame) and survey sigma `survey_sigma_m` per
/// coordinate (independent between antennas).
///
/// Covariance of the l's: with per-antenna ECEF covariances C_i rotated into LL,
/// correlated:   C(l_i, l_j) = C_1 + [i = j] C_i  (both baselines share antenna 1's error);
/// independent: C(l_i, l_j) = [i = j] (C_1 + C_i)  (the paper's block-diagonal model).
/// antenna1 (when given) receives antenna 1's geodetic position, the LL frame's origin.
attitude::EpochObservations epoch_observations(std::span<const io::PositionRecord* const> records,
                                               std::span<const Eigen::Vector3d> bf_m, double survey_sigma_m,
                                               io::BaselineCovariance model, geodesy::Geodetic* antenna1 = nullptr);

/// Observations of the antennas `use` of an assembled epoch (indices into epoch.antenna, survey
/// order, use[0] == 0, each with a record). With the epoch's joint baseline covariance (raw
/// GNSS), l_k = R_ll (x_k - x_1) with R_ll at antenna 1's record and C(l_i, l_j) = R_ll
/// C_b(i, j) R_ll^T, the blocks of the used baselines; otherwise the records' covariances
/// combined by `model` as above. antenna1 as above.
attitude::EpochObservations epoch_observations(const GnssEpoch& epoch, std::span<const std::size_t> use,
                                               const AntennaGeometry& geometry, io::BaselineCovariance model,
                                               geodesy::Geodetic* antenna1 = nullptr);

}  // namespace attcal::trial
