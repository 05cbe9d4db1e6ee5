// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The rigid-body test of a set of fixed baselines (acceptance "by the rigid body"): the
/// antennas sit on one hull whose body-frame (BF) coordinates were surveyed, so the baselines
/// must be those coordinates turned by one rotation, whatever the vessel's attitude. A
/// candidate set of integers that puts an antenna a wavelength off breaks that shape; the test
/// needs no attitude (the rotation is estimated with it).
///
/// Model, for the m baselines tested (antennas with fixed baselines): GNSS baselines b_k (any
/// Earth-fixed frame, m; joint covariance C_b), surveyed BF vectors s_k = xyz_k - xyz_1 (m;
/// independent errors sigma_s per coordinate, the survey model of epoch_observations.hpp),
///   r_k(R) = b_k - R s_k,   Cov(r) = C_b + sigma_s^2 I                                   (R1)
/// (R orthogonal: R sigma_s^2 I R^T = sigma_s^2 I, so the weight W = Cov(r)^-1 does not depend
/// on R and the problem is an ordinary weighted least squares in R). R starts from the
/// closed-form Wahba solution with weights 1 (Markley 1988, SVD) and is refined by Gauss-Newton
/// on a rotation vector theta, R <- exp([theta]x) R:
///   J_k = [R s_k]x  (dr_k / dtheta),  theta = -(J^T W J)^+ J^T W r                       (R2)
/// to convergence. The test statistic
///   T = r^T W r  ~  chi^2(3m - rank(J^T W J))                                            (R3)
/// under the hypothesis that the integers are right (to first order: the errors are
/// millimetres on metres); rank 3 in general, 2 for one baseline or collinear antennas (the
/// turn about their line is free), so one baseline is a test of its length alone. The set
/// passes when T is at most the chi-square quantile at 1 - significance.
///
/// Unlike distances between antennas, (R3) also sees an antenna moved out of the plane of
/// coplanar antennas (a deck's antennas usually are): no rotation keeps the other antennas in
/// place and moves that one.

#include <Eigen/Core>
#include <span>
#include <vector>

namespace attcal::gnss {

/// The surveyed hull.
struct RigidBody {
  /// BF coordinates of every antenna, antenna 1 first (m; any BF axes: only the shape is used).
  std::vector<Eigen::Vector3d> bf_m;
  double sigma_m = 0.005;       ///< sigma_s of (R1), per coordinate, m (>= 0)
  double significance = 0.001;  ///< of the chi-square test (R3), (0, 1)
};

struct RigidBodyTest {
  bool passed = true;
  int baselines = 0;       ///< m
  int dof = 0;             ///< of (R3); 0: nothing tested (no baseline), passed
  double statistic = 0.0;  ///< T of (R3)
  double threshold = 0.0;  ///< its chi-square quantile: T above it fails
  /// The rotation of (R2), BF -> the baselines' frame.
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
};

/// Tests the baselines `baselines_m` (antennas 2..N, index 0 antenna 2) whose `used` flag is
/// set, with their joint covariance `covariance_m2` (3(N-1) square, same frame and order),
/// against `body` (body.bf_m.size() == N).
RigidBodyTest test_rigid_body(const RigidBody& body, std::span<const Eigen::Vector3d> baselines_m,
                              const Eigen::MatrixXd& covariance_m2, const std::vector<bool>& used);

}  // namespace attcal::gnss
