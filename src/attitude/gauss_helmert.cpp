// SPDX-License-Identifier: MIT
#include "attcal/attitude/gauss_helmert.hpp"

#include <array>
#include <cassert>
#include <cmath>

#include "attcal/core/angle.hpp"
#include "attcal/core/chi_square.hpp"
#include "condition_equations.hpp"
#include "fixed_epoch.hpp"
#include "small_cholesky.hpp"
#include "wahba.hpp"

namespace attcal::attitude {
namespace {

/// chi_square_quantile(probability, dof) for integer dof, remembered per thread: an adjustment
/// needs the same two critical values epoch after epoch, and computing one costs microseconds.
double critical_value(double probability, int dof) {
  struct Entry {
    double probability = -1.0;
    int dof = 0;
    double quantile = 0.0;
  };
  thread_local std::array<Entry, 4> cache;
  thread_local std::size_t next = 0;
  for (const Entry& e : cache) {
    if (e.dof == dof && e.probability == probability) return e.quantile;
  }
  Entry& e = cache[next];
  next = (next + 1) % cache.size();
  e = {probability, dof, chi_square_quantile(probability, dof)};
  return e.quantile;
}

/// Data snooping (header: T_j = k^T E_j (E_j^T Q_k E_j)^-1 E_j^T k) over all antennas. The
/// cofactor matrix of the correlates is Q_k = M^-1 - G N^-1 G^T with M^-1 = L^-T L^-1 and
/// G = M^-1 A; only the 3x3 blocks E_j^T Q_k E_j are formed: for antenna j + 1 the diagonal block
/// j, for antenna 1 (E_1 = [I; I; ...]) the sum of all blocks.
template <typename MatD, typename MatD3, typename VecD>
OutlierTest snoop(const MatD& l_inverse, const MatD3& g, const Eigen::Matrix3d& n_inverse, const VecD& correlates,
                  double outlier_significance) {
  const Eigen::Index baselines = correlates.rows() / 3;
  OutlierTest best;
  best.critical = critical_value(1.0 - outlier_significance, 3);
  auto consider = [&](int antenna, const auto& l_inverse_e, const Eigen::Matrix3d& g_e, const Eigen::Vector3d& k_j) {
    // Q_jj = F F^T: T_j = |F^-1 k_j|^2.
    Eigen::Matrix3d f = l_inverse_e.transpose().lazyProduct(l_inverse_e) - g_e * n_inverse * g_e.transpose();
    if (!internal::cholesky_in_place(&f)) return;  // a bias the parameters absorb: not testable
    Eigen::Vector3d y = k_j;
    internal::forward_substitute(f, &y);
    const double t = y.squaredNorm();
    if (best.antenna < 0 || t > best.statistic) {
      best.antenna = antenna;
      best.statistic = t;
    }
  };
  Eigen::Matrix<double, MatD::RowsAtCompileTime, 3> l_inverse_e1 = l_inverse.template middleCols<3>(0);
  Eigen::Matrix3d g_e1 = g.template middleRows<3>(0);
  Eigen::Vector3d k_e1 = correlates.template segment<3>(0);
  for (Eigen::Index j = 1; j < baselines; ++j) {
    l_inverse_e1 += l_inverse.template middleCols<3>(3 * j);
    g_e1 += g.template middleRows<3>(3 * j);
    k_e1 += correlates.template segment<3>(3 * j);
  }
  consider(0, l_inverse_e1, g_e1, k_e1);
  for (Eigen::Index j = 0; j < baselines; ++j) {
    consider(static_cast<int>(j) + 1, l_inverse.template middleCols<3>(3 * j), g.template middleRows<3>(3 * j),
             correlates.template segment<3>(3 * j));
  }
  best.rejected = best.statistic > best.critical;
  return best;
}

/// The iterated adjustment (eq. 15-21), whitened by the Cholesky factor of M = B C B^T = L L^T:
/// with [A' | w'] = L^-1 [A | w] the normal equations are N = A'^T A', dx = -N^-1 A'^T w', the
/// correlates k = M^-1 (A dx + w) = L^-T (A' dx + w') and v^T P v = |A' dx + w'|^2.
template <int K>
GaussHelmertSolution adjust(const internal::FixedEpoch<K>& epoch, const GaussHelmertOptions& options) {
  constexpr int D = internal::kStackRows<K>;
  using MatD = Eigen::Matrix<double, D, D>;
  using VecD = Eigen::Matrix<double, D, 1>;
  using Mat3K = Eigen::Matrix<double, 3, K>;
  const Eigen::Index k = epoch.baselines();
  const Eigen::Index rows = 3 * k;

  GaussHelmertSolution s;
  Eigen::Vector3d x = paper_angles_from_rotation(internal::wahba_rotation(epoch)).vector();
  Mat3K ll_adjusted = epoch.ll_m;
  Eigen::Matrix<double, D, 4> aw(rows, 4);        // [A | w]
  Eigen::Matrix<double, D, 4> white_aw(rows, 4);  // L^-1 [A | w]
  MatD m(rows, rows);                             // M, then L in its lower triangle
  Eigen::Matrix3d n_factor;                       // N, then its Cholesky factor in the lower triangle
  Eigen::Matrix3d n_inverse = Eigen::Matrix3d::Zero();
  Eigen::Vector3d dx = Eigen::Vector3d::Zero();
  VecD white_misclosure = VecD::Zero(rows), correlates = VecD::Zero(rows), rt_k = VecD::Zero(rows);
  VecD v_ll = VecD::Zero(rows), v_bf = VecD::Zero(rows);

  s.termination = Termination::max_iterations;
  double previous_step = 0.0;
  for (int iteration = 1; iteration <= options.max_iterations; ++iteration) {
    const RotationDerivatives d = rotation_and_derivatives(PaperAngles::from_vector(x));
    internal::fill_design<K>(d, ll_adjusted, epoch.ll_m, epoch.bf_m, &aw);
    internal::fill_m(d.r, epoch.cov_ll_m2, epoch.cov_bf_m2, &m);
    if (!internal::cholesky_in_place(&m)) {
      s.rejection = Rejection::bad_covariance;  // C passed its check, so only rounding gets here
      return s;
    }
    white_aw = aw;
    internal::forward_substitute(m, &white_aw);
    const Eigen::Matrix<double, 3, 4> normal = white_aw.template leftCols<3>().transpose().lazyProduct(white_aw);
    n_factor = normal.template leftCols<3>();
    if (!internal::cholesky_in_place(&n_factor)) {
      s.rejection = Rejection::degenerate_geometry;
      return s;
    }
    // The predicted precision (GaussHelmertOptions::max_angle_sd_rad): NaN fails too.
    n_inverse.setIdentity();
    internal::forward_substitute(n_factor, &n_inverse);
    internal::backward_substitute(n_factor, &n_inverse);
    if (!(n_inverse.diagonal().maxCoeff() <= options.max_angle_sd_rad * options.max_angle_sd_rad)) {
      s.rejection = Rejection::weak_geometry;
      return s;
    }
    dx = -normal.col(3);
    internal::forward_substitute(n_factor, &dx);
    internal::backward_substitute(n_factor, &dx);
    white_misclosure.noalias() = white_aw.template leftCols<3>().lazyProduct(dx);
    white_misclosure += white_aw.col(3);
    correlates = white_misclosure;
    internal::backward_substitute(m, &correlates);
    for (Eigen::Index i = 0; i < k; ++i) {
      rt_k.template segment<3>(3 * i).noalias() = d.r.transpose() * correlates.template segment<3>(3 * i);
    }
    v_ll.noalias() = -epoch.cov_ll_m2.lazyProduct(rt_k);
    v_bf.noalias() = epoch.cov_bf_m2.lazyProduct(correlates);
    ll_adjusted = epoch.ll_m + Eigen::Map<const Mat3K>(v_ll.data(), 3, k);
    x += dx;
    s.iterations = iteration;
    if (!x.allFinite() || !v_ll.allFinite() || !v_bf.allFinite()) {
      s.termination = Termination::non_finite;
      return s;
    }
    // Distance still to go (GaussHelmertOptions::tolerance_rad): |x_k - x*| <= rho / (1 - rho) |dx_k|.
    const double step = dx.norm();
    const double rate = iteration > 1 && previous_step > 0.0 ? 2.0 * step / previous_step : 1.0;
    const bool bound_met = rate < 1.0 && step * rate / (1.0 - rate) < options.tolerance_rad;
    previous_step = step;
    if (step < options.tolerance_rad || bound_met) {
      s.termination = Termination::converged;
      break;
    }
  }

  if (s.iterations == 0) return s;  // max_iterations < 1, a broken precondition
  s.angles = {wrap_pi(x[0]), x[1], wrap_pi(x[2])};
  s.covariance_rad2 = n_inverse;
  s.residuals_m.resize(2 * rows);
  s.residuals_m << v_ll, v_bf;
  s.redundancy = static_cast<int>(rows) - 3;
  s.vtpv = white_misclosure.squaredNorm();
  s.variance_factor = s.vtpv / s.redundancy;
  s.global_test.statistic = s.vtpv;
  s.global_test.dof = s.redundancy;
  s.global_test.critical = critical_value(1.0 - options.significance, s.redundancy);
  s.global_test.passed = s.vtpv <= s.global_test.critical;
  Eigen::Matrix<double, D, 3> g = white_aw.template leftCols<3>();  // G = M^-1 A = L^-T A'
  internal::backward_substitute(m, &g);
  s.bf_sensitivity.noalias() = n_inverse * g.transpose();  // J = N^-1 G^T (M symmetric)
  if (k >= 3) {
    MatD l_inverse = MatD::Identity(rows, rows);
    internal::forward_substitute(m, &l_inverse);
    s.outlier = snoop(l_inverse, g, s.covariance_rad2, correlates, options.outlier_significance);
  }
  return s;
}

}  // namespace

bool GaussHelmertOptions::IsValid(std::string* why) const {
  auto fail = [&](const char* message) {
    if (why != nullptr) *why = message;
    return false;
  };
  if (max_iterations < 1) return fail("max_iterations must be at least 1");
  if (!(tolerance_rad > 0.0) || !std::isfinite(tolerance_rad)) return fail("tolerance_rad must be positive and finite");
  if (!(significance > 0.0 && significance < 1.0)) return fail("significance must be in (0, 1)");
  if (!(outlier_significance > 0.0 && outlier_significance < 1.0)) {
    return fail("outlier_significance must be in (0, 1)");
  }
  if (!(max_angle_sd_rad > 0.0)) return fail("max_angle_sd_rad must be positive");
  return true;
}

std::string_view to_string(Termination termination) {
  switch (termination) {
    case Termination::converged:
      return "converged";
    case Termination::max_iterations:
      return "maximum iterations reached";
    case Termination::non_finite:
      return "non-finite iterate";
  }
  return "unknown termination";
}

GaussHelmertSolution solve_gauss_helmert(const EpochObservations& obs, const GaussHelmertOptions& options) {
  assert(options.IsValid(nullptr));
  GaussHelmertSolution solution;
  solution.rejection = internal::check_shape(obs, /*with_covariance=*/true);
  if (solution.rejection != Rejection::none) return solution;
  return internal::dispatch_on_baselines(obs.baselines(), [&](auto baselines) {
    constexpr int K = decltype(baselines)::value;
    internal::FixedEpoch<K> epoch;
    GaussHelmertSolution s;
    s.rejection = internal::load_epoch(obs, &epoch);
    if (s.rejection != Rejection::none) return s;
    return adjust(epoch, options);
  });
}

ConditionLinearization linearize_conditions(const PaperAngles& angles, const Eigen::Matrix3Xd& ll_m,
                                            const Eigen::Matrix3Xd& bf_m) {
  assert(ll_m.cols() == bf_m.cols());
  const Eigen::Index rows = 3 * ll_m.cols();
  const RotationDerivatives d = rotation_and_derivatives(angles);
  Eigen::Matrix<double, Eigen::Dynamic, 4> aw(rows, 4);
  internal::fill_design<Eigen::Dynamic>(d, ll_m, ll_m, bf_m, &aw);
  ConditionLinearization lin;
  lin.a = aw.leftCols<3>();
  lin.misclosure_m = aw.col(3);
  lin.b = Eigen::MatrixXd::Zero(rows, 2 * rows);
  for (Eigen::Index k = 0; k < ll_m.cols(); ++k) lin.b.block<3, 3>(3 * k, 3 * k) = d.r;
  lin.b.rightCols(rows) = -Eigen::MatrixXd::Identity(rows, rows);
  return lin;
}

Eigen::MatrixXd misclosure_covariance(const Eigen::Matrix3d& r, const Eigen::MatrixXd& cov_ll_m2,
                                      const Eigen::MatrixXd& cov_bf_m2) {
  assert(cov_ll_m2.rows() == cov_bf_m2.rows() && cov_ll_m2.rows() % 3 == 0);
  Eigen::MatrixXd m(cov_ll_m2.rows(), cov_ll_m2.rows());
  internal::fill_m(r, cov_ll_m2, cov_bf_m2, &m);
  m.triangularView<Eigen::StrictlyUpper>() = m.transpose();
  return m;
}

}  // namespace attcal::attitude
