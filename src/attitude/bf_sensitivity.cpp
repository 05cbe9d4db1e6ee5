// SPDX-License-Identifier: MIT
#include <limits>

#include "attcal/attitude/gauss_helmert.hpp"
#include "condition_equations.hpp"
#include "fixed_epoch.hpp"
#include "small_cholesky.hpp"

namespace attcal::attitude {
namespace {

// J = N^-1 A^T M^-1 with the sizes fixed for K baselines (Eigen::Dynamic: any): M = L L^T
// factored in place, G = M^-1 A = L^-T L^-1 A, N = A^T G, J = N^-1 G^T (M symmetric), N
// factored in place too.
template <int K>
Eigen::MatrixXd sensitivity(const EpochObservations& obs, const PaperAngles& angles) {
  constexpr int D = internal::kStackRows<K>;
  using MatD = Eigen::Matrix<double, D, D>;
  const Eigen::Index rows = 3 * obs.baselines();
  const Eigen::Matrix<double, 3, K> ll = obs.ll_m;
  const Eigen::Matrix<double, 3, K> bf = obs.bf_m;
  const MatD cov_ll = obs.cov_ll_m2;
  const MatD cov_bf = obs.cov_bf_m2;
  const RotationDerivatives d = rotation_and_derivatives(angles);
  Eigen::Matrix<double, D, 4> aw(rows, 4);
  internal::fill_design<K>(d, ll, ll, bf, &aw);
  MatD m(rows, rows);
  internal::fill_m(d.r, cov_ll, cov_bf, &m);
  if (!internal::cholesky_in_place(&m)) {
    return Eigen::MatrixXd::Constant(3, rows, std::numeric_limits<double>::quiet_NaN());
  }
  Eigen::Matrix<double, D, 3> g = aw.template leftCols<3>();
  internal::forward_substitute(m, &g);
  internal::backward_substitute(m, &g);
  Eigen::Matrix3d n = aw.template leftCols<3>().transpose() * g;  // N = L_N L_N^T
  if (!internal::cholesky_in_place(&n)) {
    return Eigen::MatrixXd::Constant(3, rows, std::numeric_limits<double>::quiet_NaN());
  }
  Eigen::Matrix<double, 3, D> j = g.transpose();
  internal::forward_substitute(n, &j);
  internal::backward_substitute(n, &j);
  return j;
}

}  // namespace

Eigen::MatrixXd bf_sensitivity(const EpochObservations& obs, const PaperAngles& angles) {
  return internal::dispatch_on_baselines(obs.baselines(), [&](auto baselines) {
    return sensitivity<decltype(baselines)::value>(obs, angles);
  });
}

}  // namespace attcal::attitude
