// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// What a trial of a given length can detect: the smallest constant sensor bias (in heading,
/// pitch, roll) that the trial resolves.
///
/// Model, stated plainly. The trial estimates a bias as the mean of n differences
/// d_k = sensor_k - GNSS_k, one per GNSS epoch, n = floor(duration_s * rate_hz). Each difference
/// has variance sd_gnss^2 + sd_sensor^2 (GNSS attitude sd from the covariance analysis, sensor
/// white noise from [plan]). With white (uncorrelated) errors the mean has variance
/// (sd_gnss^2 + sd_sensor^2) / n; the bias resolvable at confidence c is the half-width of the
/// two-sided confidence interval of that mean:
///     b_min = z * sqrt(sd_gnss^2 + sd_sensor^2) / sqrt(n_eff),   z = Phi^-1((1 + c) / 2)
/// (z = 1.96 at c = 0.95): a bias of b_min is declared non-zero with probability about one half,
/// a bias of 2 b_min with probability 0.975 at c = 0.95.
///
/// Autocorrelated errors (multipath, sea-state-correlated sensor errors) carry fewer independent
/// samples and need a longer trial. With a first-order Gauss-Markov correlation
/// rho = exp(-dt / tau) between epochs dt = 1 / rate_hz apart (tau = [plan] correlation_time_s),
/// the exact variance of the mean of n samples gives
///     n_eff = n^2 / (n + 2 sum_{k=1}^{n-1} (n - k) rho^k)
///           = n^2 / (n + 2 rho (n (1 - rho) - (1 - rho^n)) / (1 - rho)^2),
/// which is n for white errors (tau = 0) and about duration / (2 tau) when tau >> dt. Errors
/// with longer memory than the model's (a slowly wandering sensor bias) are not covered.

#include <Eigen/Core>

#include "attcal/io/survey.hpp"

namespace attcal::plan {

/// n_eff for n samples (n >= 1) with lag-one correlation rho in [0, 1); in [1, n].
double effective_samples(double n, double rho);

/// z with P(|N(0, 1)| <= z) = confidence, confidence in (0, 1).
double two_sided_z(double confidence);

struct BiasResolution {
  double epochs = 0;               ///< n = floor(duration_s * rate_hz)
  double effective_epochs = 0;     ///< n_eff (= n for white errors)
  double z = 0;                    ///< two-sided normal quantile of the confidence
  Eigen::Vector3d gnss_sd_rad;     ///< sd_gnss used: heading, pitch, roll, radians
  Eigen::Vector3d sensor_sd_rad;   ///< sd_sensor used: heading, pitch, roll, radians
  Eigen::Vector3d resolvable_rad;  ///< b_min: heading, pitch, roll, radians
  /// Standard error of the estimated bias, sqrt(sd_gnss^2 + sd_sensor^2) / sqrt(n_eff), radians.
  Eigen::Vector3d standard_error_rad;
};

/// b_min for a trial with `section`'s duration, rate, correlation time, confidence and sensor
/// noise, and a GNSS attitude sd of gnss_sd_rad (heading, pitch, roll, radians; attcal plan
/// uses the RMS over headings of the level table).
BiasResolution resolvable_bias(const Eigen::Vector3d& gnss_sd_rad, const io::PlanSection& section);

}  // namespace attcal::plan
