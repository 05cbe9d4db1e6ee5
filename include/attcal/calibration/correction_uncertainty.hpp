// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// How sure a correction (-mean of sensor - GNSS, comparison.hpp) is: a random part, a
/// systematic part, their combination and a 95 % interval.
///
/// Random part. The differences are autocorrelated, so the mean's standard error is
///     u_random = std / sqrt(n_eff),   n_eff = n / (1 + 2 sum_k rho_k)
/// with Geyer's truncation of the sum (autocorrelation.hpp), std the population standard
/// deviation of the n differences.
///
/// Systematic part. The surveyed BF coordinates b carry one error delta_b (covariance C_b =
/// sigma_m^2 I, the survey file's sigma_m) that is the same at every epoch. Through the
/// Gauss-Helmert adjustment (gauss_helmert.hpp) it moves epoch k's attitude by J_k delta_b with
///     J_k = d x / d b = N^-1 A^T M^-1     (from dx = -N^-1 A^T M^-1 w and d w / d b = -I),
/// M = Rb C_l Rb^T + C_b, N = A^T M^-1 A, all at the adjustment's last linearisation (A at its
/// adjusted l's, the one its covariance comes from); the heading row turned in
/// sign for the marine heading (= -h). The mean difference then carries -Jbar delta_b, Jbar
/// the mean of J_k over the compared epochs, so
///     u_systematic^2 = (Jbar C_b Jbar^T)_aa.
/// It does not average down with n at all. (The common-mode GNSS error cancels in the
/// baselines; a slowly varying multipath error is in the random part through n_eff.)
///
/// The paper's per-epoch covariance C_x = N^-1 (its Table 2) holds both kinds: the GNSS noise,
/// new at every epoch, and the survey's J_k C_b J_k^T, the same error at every epoch. Averaging
/// Table 2's sigma over n epochs as if it were all random understates the systematic part by
/// sqrt(n); this module keeps them apart.
///
/// Combination and interval:
///     u = sqrt(u_random^2 + u_systematic^2),   ci95 = correction -+ k u,
/// k the 97.5 % point of Student's t with the Welch-Satterthwaite degrees of freedom
///     nu = u^4 / (u_random^4 / (n_eff - 1))   (the systematic part taken as known exactly),
/// which is 1.96 for large n_eff (the Cornish-Fisher expansion of Abramowitz & Stegun 26.7.5).
/// Where the systematic part is not known (NaN), it counts as 0 in u and the interval, and is
/// reported as unknown. NaN throughout with n < 2.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <span>

#include "attcal/calibration/autocorrelation.hpp"

namespace attcal::calibration {

struct AngleUncertainty {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  double correction_rad = kNaN;
  double random_rad = kNaN;      ///< u_random
  double systematic_rad = kNaN;  ///< u_systematic
  double combined_rad = kNaN;    ///< u
  double coverage_factor = kNaN; ///< k
  double ci95_low_rad = kNaN;
  double ci95_high_rad = kNaN;
  EffectiveSampleSize samples;
};

struct CorrectionUncertainty {
  AngleUncertainty heading, pitch, roll;
};

/// The uncertainty of one angle's correction from its differences (radians, NaN not allowed) on
/// grid indices (strictly increasing), and the systematic standard deviation (radians, >= 0).
AngleUncertainty correction_uncertainty(std::span<const double> differences, std::span<const std::int64_t> index,
                                        double systematic_sd_rad);

/// 97.5 % point of Student's t with nu > 0 degrees of freedom (infinite: 1.959964); the
/// Cornish-Fisher expansion in 1/nu to 1/nu^4 (A&S 26.7.5) above nu = 2, within 2e-3 relative
/// for nu >= 3 (1.2e-3 at 3, 1e-5 at 10); the exact values at nu <= 1 (12.706) and nu <= 2 (4.303).
double student_t_975(double nu);

/// J = d(marine heading, pitch, roll) / d(b) of one epoch's adjustment, rad/m: 3 x 3(n-1),
/// columns in the stacking order of the adjusted observations' bf_m, from its
/// GaussHelmertSolution::bf_sensitivity (paper angles), whose heading row's sign it turns to the
/// marine convention; empty where that is empty (a solution not reported).
Eigen::MatrixXd survey_sensitivity(Eigen::MatrixXd bf_sensitivity);

}  // namespace attcal::calibration
