// SPDX-License-Identifier: MIT
// Latency: central-difference rates, one least-squares fit, and the iterated estimate on a
// synthetic motion whose latency, biases and noise are known exactly.

#include "attcal/calibration/latency.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "attcal/calibration/alignment.hpp"
#include "synthetic_motion.hpp"

namespace attcal::calibration {
namespace {

using testing::SensorErrors;

TEST(AttitudeRate, CentralDifferencesUnwrapHeadingAndSkipGaps) {
  GnssSeries s;
  const Time t0 = testing::start();
  // Heading across north at 2 deg/s, pitch at 1 deg/s; epoch 3 missing (t = 0.6 s).
  for (const double t : {0.0, 0.2, 0.4, 0.8, 1.0, 1.2}) {
    s.time.push_back(t0.plus_seconds(t));
    s.attitude.push_back({wrap_two_pi(deg_to_rad(359.5 + 2.0 * t)), deg_to_rad(1.0 * t), 0.0});
  }
  std::vector<std::optional<Eigen::Vector3d>> rates;
  for (std::size_t k = 0; k < s.size(); ++k) rates.push_back(attitude_rate(s, k, rate_spacing_limit_ns(s)));
  ASSERT_EQ(rates.size(), 6U);
  EXPECT_FALSE(rates[0]);
  ASSERT_TRUE(rates[1]);
  EXPECT_NEAR((*rates[1])[0], deg_to_rad(2.0), 1e-12);  // 359.5 -> 0.3 deg across north
  EXPECT_NEAR((*rates[1])[1], deg_to_rad(1.0), 1e-12);
  EXPECT_FALSE(rates[2]);  // next neighbour across the gap
  EXPECT_FALSE(rates[3]);  // previous neighbour across the gap
  EXPECT_TRUE(rates[4]);
  EXPECT_FALSE(rates[5]);
}

TEST(Latency, RecoversTauAndBiasesOnSyntheticMotion) {
  for (const double tau : {-0.2, 0.0, 0.05, 0.2}) {
    SCOPED_TRACE(tau);
    const GnssSeries gnss = testing::gnss_series(300.0, 0.2, arcsec_to_rad(20.0), 1);
    SensorErrors e;
    e.tau_s = tau;
    e.bias_rad = {arcsec_to_rad(600.0), arcsec_to_rad(-120.0), arcsec_to_rad(45.0)};
    e.noise_rad = {arcsec_to_rad(180.0), arcsec_to_rad(36.0), arcsec_to_rad(36.0)};
    const auto sensor = testing::sensor_log(300.0, 0.03, e, 2);
    AlignOptions configured;
    const LatencyEstimate est = estimate_latency(gnss, sensor_angles(sensor), configured);
    ASSERT_TRUE(est.ok) << est.why;
    // Per epoch, tau is measured to about sigma / rms rate ~ 45" / 5000"/s ~ 10 ms; over 1500
    // epochs and two moving angles the sd is a few tenths of a ms: 1 ms is over 3 sd.
    EXPECT_NEAR(est.estimate_s, tau, 1e-3) << "sd " << est.sd_s;
    EXPECT_LT(est.sd_s, 0.5e-3);
    EXPECT_LT(std::abs(est.estimate_s - tau), 4.0 * est.sd_s + 1e-4);
    // Biases at the estimated latency: within a few standard errors (noise / sqrt(n)).
    EXPECT_NEAR(est.bias_rad[0], e.bias_rad[0], arcsec_to_rad(5.0 * 185.0 / std::sqrt(1500.0)));
    EXPECT_NEAR(est.bias_rad[1], e.bias_rad[1], arcsec_to_rad(5.0 * 45.0 / std::sqrt(1500.0)));
    EXPECT_NEAR(est.bias_rad[2], e.bias_rad[2], arcsec_to_rad(5.0 * 45.0 / std::sqrt(1500.0)));
    // The cross-correlation curve peaks at the same lag, to within its grid's refinement.
    EXPECT_NEAR(est.curve_peak_s, tau, 0.02);
  }
}

TEST(Latency, TheConfiguredLatencyIsTheKnownPart) {
  const GnssSeries gnss = testing::gnss_series(200.0, 0.2, arcsec_to_rad(20.0), 3);
  SensorErrors e;
  e.tau_s = 0.15;
  e.noise_rad = {arcsec_to_rad(60.0), arcsec_to_rad(30.0), arcsec_to_rad(30.0)};
  const auto sensor = testing::sensor_log(200.0, 0.03, e, 4);
  AlignOptions configured;
  configured.latency_s = 0.1;
  const LatencyEstimate est = estimate_latency(gnss, sensor_angles(sensor), configured);
  ASSERT_TRUE(est.ok) << est.why;
  EXPECT_NEAR(est.estimate_s, 0.05, 1e-3);
}

TEST(Latency, OneFitIsBiasedByTheRatesButTheIterationIsNot) {
  // At 1 Hz the central difference of the 7.5 s roll is 12 % low; one fit overstates tau by about
  // that much, the iterated estimate does not.
  const GnssSeries gnss = testing::gnss_series(600.0, 1.0, arcsec_to_rad(10.0), 5);
  SensorErrors e;
  e.tau_s = 0.2;
  e.noise_rad = {arcsec_to_rad(30.0), arcsec_to_rad(20.0), arcsec_to_rad(20.0)};
  const auto sensor = testing::sensor_log(600.0, 0.03, e, 6);
  const LatencyFit one = fit_latency(gnss, aligned_differences(gnss, sensor_angles(sensor), AlignOptions{}));
  ASSERT_TRUE(one.ok);
  EXPECT_GT(one.tau_s, 0.21);
  const LatencyEstimate est = estimate_latency(gnss, sensor_angles(sensor), AlignOptions{});
  ASSERT_TRUE(est.ok) << est.why;
  EXPECT_NEAR(est.estimate_s, 0.2, 2e-3) << "sd " << est.sd_s;
  EXPECT_GT(est.iterations, 2);
}

TEST(Latency, TheCurveIsThePooledCorrelationOfTheShiftedAlignments) {
  // Each point of the curve against the sensor aligned at its shifted latency by align() and the
  // pooled pitch/roll correlation formed in two passes in long double. The curve's one pass of
  // shifted sums over 1500 epochs and two angles loses at most about n eps (1 + (mean - K)^2 /
  // variance) ~ 3000 * 1.1e-16 * 10 ~ 3e-12; the bound is 1e-11, where a wrong centring or
  // pooling is off by 1e-3 or more.
  const GnssSeries gnss = testing::gnss_series(300.0, 0.2, arcsec_to_rad(20.0), 11);
  SensorErrors e;
  e.tau_s = 0.1;
  e.bias_rad = {arcsec_to_rad(300.0), arcsec_to_rad(-200.0), arcsec_to_rad(150.0)};
  e.noise_rad = {arcsec_to_rad(60.0), arcsec_to_rad(30.0), arcsec_to_rad(30.0)};
  const std::vector<attitude::AttitudeSample> sensor = testing::sensor_log(300.0, 0.03, e, 12);
  AlignOptions configured;
  configured.latency_s = 0.02;
  const LatencyEstimate est = estimate_latency(gnss, sensor_angles(sensor), configured);
  ASSERT_TRUE(est.ok) << est.why;
  ASSERT_GE(est.curve.size(), 3U);
  for (const CrossCorrelationPoint& point : est.curve) {
    AlignOptions shifted = configured;
    shifted.latency_s = configured.latency_s + point.lag_s;
    const Alignment aligned = align(gnss.time, sensor, shifted);
    long double cov = 0.0L, v_s = 0.0L, v_g = 0.0L;
    for (int a = 0; a < 2; ++a) {
      const auto sensor_angle = [a](const AlignedSample& x) { return a == 0 ? x.pitch_rad : x.roll_rad; };
      const auto gnss_angle = [&](std::size_t k) { return a == 0 ? gnss.attitude[k].pitch_rad : gnss.attitude[k].roll_rad; };
      long double ms = 0.0L, mg = 0.0L;
      std::size_t n = 0;
      for (std::size_t k = 0; k < gnss.size(); ++k) {
        if (!aligned.at_epoch[k] || std::isnan(sensor_angle(*aligned.at_epoch[k]))) continue;
        ms += sensor_angle(*aligned.at_epoch[k]);
        mg += gnss_angle(k);
        ++n;
      }
      ASSERT_GE(n, 3U);
      ms /= static_cast<long double>(n);
      mg /= static_cast<long double>(n);
      for (std::size_t k = 0; k < gnss.size(); ++k) {
        if (!aligned.at_epoch[k] || std::isnan(sensor_angle(*aligned.at_epoch[k]))) continue;
        const long double x = sensor_angle(*aligned.at_epoch[k]) - ms, y = gnss_angle(k) - mg;
        cov += x * y;
        v_s += x * x;
        v_g += y * y;
      }
    }
    const double want = static_cast<double>(cov / std::sqrt(v_s * v_g));
    EXPECT_NEAR(point.correlation, want, 1e-11) << "lag " << point.lag_s << " s";
  }
}

TEST(Latency, SamplesSpilledToAFileGiveTheEstimateOfSamplesInMemory) {
  // 20 000 samples: more than one of the windows' read chunks, read by the curve's cursors
  // through one window per thread; every number the same, bit for bit.
  const GnssSeries gnss = testing::gnss_series(600.0, 0.2, arcsec_to_rad(20.0), 7);
  SensorErrors e;
  e.tau_s = 0.07;
  e.noise_rad = {arcsec_to_rad(60.0), arcsec_to_rad(30.0), arcsec_to_rad(30.0)};
  const std::vector<SensorAngles> sensor = sensor_angles(testing::sensor_log(600.0, 0.03, e, 8));
  SampleStore spilled = SampleStore::spilled_to(std::filesystem::temp_directory_path());
  for (const SensorAngles& s : sensor) spilled.push_back(s);
  const LatencyEstimate in_memory = estimate_latency(gnss, SampleStore(sensor), AlignOptions{});
  const LatencyEstimate from_file = estimate_latency(gnss, spilled, AlignOptions{});
  ASSERT_TRUE(in_memory.ok) << in_memory.why;
  EXPECT_EQ(from_file.estimate_s, in_memory.estimate_s);
  EXPECT_EQ(from_file.sd_s, in_memory.sd_s);
  EXPECT_EQ(from_file.iterations, in_memory.iterations);
  ASSERT_EQ(from_file.curve.size(), in_memory.curve.size());
  for (std::size_t i = 0; i < in_memory.curve.size(); ++i) {
    EXPECT_EQ(from_file.curve[i].correlation, in_memory.curve[i].correlation) << i;
  }
  EXPECT_EQ(from_file.curve_peak_s, in_memory.curve_peak_s);
}

TEST(Latency, NoMotionIsNotAnEstimate) {
  GnssSeries gnss;
  std::vector<attitude::AttitudeSample> sensor;
  for (int k = 0; k < 100; ++k) {
    gnss.time.push_back(testing::start().plus_seconds(k * 0.2));
    gnss.attitude.push_back({1.0, 0.01, 0.02});
  }
  for (int k = 0; k < 700; ++k) {
    attitude::AttitudeSample s;
    s.time = testing::start().plus_seconds(-0.5 + k * 0.03);
    s.heading_rad = 1.0;
    s.pitch_rad = 0.01;
    s.roll_rad = 0.02;
    sensor.push_back(s);
  }
  const LatencyEstimate est = estimate_latency(gnss, sensor_angles(sensor), AlignOptions{});
  EXPECT_FALSE(est.ok);
  EXPECT_FALSE(est.why.empty());
}

}  // namespace
}  // namespace attcal::calibration
