// SPDX-License-Identifier: MIT
#include "attcal/plan/bias_resolution.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

#include "attcal/core/angle.hpp"
#include "attcal/core/chi_square.hpp"

namespace attcal::plan {

double effective_samples(double n, double rho) {
  assert(n >= 1.0 && rho >= 0.0 && rho < 1.0);
  if (rho == 0.0) return n;
  // 1 - rho and 1 - rho^n through expm1, exact where rho is within rounding of 1.
  const double log_rho = std::log(rho);
  const double one_minus_rho = -std::expm1(log_rho);
  const double one_minus_rho_n = -std::expm1(n * log_rho);
  const double lag_sum =
      rho * (n * one_minus_rho - one_minus_rho_n) / (one_minus_rho * one_minus_rho);
  return std::clamp(n * n / (n + 2.0 * lag_sum), 1.0, n);
}

double two_sided_z(double confidence) { return std::sqrt(chi_square_quantile(confidence, 1.0)); }

BiasResolution resolvable_bias(const Eigen::Vector3d& gnss_sd_rad, const io::PlanSection& section) {
  BiasResolution b;
  b.epochs = std::max(1.0, std::floor(section.duration_s * section.rate_hz));
  const double rho = section.correlation_time_s > 0.0
                         ? std::exp(-1.0 / (section.rate_hz * section.correlation_time_s))
                         : 0.0;
  b.effective_epochs = effective_samples(b.epochs, rho);
  b.z = two_sided_z(section.confidence);
  b.gnss_sd_rad = gnss_sd_rad;
  b.sensor_sd_rad =
      Eigen::Vector3d(section.sensor_noise_heading_arcsec, section.sensor_noise_pitch_arcsec,
                      section.sensor_noise_roll_arcsec) /
      kArcsecPerRad;
  b.standard_error_rad = (b.gnss_sd_rad.cwiseAbs2() + b.sensor_sd_rad.cwiseAbs2()).cwiseSqrt() /
                         std::sqrt(b.effective_epochs);
  b.resolvable_rad = b.z * b.standard_error_rad;
  return b;
}

}  // namespace attcal::plan
