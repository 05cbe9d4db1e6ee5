// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// When things happen in a simulated trial: the GNSS epochs (GPST, every 1 / gnss_rate_hz from
/// the start) and the sensor's stamps (on the sensor's scale, every sensor interval from
/// first_stamp_offset_s). Both run from the start to the end of the trial inclusive. Offsets
/// are kept in whole nanoseconds, so times are exact.

#include <cstddef>
#include <cstdint>

#include "attcal/sim/scenario.hpp"
#include "attcal/time/time.hpp"

namespace attcal::sim {

class Timeline {
 public:
  /// The timeline of a validated scenario.
  explicit Timeline(const Scenario& scenario);

  const Time& start_utc() const { return start_utc_; }
  const Time& start_gpst() const { return start_gpst_; }
  /// GPST - UTC at the start, seconds.
  int gpst_minus_utc_s() const;
  double duration_s() const { return static_cast<double>(duration_ns_) * 1e-9; }

  std::size_t gnss_epoch_count() const { return gnss_count_; }
  double gnss_interval_s() const { return static_cast<double>(gnss_interval_ns_) * 1e-9; }
  /// Seconds from the start to GNSS epoch k.
  double gnss_offset_s(std::size_t k) const { return static_cast<double>(gnss_offset_ns(k)) * 1e-9; }
  /// GNSS epoch k on GPST.
  Time gnss_time(std::size_t k) const { return Time(start_gpst_.ns() + gnss_offset_ns(k), TimeScale::gpst); }

  std::size_t sensor_stamp_count() const { return sensor_count_; }
  double sensor_interval_s() const { return static_cast<double>(sensor_interval_ns_) * 1e-9; }
  /// Seconds from the start to sensor stamp j.
  double sensor_offset_s(std::size_t j) const { return static_cast<double>(sensor_offset_ns(j)) * 1e-9; }
  /// Sensor stamp j on the sensor's time scale.
  Time sensor_stamp(std::size_t j) const;

 private:
  std::int64_t gnss_offset_ns(std::size_t k) const { return static_cast<std::int64_t>(k) * gnss_interval_ns_; }
  std::int64_t sensor_offset_ns(std::size_t j) const {
    return sensor_first_ns_ + static_cast<std::int64_t>(j) * sensor_interval_ns_;
  }

  Time start_utc_;
  Time start_gpst_;
  TimeScale sensor_scale_;
  std::int64_t duration_ns_;
  std::int64_t gnss_interval_ns_;
  std::size_t gnss_count_;
  std::int64_t sensor_first_ns_;
  std::int64_t sensor_interval_ns_;
  std::size_t sensor_count_;
};

}  // namespace attcal::sim
