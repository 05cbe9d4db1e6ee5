// SPDX-License-Identifier: MIT
#include "attcal/sim/timeline.hpp"

#include <cmath>

#include "attcal/time/leap_seconds.hpp"

namespace attcal::sim {
namespace {
constexpr std::int64_t kNsPerMs = 1'000'000;
}  // namespace

Timeline::Timeline(const Scenario& scenario)
    : start_utc_(scenario.trial.start_utc),
      start_gpst_(to_gpst(scenario.trial.start_utc)),
      sensor_scale_(scenario.sensor.time_scale),
      duration_ns_(std::llround(scenario.trial.duration_s * 1e9)),
      gnss_interval_ns_(gnss_interval_ms(scenario.trial) * kNsPerMs),
      gnss_count_(static_cast<std::size_t>(duration_ns_ / gnss_interval_ns_) + 1),
      sensor_first_ns_(std::llround(scenario.sensor.first_stamp_offset_s * 1e3) * kNsPerMs),
      sensor_interval_ns_(sensor_interval_ms(scenario.sensor) * kNsPerMs),
      sensor_count_(sensor_first_ns_ > duration_ns_
                        ? 0
                        : static_cast<std::size_t>((duration_ns_ - sensor_first_ns_) / sensor_interval_ns_) + 1) {}

int Timeline::gpst_minus_utc_s() const {
  return static_cast<int>((start_gpst_.ns() - start_utc_.ns()) / Time::kNsPerSecond);
}

Time Timeline::sensor_stamp(std::size_t j) const {
  const Time& start = sensor_scale_ == TimeScale::utc ? start_utc_ : start_gpst_;
  return Time(start.ns() + sensor_offset_ns(j), sensor_scale_);
}

}  // namespace attcal::sim
