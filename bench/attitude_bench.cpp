// SPDX-License-Identifier: MIT
// Cost per epoch of the three attitude estimators on Table 1's geometry (method.md), with a full
// covariance: LL baselines correlated through antenna 1 (C(l_i, l_j) = C_1 + [i = j] C_i) and
// correlated coordinates within each antenna. BM_GaussHelmert4DenseReference is the textbook
// dynamic-size dense implementation of the same adjustment (explicit B, C, inverses), kept only
// as the baseline the optimised one is measured against.

#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>
#include <random>
#include <vector>

#include "attcal/attitude/closed_form.hpp"
#include "attcal/attitude/conventions.hpp"
#include "attcal/attitude/direct_solution.hpp"
#include "attcal/attitude/gauss_helmert.hpp"
#include "attcal/core/angle.hpp"

namespace attcal::attitude {
namespace {

// Table 1: BF coordinates of antennas 2-4 relative to antenna 1 (m).
const Eigen::Matrix<double, 3, 3> kTable1 =
    (Eigen::Matrix3d() << 0.1993, 15.0519, 14.8971, 14.3875, 0.1483, 14.2538, -0.0024, -0.1075, 0.8699).finished();

/// A random 3x3 covariance with standard deviations sd_m (m) and correlations up to about 0.5.
Eigen::Matrix3d random_covariance(std::mt19937& rng, double sd_m) {
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  Eigen::Matrix3d corr = Eigen::Matrix3d::Identity();
  corr(1, 0) = corr(0, 1) = u(rng);
  corr(2, 0) = corr(0, 2) = u(rng) * 0.5;
  corr(2, 1) = corr(1, 2) = u(rng) * 0.5;
  return sd_m * sd_m * corr;
}

/// num_epochs epochs with the first `antennas` antennas of Table 1 at random attitudes, noise
/// drawn from the full covariance; with survey_sigma_m > 0 the survey's covariance is
/// survey_sigma_m^2 I instead, as a trial builds it.
std::vector<EpochObservations> make_epochs(int antennas, int num_epochs, double survey_sigma_m = 0.0) {
  std::mt19937 rng(20130101);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> angle(-0.2, 0.2), heading(-kPi, kPi);
  const int k = antennas - 1;
  std::vector<EpochObservations> epochs;
  for (int e = 0; e < num_epochs; ++e) {
    EpochObservations obs;
    std::vector<Eigen::Matrix3d> position_cov;
    for (int a = 0; a < antennas; ++a) position_cov.push_back(random_covariance(rng, 0.002));
    obs.cov_ll_m2 = Eigen::MatrixXd(3 * k, 3 * k);
    obs.cov_bf_m2 = Eigen::MatrixXd::Zero(3 * k, 3 * k);
    for (int i = 0; i < k; ++i) {
      for (int j = 0; j < k; ++j) {
        obs.cov_ll_m2.block<3, 3>(3 * i, 3 * j) = position_cov[0] + (i == j ? position_cov[i + 1] : Eigen::Matrix3d::Zero());
      }
      obs.cov_bf_m2.block<3, 3>(3 * i, 3 * i) = survey_sigma_m > 0.0
                                                     ? Eigen::Matrix3d(survey_sigma_m * survey_sigma_m * Eigen::Matrix3d::Identity())
                                                     : random_covariance(rng, 0.005);
    }
    const Eigen::Matrix3d r = rotation_ll_to_bf({heading(rng), angle(rng), angle(rng)});
    auto standard_normal = [&] { return Eigen::VectorXd(Eigen::VectorXd::NullaryExpr(3 * k, [&] { return gauss(rng); })); };
    const Eigen::VectorXd l_noise = obs.cov_ll_m2.llt().matrixL() * standard_normal();
    const Eigen::VectorXd b_noise = obs.cov_bf_m2.llt().matrixL() * standard_normal();
    obs.bf_m = kTable1.leftCols(k) + b_noise.reshaped(3, k);
    obs.ll_m = r.transpose() * kTable1.leftCols(k) + l_noise.reshaped(3, k);
    epochs.push_back(obs);
  }
  return epochs;
}

constexpr int kEpochs = 64;

template <typename Solve>
void run(benchmark::State& state, int antennas, Solve solve, double survey_sigma_m = 0.0) {
  const std::vector<EpochObservations> epochs = make_epochs(antennas, kEpochs, survey_sigma_m);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solve(epochs[i]));
    i = (i + 1) % epochs.size();
  }
  state.SetItemsProcessed(state.iterations());
}

/// Linearisations per epoch, averaged over the benchmark's epochs.
double mean_iterations(int antennas, double survey_sigma_m = 0.0) {
  const std::vector<EpochObservations> epochs = make_epochs(antennas, kEpochs, survey_sigma_m);
  double sum = 0.0;
  for (const EpochObservations& obs : epochs) sum += solve_gauss_helmert(obs).iterations;
  return sum / static_cast<double>(epochs.size());
}

void BM_GaussHelmert4FullCov(benchmark::State& state) {
  run(state, 4, [](const EpochObservations& obs) { return solve_gauss_helmert(obs); });
  state.counters["iterations"] = mean_iterations(4);
}
BENCHMARK(BM_GaussHelmert4FullCov);

void BM_GaussHelmert4Survey(benchmark::State& state) {
  run(state, 4, [](const EpochObservations& obs) { return solve_gauss_helmert(obs); }, 0.005);
  state.counters["iterations"] = mean_iterations(4, 0.005);
}
BENCHMARK(BM_GaussHelmert4Survey);

void BM_GaussHelmert3(benchmark::State& state) {
  run(state, 3, [](const EpochObservations& obs) { return solve_gauss_helmert(obs); });
  state.counters["iterations"] = mean_iterations(3);
}
BENCHMARK(BM_GaussHelmert3);

void BM_ClosedForm4(benchmark::State& state) {
  run(state, 4, [](const EpochObservations& obs) { return solve_closed_form(obs); });
}
BENCHMARK(BM_ClosedForm4);

void BM_Direct(benchmark::State& state) {
  run(state, 4, [](const EpochObservations& obs) { return solve_direct(obs); });
}
BENCHMARK(BM_Direct);

/// The textbook form of the adjustment (gauss_helmert.hpp) with dynamic-size dense matrices:
/// B and C formed explicitly, M and N inverted. Same start, iterations and outputs (angles,
/// covariance, residuals, v^T P v, the outlier statistics); no input checks.
Eigen::Vector3d dense_reference(const EpochObservations& obs, Eigen::Matrix3d* cov, double* vtpv,
                                Eigen::VectorXd* outlier_statistics) {
  const Eigen::Index k = obs.baselines(), rows = 3 * k;
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(2 * rows, 2 * rows);
  c.topLeftCorner(rows, rows) = obs.cov_ll_m2;
  c.bottomRightCorner(rows, rows) = obs.cov_bf_m2;
  const Eigen::VectorXd l_obs = obs.ll_m.reshaped();
  const Eigen::VectorXd b_obs = obs.bf_m.reshaped();
  Eigen::VectorXd l = l_obs;
  Eigen::Vector3d x = solve_closed_form(obs).angles.vector();
  Eigen::MatrixXd a(rows, 3), b = Eigen::MatrixXd::Zero(rows, 2 * rows), m_inv, n_inv;
  Eigen::VectorXd w(rows), correlates, dx;
  for (int iteration = 0; iteration < 10; ++iteration) {
    const RotationDerivatives d = rotation_and_derivatives(PaperAngles::from_vector(x));
    for (Eigen::Index i = 0; i < k; ++i) {
      const Eigen::Vector3d li = l.segment<3>(3 * i);
      a.block<3, 1>(3 * i, 0) = d.d_h * li;
      a.block<3, 1>(3 * i, 1) = d.d_p * li;
      a.block<3, 1>(3 * i, 2) = d.d_r * li;
      w.segment<3>(3 * i) = d.r * l_obs.segment<3>(3 * i) - b_obs.segment<3>(3 * i);
      b.block<3, 3>(3 * i, 3 * i) = d.r;
    }
    b.rightCols(rows) = -Eigen::MatrixXd::Identity(rows, rows);
    m_inv = (b * c * b.transpose()).inverse();
    n_inv = (a.transpose() * m_inv * a).inverse();
    dx = -n_inv * a.transpose() * m_inv * w;
    correlates = m_inv * (a * dx + w);
    const Eigen::VectorXd v = -c * b.transpose() * correlates;
    l = l_obs + v.head(rows);
    x += dx;
    if (dx.norm() < 1e-10) break;
  }
  *cov = n_inv;
  *vtpv = correlates.dot(b * c * b.transpose() * correlates);
  const Eigen::MatrixXd q = m_inv - m_inv * a * n_inv * a.transpose() * m_inv;
  outlier_statistics->resize(k + 1);
  Eigen::MatrixXd e1 = Eigen::MatrixXd::Zero(rows, 3);
  for (Eigen::Index i = 0; i < k; ++i) {
    e1.block<3, 3>(3 * i, 0).setIdentity();
    const Eigen::Vector3d ki = correlates.segment<3>(3 * i);
    (*outlier_statistics)[i + 1] = ki.dot(q.block<3, 3>(3 * i, 3 * i).inverse() * ki);
  }
  const Eigen::Vector3d k1 = e1.transpose() * correlates;
  (*outlier_statistics)[0] = k1.dot((e1.transpose() * q * e1).inverse() * k1);
  return x;
}

void BM_GaussHelmert4DenseReference(benchmark::State& state) {
  run(state, 4, [](const EpochObservations& obs) {
    Eigen::Matrix3d cov;
    double vtpv = 0.0;
    Eigen::VectorXd outliers;
    return dense_reference(obs, &cov, &vtpv, &outliers);
  });
}
BENCHMARK(BM_GaussHelmert4DenseReference);

}  // namespace
}  // namespace attcal::attitude
