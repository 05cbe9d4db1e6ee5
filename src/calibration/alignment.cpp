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

// A sample's stamp, ns on its scale.
std::int64_t stamp_ns(const attitude::AttitudeSample& s) { return s.time.ns(); }
std::int64_t stamp_ns(const SensorAngles& s) { return s.ns; }

// The sample itself, at an epoch that falls on its time (a NaN heading stays NaN).
template <typename Sample>
AlignedSample take(const Sample& s) {
  return {wrap_two_pi(s.heading_rad), s.pitch_rad, s.roll_rad};
}

// Interpolation between samples a at a_ns and b at b_ns (a_ns <= t.ns() <= b_ns, a_ns < b_ns).
template <typename Sample>
AlignedSample interpolate_at(const Sample& a, std::int64_t a_ns, const Sample& b, std::int64_t b_ns, const Time& t) {
  // Fractions from whole nanoseconds: exact differences, one rounding in the division.
  const double f = static_cast<double>(t.ns() - a_ns) / static_cast<double>(b_ns - a_ns);
  // NaN in either end propagates through the arithmetic to that angle alone.
  return {wrap_two_pi(a.heading_rad + f * wrap_pi(b.heading_rad - a.heading_rad)),
          lerp(a.pitch_rad, b.pitch_rad, f), lerp(a.roll_rad, b.roll_rad, f)};
}

// The options, once checked (InputError when invalid).
const AlignOptions& valid(const AlignOptions& options) {
  std::string why;
  if (!options.is_valid(&why)) throw InputError("alignment options: " + why);
  return options;
}

// Two consecutive samples at a_ns and b_ns too far apart to interpolate between: in nanoseconds,
// so that a gap of exactly max_gap_s (0.2 s = 200000000 ns) is within it.
bool gap_exceeds_limit(const AlignOptions& options, std::int64_t a_ns, std::int64_t b_ns) {
  return static_cast<double>(b_ns - a_ns) > options.max_gap_s * 1e9;
}

[[noreturn]] void throw_mixed_scales(TimeScale first, TimeScale other) {
  throw std::invalid_argument("alignment: sensor and GNSS times on different scales (" + std::string(to_string(first)) +
                              " and " + std::string(to_string(other)) + "): convert the sensor's stamps first");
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
  return interpolate_at(a, a.time.ns(), b, b.time.ns(), t);
}

SensorAligner::SensorAligner(const AlignOptions& options) : options_(valid(options)) {}

void SensorAligner::check_scale(const Time& t) {
  if (!scale_) {
    scale_ = t.scale();
  } else if (*scale_ != t.scale()) {
    throw_mixed_scales(*scale_, t.scale());
  }
}

void SensorAligner::reject(std::size_t index, std::string_view reason) {
  result_.epochs_unaligned.add(reason, index + 1);
}

std::size_t SensorAligner::add_epoch(const Time& epoch) {
  check_scale(epoch);
  const std::size_t index = first_ + results_.size();
  results_.emplace_back();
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
    results_[index - first_] = take(*latest_);
  } else if (earlier(t, *first_sample_time_)) {
    reject(index, kOutsideSensorSpan);
  } else if (!previous_ || earlier(t, previous_->time)) {
    throw std::invalid_argument("alignment: epoch " + format_iso(t) +
                                " added after the sensor stream moved past it: add epochs earlier");
  } else if (t == previous_->time) {
    results_[index - first_] = take(*previous_);
  } else if (gap_exceeds_limit(options_, previous_->time.ns(), latest_->time.ns())) {
    reject(index, kSensorGap);
  } else {
    results_[index - first_] = interpolate(*previous_, *latest_, t);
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

void SensorAligner::forget_settled() {
  for (const std::size_t last = settled(); first_ < last; ++first_) results_.pop_front();
}

Alignment SensorAligner::finish() {
  for (const PendingEpoch& p : pending_) reject(p.index, kOutsideSensorSpan);
  pending_.clear();
  result_.at_epoch.assign(results_.begin(), results_.end());
  result_.first_epoch = first_;
  results_.clear();
  first_ = 0;
  scale_.reset();
  first_sample_time_.reset();
  previous_.reset();
  latest_.reset();
  latest_epoch_.reset();
  return std::exchange(result_, Alignment{});
}

template <typename Source>
BasicAlignmentCursor<Source>::BasicAlignmentCursor(Source& sensor, const AlignOptions& options)
    : sensor_(&sensor),
      options_(valid(options)),
      shift_ns_(std::llround(-options.latency_s * 1e9)) {}  // as Time::plus_seconds(-latency_s)

template <typename Source>
std::int64_t BasicAlignmentCursor<Source>::shifted_ns(std::size_t i) const {
  return stamp_ns((*sensor_)[i]) + shift_ns_;
}

template <typename Source>
std::size_t BasicAlignmentCursor<Source>::next_kept(std::size_t i) const {
  const std::int64_t kept_ns = stamp_ns((*sensor_)[i]);
  std::size_t j = i + 1;
  while (j < sensor_->size() && stamp_ns((*sensor_)[j]) <= kept_ns) ++j;
  return j;
}

template <typename Source>
std::optional<AlignedSample> BasicAlignmentCursor<Source>::at(const Time& t, std::string_view* why) {
  const auto fail = [why](std::string_view reason) {
    if (why != nullptr) *why = reason;
    return std::optional<AlignedSample>();
  };
  if (t.ns() < latest_epoch_ns_) return fail(kEpochTimeNotIncreasing);
  latest_epoch_ns_ = t.ns();
  const std::size_t n = sensor_->size();
  while (after_ < n && shifted_ns(after_) < t.ns()) {
    before_ = after_;
    after_ = next_kept(after_);
  }
  if (after_ == n) return fail(kOutsideSensorSpan);
  if (shifted_ns(after_) == t.ns()) return take((*sensor_)[after_]);
  if (before_ == kNone) return fail(kOutsideSensorSpan);
  // Copies: a window's references last only until it next reads.
  const auto a = (*sensor_)[before_];
  const auto b = (*sensor_)[after_];
  const std::int64_t a_ns = stamp_ns(a) + shift_ns_, b_ns = stamp_ns(b) + shift_ns_;
  if (gap_exceeds_limit(options_, a_ns, b_ns)) return fail(kSensorGap);
  return interpolate_at(a, a_ns, b, b_ns, t);
}

template class BasicAlignmentCursor<SampleWindow>;
template class BasicAlignmentCursor<std::span<const attitude::AttitudeSample>>;

Alignment align(std::span<const Time> gnss_epochs, std::span<const attitude::AttitudeSample> sensor,
                const AlignOptions& options) {
  BasicAlignmentCursor<std::span<const attitude::AttitudeSample>> cursor(sensor, options);
  // Every time on the scale of the first one (used only when there is a first one).
  const TimeScale scale = !gnss_epochs.empty() ? gnss_epochs.front().scale()
                          : !sensor.empty()    ? sensor.front().time.scale()
                                               : TimeScale::gpst;
  const auto check_scale = [scale](const Time& t) {
    if (t.scale() != scale) throw_mixed_scales(scale, t.scale());
  };
  Alignment out;
  std::optional<std::int64_t> last_kept_ns;
  for (const attitude::AttitudeSample& s : sensor) {
    check_scale(s.time);
    if (last_kept_ns && s.time.ns() <= *last_kept_ns) {
      out.samples_skipped.add(kTimeNotIncreasing, s.line);
    } else {
      last_kept_ns = s.time.ns();
    }
  }
  out.at_epoch.resize(gnss_epochs.size());
  for (std::size_t k = 0; k < gnss_epochs.size(); ++k) {
    const Time& t = gnss_epochs[k];
    check_scale(t);
    std::string_view why;
    out.at_epoch[k] = cursor.at(t, &why);
    if (!out.at_epoch[k]) out.epochs_unaligned.add(why, k + 1);
  }
  return out;
}

std::vector<std::optional<AlignedSample>> aligned_at(std::span<const Time> gnss_epochs, const SampleStore& sensor,
                                                     const AlignOptions& options) {
  SampleWalk walk(sensor, options);
  std::vector<std::optional<AlignedSample>> out(gnss_epochs.size());
  for (std::size_t k = 0; k < gnss_epochs.size(); ++k) out[k] = walk.at(gnss_epochs[k]);
  return out;
}

}  // namespace attcal::calibration
