// SPDX-License-Identifier: MIT
// Cost of the sensor diagnostics' kernels on long series (issue 6's latency, misalignment and
// correction uncertainty): the effective sample size of an AR(1) series (Geyer's sequence over
// the lag sums, direct to lag 31 and by FFT in chunks of 1024 lags beyond: past a few dozen
// lags its cost hardly grows with the truncation lag), and one
// Gauss-Newton estimate of the mounting misalignment (items/s = epochs/s).

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <optional>
#include <random>
#include <vector>

#include "attcal/attitude/conventions.hpp"
#include "attcal/calibration/alignment.hpp"
#include "attcal/calibration/autocorrelation.hpp"
#include "attcal/calibration/misalignment.hpp"
#include "attcal/core/angle.hpp"

namespace attcal::calibration {
namespace {

// x_k = phi x_{k-1} + e_k on a full grid: tau_int = (1 + phi) / (1 - phi).
void BM_EffectiveSampleSizeAr1(benchmark::State& state) {
  const double phi = static_cast<double>(state.range(0)) / 1000.0;
  const std::size_t n = 200'000;
  std::mt19937_64 random(5);
  std::normal_distribution<double> e;
  std::vector<double> x(n);
  std::vector<std::int64_t> index(n);
  double v = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    v = phi * v + e(random);
    x[k] = v;
    index[k] = static_cast<std::int64_t>(k);
  }
  std::size_t lag = 0;
  for (auto _ : state) lag = effective_sample_size(x, index).truncation_lag;
  state.counters["truncation_lag"] = static_cast<double>(lag);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}
BENCHMARK(BM_EffectiveSampleSizeAr1)->Arg(0)->Arg(900)->Arg(990)->Unit(benchmark::kMillisecond);

// 10 Hz epochs of sea-state motion, the sensor mounted 0.1 deg off about each axis with 10"
// noise per angle.
void BM_MisalignmentPerEpoch(benchmark::State& state) {
  const std::size_t n = 100'000;
  std::mt19937_64 random(9);
  std::normal_distribution<double> noise(0.0, arcsec_to_rad(10.0));
  const Eigen::Matrix3d mounting =
      attitude::rotation_ll_to_bf(attitude::to_paper({deg_to_rad(0.1), deg_to_rad(0.1), deg_to_rad(0.1)}));
  std::vector<attitude::MarineAttitude> gnss(n);
  std::vector<std::optional<AlignedSample>> sensor(n);
  std::vector<std::int64_t> index(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double t = 0.1 * static_cast<double>(k);
    gnss[k] = {wrap_two_pi(deg_to_rad(40.0 + 20.0 * std::sin(0.01 * t))), deg_to_rad(2.0 * std::sin(0.9 * t)),
               deg_to_rad(5.0 * std::sin(0.6 * t))};
    const attitude::MarineAttitude s = predicted_sensor(mounting, gnss[k]);
    sensor[k] = AlignedSample{wrap_two_pi(s.heading_rad + noise(random)), s.pitch_rad + noise(random),
                              s.roll_rad + noise(random)};
    index[k] = static_cast<std::int64_t>(k);
  }
  int iterations = 0;
  for (auto _ : state) iterations = estimate_misalignment(gnss, sensor, index).iterations;
  state.counters["gauss_newton_iterations"] = iterations;
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}
BENCHMARK(BM_MisalignmentPerEpoch)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace attcal::calibration
