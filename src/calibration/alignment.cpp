// SPDX-License-Identifier: MIT
#include "attcal/calibration/alignment.hpp"

#include <cassert>
#include <cmath>
#include <stdexcept>
#include <utility>

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"

namespace attcal::calibration {
namespace {

double lerp(double a, double b, double f) { return a + f * (b - a); }

// The sample itself, at an epoch that falls on its time (a NaN heading stays NaN).
AlignedSample take(const attitude::AttitudeSample& s, const Time& t) {
  return {t, wrap_two_pi(s.heading_rad), s.pitch_rad, s.roll_rad};
}

}  // namespace

bool AlignOptions::is_valid(std::string* why) const {
  const auto fail = [why](const char* message) {
    if (why != nullptr) *why = message;
    return false;
  };
  if (!std::isfinite(max_gap_s) || max_gap_s <= 0.0) return fail("max_gap_s must be a positive number of seconds");
  if (!std::isfinite(latency_s)) return fail("latency_s must be a finite number of seconds");
  return true;
}

AlignedSample interpolate(const attitude::AttitudeSample& a, const attitude::AttitudeSample& b, const Time& t) {
  assert(!earlier(t, a.time) && !earlier(b.time, t) && earlier(a.time, b.time));
  // Fractions from whole nanoseconds: exact differences, one rounding in the division.
  const double f = static_cast<double>(t.ns() - a.time.ns()) / static_cast<double>(b.time.ns() - a.time.ns());
  // NaN in either end propagates through the arithmetic to that angle alone.
  return {t, wrap_two_pi(a.heading_rad + f * wrap_pi(b.heading_rad - a.heading_rad)),
          lerp(a.pitch_rad, b.pitch_rad, f), lerp(a.roll_rad, b.roll_rad, f)};
}

SensorAligner::SensorAligner(const AlignOptions& options) : options_(options) {
  std::string why;
  if (!options_.is_valid(&why)) throw InputError("alignment options: " + why);
}

void SensorAligner::check_scale(const Time& t) {
  if (!scale_) {
    scale_ = t.scale();
  } else if (*scale_ != t.scale()) {
    throw std::invalid_argument("alignment: sensor and GNSS times on different scales (" +
                                std::string(to_string(*scale_)) + " and " + std::string(to_string(t.scale())) +
                                "): convert the sensor's stamps first");
  }
}

bool SensorAligner::gap_exceeds_limit(const Time& a, const Time& b) const {
  // In nanoseconds, so that a gap of exactly max_gap_s (0.2 s = 200000000 ns) is within it.
  return static_cast<double>(b.ns() - a.ns()) > options_.max_gap_s * 1e9;
}

void SensorAligner::reject(std::size_t index, std::string_view reason) {
  result_.epochs_unaligned.add(reason, index + 1);
}

std::size_t SensorAligner::add_epoch(const Time& epoch) {
  check_scale(epoch);
  const std::size_t index = result_.at_epoch.size();
  result_.at_epoch.emplace_back();
  if (latest_epoch_ && earlier(epoch, *latest_epoch_)) {
    reject(index, kEpochTimeNotIncreasing);
    return index;
  }
  latest_epoch_ = epoch;
  if (!latest_ || !pending_.empty() || earlier(latest_->time, epoch)) {
    pending_.push_back({index, epoch});
  } else {
    resolve(index, epoch);
  }
  return index;
}

void SensorAligner::resolve(std::size_t index, const Time& t) {
  assert(latest_ && !earlier(latest_->time, t));
  if (t == latest_->time) {
    result_.at_epoch[index] = take(*latest_, t);
  } else if (earlier(t, *first_sample_time_)) {
    reject(index, kOutsideSensorSpan);
  } else if (!previous_ || earlier(t, previous_->time)) {
    throw std::invalid_argument("alignment: epoch " + format_iso(t) +
                                " added after the sensor stream moved past it: add epochs earlier");
  } else if (t == previous_->time) {
    result_.at_epoch[index] = take(*previous_, t);
  } else if (gap_exceeds_limit(previous_->time, latest_->time)) {
    reject(index, kSensorGap);
  } else {
    result_.at_epoch[index] = interpolate(*previous_, *latest_, t);
  }
}

void SensorAligner::push(const attitude::AttitudeSample& sample) {
  check_scale(sample.time);
  attitude::AttitudeSample shifted = sample;
  shifted.time = sample.time.plus_seconds(-options_.latency_s);
  if (latest_ && !earlier(latest_->time, shifted.time)) {
    result_.samples_skipped.add(kTimeNotIncreasing, sample.line);
    return;
  }
  if (!first_sample_time_) first_sample_time_ = shifted.time;
  previous_ = std::exchange(latest_, shifted);
  while (!pending_.empty() && !earlier(shifted.time, pending_.front().time)) {
    resolve(pending_.front().index, pending_.front().time);
    pending_.pop_front();
  }
}

Alignment SensorAligner::finish() {
  for (const PendingEpoch& p : pending_) reject(p.index, kOutsideSensorSpan);
  pending_.clear();
  scale_.reset();
  first_sample_time_.reset();
  previous_.reset();
  latest_.reset();
  latest_epoch_.reset();
  return std::exchange(result_, Alignment{});
}

Alignment align(std::span<const Time> gnss_epochs, std::span<const attitude::AttitudeSample> sensor,
                const AlignOptions& options) {
  // The two streams merged by time (the sensor's by stamp - latency_s): each epoch is added just
  // before the first sample at or after it, so that the aligner waits on a bracket's epochs
  // alone. The result is that of adding every epoch first (the feeding rule above).
  SensorAligner aligner(options);
  aligner.reserve(gnss_epochs.size());
  std::size_t next = 0;
  for (const attitude::AttitudeSample& s : sensor) {
    const Time shifted = s.time.plus_seconds(-options.latency_s);
    // Nanoseconds compared as they are: the aligner itself refuses times on two scales.
    while (next < gnss_epochs.size() && gnss_epochs[next].ns() <= shifted.ns()) aligner.add_epoch(gnss_epochs[next++]);
    aligner.push(s);
  }
  while (next < gnss_epochs.size()) aligner.add_epoch(gnss_epochs[next++]);
  return aligner.finish();
}

}  // namespace attcal::calibration
