// SPDX-License-Identifier: MIT
#include "attcal/gnss/rigid_body_check.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cassert>
#include <cmath>

#include "attcal/core/chi_square.hpp"

namespace attcal::gnss {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return s;
}

}  // namespace

RigidBodyTest test_rigid_body(const RigidBody& body, std::span<const Eigen::Vector3d> baselines_m,
                              const Eigen::MatrixXd& covariance_m2, const std::vector<bool>& used) {
  const std::size_t n = body.bf_m.size();
  assert(baselines_m.size() + 1 == n && used.size() + 1 == n);
  assert(covariance_m2.rows() == static_cast<Eigen::Index>(3 * (n - 1)));
  std::vector<std::size_t> k_of;  // baseline index (0 = antenna 2) of each tested baseline
  for (std::size_t k = 0; k + 1 < n; ++k)
    if (used[k]) k_of.push_back(k);
  RigidBodyTest t;
  t.baselines = static_cast<int>(k_of.size());
  if (k_of.empty()) return t;

  const auto m = static_cast<Eigen::Index>(k_of.size());
  Eigen::VectorXd b(3 * m);
  Eigen::Matrix3Xd s(3, m);
  Eigen::MatrixXd cov(3 * m, 3 * m);
  for (Eigen::Index i = 0; i < m; ++i) {
    const std::size_t ki = k_of[static_cast<std::size_t>(i)];
    b.segment<3>(3 * i) = baselines_m[ki];
    s.col(i) = body.bf_m[ki + 1] - body.bf_m[0];
    for (Eigen::Index j = 0; j < m; ++j) {
      cov.block<3, 3>(3 * i, 3 * j) = covariance_m2.block<3, 3>(static_cast<Eigen::Index>(3 * ki),
                                                               static_cast<Eigen::Index>(3 * k_of[static_cast<std::size_t>(j)]));
    }
  }
  cov += Eigen::MatrixXd::Identity(3 * m, 3 * m) * (body.sigma_m * body.sigma_m);  // (R1)
  const Eigen::LLT<Eigen::MatrixXd> weight(0.5 * (cov + cov.transpose()));

  // Start: R maximising sum_k b_k^T R s_k (Wahba, unit weights), by the SVD of sum_k b_k s_k^T.
  Eigen::Matrix3d profile = Eigen::Matrix3d::Zero();
  for (Eigen::Index i = 0; i < m; ++i) profile += b.segment<3>(3 * i) * s.col(i).transpose();
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(profile, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d u = svd.matrixU();
  if (u.determinant() * svd.matrixV().determinant() < 0.0) u.col(2) = -u.col(2);
  Eigen::Matrix3d r = u * svd.matrixV().transpose();

  Eigen::VectorXd res(3 * m);
  Eigen::MatrixXd jac(3 * m, 3);
  int rank = 0;
  for (int iteration = 0; iteration < 10; ++iteration) {
    for (Eigen::Index i = 0; i < m; ++i) {
      const Eigen::Vector3d rs = r * s.col(i);
      res.segment<3>(3 * i) = b.segment<3>(3 * i) - rs;
      jac.middleRows<3>(3 * i) = skew(rs);  // (R2): d(-exp([theta]x) R s) / dtheta = [R s]x
    }
    const Eigen::MatrixXd wj = weight.solve(jac);
    const Eigen::Matrix3d normal = jac.transpose() * wj;
    const Eigen::Vector3d gradient = wj.transpose() * res;
    // The pseudo-inverse: one baseline (or collinear ones) leaves the turn about it free.
    const Eigen::JacobiSVD<Eigen::Matrix3d> ns(normal, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const double tolerance = 1e-9 * ns.singularValues()(0);
    Eigen::Vector3d theta = Eigen::Vector3d::Zero();
    rank = 0;
    for (int c = 0; c < 3; ++c) {
      const double sv = ns.singularValues()(c);
      if (sv <= tolerance) continue;
      ++rank;
      theta -= ns.matrixV().col(c) * (ns.matrixU().col(c).dot(gradient) / sv);
    }
    const double angle = theta.norm();
    if (angle > 0.0) r = Eigen::AngleAxisd(angle, theta / angle).toRotationMatrix() * r;
    if (angle < 1e-12) break;
  }
  for (Eigen::Index i = 0; i < m; ++i) res.segment<3>(3 * i) = b.segment<3>(3 * i) - r * s.col(i);
  t.rotation = r;
  t.statistic = res.dot(weight.solve(res));  // (R3)
  t.dof = static_cast<int>(3 * m) - rank;
  t.threshold = chi_square_quantile(1.0 - body.significance, t.dof);
  t.passed = t.statistic <= t.threshold;
  return t;
}

}  // namespace attcal::gnss
