// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Alignment of an attitude sensor's samples (tens of Hz) to the GNSS attitude epochs (1-20 Hz):
/// the sensor's attitude at each GNSS epoch time, interpolated between the two sensor samples
/// that bracket it.
///
/// Time. Sensor stamps are first corrected for the sensor's latency: a sensor that stamps its
/// samples latency_s late reports at stamp t what happened at t - latency_s, so the sample is
/// placed at t - latency_s. Sensor and GNSS times must be on one scale (the caller converts the
/// sensor's UTC stamps to GPST first, with to_gpst); mixing scales throws std::invalid_argument,
/// in every build type, because the result would otherwise be silently shifted by the leap
/// seconds (18 s since 2017). Samples kept as SensorAngles (the diagnostics' re-alignments:
/// aligned_at, aligned_differences and what uses them) carry no scale, so that check is made
/// where they are formed: a field check forms them from samples already on GPST.
///
/// Interpolation: per angle, between the bracketing samples a (time t_a) and b (time t_b), at
/// the fraction f = (t - t_a) / (t_b - t_a) in [0, 1]:
///   heading  h = wrap_[0, 2 pi)(h_a + f * wrap_(-pi, pi](h_b - h_a)),
///            i.e. along the shorter way round, never the long way across north; a heading change
///            of more than 180 deg between two consecutive samples cannot be told from the
///            opposite turn and is taken the short way (at 33 Hz that would need > 5900 deg/s);
///   pitch, roll  linear: x = x_a + f * (x_b - x_a).
/// This was chosen over quaternion slerp because the comparison is made angle by angle: each
/// angle's interpolation error is then bounded on its own by the classical linear-interpolation
/// bound (t_b - t_a)^2 / 8 * max |x''| over the bracket (x'' the angle's second time derivative;
/// for heading, of the unwrapped heading), a gyrocompass's heading-only samples are interpolated
/// the same way, and a missing angle leaves the others usable. Over one 30 ms bracket the two
/// methods differ only by terms of second order in the bracket's rotation, the order of the
/// interpolation error itself.
///
/// Rules: an epoch is aligned only when bracketed by two consecutive sensor samples at most
/// max_gap_s apart (an epoch at the time of a sample takes that sample, whatever the gaps around
/// it); never extrapolated before the first or after the last sample; an angle absent (NaN) in
/// either bracketing sample is NaN in the result. Every epoch not aligned, and every sensor
/// sample skipped, is counted under its reason (kSensorGap, ...).
///
/// Memory: SensorAligner keeps the current bracket (two samples) and the GNSS epochs still
/// waiting for a later sensor sample; it grows with the number of GNSS epochs, never with the
/// sensor's rate or the length of its log.

#include <cstddef>
#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "attcal/attitude/sample.hpp"
#include "attcal/calibration/sample_store.hpp"
#include "attcal/core/tally.hpp"
#include "attcal/time/time.hpp"

namespace attcal::calibration {

/// Reasons under which alignment counts epochs it could not align.
inline constexpr std::string_view kSensorGap = "sensor gap";
inline constexpr std::string_view kOutsideSensorSpan = "outside sensor span";
inline constexpr std::string_view kEpochTimeNotIncreasing = "epoch time not increasing";
/// Reason under which alignment counts sensor samples it skipped.
inline constexpr std::string_view kTimeNotIncreasing = "time not increasing";

struct AlignOptions {
  /// Largest time (s) between two consecutive sensor samples across which an epoch is
  /// interpolated; > 0. The survey file's sensor.max_gap_s.
  double max_gap_s = 0.2;
  /// The sensor's known latency (s), subtracted from its stamps; finite, either sign. The survey
  /// file's sensor.latency_s.
  double latency_s = 0.0;

  /// True when every field is valid; otherwise false, with the reason in *why when given.
  bool is_valid(std::string* why = nullptr) const;
};

/// The sensor's attitude interpolated at one GNSS epoch (whose time the caller has); marine
/// convention (conventions.hpp), radians, NaN where the sensor did not give that angle.
struct AlignedSample {
  double heading_rad = std::numeric_limits<double>::quiet_NaN();  ///< clockwise from north, [0, 2 pi)
  double pitch_rad = std::numeric_limits<double>::quiet_NaN();    ///< bow up
  double roll_rad = std::numeric_limits<double>::quiet_NaN();     ///< starboard down
};

struct Alignment {
  /// One entry per GNSS epoch, in the order given, from epoch first_epoch on; nullopt where the
  /// epoch was not aligned.
  std::vector<std::optional<AlignedSample>> at_epoch;
  /// The index of the epoch at_epoch[0] is: 0, but for a SensorAligner whose settled results were
  /// forgotten (SensorAligner::forget_settled).
  std::size_t first_epoch = 0;
  /// Epochs not aligned, by reason; examples are 1-based epoch numbers (index + 1).
  RejectionTally epochs_unaligned;
  /// Sensor samples skipped, by reason; examples are the samples' source lines.
  RejectionTally samples_skipped;
};

/// Interpolation of two sensor samples at time t (the rule above), t_a <= t <= t_b and
/// t_a < t_b, all on one scale; the samples' times are taken as given (latency already applied).
AlignedSample interpolate(const attitude::AttitudeSample& a, const attitude::AttitudeSample& b, const Time& t);

/// Streaming alignment. Feed the GNSS epoch times in order with add_epoch and the sensor samples
/// in stamp order with push, interleaved in any way that adds each epoch before the SECOND sensor
/// sample later than it is pushed (the aligner keeps one bracket only): adding all epochs first
/// does, and so does merging the two streams by time (the sensor's by stamp - latency_s). Then
/// call finish once.
class SensorAligner {
 public:
  /// Throws InputError when the options are invalid.
  explicit SensorAligner(const AlignOptions& options);

  /// Registers the next GNSS epoch (time on the common scale) and returns its index (0 for the
  /// first epoch added, 1 for the next, ...). An epoch earlier than the previous one is counted under
  /// kEpochTimeNotIncreasing. Throws std::invalid_argument when the epoch is on another scale
  /// than what came before, or when the sensor stream has already moved past its bracket (the
  /// feeding order above was broken).
  std::size_t add_epoch(const Time& epoch);

  /// Feeds the next sensor sample (stamp as logged; the latency is applied here). A sample not
  /// later than the previous one, after the latency correction, is counted under
  /// kTimeNotIncreasing and skipped. Throws std::invalid_argument when the sample is on another
  /// scale than what came before.
  void push(const attitude::AttitudeSample& sample);

  /// Epochs registered and still waiting for a later sensor sample.
  std::size_t pending() const { return pending_.size(); }

  /// Epochs are settled in the order added: every epoch with an index below this one has its
  /// final result in at() (a later sample changes nothing for it).
  std::size_t settled() const { return pending_.empty() ? first_ + results_.size() : pending_.front().index; }
  /// The result of a settled epoch not forgotten (nullopt where not aligned; the reason is in
  /// finish()'s epochs_unaligned).
  const std::optional<AlignedSample>& at(std::size_t index) const { return results_[index - first_]; }
  /// Forgets the results of the epochs settled so far (at() is then invalid for them), for a
  /// caller that has read them: one that reads each epoch's result as it settles keeps the
  /// aligner's memory to the epochs still pending, instead of a result per epoch.
  void forget_settled();

  /// Ends the sensor stream: epochs still waiting lie after the last sample and are counted
  /// under kOutsideSensorSpan. Returns the alignment, at_epoch from the first epoch not forgotten
  /// (Alignment::first_epoch), and leaves the aligner empty.
  Alignment finish();

 private:
  struct PendingEpoch {
    std::size_t index;
    Time time;
  };

  void check_scale(const Time& t);
  // Aligns an epoch at or before the latest sample from the current bracket.
  void resolve(std::size_t index, const Time& t);
  void reject(std::size_t index, std::string_view reason);

  AlignOptions options_;
  std::optional<TimeScale> scale_;
  std::optional<Time> first_sample_time_;
  std::optional<attitude::AttitudeSample> previous_;  // earlier sample of the current bracket
  std::optional<attitude::AttitudeSample> latest_;    // later sample of the current bracket
  std::optional<Time> latest_epoch_;
  std::deque<PendingEpoch> pending_;
  std::deque<std::optional<AlignedSample>> results_;  // of epochs first_, first_ + 1, ...
  std::size_t first_ = 0;
  Alignment result_;  // the tallies; at_epoch is formed by finish()
};

/// A forward walk over sensor samples in stamp order that aligns epochs one at a time by the
/// rules above, storing nothing: what align() is made of (over the samples as read, a
/// std::span<const attitude::AttitudeSample>), and the diagnostics' re-alignments at other
/// latencies (over a SampleStore, through a SampleWindow). A sample not later than the last one
/// kept is passed over, as SensorAligner skips it (the latency shifts every stamp alike, so the
/// samples kept do not depend on it); an epoch earlier than the latest one asked is not aligned
/// (kEpochTimeNotIncreasing), as SensorAligner counts it. Epochs and samples on one scale
/// (align() checks; the cursor does not, and SensorAngles carry no scale).
template <typename Source>
class BasicAlignmentCursor {
 public:
  /// `sensor` must outlive the cursor. Throws InputError when the options are invalid.
  BasicAlignmentCursor(Source& sensor, const AlignOptions& options);

  /// The sensor at epoch t; nullopt where the epoch is not aligned, with the reason
  /// (kSensorGap, kOutsideSensorSpan, kEpochTimeNotIncreasing) in *why when given.
  std::optional<AlignedSample> at(const Time& t, std::string_view* why = nullptr);

  /// The first sample a later call to at() may read: a SampleWindow walked by this cursor alone
  /// may release the samples before it.
  std::size_t first_needed() const { return before_ == kNone ? after_ : before_; }

 private:
  std::int64_t shifted_ns(std::size_t i) const;
  std::size_t next_kept(std::size_t i) const;

  Source* sensor_;
  AlignOptions options_;
  std::int64_t shift_ns_ = 0;  // added to each stamp: -latency_s, as SensorAligner::push applies it
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  std::size_t before_ = kNone;  // the kept sample before after_, kNone while there is none
  std::size_t after_ = 0;       // the first kept sample not earlier than the latest epoch asked
  std::int64_t latest_epoch_ns_ = std::numeric_limits<std::int64_t>::min();
};

/// The diagnostics' cursor, over the samples they keep.
using AlignmentCursor = BasicAlignmentCursor<SampleWindow>;
extern template class BasicAlignmentCursor<SampleWindow>;
extern template class BasicAlignmentCursor<std::span<const attitude::AttitudeSample>>;

/// A re-alignment of kept samples, one epoch at a time: an AlignmentCursor over a SampleWindow of
/// its own, which lets go of the samples the cursor no longer needs. `sensor` must outlive it.
class SampleWalk {
 public:
  /// Throws InputError when the options are invalid.
  SampleWalk(const SampleStore& sensor, const AlignOptions& options) : window_(sensor), cursor_(window_, options) {}
  SampleWalk(const SampleWalk&) = delete;
  SampleWalk& operator=(const SampleWalk&) = delete;

  /// AlignmentCursor::at; throws InputError when a spilled log cannot be read.
  std::optional<AlignedSample> at(const Time& t) {
    std::optional<AlignedSample> a = cursor_.at(t);
    window_.release_before(cursor_.first_needed());
    return a;
  }

 private:
  SampleWindow window_;
  AlignmentCursor cursor_;  // walks window_
};

/// The sensor's attitude at each GNSS epoch, walked with an AlignmentCursor: the result of a
/// SensorAligner fed every epoch, then every sample.
/// gnss_epochs in increasing time order, sensor in increasing stamp order (violations are
/// counted, as above); both on one scale (std::invalid_argument otherwise). Throws InputError
/// when the options are invalid.
Alignment align(std::span<const Time> gnss_epochs, std::span<const attitude::AttitudeSample> sensor,
                const AlignOptions& options);

/// The sensor at each GNSS epoch, in the order given (Alignment::at_epoch of align() for the
/// same samples), nullopt where not aligned: the diagnostics' re-alignment of the samples they
/// keep, on the epochs' scale, in stamp order (an epoch earlier than one before it is not
/// aligned, as in align()). Throws InputError when the options are invalid or a spilled log
/// cannot be read.
std::vector<std::optional<AlignedSample>> aligned_at(std::span<const Time> gnss_epochs, const SampleStore& sensor,
                                                     const AlignOptions& options);

}  // namespace attcal::calibration
