// SPDX-License-Identifier: MIT
#include "attcal/attitude/direct_solution.hpp"

#include "fixed_epoch.hpp"

namespace attcal::attitude {
namespace {

/// Orthonormal triad [t1 t2 t3] of two baselines: t1 along g2, t3 normal to the plane of g2 and
/// g3, t2 = t3 x t1 completing it right-handed.
Eigen::Matrix3d triad(const Eigen::Vector3d& g2, const Eigen::Vector3d& g3) {
  Eigen::Matrix3d t;
  t.col(0) = g2.normalized();
  t.col(2) = g2.cross(g3).normalized();
  t.col(1) = t.col(2).cross(t.col(0));
  return t;
}

}  // namespace

DirectSolution solve_direct(const EpochObservations& obs) {
  DirectSolution solution;
  solution.rejection = internal::check_shape(obs, /*with_covariance=*/false);
  if (solution.rejection != Rejection::none) return solution;
  const Eigen::Matrix<double, 3, 2> ll = obs.ll_m.leftCols<2>();
  const Eigen::Matrix<double, 3, 2> bf = obs.bf_m.leftCols<2>();
  if (!ll.allFinite() || !bf.allFinite()) {
    solution.rejection = Rejection::non_finite_input;
    return solution;
  }
  if (!internal::geometry_ok(ll, bf)) {
    solution.rejection = Rejection::degenerate_geometry;
    return solution;
  }
  // R maps the LL triad onto the BF triad: R T_ll = T_bf, T orthogonal.
  solution.r_ll_to_bf = triad(bf.col(0), bf.col(1)) * triad(ll.col(0), ll.col(1)).transpose();
  solution.angles = paper_angles_from_rotation(solution.r_ll_to_bf);
  return solution;
}

}  // namespace attcal::attitude
