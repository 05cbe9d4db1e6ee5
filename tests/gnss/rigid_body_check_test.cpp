// SPDX-License-Identifier: MIT
// The rigid-body test of fixed baselines (rigid_body_check.hpp) against its own hypothesis,
// by Monte-Carlo: baselines drawn as the surveyed hull turned by a random rotation plus
// Gaussian GNSS errors of a random joint covariance, and the survey drawn with its own errors.
// Under the hypothesis T is chi-square with 3m - 3 degrees of freedom (3m - 2 for one
// baseline): its mean and its rejection rate must be those of the distribution, within the
// Monte-Carlo scatter; a baseline a carrier wavelength off must fail, also when it moves out
// of the plane of coplanar antennas, which distances between the antennas cannot see.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "attcal/core/chi_square.hpp"
#include "attcal/gnss/rigid_body_check.hpp"

namespace attcal::gnss {
namespace {

// The paper's Table 1 (data/scenarios/paper.toml): BF x starboard, y forward, z up, m.
const std::vector<Eigen::Vector3d> kPaper{{0.0, 0.0, 0.0},
                                          {0.1993, 14.3875, -0.0024},
                                          {15.0519, 0.1483, -0.1075},
                                          {14.8971, 14.2538, 0.8699}};
// Four antennas in one plane (z = 0): a deck.
const std::vector<Eigen::Vector3d> kDeck{{0.0, 0.0, 0.0}, {0.0, 14.0, 0.0}, {12.0, 0.0, 0.0}, {12.0, 14.0, 0.0}};
constexpr double kLambdaL1 = 299792458.0 / 1575.42e6;  // m

Eigen::Matrix3d random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
  return q.normalized().toRotationMatrix();
}

// A random joint covariance of n baselines with standard deviations of a few millimetres and
// correlations between baselines and axes (A A^T with A Gaussian).
Eigen::MatrixXd random_covariance(Eigen::Index n, std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Eigen::MatrixXd a(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) a(i, j) = 0.0015 * g(rng);
  return a * a.transpose() + Eigen::MatrixXd::Identity(n, n) * 1e-6;
}

struct Draw {
  std::vector<Eigen::Vector3d> baselines;
  Eigen::MatrixXd covariance;
  RigidBody body;
};

// The hull `truth` turned at random, GNSS errors from a random covariance, and the survey as
// the file would give it: the truth with errors sigma_s on each s_k = xyz_k - xyz_1.
Draw draw(const std::vector<Eigen::Vector3d>& truth, double sigma_s, std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Draw d;
  const auto m = static_cast<Eigen::Index>(truth.size() - 1);
  d.covariance = random_covariance(3 * m, rng);
  Eigen::VectorXd z(3 * m);
  for (Eigen::Index i = 0; i < 3 * m; ++i) z(i) = g(rng);
  const Eigen::VectorXd e = d.covariance.llt().matrixL() * z;
  const Eigen::Matrix3d r = random_rotation(rng);
  d.body.sigma_m = sigma_s;
  d.body.bf_m.push_back(truth[0]);
  for (Eigen::Index k = 0; k < m; ++k) {
    const Eigen::Vector3d s = truth[static_cast<std::size_t>(k + 1)] - truth[0];
    d.baselines.push_back(r * s + e.segment<3>(3 * k));
    d.body.bf_m.push_back(truth[0] + s + sigma_s * Eigen::Vector3d(g(rng), g(rng), g(rng)));
  }
  return d;
}

struct Scatter {
  double mean_t = 0.0;
  double rejected = 0.0;  // fraction
  int dof = 0;
};

Scatter monte_carlo(const std::vector<Eigen::Vector3d>& hull, const std::vector<bool>& used, int trials,
                    double significance, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  Scatter out;
  for (int i = 0; i < trials; ++i) {
    Draw d = draw(hull, 0.004, rng);
    d.body.significance = significance;
    const RigidBodyTest t = test_rigid_body(d.body, d.baselines, d.covariance, used);
    out.mean_t += t.statistic / trials;
    out.rejected += t.passed ? 0.0 : 1.0 / trials;
    out.dof = t.dof;
  }
  return out;
}

// Under the hypothesis: mean of T = dof within 4 standard errors (var T = 2 dof), rejection
// rate = alpha within 4 binomial standard errors.
void expect_chi_square(const Scatter& s, int dof, int trials, double alpha) {
  EXPECT_EQ(s.dof, dof);
  EXPECT_NEAR(s.mean_t, dof, 4.0 * std::sqrt(2.0 * dof / trials));
  EXPECT_NEAR(s.rejected, alpha, 4.0 * std::sqrt(alpha * (1.0 - alpha) / trials));
}

TEST(RigidBody, StatisticIsChiSquareWithFourAntennas) {
  const int trials = 4000;
  const Scatter s = monte_carlo(kPaper, {true, true, true}, trials, 0.05, 1);
  std::printf("4 antennas: mean T %.3f (dof 6), rejected %.4f (alpha 0.05)\n", s.mean_t, s.rejected);
  expect_chi_square(s, 6, trials, 0.05);
}

TEST(RigidBody, StatisticIsChiSquareWithThreeAntennasAndOneBaseline) {
  const int trials = 4000;
  // Antenna 3 not fixed: baselines 2 and 4 only, 6 - 3 = 3 degrees of freedom.
  const Scatter three = monte_carlo(kPaper, {true, false, true}, trials, 0.05, 2);
  expect_chi_square(three, 3, trials, 0.05);
  // One baseline: its length alone, 1 degree of freedom.
  const Scatter one = monte_carlo(kPaper, {true, false, false}, trials, 0.05, 3);
  std::printf("2 baselines: mean T %.3f (dof 3), rejected %.4f; 1 baseline: mean T %.3f (dof 1), rejected %.4f\n",
              three.mean_t, three.rejected, one.mean_t, one.rejected);
  expect_chi_square(one, 1, trials, 0.05);
}

TEST(RigidBody, OneBaselineIsItsLength) {
  // One baseline: T = (|b| - |s|)^2 / (u^T C u + sigma_s^2), u = b / |b| (to first order).
  std::mt19937_64 rng(4);
  for (int i = 0; i < 20; ++i) {
    const Draw d = draw(kPaper, 0.003, rng);
    const std::vector<bool> used{false, true, false};
    const RigidBodyTest t = test_rigid_body(d.body, d.baselines, d.covariance, used);
    const Eigen::Vector3d b = d.baselines[1];
    const Eigen::Vector3d u = b.normalized();
    const double var = u.dot(d.covariance.block<3, 3>(3, 3) * u) + d.body.sigma_m * d.body.sigma_m;
    const double w = (b.norm() - (d.body.bf_m[2] - d.body.bf_m[0]).norm()) / std::sqrt(var);
    EXPECT_EQ(t.dof, 1);
    // The closed form is first order: the adjustment's minimum over the sphere |R s| = |s|
    // differs from it by terms of relative order sd / length (sd = sqrt(var), a few mm on 15 m):
    // 4 times that bounds it.
    const double length = (d.body.bf_m[2] - d.body.bf_m[0]).norm();
    EXPECT_NEAR(t.statistic, w * w, 4.0 * std::sqrt(var) / length * (1.0 + w * w));
  }
}

TEST(RigidBody, AWavelengthOffFails) {
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> antenna(0, 2);
  for (int i = 0; i < 200; ++i) {
    Draw d = draw(kPaper, 0.005, rng);
    std::normal_distribution<double> g;
    const Eigen::Vector3d dir = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    d.baselines[static_cast<std::size_t>(antenna(rng))] += kLambdaL1 * dir;
    const RigidBodyTest t = test_rigid_body(d.body, d.baselines, d.covariance, {true, true, true});
    // 0.19 m against errors of a few millimetres: T in the hundreds at the least.
    EXPECT_FALSE(t.passed) << "trial " << i << " T " << t.statistic;
  }
}

TEST(RigidBody, SeesAnAntennaLeavingThePlaneOfTheDeck) {
  std::mt19937_64 rng(6);
  for (int i = 0; i < 50; ++i) {
    Draw d = draw(kDeck, 0.002, rng);
    // Antenna 4 a wavelength up (in BF): every distance between the antennas changes by
    // lambda^2 / (2 D) ~ 1 mm, within their noise; the shape does not.
    const Eigen::Matrix3d r = test_rigid_body(d.body, d.baselines, d.covariance, {true, true, true}).rotation;
    d.baselines[2] += r * Eigen::Vector3d(0.0, 0.0, kLambdaL1);
    const RigidBodyTest t = test_rigid_body(d.body, d.baselines, d.covariance, {true, true, true});
    EXPECT_FALSE(t.passed) << "trial " << i << " T " << t.statistic;
    for (std::size_t k = 1; k < 4; ++k) {
      for (std::size_t j = 0; j < k; ++j) {
        const Eigen::Vector3d bk = d.baselines[k - 1];
        const Eigen::Vector3d bj = j == 0 ? Eigen::Vector3d::Zero() : d.baselines[j - 1];
        const double change = (bk - bj).norm() - (d.body.bf_m[k] - d.body.bf_m[j]).norm();
        EXPECT_LT(std::abs(change), 0.03) << "antennas " << j + 1 << ", " << k + 1;
      }
    }
  }
}

TEST(RigidBody, RecoversTheRotation) {
  // Without errors, the rotation of (R2) is the one the hull was turned by, and T is 0.
  std::mt19937_64 rng(7);
  const Eigen::Matrix3d r = random_rotation(rng);
  RigidBody body{kPaper, 0.0, 0.001};
  std::vector<Eigen::Vector3d> b;
  for (std::size_t k = 1; k < 4; ++k) b.push_back(r * kPaper[k]);
  const RigidBodyTest t = test_rigid_body(body, b, Eigen::MatrixXd::Identity(9, 9) * 1e-6, {true, true, true});
  EXPECT_TRUE(t.passed);
  EXPECT_LT(t.statistic, 1e-18);
  EXPECT_LT((t.rotation - r).norm(), 1e-12);
}

}  // namespace
}  // namespace attcal::gnss
