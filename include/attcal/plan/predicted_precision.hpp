// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Predicted precision of heading, pitch and roll at one attitude: the a-priori covariance
/// (sigma0 = 1) of the Gauss-Helmert adjustment, C_x = (A^T (B C B^T)^-1 A)^-1 (method.md eq. 21;
/// attitude/gauss_helmert.hpp), evaluated on noise-free observations at that attitude
/// (plan_observations.hpp). It is the covariance the trial's per-epoch adjustment will report
/// when the [plan] sigmas are right, to first order in the noise (the noise is millimetres on
/// baselines of metres, so the neglected terms are parts in 10^4 of the sd).

#include <Eigen/Core>
#include <limits>
#include <string>

#include "attcal/attitude/conventions.hpp"
#include "attcal/plan/plan_model.hpp"

namespace attcal::plan {

struct PredictedPrecision {
  attitude::MarineAttitude attitude;  ///< where it was evaluated (marine convention, radians)
  bool ok = false;                    ///< false: the adjustment has no solution (see status)
  std::string status;  ///< "ok", or the adjustment's rejection (e.g. collinear antennas)
  /// Covariance of marine (heading, pitch, roll), radians^2 (heading = -h: the paper's
  /// covariance with the sign of the heading row and column turned). NaN unless ok.
  Eigen::Matrix3d covariance_rad2 =
      Eigen::Matrix3d::Constant(std::numeric_limits<double>::quiet_NaN());

  /// Standard deviations of heading, pitch, roll, radians.
  Eigen::Vector3d sd_rad() const { return covariance_rad2.diagonal().cwiseSqrt(); }
  /// The same in arc seconds.
  Eigen::Vector3d sd_arcsec() const;
};

/// The predicted precision at `attitude` (marine convention, radians).
PredictedPrecision predict_precision(const PlanModel& model,
                                     const attitude::MarineAttitude& attitude);

}  // namespace attcal::plan
