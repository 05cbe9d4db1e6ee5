// SPDX-License-Identifier: MIT
// Cost of bringing the sensor to the GNSS epochs: one interpolation (alignment.hpp: heading the
// short way round, pitch and roll linear) per sample, and the streaming aligner fed a 33 Hz
// sensor and 10 Hz epochs merged by time as a streamed run feeds it (items/s = sensor samples/s),
// and the cursor the diagnostics walk at other latencies (items/s = epochs/s).
// The sensor follows a slow roll/pitch/yaw motion; stamps 30 ms apart, epochs 100 ms apart.

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "attcal/attitude/sample.hpp"
#include "attcal/calibration/alignment.hpp"
#include "attcal/calibration/sample_store.hpp"
#include "attcal/core/angle.hpp"

namespace attcal::calibration {
namespace {

constexpr std::int64_t kSensorStepNs = 30'000'000;  // 33 Hz, as logged
constexpr std::int64_t kEpochStepNs = 100'000'000;   // 10 Hz
constexpr int kSamples = 300'000;                    // 2.5 h of sensor

std::vector<attitude::AttitudeSample> sensor() {
  std::vector<attitude::AttitudeSample> s(kSamples);
  for (int i = 0; i < kSamples; ++i) {
    const double t = i * 0.03;
    s[i].time = Time(1'542'695'418'011'000'000 + i * kSensorStepNs, TimeScale::gpst);
    s[i].heading_rad = wrap_two_pi(deg_to_rad(359.0 + 5.0 * std::sin(0.05 * t)));  // across north
    s[i].pitch_rad = deg_to_rad(1.2 * std::sin(1.3 * t));
    s[i].roll_rad = deg_to_rad(2.5 * std::sin(0.7 * t));
    s[i].line = static_cast<std::size_t>(i) + 1;
  }
  return s;
}

void BM_InterpolatePerSample(benchmark::State& state) {
  const std::vector<attitude::AttitudeSample> s = sensor();
  double sink = 0.0;
  std::size_t i = 0;
  for (auto _ : state) {
    const attitude::AttitudeSample& a = s[i];
    const attitude::AttitudeSample& b = s[i + 1];
    const AlignedSample x = interpolate(a, b, a.time.plus_seconds(0.011));
    sink += x.heading_rad + x.pitch_rad + x.roll_rad;
    i = (i + 2 < s.size()) ? i + 1 : 0;
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_InterpolatePerSample);

void BM_StreamingAlignerPerSample(benchmark::State& state) {
  const std::vector<attitude::AttitudeSample> s = sensor();
  std::size_t aligned = 0;
  for (auto _ : state) {
    SensorAligner aligner(AlignOptions{});
    Time epoch(s.front().time.ns() + 5'000'000, TimeScale::gpst);
    for (const attitude::AttitudeSample& x : s) {
      while (earlier(epoch, x.time)) {
        aligner.add_epoch(epoch);
        epoch = Time(epoch.ns() + kEpochStepNs, TimeScale::gpst);
      }
      aligner.push(x);
    }
    const Alignment a = aligner.finish();
    aligned += a.at_epoch.size();
  }
  benchmark::DoNotOptimize(aligned);
  state.SetItemsProcessed(state.iterations() * kSamples);
}
BENCHMARK(BM_StreamingAlignerPerSample)->Unit(benchmark::kMillisecond);

// The walk the diagnostics re-align with (one per latency tried): the same sensor and 10 Hz
// epochs, items/s = epochs/s; the samples in memory (argument 0) or spilled to a temporary file
// (argument 1: read back through the window as a trial reads them).
void BM_AlignmentCursorPerEpoch(benchmark::State& state) {
  const std::vector<attitude::AttitudeSample> s = sensor();
  std::vector<Time> epochs;
  for (Time t(s.front().time.ns() + 5'000'000, TimeScale::gpst); earlier(t, s.back().time);
       t = Time(t.ns() + kEpochStepNs, TimeScale::gpst)) {
    epochs.push_back(t);
  }
  SampleStore store = state.range(0) == 0 ? SampleStore() : SampleStore::spilled_to(std::filesystem::temp_directory_path());
  for (const attitude::AttitudeSample& x : s) store.push_back(sensor_angles(x));
  double sink = 0.0;
  for (auto _ : state) {
    SampleWindow window(store);
    AlignmentCursor cursor(window, AlignOptions{});
    for (const Time& t : epochs) {
      if (const std::optional<AlignedSample> a = cursor.at(t)) sink += a->pitch_rad;
      window.release_before(cursor.first_needed());
    }
  }
  benchmark::DoNotOptimize(sink);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(epochs.size()));
}
BENCHMARK(BM_AlignmentCursorPerEpoch)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace attcal::calibration
