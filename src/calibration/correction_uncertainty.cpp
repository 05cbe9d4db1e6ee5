// SPDX-License-Identifier: MIT
#include "attcal/calibration/correction_uncertainty.hpp"

#include <cmath>

#include "attcal/attitude/gauss_helmert.hpp"

namespace attcal::calibration {

double student_t_975(double nu) {
  constexpr double z = 1.959963984540054;
  if (!(nu > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  if (std::isinf(nu)) return z;
  if (nu <= 1.0) return 12.706204736174707;
  if (nu <= 2.0) return 4.302652729749464;
  // Cornish-Fisher expansion of the t quantile in 1/nu (Abramowitz & Stegun 26.7.5).
  const double z2 = z * z, z3 = z2 * z, z5 = z3 * z2, z7 = z5 * z2, z9 = z7 * z2;
  const double g1 = (z3 + z) / 4.0;
  const double g2 = (5.0 * z5 + 16.0 * z3 + 3.0 * z) / 96.0;
  const double g3 = (3.0 * z7 + 19.0 * z5 + 17.0 * z3 - 15.0 * z) / 384.0;
  const double g4 = (79.0 * z9 + 776.0 * z7 + 1482.0 * z5 - 1920.0 * z3 - 945.0 * z) / 92160.0;
  return z + g1 / nu + g2 / (nu * nu) + g3 / (nu * nu * nu) + g4 / (nu * nu * nu * nu);
}

AngleUncertainty correction_uncertainty(std::span<const double> d, std::span<const std::int64_t> index,
                                        double systematic_sd_rad) {
  AngleUncertainty u;
  u.samples = effective_sample_size(d, index);
  u.systematic_rad = systematic_sd_rad;
  if (d.size() < 2) return u;
  double mean = 0.0;
  for (double x : d) mean += x;
  mean /= static_cast<double>(d.size());
  double ss = 0.0;
  for (double x : d) ss += (x - mean) * (x - mean);
  const double sd = std::sqrt(ss / static_cast<double>(d.size()));
  u.correction_rad = -mean;
  u.random_rad = sd / std::sqrt(u.samples.n_eff);
  const double sys = std::isfinite(systematic_sd_rad) ? systematic_sd_rad : 0.0;
  u.combined_rad = std::hypot(u.random_rad, sys);
  const double r4 = std::pow(u.random_rad, 4.0);
  const double nu = (u.samples.n_eff > 1.0 && r4 > 0.0) ? std::pow(u.combined_rad, 4.0) / (r4 / (u.samples.n_eff - 1.0))
                                                        : std::numeric_limits<double>::infinity();
  u.coverage_factor = student_t_975(nu);
  u.ci95_low_rad = u.correction_rad - u.coverage_factor * u.combined_rad;
  u.ci95_high_rad = u.correction_rad + u.coverage_factor * u.combined_rad;
  return u;
}

Eigen::MatrixXd survey_sensitivity(Eigen::MatrixXd bf_sensitivity) {
  if (bf_sensitivity.rows() == 3) bf_sensitivity.row(0) *= -1.0;  // marine heading = -h
  return bf_sensitivity;
}

}  // namespace attcal::calibration
