// SPDX-License-Identifier: MIT
#pragma once
// An independent reference for the Gauss-Helmert adjustment: direct minimisation of the same
// weighted objective with a generic Gauss-Newton solver and numerical derivatives, sharing no
// code with the library beyond the rotation matrix of eq. 2.
//
// The constraint b_i = R l_i (optionally b_i = R l_i + nabla, the data-snooping alternative) is
// used to eliminate the adjusted b's, leaving an unconstrained problem over
// z = (h, p, r, l_2..l_n adjusted[, nabla]):
//     minimise  J(z) = e(z)^T C^-1 e(z),   e = (l_adj - l_obs, b(z) - b_obs),
// solved by Gauss-Newton on the whitened residual L^-1 e (C = L L^T) with central-difference
// Jacobians.

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/QR>

#include "attcal/attitude/conventions.hpp"
#include "attcal/attitude/observations.hpp"

namespace attcal::attitude::testing {

/// Which conditions carry the free bias nabla (the alternative hypothesis of data snooping).
struct BiasedAntenna {
  int antenna = -1;  ///< -1: no bias (the null hypothesis); 0: every condition; k + 1: baseline k
};

struct BruteForceMinimum {
  PaperAngles angles;
  Eigen::VectorXd residuals_m;  ///< (l_adj - l_obs, b_adj - b_obs)
  double objective = 0.0;       ///< J at the minimum
  int iterations = 0;
};

class BruteForceAdjustment {
 public:
  BruteForceAdjustment(const EpochObservations& obs, BiasedAntenna bias = {})
      : obs_(obs), bias_(bias), k_(obs.baselines()) {
    Eigen::MatrixXd c = Eigen::MatrixXd::Zero(6 * k_, 6 * k_);
    c.topLeftCorner(3 * k_, 3 * k_) = obs.cov_ll_m2;
    c.bottomRightCorner(3 * k_, 3 * k_) = obs.cov_bf_m2;
    chol_l_ = c.llt().matrixL();
  }

  /// Gauss-Newton from the angles `start` and the observed l's (nabla = 0).
  BruteForceMinimum minimise(const PaperAngles& start) const {
    Eigen::VectorXd z = Eigen::VectorXd::Zero(unknowns());
    z.head<3>() = start.vector();
    z.segment(3, 3 * k_) = obs_.ll_m.reshaped();
    BruteForceMinimum out;
    for (out.iterations = 1; out.iterations <= 100; ++out.iterations) {
      const Eigen::VectorXd e = whitened(z);
      Eigen::MatrixXd jac(e.size(), z.size());
      for (Eigen::Index j = 0; j < z.size(); ++j) {
        // Steps scaled to the unknown: 1e-6 rad for the angles, 1e-6 m for the coordinates.
        const double step = 1e-6;
        Eigen::VectorXd plus = z, minus = z;
        plus[j] += step;
        minus[j] -= step;
        jac.col(j) = (whitened(plus) - whitened(minus)) / (2.0 * step);
      }
      const Eigen::VectorXd dz = jac.colPivHouseholderQr().solve(-e);
      z += dz;
      if (dz.norm() < 1e-13) break;
    }
    out.angles = PaperAngles::from_vector(z.head<3>());
    out.residuals_m = residual(z);
    out.objective = whitened(z).squaredNorm();
    return out;
  }

 private:
  Eigen::Index unknowns() const { return 3 + 3 * k_ + (bias_.antenna >= 0 ? 3 : 0); }

  Eigen::VectorXd residual(const Eigen::VectorXd& z) const {
    const Eigen::Matrix3d r = rotation_ll_to_bf(PaperAngles::from_vector(z.head<3>()));
    Eigen::VectorXd e(6 * k_);
    for (Eigen::Index i = 0; i < k_; ++i) {
      const Eigen::Vector3d l = z.segment<3>(3 + 3 * i);
      Eigen::Vector3d b = r * l;
      if (bias_.antenna == 0 || bias_.antenna == i + 1) b += z.tail<3>();
      e.segment<3>(3 * i) = l - obs_.ll_m.col(i);
      e.segment<3>(3 * k_ + 3 * i) = b - obs_.bf_m.col(i);
    }
    return e;
  }

  Eigen::VectorXd whitened(const Eigen::VectorXd& z) const {
    return chol_l_.triangularView<Eigen::Lower>().solve(residual(z));
  }

  EpochObservations obs_;
  BiasedAntenna bias_;
  Eigen::Index k_;
  Eigen::MatrixXd chol_l_;
};

}  // namespace attcal::attitude::testing
