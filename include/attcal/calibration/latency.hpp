// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The sensor's residual latency tau: how late its time stamps are beyond the configured
/// latency_s (positive: a reading stamped t shows what happened at t - tau), estimated jointly
/// with the three angle biases by least squares on all three angles.
///
/// Model. A sensor late by tau, aligned at a GNSS epoch t, reads x(t - tau) + b ~ x(t) + b -
/// tau x'(t), so per angle a (heading, pitch, roll) and compared epoch k
///     d_{a,k} = b_a - tau * w_{a,k} + e_{a,k},
/// d = sensor - GNSS (gnss_series.hpp), w the GNSS attitude's angular rate by central
/// differences (attitude_rate). Epochs without a rate (a neighbour missing, a gap) are left out.
/// Weighted least squares with one weight per angle, 1 / s_a^2, s_a^2 the angle's residual
/// variance (from an unweighted first fit, then refitted once); eliminating the biases,
///     tau = - sum_a w_a sum_k (d_{a,k} - dbar_a)(w_{a,k} - wbar_a) / D,
///     D = sum_a w_a sum_k (w_{a,k} - wbar_a)^2.
///
/// Iteration. The first-order model and the central-difference rates (low by sin(w dt)/(w dt))
/// make one fit biased in proportion to tau itself. estimate_latency therefore re-aligns the
/// sensor at latency_s + tau_hat and fits the remainder, until the step is below 1 us: at the
/// fixed point the differences are uncorrelated with the rates, whatever the rates' scale error,
/// so the estimate does not inherit it.
///
/// Standard error. The residuals are autocorrelated (sea state, multipath), so the textbook
/// sd = 1 / sqrt(D) (reported as sd_white_s) is too small. sd_s is the HAC (Newey-West) standard
/// error of the sum that defines tau: with the influence of epoch k
///     psi_k = - sum_a w_a (w_{a,k} - wbar_a) e_{a,k} / D,
/// Var(tau) = sum_{|l| <= L} (1 - |l| / (L + 1)) sum_k psi_k psi_{k+l}, L the Geyer truncation
/// lag of psi (autocorrelation.hpp).
///
/// Cross-correlation diagnostic. For shifts s on a grid around 0 (beyond the configured
/// latency), the sensor is re-aligned at latency_s + s and the pooled correlation of the sensor's
/// pitch and roll with the GNSS's over the common epochs is computed,
///     rho(s) = sum_a cov_a(s) / sqrt(sum_a var_sensor_a(s) * sum_a var_gnss_a(s)),  a = pitch, roll,
/// (heading is left out: turns, not the sea, dominate its variance). It peaks near tau; its peak
/// (refined by a parabola through the best three points) is a cross-check on the least squares,
/// not the estimate.

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "attcal/calibration/alignment.hpp"
#include "attcal/calibration/gnss_series.hpp"

namespace attcal::calibration {

/// One fit of the model above to differences at one latency (no iteration).
struct LatencyFit {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  bool ok = false;           ///< enough epochs (>= 10) and motion (D > 0)
  std::size_t epochs = 0;    ///< epochs with a rate and at least one difference
  double tau_s = kNaN;       ///< the latency beyond the one the differences were aligned at, s
  double sd_s = kNaN;        ///< HAC standard error, s
  double sd_white_s = kNaN;  ///< standard error as if the residuals were white, s
  std::size_t bandwidth = 0; ///< HAC bandwidth L, epochs
  Eigen::Vector3d bias_rad = Eigen::Vector3d::Constant(kNaN);         ///< b (heading, pitch, roll)
  Eigen::Vector3d residual_sd_rad = Eigen::Vector3d::Constant(kNaN);  ///< s_a
};

/// Fits the model to the differences (per epoch of `series`, NaN where absent) with the series'
/// rates (attitude_rate, formed epoch by epoch). `difference` has one entry per epoch of the series.
LatencyFit fit_latency(const GnssSeries& series, std::span<const Eigen::Vector3d> difference);

struct LatencyOptions {
  int max_iterations = 10;       ///< re-alignments; >= 1
  double tolerance_s = 1e-6;     ///< stop when a step is smaller, s
  double max_abs_s = 2.0;        ///< an estimate beyond this is refused (not ok), s
  double curve_half_width_s = 0.5;  ///< cross-correlation shifts in [-w, w], s
  double curve_step_s = 0.05;       ///< spacing of the shifts, s
};

struct CrossCorrelationPoint {
  double lag_s = 0.0;        ///< shift beyond the configured latency, s
  double correlation = 0.0;  ///< rho(s), NaN with fewer than 3 common epochs
};

struct LatencyEstimate {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  bool ok = false;
  std::string why;             ///< when not ok
  double estimate_s = kNaN;    ///< tau beyond the configured latency_s, s (positive: late)
  double sd_s = kNaN;          ///< HAC standard error, s
  double sd_white_s = kNaN;    ///< white-residual standard error, s
  std::size_t epochs = 0;
  std::size_t bandwidth = 0;
  int iterations = 0;
  Eigen::Vector3d bias_rad = Eigen::Vector3d::Constant(kNaN);  ///< biases at the estimated latency
  std::vector<CrossCorrelationPoint> curve;
  double curve_peak_s = kNaN;  ///< the curve's refined peak, s
};

/// The latency estimate for a sensor (stamps on the series' scale, in stamp order) against the
/// series; `configured` carries the survey's latency_s and max_gap_s. Throws InputError when
/// the options are invalid.
LatencyEstimate estimate_latency(const GnssSeries& series, const SampleStore& sensor,
                                 const AlignOptions& configured, const LatencyOptions& options = {});

}  // namespace attcal::calibration
