// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The rigorous attitude estimator: a least-squares adjustment in the implicit (Gauss-Helmert)
/// model of method.md eq. 8-21, with the full covariance of all observations, iterated to
/// convergence, with the a-priori covariance of the attitude, the global test of the variance
/// factor and data snooping for a blunder in one antenna.
///
/// Background
/// ==========
///
/// Model (eq. 8-9). For the antennas i = 2..n (baseline k = i - 2), with l_i the LL coordinates
/// of antenna i relative to antenna 1 and b_i its surveyed BF coordinates,
///     f_i(x, L) = R(x) l_i - b_i = 0,     x = (h, p, r)  (radians, conventions.hpp),
/// L = (l_2 .. l_n, b_2 .. b_n) the 6(n-1) observations, with covariance (m^2)
///     C = blockdiag(C_l, C_b),   C_l = cov_ll_m2, C_b = cov_bf_m2,
/// both full: correlations between antennas and between coordinates are kept (method.md item 6;
/// the paper's eq. 15 and 18 keep only 6x6 blocks per antenna). The a-priori variance factor is
/// sigma0^2 = 1: the covariances are taken as given, in m^2. The residual order here is all l's,
/// then all b's (eq. 17 interleaves them per antenna; the estimate does not depend on it).
///
/// Linearisation (eq. 10-14) at (x_k, L_k):  A dx + B v + w = 0, with
///     A_i = [dR/dh l_i, dR/dp l_i, dR/dr l_i]   (3x3, columns in the order h, p, r, eq. 12;
///                                               eq. 16's order (h, r, p) is a misprint),
///     B   = [blockdiag(R, .., R), -I]            (3(n-1) x 6(n-1); eq. 13 per antenna),
///     w   = f(x_k, L_k) + B (L_obs - L_k),
/// evaluated at the current ADJUSTED observations L_k and parameters x_k, and v = L - L_obs the
/// total residual (Pope 1972, "Some pitfalls to be avoided in the iterative adjustment of
/// nonlinear problems"; method.md item 7). Because f is linear in L, w = f(x_k, L_obs) = R l_obs
/// - b_obs, but A must use the adjusted l's, or the iteration converges to the wrong point.
///
/// Solution (eq. 19-21). With M = B C B^T = Rb C_l Rb^T + C_b (Rb = blockdiag(R)), a
/// 3(n-1)-square positive definite matrix, and N = A^T M^-1 A:
///     dx  = -N^-1 A^T M^-1 w                       (eq. 19),   x_{k+1} = x_k + dx   (eq. 20),
///     k   = M^-1 (A dx + w)                        (the Lagrange multipliers, "correlates"),
///     v   = -C B^T k = (-C_l Rb^T k, C_b k),       L_{k+1} = L_obs + v,
///     C_x = N^-1                                   (eq. 21 with sigma0 = 1; radians^2).
/// The iteration stops when |dx| (Euclidean, radians) < tolerance_rad; C_x, v and the tests come
/// from the last linearisation.
///
/// Quality. The weighted sum of squared residuals needs no inverse of C:
///     v^T C^-1 v = k^T B C C^-1 C B^T k = k^T M k = k^T (A dx + w),
/// the redundancy is r = 3(n-1) - 3 (6 with four antennas, 3 with three) and the a-posteriori
/// variance factor sigma0_hat^2 = v^T C^-1 v / r. Global test (Koch 1999, "Parameter Estimation
/// and Hypothesis Testing in Linear Models", sec. 4.4): v^T C^-1 v ~ chi2(r) when the model and
/// the covariances hold; the test fails when it exceeds chi2_{1 - significance}(r).
///
/// Data snooping (Baarda 1968; multi-dimensional form, Teunissen 2000, "Testing theory", sec.
/// 4.3). A blunder in antenna j's coordinates (its l or b) biases the conditions of antenna j by
/// E_j nabla, nabla in R^3, E_j selecting its three rows; a blunder in antenna 1's position
/// shifts every l_i, so E_1 stacks an identity over every antenna. Since k = Q_k w with
///     Q_k = M^-1 - M^-1 A N^-1 A^T M^-1 = cov(k),
/// the test of that alternative is
///     T_j = k^T E_j (E_j^T Q_k E_j)^-1 E_j^T k  ~  chi2(3)  under the null hypothesis,
/// the decrease of v^T C^-1 v when nabla is estimated. All n antennas are tested; the largest
/// T_j is reported and flagged when it exceeds chi2_{1 - outlier_significance}(3). With three
/// antennas the redundancy is 3, every T_j equals v^T C^-1 v and no antenna can be singled out,
/// so data snooping needs n >= 4.
///
/// Input checks (rejection.hpp), in order: shape (too_few_antennas, inconsistent_sizes),
/// non_finite_input, bad_covariance (C_l or C_b not symmetric positive definite; a survey
/// treated as exact still needs a small covariance), degenerate_geometry (the baselines of
/// either frame collinear: spread rho = sqrt(sum_{j<k} |g_j x g_k|^2) / sum_k |g_k|^2, about the
/// array's width over its length, below 1e-3; or N not positive definite), weak_geometry (the
/// a-priori standard deviation of an angle, sqrt of a diagonal element of N^-1 at any
/// linearisation, above max_angle_sd_rad; see there).
///
/// Cost. 3, 4 and 5 antennas run on matrices of compile-time size, with a Cholesky factorisation
/// of M instead of inverses and M built block by block; about 1 to 3 microseconds per epoch.

#include <Eigen/Core>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "attcal/attitude/conventions.hpp"
#include "attcal/attitude/observations.hpp"
#include "attcal/attitude/rejection.hpp"

namespace attcal::attitude {

struct GaussHelmertOptions {
  /// Most linearisations (each one computes one dx); >= 1. Three suffice from the closed-form
  /// start with GNSS-grade data.
  int max_iterations = 10;
  /// Convergence when the remaining distance to the fixed point is below this (radians;
  /// 1e-10 rad = 2e-5"): when |dx| is, or when the a-posteriori bound of a linearly converging
  /// iteration, rho / (1 - rho) |dx|, is, with the rate rho taken as twice the observed ratio
  /// |dx_k| / |dx_k-1| (a two-step estimate of it, given a safety factor) and below 1. The rate
  /// is about the noise over the baseline length (1e-4 for GNSS-fixed data), so the bound usually
  /// ends the iteration at its second step where |dx| < 1e-10 would take a third.
  double tolerance_rad = 1e-10;
  /// Probability of rejecting a correct model in the global test, in (0, 1).
  double significance = 0.05;
  /// Probability of flagging a correct antenna in each data-snooping test, in (0, 1).
  double outlier_significance = 0.001;
  /// Largest a-priori standard deviation of h, p or r (radians, > 0; infinity turns the check
  /// off) before the epoch is rejected as weak_geometry: sqrt(max diag N^-1), N = A^T M^-1 A, the
  /// conditioning of the normal matrix in the unit of the result. It catches what the
  /// scale-free geometry spread cannot: an array that is nearly collinear or short compared with
  /// its noise. For a rotation about an axis u the precision is sd = sigma / sqrt(sum_k d_k^2),
  /// d_k the distance of baseline k's end from u and sigma the standard deviation of one
  /// coordinate of M (GNSS and survey together, ~sqrt(2 sigma_gnss^2 + sigma_bf^2)). A nearly
  /// collinear array, one antenna at width w off the line of the others, has sd ~ sigma / w
  /// about the line; the default of 1 degree (0.01745 rad, 3600") is reached at w = 57 sigma,
  /// e.g. 0.3 m off the line for sigma = 5 mm, or a whole array of 0.4 m baselines (sd ~
  /// sigma / (L / sqrt 2)). Healthy vessel arrays (baselines of metres, sigma of millimetres)
  /// are at 10-1000", far below it; an angle known to a degree cannot check an attitude sensor
  /// (nominal 0.02-0.2 deg), and at that size the adjustment's first-order covariance and tests
  /// lose their meaning (second-order terms ~ sd^2 = 1e-4 rad reach the result itself).
  double max_angle_sd_rad = 0.017453292519943295;

  /// True when every option is in range; otherwise false with the reason in *why (if not null).
  bool IsValid(std::string* why) const;
};

enum class Termination {
  converged,       ///< the remaining distance to the fixed point is below tolerance_rad
  max_iterations,  ///< max_iterations reached; the last iterate is reported
  non_finite,      ///< an iterate became NaN or infinite; nothing is reported
};

/// "converged", "maximum iterations reached", "non-finite iterate".
std::string_view to_string(Termination termination);

/// Global test of the variance factor: statistic = v^T C^-1 v against chi2_{1 - significance}(dof).
struct GlobalTest {
  double statistic = 0;
  int dof = 0;
  double critical = 0;
  bool passed = true;
};

/// The data-snooping test with the largest statistic (chi2(3) under the null hypothesis).
struct OutlierTest {
  /// 0-based antenna index: 0 = antenna 1 (the origin), k + 1 = the antenna of baseline k.
  int antenna = -1;
  double statistic = 0;
  double critical = 0;
  bool rejected = false;  ///< statistic > critical: the antenna is flagged as carrying a blunder
};

struct GaussHelmertSolution {
  Rejection rejection = Rejection::none;
  Termination termination = Termination::converged;
  int iterations = 0;  ///< linearisations done
  /// Attitude in the paper's convention, radians: h and r in (-pi, pi]. NaN unless ok() or
  /// termination is max_iterations.
  PaperAngles angles{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
                     std::numeric_limits<double>::quiet_NaN()};
  /// A-priori (sigma0 = 1) covariance of (h, p, r), radians^2 (eq. 21). Scale by
  /// variance_factor for the a-posteriori one.
  Eigen::Matrix3d covariance_rad2 = Eigen::Matrix3d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// v = L_adjusted - L_obs, m: the 3(n-1) l residuals (LL), then the 3(n-1) b residuals (BF).
  Eigen::VectorXd residuals_m;
  int redundancy = 0;          ///< 3(n-1) - 3
  double vtpv = 0;             ///< v^T C^-1 v (dimensionless)
  double variance_factor = 0;  ///< a-posteriori sigma0^2 = vtpv / redundancy
  GlobalTest global_test;
  std::optional<OutlierTest> outlier;  ///< present when n >= 4 and the solution is reported
  /// dx/db, the survey sensitivity: how the adjusted angles (paper convention) move with the BF
  /// coordinates, to first order, J = N^-1 A^T M^-1 (eq. 19 with dw/db = -I) of the last
  /// linearisation, the one covariance_rad2 comes from; rad/m, 3 x 3(n-1), columns in the
  /// stacking order of obs.bf_m. With J_l = dx/dl = -J Rb the l's share,
  /// J_l C_l J_l^T + J C_b J^T = N^-1: J C_b J^T is the survey's part of covariance_rad2. Empty
  /// unless the solution is reported.
  Eigen::MatrixXd bf_sensitivity;

  /// Solved and converged.
  bool ok() const { return rejection == Rejection::none && termination == Termination::converged; }
};

/// Gauss-Helmert adjustment of one epoch (ll_m in LL, bf_m in BF, metres; covariances in m^2),
/// started from solve_closed_form. options must be valid (IsValid), a precondition.
GaussHelmertSolution solve_gauss_helmert(const EpochObservations& obs, const GaussHelmertOptions& options = {});

/// The condition equations linearised at (x, L) = (angles, ll_m, bf_m), as the adjustment
/// evaluates them (eq. 11-14): the adjustment's own design and M in dynamic-size matrices, with
/// B written out, for tests to check them against.
struct ConditionLinearization {
  Eigen::VectorXd misclosure_m;  ///< f(x, L) = R l_i - b_i stacked by baseline, m (3(n-1))
  Eigen::MatrixXd a;             ///< df/dx, 3(n-1) x 3, columns (h, p, r), m/rad (eq. 12)
  Eigen::MatrixXd b;             ///< df/dL, 3(n-1) x 6(n-1), L = (l's, b's) (eq. 13)
};
ConditionLinearization linearize_conditions(const PaperAngles& angles, const Eigen::Matrix3Xd& ll_m,
                                            const Eigen::Matrix3Xd& bf_m);

/// M = B C B^T (eq. 16), the covariance of the misclosures, m^2, 3(n-1) square: with
/// B = [diag(R, ..., R), -I] and the l's uncorrelated with the b's, M_ij = R C_ll,ij R^T + C_bf,ij,
/// formed by 3 x 3 blocks as the adjustment forms it. r: R(x) of eq. 2 (LL to BF).
Eigen::MatrixXd misclosure_covariance(const Eigen::Matrix3d& r, const Eigen::MatrixXd& cov_ll_m2,
                                      const Eigen::MatrixXd& cov_bf_m2);

}  // namespace attcal::attitude
