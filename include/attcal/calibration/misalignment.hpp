// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The mounting misalignment: the rotation between the sensor's frame S and the GNSS body frame
/// BF, estimated on SO(3) from every compared epoch, with its covariance, stated as the three
/// mounting angles an acquisition system takes.
///
/// Model. With R_g the GNSS attitude (LL -> BF, conventions.hpp) and R_s the sensor's (LL -> S),
///     R_s = R_mis R_g,          R_mis = R(mounting angles) (LL -> BF convention applied BF -> S),
/// the sensor model of the simulator (scenario.hpp). The mounting angles are the marine angles
/// of R_mis: what the sensor would read with the vessel level and heading north (at any level
/// heading the sensor reads pitch and roll = the mounting pitch and roll, heading = true heading
/// + mounting heading): heading clockwise positive, pitch bow up, roll starboard down
/// (FORMATS.md §6: the Kongsberg/POS MV form, rotations positive clockwise about forward,
/// starboard, down axes). Sign for entry: the value a system SUBTRACTS from the sensor (or a
/// Qinsy-style offset to ADD is minus these), see docs/diagnostics.md.
///
/// Why not three angle means: a rotation about one axis moves the other angles with the motion
/// (a heading misalignment m turns roll into pitch, d_pitch ~ -m * roll, at every roll), so
/// per-angle means miss it and leave it in the standard deviations. A constant sensor bias of
/// the angles and a mounting rotation differ only through that coupling: the rotation absorbs
/// any constant offset; what it cannot explain stays in the residuals.
///
/// Estimation.
///  1. Start: the chordal mean of E_k = R_s,k R_g,k^T projected onto SO(3) by the SVD,
///     R0 = U diag(1, 1, det(U V^T)) V^T (Moakher 2002, "Means and averaging in the group of
///     rotations", SIAM J. Matrix Anal. Appl. 24(1), sec. 3.3). A sensor without heading takes the
///     GNSS heading here.
///  2. Gauss-Newton on so(3): R_mis = exp([delta]x) R_hat (left perturbation, sensor frame),
///     residuals in the sensor's own angles, r_{a,k} = x_{a,k}^sensor - angle_a(R_mis R_g,k)
///     (heading wrapped), weighted per angle by w_a = n_a / ss_a (ss_a the angle's residual sum
///     of squares over its n_a epochs, re-estimated at every linearisation): the sensor's noise
///     lives in its angles, very unequal between heading and pitch/roll. Jacobians analytic
///     (angle_jacobian below). The estimate is where the weighted score vanishes,
///         g = sum_a w_a b_a = 0,   b_a = sum_k J_{a,k}^T r_{a,k},   A_a = sum_k J_{a,k}^T J_{a,k},
///     the stationary point of L = sum_a (n_a / 2) ln ss_a, the negative profile log-likelihood
///     (the per-angle variances maximised out; minimised), whose gradient is -g. Re-weighted
///     Gauss-Newton steps H^-1 g, H = sum_a w_a A_a, converge to it only linearly (the weights
///     move with R_hat: on a 24 h trial each step is 0.06 of the one before). The steps are Newton's on L instead,
///     with the Gauss-Newton approximation 2 A_a of each ss_a's Hessian:
///         delta = H_L^-1 g,   H_L = H - sum_a (2 w_a^2 / n_a) b_a b_a^T,
///     the rank-one terms being the weights' own derivatives. What is left is the Gauss-Newton
///     approximation's (the residuals' curvature), so each step is a small fraction of the one
///     before (24 h trial: 8.9e-4, 6.5e-6, 1.9e-9, then 5e-14 rad, not taken: 4 linearisations
///     against 7 and a final one). The Newton step is taken where H_L >= H / 2, which bounds it
///     by twice the re-weighted step H^-1 g in H's metric (H_L - H / 2 keeps 0.34 to 0.50 of H's
///     smallest eigenvalue in the trials and tests here); the step is H^-1 g otherwise (the
///     weights too entangled with the rotation, or far from the estimate). No step is damped.
///     Stops when |delta| < 1e-10 rad (2e-5 arcsec, a thousandth of the smallest standard
///     deviation a trial's thousands of epochs give), that step not taken, or after 20
///     linearisations.
///  3. Covariance: the HAC (Newey-West) sandwich H^-1 S H^-1, H = sum_k J_k^T W J_k, S from
///     the scores g_k = J_k^T W r_k with Bartlett weights and bandwidth the largest Geyer
///     truncation lag of the three score components (autocorrelation.hpp); mapped from delta to
///     the mounting angles by the Jacobian of the angles of exp([delta]x) R_hat.
///
/// Explained spread: per angle, the population std of the differences sensor - GNSS about their
/// mean (std_before) and of the residuals after the rotation (std_after), over the same epochs.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>

#include "attcal/attitude/conventions.hpp"
#include "attcal/calibration/alignment.hpp"

namespace attcal::calibration {

struct MisalignmentEstimate {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  bool ok = false;
  std::string why;  ///< when not ok
  std::size_t epochs = 0;
  int iterations = 0;  ///< linearisations, the last one's step below the tolerance (not taken)
  std::size_t bandwidth = 0;  ///< HAC bandwidth, epochs
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< R_mis (BF -> S)
  /// Mounting angles (marine: heading clockwise, pitch bow up, roll starboard down), radians,
  /// heading in (-pi, pi].
  attitude::MarineAttitude angles{kNaN, kNaN, kNaN};
  Eigen::Matrix3d covariance_rad2 = Eigen::Matrix3d::Constant(kNaN);  ///< of (heading, pitch, roll)
  Eigen::Vector3d sd_rad = Eigen::Vector3d::Constant(kNaN);
  /// Per angle (heading, pitch, roll): std of sensor - GNSS about the mean, and of the residuals
  /// after the rotation, radians (NaN where the sensor lacks the angle).
  Eigen::Vector3d std_before_rad = Eigen::Vector3d::Constant(kNaN);
  Eigen::Vector3d std_after_rad = Eigen::Vector3d::Constant(kNaN);
};

/// The sensor aligned to epoch k of a series (nullopt: not compared), asked once per epoch in
/// increasing k: a re-alignment can walk its samples forward instead of keeping a result per
/// epoch.
using SensorAtEpoch = std::function<std::optional<AlignedSample>(std::size_t k)>;

/// Estimates R_mis from epochs k: GNSS attitude gnss[k] (marine, radians), the sensor aligned to
/// it sensor_at(k) and the epoch's grid index (autocorrelation.hpp, strictly increasing). Needs
/// pitch and roll from the sensor; at least 10 compared epochs. Keeps 72 bytes per epoch used
/// while it iterates.
MisalignmentEstimate estimate_misalignment(std::span<const attitude::MarineAttitude> gnss, const SensorAtEpoch& sensor_at,
                                           std::span<const std::int64_t> grid_index);
/// The same with the sensor at every epoch given, sensor[k].
MisalignmentEstimate estimate_misalignment(std::span<const attitude::MarineAttitude> gnss,
                                           std::span<const std::optional<AlignedSample>> sensor,
                                           std::span<const std::int64_t> grid_index);

/// The sensor's angles predicted for GNSS attitude `gnss` through mounting rotation r_mis
/// (marine, radians): the angles of r_mis R(gnss).
attitude::MarineAttitude predicted_sensor(const Eigen::Matrix3d& r_mis, const attitude::MarineAttitude& gnss);

/// d(marine heading, pitch, roll of exp([delta]x) r) / d delta at delta = 0, rad/rad (3 x 3,
/// columns delta_x, delta_y, delta_z of a rotation vector on the left, in r's target frame;
/// rows heading, pitch, roll). Analytic; at pitch +-90 deg, where heading and roll are not
/// differentiable, their rows are 0.
Eigen::Matrix3d angle_jacobian(const Eigen::Matrix3d& r);

}  // namespace attcal::calibration
