// SPDX-License-Identifier: MIT
#include "attcal/calibration/alignment.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include "attcal/calibration/comparison.hpp"
#include "attcal/calibration/gnss_series.hpp"
#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/time/leap_seconds.hpp"
#include "support/attitude_matchers.hpp"

namespace attcal::calibration {
namespace {

using attitude::AttitudeSample;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::int64_t kNs = Time::kNsPerSecond;
// A 33 Hz sensor's period, whole nanoseconds.
constexpr std::int64_t kSensorPeriodNs = kNs / 33;

// 2024-06-01T00:00:00 GPST, where the trials below start.
Time trial_start() { return Time::from_calendar({2024, 6, 1, 0, 0, 0.0}, TimeScale::gpst); }

Time at_ns(std::int64_t ns_from_start, TimeScale scale = TimeScale::gpst) {
  return Time(trial_start().ns() + ns_from_start, scale);
}

double seconds_from_start(const Time& t) { return static_cast<double>(t.ns() - trial_start().ns()) * 1e-9; }

// An attitude history: marine heading (unwrapped, radians), pitch, roll as functions of the time
// in seconds from the trial start.
struct Motion {
  std::function<double(double)> heading, pitch, roll;
};

// Sensor samples of a motion every period_ns over [0, duration_s], stamped at their true times.
std::vector<AttitudeSample> sample(const Motion& m, double duration_s, std::int64_t period_ns = kSensorPeriodNs) {
  std::vector<AttitudeSample> out;
  std::size_t line = 1;
  for (std::int64_t ns = 0; static_cast<double>(ns) * 1e-9 <= duration_s; ns += period_ns) {
    const Time t = at_ns(ns);
    const double s = seconds_from_start(t);
    out.push_back({t, wrap_two_pi(m.heading(s)), m.pitch(s), m.roll(s), line++});
  }
  return out;
}

// GNSS epochs at rate_hz from first_s to last_s inclusive.
std::vector<Time> epochs(double first_s, double last_s, double rate_hz) {
  std::vector<Time> out;
  const std::int64_t first_ns = std::llround(first_s * 1e9);
  const std::int64_t step_ns = std::llround(1e9 / rate_hz);
  const std::int64_t count = std::llround((last_s - first_s) * rate_hz) + 1;
  for (std::int64_t k = 0; k < count; ++k) out.push_back(at_ns(first_ns + k * step_ns));
  return out;
}

AttitudeSample at(double seconds, double heading_deg, double pitch_deg = 0.0, double roll_deg = 0.0,
                  std::size_t line = 0) {
  return {at_ns(std::llround(seconds * 1e9)), deg_to_rad(heading_deg), deg_to_rad(pitch_deg), deg_to_rad(roll_deg),
          line};
}

// ---------------------------------------------------------------------------------------------
// Interpolation against closed forms

TEST(Interpolation, LinearMotionIsReproducedToRoundOff) {
  // Turning at 12 deg/s through north (the heading wraps twice in 60 s), pitch and roll ramps.
  const Motion m{[](double s) { return deg_to_rad(350.0 + 12.0 * s); }, [](double s) { return deg_to_rad(-2.0 + 0.05 * s); },
                 [](double s) { return deg_to_rad(3.0 - 0.1 * s); }};
  const std::vector<AttitudeSample> sensor = sample(m, 60.0);
  const std::vector<Time> gnss = epochs(0.05, 59.95, 10.0);
  const Alignment a = align(gnss, sensor, {});
  ASSERT_EQ(a.at_epoch.size(), gnss.size());
  EXPECT_EQ(a.epochs_unaligned.total(), 0U);
  for (std::size_t i = 0; i < gnss.size(); ++i) {
    ASSERT_TRUE(a.at_epoch[i].has_value());
    const AlignedSample& s = *a.at_epoch[i];
    const double t = seconds_from_start(gnss[i]);
    EXPECT_ANGLE_NEAR(s.heading_rad, m.heading(t), 1e-6);
    EXPECT_GE(s.heading_rad, 0.0);
    EXPECT_LT(s.heading_rad, 2.0 * kPi);
    EXPECT_NEAR(s.pitch_rad, m.pitch(t), 1e-14);
    EXPECT_NEAR(s.roll_rad, m.roll(t), 1e-14);
  }
}

// Linear interpolation of a function f over a bracket of width h errs by at most
// h^2 / 8 * max |f''|. For A sin(w t), max |f''| = A w^2.
TEST(Interpolation, SinusoidalMotionWithinTheLinearInterpolationBound) {
  constexpr double kPitchAmp = deg_to_rad(5.0), kRollAmp = deg_to_rad(20.0), kHeadingAmp = deg_to_rad(30.0);
  const double w_pitch = 2.0 * kPi / 8.0, w_roll = 2.0 * kPi / 6.0, w_heading = 2.0 * kPi / 40.0;
  // Heading swings +-30 deg around north, crossing 0/360 twice per period.
  const Motion m{[&](double s) { return kHeadingAmp * std::sin(w_heading * s); },
                 [&](double s) { return kPitchAmp * std::sin(w_pitch * s); },
                 [&](double s) { return kRollAmp * std::sin(w_roll * s + 0.3); }};
  const std::vector<AttitudeSample> sensor = sample(m, 120.0);
  const std::vector<Time> gnss = epochs(0.0, 120.0 - 0.1, 10.0);
  const Alignment a = align(gnss, sensor, {});
  EXPECT_EQ(a.epochs_unaligned.total(), 0U);

  const double h = static_cast<double>(kSensorPeriodNs) * 1e-9;
  const auto bound = [h](double amp, double w) { return h * h / 8.0 * amp * w * w + 1e-15; };
  double worst_pitch = 0.0, worst_roll = 0.0, worst_heading = 0.0;
  for (std::size_t i = 0; i < gnss.size(); ++i) {
    ASSERT_TRUE(a.at_epoch[i].has_value());
    const double t = seconds_from_start(gnss[i]);
    worst_pitch = std::max(worst_pitch, std::abs(a.at_epoch[i]->pitch_rad - m.pitch(t)));
    worst_roll = std::max(worst_roll, std::abs(a.at_epoch[i]->roll_rad - m.roll(t)));
    worst_heading = std::max(worst_heading, std::abs(wrap_pi(a.at_epoch[i]->heading_rad - m.heading(t))));
  }
  EXPECT_LE(worst_pitch, bound(kPitchAmp, w_pitch));
  EXPECT_LE(worst_roll, bound(kRollAmp, w_roll));
  EXPECT_LE(worst_heading, bound(kHeadingAmp, w_heading));
  // The bound is the right size, not a loose one: the worst epoch comes within a factor 4 of it.
  EXPECT_GT(worst_roll, bound(kRollAmp, w_roll) / 4.0);
}

TEST(Interpolation, HeadingAcrossNorthTakesTheShortWay) {
  const AttitudeSample a = at(0.0, 359.9), b = at(1.0, 0.1);
  EXPECT_ANGLE_NEAR(interpolate(a, b, at_ns(kNs / 2)).heading_rad, 0.0, 1e-6);
  EXPECT_ANGLE_NEAR(interpolate(a, b, at_ns(kNs / 4)).heading_rad, deg_to_rad(359.95), 1e-6);
  EXPECT_ANGLE_NEAR(interpolate(a, b, at_ns(3 * kNs / 4)).heading_rad, deg_to_rad(0.05), 1e-6);
  // And the other way round, turning to port through north.
  const AttitudeSample c = at(0.0, 0.1), d = at(1.0, 359.9);
  EXPECT_ANGLE_NEAR(interpolate(c, d, at_ns(kNs / 4)).heading_rad, deg_to_rad(0.05), 1e-6);
  EXPECT_ANGLE_NEAR(interpolate(c, d, at_ns(3 * kNs / 4)).heading_rad, deg_to_rad(359.95), 1e-6);
  const double h = interpolate(a, b, at_ns(kNs / 4)).heading_rad;
  EXPECT_GE(h, 0.0);
  EXPECT_LT(h, 2.0 * kPi);
}

TEST(Interpolation, LargeHeadingStepsTakeTheShorterTurn) {
  const auto mid = [](double from_deg, double to_deg) {
    return rad_to_deg(interpolate(at(0.0, from_deg), at(1.0, to_deg), at_ns(kNs / 2)).heading_rad);
  };
  EXPECT_NEAR(mid(350.0, 20.0), 5.0, 1e-9);
  EXPECT_NEAR(mid(100.0, 260.0), 180.0, 1e-9);   // 160 deg to starboard
  EXPECT_NEAR(mid(10.0, 200.0), 285.0, 1e-9);    // 190 deg to starboard is 170 deg to port
  EXPECT_NEAR(mid(200.0, 10.0), 285.0, 1e-9);
  EXPECT_NEAR(mid(90.0, 90.0), 90.0, 1e-9);
}

TEST(Interpolation, LargeRollAndPitchAreLinear) {
  const AttitudeSample a = at(0.0, 45.0, -30.0, 40.0), b = at(0.5, 50.0, 30.0, -40.0);
  const AlignedSample s = interpolate(a, b, at_ns(kNs / 8));  // f = 1/4
  EXPECT_NEAR(rad_to_deg(s.pitch_rad), -15.0, 1e-9);
  EXPECT_NEAR(rad_to_deg(s.roll_rad), 20.0, 1e-9);
  EXPECT_NEAR(rad_to_deg(s.heading_rad), 46.25, 1e-9);
}

TEST(Interpolation, AMissingAngleInEitherSampleIsMissing) {
  AttitudeSample gyro_a = at(0.0, 10.0), gyro_b = at(0.1, 12.0);
  gyro_a.pitch_rad = gyro_a.roll_rad = gyro_b.pitch_rad = gyro_b.roll_rad = kNaN;
  const AlignedSample s = interpolate(gyro_a, gyro_b, at_ns(kNs / 20));
  EXPECT_NEAR(rad_to_deg(s.heading_rad), 11.0, 1e-9);
  EXPECT_TRUE(std::isnan(s.pitch_rad));
  EXPECT_TRUE(std::isnan(s.roll_rad));

  AttitudeSample no_heading = at(0.1, 0.0, 1.0, 2.0);
  no_heading.heading_rad = kNaN;
  const AlignedSample t = interpolate(at(0.0, 10.0, 3.0, 4.0), no_heading, at_ns(kNs / 20));
  EXPECT_TRUE(std::isnan(t.heading_rad));
  EXPECT_NEAR(rad_to_deg(t.pitch_rad), 2.0, 1e-9);
  EXPECT_NEAR(rad_to_deg(t.roll_rad), 3.0, 1e-9);
}

// ---------------------------------------------------------------------------------------------
// Gaps, ends and order

TEST(Alignment, NeverExtrapolatesBeforeTheFirstOrAfterTheLastSample) {
  const std::vector<AttitudeSample> sensor = {at(1.0, 10.0), at(1.1, 11.0), at(1.2, 12.0)};
  const std::vector<Time> gnss = {at_ns(kNs / 2), at_ns(kNs), at_ns(11 * kNs / 10), at_ns(12 * kNs / 10),
                                  at_ns(12 * kNs / 10 + 1), at_ns(2 * kNs)};
  const Alignment a = align(gnss, sensor, {});
  EXPECT_FALSE(a.at_epoch[0].has_value());
  ASSERT_TRUE(a.at_epoch[1].has_value());  // exactly at the first sample
  EXPECT_NEAR(rad_to_deg(a.at_epoch[1]->heading_rad), 10.0, 1e-9);
  ASSERT_TRUE(a.at_epoch[2].has_value());
  EXPECT_NEAR(rad_to_deg(a.at_epoch[2]->heading_rad), 11.0, 1e-9);
  ASSERT_TRUE(a.at_epoch[3].has_value());  // exactly at the last sample
  EXPECT_NEAR(rad_to_deg(a.at_epoch[3]->heading_rad), 12.0, 1e-9);
  EXPECT_FALSE(a.at_epoch[4].has_value());  // one nanosecond after it
  EXPECT_FALSE(a.at_epoch[5].has_value());
  EXPECT_EQ(a.epochs_unaligned.count(kOutsideSensorSpan), 3U);
  EXPECT_EQ(a.epochs_unaligned.total(), 3U);
  EXPECT_EQ(a.epochs_unaligned.reasons().at(std::string(kOutsideSensorSpan)).examples,
            (std::vector<std::size_t>{1, 5, 6}));
}

TEST(Alignment, NoInterpolationAcrossAGap) {
  // Samples every 0.1 s with a 0.5 s hole between 1.0 and 1.5 s; max_gap_s 0.2.
  std::vector<AttitudeSample> sensor;
  for (double s : {0.8, 0.9, 1.0, 1.5, 1.6, 1.7}) sensor.push_back(at(s, 100.0 * s));
  const std::vector<Time> gnss = epochs(0.85, 1.65, 10.0);  // 0.85, 0.95, ... 1.65
  const Alignment a = align(gnss, sensor, {0.2, 0.0});
  ASSERT_EQ(gnss.size(), 9U);
  std::vector<bool> aligned;
  for (const auto& s : a.at_epoch) aligned.push_back(s.has_value());
  EXPECT_EQ(aligned, (std::vector<bool>{true, true, false, false, false, false, false, true, true}));
  EXPECT_EQ(a.epochs_unaligned.count(kSensorGap), 5U);
  // Across a gap no wider than max_gap_s, interpolation goes on; the limit itself is allowed.
  const Alignment wide = align(gnss, sensor, {0.5, 0.0});
  EXPECT_EQ(wide.epochs_unaligned.total(), 0U);
  EXPECT_NEAR(rad_to_deg(wide.at_epoch[4]->heading_rad), 125.0, 1e-9);
}

TEST(Alignment, EpochOnASampleNextToAGapTakesThatSample) {
  const std::vector<AttitudeSample> sensor = {at(0.0, 1.0), at(5.0, 2.0), at(10.0, 3.0)};
  const std::vector<Time> gnss = {at_ns(0), at_ns(2 * kNs), at_ns(5 * kNs), at_ns(10 * kNs)};
  const Alignment a = align(gnss, sensor, {});
  EXPECT_TRUE(a.at_epoch[0].has_value());
  EXPECT_FALSE(a.at_epoch[1].has_value());
  ASSERT_TRUE(a.at_epoch[2].has_value());
  EXPECT_NEAR(rad_to_deg(a.at_epoch[2]->heading_rad), 2.0, 1e-9);
  EXPECT_TRUE(a.at_epoch[3].has_value());
  EXPECT_EQ(a.epochs_unaligned.count(kSensorGap), 1U);
}

TEST(Alignment, SamplesOutOfOrderAreCountedAndSkipped) {
  const std::vector<AttitudeSample> sensor = {at(0.0, 0.0, 0, 0, 1), at(0.1, 1.0, 0, 0, 2),
                                              at(0.05, 50.0, 0, 0, 3),  // back in time
                                              at(0.1, 60.0, 0, 0, 4),   // repeated stamp
                                              at(0.2, 2.0, 0, 0, 5)};
  const std::vector<Time> gnss = {at_ns(kNs / 20), at_ns(3 * kNs / 20)};
  const Alignment a = align(gnss, sensor, {});
  EXPECT_EQ(a.samples_skipped.count(kTimeNotIncreasing), 2U);
  EXPECT_EQ(a.samples_skipped.reasons().at(std::string(kTimeNotIncreasing)).examples,
            (std::vector<std::size_t>{3, 4}));
  EXPECT_NEAR(rad_to_deg(a.at_epoch[0]->heading_rad), 0.5, 1e-9);
  EXPECT_NEAR(rad_to_deg(a.at_epoch[1]->heading_rad), 1.5, 1e-9);
}

TEST(Alignment, EpochsOutOfOrderAreCounted) {
  const std::vector<AttitudeSample> sensor = {at(0.0, 0.0), at(1.0, 0.0)};  // gap of 1 s, see options
  const std::vector<Time> gnss = {at_ns(kNs / 2), at_ns(kNs / 4), at_ns(kNs / 2)};
  const Alignment a = align(gnss, sensor, {2.0, 0.0});
  EXPECT_TRUE(a.at_epoch[0].has_value());
  EXPECT_FALSE(a.at_epoch[1].has_value());
  EXPECT_TRUE(a.at_epoch[2].has_value()) << "a repeated epoch is not out of order";
  EXPECT_EQ(a.epochs_unaligned.count(kEpochTimeNotIncreasing), 1U);
}

TEST(Alignment, NoSensorAtAll) {
  const std::vector<Time> gnss = epochs(0.0, 1.0, 10.0);
  const Alignment a = align(gnss, {}, {});
  EXPECT_EQ(a.at_epoch.size(), gnss.size());
  EXPECT_EQ(a.epochs_unaligned.count(kOutsideSensorSpan), gnss.size());
}

TEST(Alignment, InvalidOptionsAreRejected) {
  std::string why;
  EXPECT_TRUE(AlignOptions{}.is_valid(&why));
  EXPECT_FALSE((AlignOptions{0.0, 0.0}.is_valid(&why)));
  EXPECT_NE(why.find("max_gap_s"), std::string::npos);
  EXPECT_FALSE((AlignOptions{kNaN, 0.0}.is_valid()));
  EXPECT_FALSE((AlignOptions{0.2, std::numeric_limits<double>::infinity()}.is_valid(&why)));
  EXPECT_NE(why.find("latency_s"), std::string::npos);
  EXPECT_THROW(SensorAligner(AlignOptions{-1.0, 0.0}), InputError);
}

// ---------------------------------------------------------------------------------------------
// Streaming

TEST(Alignment, TheCursorGivesWhatAnAlignerFedEveryEpochFirstGives) {
  // An irregular log against the streaming aligner fed as align() once was: every epoch, then
  // every sample; align(), aligned_at() and aligned_differences() (the samples as SensorAngles)
  // alike. Gaps over max_gap_s, samples repeated and out of order, epochs repeated, out of order,
  // on a sample's (shifted) time, before the first and after the last sample, a latency that is
  // no whole number of sample periods.
  const Motion m{[](double s) { return deg_to_rad(170.0 + 25.0 * std::sin(0.7 * s)); },
                 [](double s) { return deg_to_rad(2.0 * std::sin(1.3 * s)); },
                 [](double s) { return deg_to_rad(6.0 * std::cos(0.9 * s)); }};
  std::vector<AttitudeSample> sensor;
  for (const AttitudeSample& s : sample(m, 40.0)) {
    const double t = seconds_from_start(s.time);
    if ((t > 7.0 && t < 7.5) || (t > 21.0 && t < 21.15)) continue;  // a gap over 0.2 s, one under
    sensor.push_back(s);
    if (sensor.size() % 97 == 0) sensor.push_back(s);                              // repeated
    if (sensor.size() % 211 == 0) sensor.push_back(sensor[sensor.size() - 5]);     // out of order
  }
  const AlignOptions options{0.2, 0.123};
  std::vector<Time> gnss = epochs(-1.0, 42.0, 10.0);
  gnss.insert(gnss.begin() + 100, gnss[100]);                     // repeated
  gnss.insert(gnss.begin() + 200, gnss[150]);                     // out of order
  gnss.insert(gnss.begin() + 250, sensor[600].time.plus_seconds(-0.123));  // on a sample
  std::sort(gnss.begin() + 240, gnss.begin() + 260, [](const Time& a, const Time& b) { return earlier(a, b); });

  SensorAligner aligner(options);
  for (const Time& t : gnss) aligner.add_epoch(t);
  for (const AttitudeSample& s : sensor) aligner.push(s);
  const Alignment reference = aligner.finish();
  const Alignment walked = align(gnss, sensor, options);
  // The diagnostics' re-alignment of the same samples kept compactly.
  const std::vector<std::optional<AlignedSample>> compact = aligned_at(gnss, sensor_angles(sensor), options);
  GnssSeries series;  // GNSS attitudes at the epochs, times as given (out of order too)
  series.time = gnss;
  for (std::size_t i = 0; i < gnss.size(); ++i) series.attitude.push_back({0.1 * static_cast<double>(i % 7), 0.01, -0.02});
  const std::vector<Eigen::Vector3d> differences = aligned_differences(series, sensor_angles(sensor), options);

  ASSERT_EQ(walked.at_epoch.size(), reference.at_epoch.size());
  ASSERT_EQ(compact.size(), reference.at_epoch.size());
  for (std::size_t i = 0; i < gnss.size(); ++i) {
    ASSERT_EQ(walked.at_epoch[i].has_value(), reference.at_epoch[i].has_value()) << "epoch " << i;
    ASSERT_EQ(compact[i].has_value(), reference.at_epoch[i].has_value()) << "epoch " << i;
    if (!reference.at_epoch[i]) {
      EXPECT_TRUE(differences[i].array().isNaN().all()) << i;
      continue;
    }
    const Eigen::Vector3d expected = attitude_difference(*reference.at_epoch[i], series.attitude[i]);
    for (int a = 0; a < 3; ++a) EXPECT_EQ(differences[i][a], expected[a]) << i << " angle " << a;
    for (const std::optional<AlignedSample>* a : {&walked.at_epoch[i], &compact[i]}) {
      EXPECT_EQ((*a)->heading_rad, reference.at_epoch[i]->heading_rad) << i;
      EXPECT_EQ((*a)->pitch_rad, reference.at_epoch[i]->pitch_rad) << i;
      EXPECT_EQ((*a)->roll_rad, reference.at_epoch[i]->roll_rad) << i;
    }
  }
  for (const RejectionTally* t : {&walked.epochs_unaligned, &walked.samples_skipped}) EXPECT_GT(t->total(), 0U);
  for (const std::string_view reason : {kSensorGap, kOutsideSensorSpan, kEpochTimeNotIncreasing}) {
    EXPECT_GT(reference.epochs_unaligned.count(reason), 0U) << reason;
  }
  const auto same = [](const RejectionTally& a, const RejectionTally& b) {
    if (a.reasons().size() != b.reasons().size() || a.total() != b.total()) return false;
    for (const auto& [reason, r] : a.reasons()) {
      const auto it = b.reasons().find(reason);
      if (it == b.reasons().end() || it->second.count != r.count || it->second.examples != r.examples) return false;
    }
    return true;
  };
  EXPECT_TRUE(same(walked.epochs_unaligned, reference.epochs_unaligned));
  EXPECT_TRUE(same(walked.samples_skipped, reference.samples_skipped));
}

TEST(SensorAligner, InterleavedFeedingGivesTheSameResultWithBoundedMemory) {
  const Motion m{[](double s) { return deg_to_rad(30.0 * std::sin(s)); }, [](double s) { return deg_to_rad(std::sin(2 * s)); },
                 [](double s) { return deg_to_rad(5.0 * std::cos(s)); }};
  const std::vector<AttitudeSample> sensor = sample(m, 30.0);
  const std::vector<Time> gnss = epochs(0.0, 30.5, 20.0);
  const AlignOptions options{0.2, 0.0};
  const Alignment batch = align(gnss, sensor, options);

  // Merge the two streams by time, as a reader of two files would.
  SensorAligner aligner(options);
  std::size_t next_epoch = 0, most_pending = 0;
  for (const AttitudeSample& s : sensor) {
    while (next_epoch < gnss.size() && !earlier(s.time, gnss[next_epoch])) aligner.add_epoch(gnss[next_epoch++]);
    aligner.push(s);
    most_pending = std::max(most_pending, aligner.pending());
  }
  while (next_epoch < gnss.size()) aligner.add_epoch(gnss[next_epoch++]);
  EXPECT_LE(most_pending, 1U) << "merged feeding keeps no more than the epoch in the current bracket";
  const Alignment streamed = aligner.finish();

  ASSERT_EQ(streamed.at_epoch.size(), batch.at_epoch.size());
  for (std::size_t i = 0; i < gnss.size(); ++i) {
    ASSERT_EQ(streamed.at_epoch[i].has_value(), batch.at_epoch[i].has_value()) << i;
    if (!batch.at_epoch[i]) continue;
    EXPECT_EQ(streamed.at_epoch[i]->heading_rad, batch.at_epoch[i]->heading_rad);
    EXPECT_EQ(streamed.at_epoch[i]->pitch_rad, batch.at_epoch[i]->pitch_rad);
    EXPECT_EQ(streamed.at_epoch[i]->roll_rad, batch.at_epoch[i]->roll_rad);
  }
  const auto after_last = static_cast<std::size_t>(
      std::count_if(gnss.begin(), gnss.end(), [&](const Time& t) { return earlier(sensor.back().time, t); }));
  EXPECT_GT(after_last, 0U);
  EXPECT_EQ(batch.epochs_unaligned.count(kOutsideSensorSpan), after_last);
  EXPECT_EQ(streamed.epochs_unaligned.count(kOutsideSensorSpan), after_last);
  EXPECT_EQ(streamed.epochs_unaligned.total(), after_last);
}

TEST(SensorAligner, ResultsReadAsTheySettleAndForgottenAreTheBatchResults) {
  const Motion m{[](double s) { return deg_to_rad(30.0 * std::sin(s)); }, [](double s) { return deg_to_rad(std::sin(2 * s)); },
                 [](double s) { return deg_to_rad(5.0 * std::cos(s)); }};
  std::vector<AttitudeSample> sensor = sample(m, 30.0);
  sensor.erase(sensor.begin() + 300, sensor.begin() + 340);  // a gap of 1.2 s: epochs in it are not aligned
  std::vector<Time> gnss = epochs(-0.5, 30.5, 20.0);         // before and after the samples too
  gnss.insert(gnss.begin() + 200, gnss[150]);                // back in time
  const AlignOptions options{0.2, 0.0};
  const Alignment batch = align(gnss, sensor, options);

  SensorAligner aligner(options);
  std::vector<std::optional<AlignedSample>> read;  // each epoch's result, read once it settled
  std::size_t next_epoch = 0, most_kept = 0;
  const auto read_settled = [&] {
    while (read.size() < aligner.settled()) read.push_back(aligner.at(read.size()));
    aligner.forget_settled();
  };
  for (const AttitudeSample& s : sensor) {
    while (next_epoch < gnss.size() && !earlier(s.time, gnss[next_epoch])) {
      aligner.add_epoch(gnss[next_epoch++]);
      read_settled();
    }
    aligner.push(s);
    read_settled();
    most_kept = std::max(most_kept, next_epoch - read.size());
  }
  while (next_epoch < gnss.size()) aligner.add_epoch(gnss[next_epoch++]);
  read_settled();
  const Alignment rest = aligner.finish();
  EXPECT_LE(most_kept, 1U) << "no more than the epoch in the current bracket waits";
  ASSERT_EQ(rest.first_epoch, read.size());
  read.insert(read.end(), rest.at_epoch.begin(), rest.at_epoch.end());

  ASSERT_EQ(read.size(), batch.at_epoch.size());
  std::size_t aligned = 0;
  for (std::size_t i = 0; i < read.size(); ++i) {
    ASSERT_EQ(read[i].has_value(), batch.at_epoch[i].has_value()) << i;
    if (!read[i]) continue;
    ++aligned;
    EXPECT_EQ(read[i]->heading_rad, batch.at_epoch[i]->heading_rad) << i;
    EXPECT_EQ(read[i]->pitch_rad, batch.at_epoch[i]->pitch_rad) << i;
    EXPECT_EQ(read[i]->roll_rad, batch.at_epoch[i]->roll_rad) << i;
  }
  EXPECT_GT(aligned, 500U);
  EXPECT_EQ(rest.epochs_unaligned.total(), batch.epochs_unaligned.total());
  for (const std::string_view reason : {kSensorGap, kOutsideSensorSpan, kEpochTimeNotIncreasing}) {
    EXPECT_GT(batch.epochs_unaligned.count(reason), 0U) << reason;
    EXPECT_EQ(rest.epochs_unaligned.count(reason), batch.epochs_unaligned.count(reason)) << reason;
  }
}

TEST(SensorAligner, AnEpochInTheCurrentBracketIsAlignedAtOnce) {
  SensorAligner aligner({});
  for (double s : {0.0, 0.1, 0.2, 0.3}) aligner.push(at(s, 10.0 * s));
  aligner.add_epoch(at_ns(kNs / 4));  // in the current bracket (0.2, 0.3)
  EXPECT_EQ(aligner.pending(), 0U);
  aligner.add_epoch(at_ns(kNs / 2));  // after the latest sample: waits for the next
  EXPECT_EQ(aligner.pending(), 1U);
  const Alignment a = aligner.finish();
  ASSERT_TRUE(a.at_epoch[0].has_value());
  EXPECT_NEAR(rad_to_deg(a.at_epoch[0]->heading_rad), 2.5, 1e-9);
  EXPECT_EQ(a.epochs_unaligned.count(kOutsideSensorSpan), 1U);
}

TEST(SensorAligner, AnEpochAddedAfterTheSensorPassedItsBracketIsAnError) {
  SensorAligner aligner({});
  for (double s : {0.0, 0.1, 0.2, 0.3}) aligner.push(at(s, 0.0));
  EXPECT_THROW(aligner.add_epoch(at_ns(kNs / 20)), std::invalid_argument);
}

TEST(SensorAligner, FinishLeavesItEmptyForAnotherRun) {
  SensorAligner aligner({});
  aligner.add_epoch(at_ns(kNs / 20));
  for (double s : {0.0, 0.1}) aligner.push(at(s, 0.0));
  EXPECT_EQ(aligner.finish().at_epoch.size(), 1U);
  AttitudeSample utc = at(0.0, 0.0);
  utc.time = Time(utc.time.ns(), TimeScale::utc);
  aligner.push(utc);  // a new stream, on its own scale
  const Alignment second = aligner.finish();
  EXPECT_TRUE(second.at_epoch.empty());
  EXPECT_EQ(second.samples_skipped.total(), 0U);
}

TEST(SensorAligner, MixedTimeScalesThrow) {
  SensorAligner aligner({});
  aligner.add_epoch(at_ns(0));
  AttitudeSample utc = at(0.0, 1.0);
  utc.time = Time(utc.time.ns(), TimeScale::utc);
  EXPECT_THROW(aligner.push(utc), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------
// Timing errors show up in the comparison

// Differences between an aligned sensor and the truth at the GNSS epochs, through the comparison.
Comparison compare_with_truth(const Motion& truth, const std::vector<Time>& gnss, const Alignment& a) {
  ComparisonAccumulator acc({deg_to_rad(0.1), deg_to_rad(0.05), deg_to_rad(0.05)});
  for (std::size_t i = 0; i < gnss.size(); ++i) {
    const double t = seconds_from_start(gnss[i]);
    acc.add({wrap_two_pi(truth.heading(t)), truth.pitch(t), truth.roll(t)}, {}, a.at_epoch[i]);
  }
  return acc.result();
}

// A ship turning at 1 deg/s and rolling +-10 deg with an 8 s period.
Motion turning_and_rolling() {
  return {[](double s) { return deg_to_rad(1.0 * s); }, [](double s) { return deg_to_rad(2.0 * std::sin(s)); },
          [](double s) { return deg_to_rad(10.0 * std::sin(2.0 * kPi * s / 8.0)); }};
}

TEST(Latency, AOneSecondLateStampIsCaughtByTheComparison) {
  const Motion truth = turning_and_rolling();
  std::vector<AttitudeSample> sensor = sample(truth, 120.0);
  for (AttitudeSample& s : sensor) s.time = s.time.plus_seconds(1.0);  // stamps 1 s late
  const std::vector<Time> gnss = epochs(5.0, 115.0, 1.0);

  // With the right latency only the interpolation error is left: for the roll at most
  // h^2 / 8 * 10 deg * (2 pi / 8 s)^2 = 2.6" with h = 1/33 s; none for the linear heading.
  const Comparison right = compare_with_truth(truth, gnss, align(gnss, sensor, {0.2, 1.0}));
  EXPECT_EQ(right.roll.difference.n, gnss.size());
  EXPECT_LT(std::abs(rad_to_arcsec(right.heading.difference.mean)), 1e-6);
  EXPECT_LT(rad_to_arcsec(right.roll.difference.std), 2.6);
  EXPECT_LT(rad_to_arcsec(right.roll.difference.rmse), 2.6);

  const Comparison wrong = compare_with_truth(truth, gnss, align(gnss, sensor, {0.2, 0.0}));
  // The sensor then reports 1 s of the past at each epoch: heading 1 deg behind the turn, and
  // roll off by up to 10 deg * 2 pi / 8 * 1 s ~ 7 deg (std ~ 5 deg).
  EXPECT_NEAR(rad_to_deg(wrong.heading.difference.mean), -1.0, 1e-3);
  EXPECT_GT(rad_to_deg(wrong.roll.difference.std), 4.0);
  EXPECT_FALSE(wrong.roll.pass);
  EXPECT_TRUE(right.roll.pass);
}

TEST(Latency, TheEighteenSecondsOfGpstMinusUtcShowUp) {
  const Motion truth = turning_and_rolling();
  // The sensor stamps UTC; GNSS epochs are GPST (18 s ahead in 2024).
  std::vector<AttitudeSample> sensor = sample(truth, 200.0);
  for (AttitudeSample& s : sensor) s.time = to_utc(s.time);
  const std::vector<Time> gnss = epochs(30.0, 170.0, 1.0);

  std::vector<AttitudeSample> converted = sensor;
  for (AttitudeSample& s : converted) s.time = to_gpst(s.time);
  const Comparison right = compare_with_truth(truth, gnss, align(gnss, converted, {}));
  EXPECT_EQ(right.heading.difference.n, gnss.size());
  EXPECT_LT(std::abs(rad_to_arcsec(right.heading.difference.mean)), 1e-6);
  EXPECT_LT(rad_to_arcsec(right.roll.difference.rmse), 2.6);

  // Taking the UTC stamps for GPST places every sample 18 s early: at each epoch the sensor
  // seems to report the attitude of 18 s later, 18 deg further into the turn.
  std::vector<AttitudeSample> relabelled = sensor;
  for (AttitudeSample& s : relabelled) s.time = Time(s.time.ns(), TimeScale::gpst);
  const Comparison wrong = compare_with_truth(truth, gnss, align(gnss, relabelled, {}));
  EXPECT_NEAR(rad_to_deg(wrong.heading.difference.mean), 18.0, 1e-3);
  EXPECT_GT(rad_to_deg(wrong.roll.difference.std), 4.0);

  // Not converting at all is caught before any number is computed.
  EXPECT_THROW(align(gnss, sensor, {}), std::invalid_argument);
}

}  // namespace
}  // namespace attcal::calibration
