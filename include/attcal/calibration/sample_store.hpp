// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The sensor's samples as the diagnostics keep them. The latency estimate and the misalignment
/// re-align the sensor at latencies known only once its whole log has been read (latency.hpp,
/// sensor_diagnostics.hpp), so its samples must wait for them: a SampleStore keeps them in stamp
/// order, compactly (SensorAngles, 32 bytes), either in memory or spilled to an unnamed temporary
/// file. Spilled, a trial's memory does not grow with the sensor's rate or the length of its log
/// (a day at 33 Hz is 92 MB of samples): each re-alignment reads the file forward through a
/// SampleWindow, a few hundred kilobytes at a time.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "attcal/attitude/sample.hpp"

namespace attcal::calibration {

/// A sensor sample as the re-alignments read it: its stamp, nanoseconds on the samples' one
/// scale (as logged, no latency applied), and its marine angles, radians, NaN where absent.
/// 32 bytes against AttitudeSample's 48.
struct SensorAngles {
  std::int64_t ns = 0;
  double heading_rad = std::numeric_limits<double>::quiet_NaN();
  double pitch_rad = std::numeric_limits<double>::quiet_NaN();
  double roll_rad = std::numeric_limits<double>::quiet_NaN();
};

/// A sample's stamp and angles.
inline SensorAngles sensor_angles(const attitude::AttitudeSample& s) {
  return {s.time.ns(), s.heading_rad, s.pitch_rad, s.roll_rad};
}
/// Every sample's, in the same order.
std::vector<SensorAngles> sensor_angles(std::span<const attitude::AttitudeSample> samples);

/// Samples in the order appended (the re-alignments want stamp order), in memory or in a
/// temporary file. Moved, not copied.
class SampleStore {
 public:
  /// An empty store kept in memory.
  SampleStore();
  /// These samples, kept in memory (implicit: a vector of samples is a store).
  SampleStore(std::vector<SensorAngles> samples);  // NOLINT(google-explicit-constructor)
  /// An empty store spilled to a temporary file in `directory`, created and removed from the folder
  /// at once, so that nothing is left behind however the run ends (the file lives while the store
  /// does). Throws InputError naming the folder when the file cannot be created.
  static SampleStore spilled_to(const std::filesystem::path& directory);

  SampleStore(SampleStore&&) noexcept;
  SampleStore& operator=(SampleStore&&) noexcept;
  SampleStore(const SampleStore&) = delete;
  SampleStore& operator=(const SampleStore&) = delete;
  ~SampleStore();

  /// Appends a sample. Throws InputError naming the temporary file when writing it fails (a full
  /// disk). Windows opened before are not valid after it.
  void push_back(const SensorAngles& sample);
  /// Room for `samples` in memory (no effect on a spilled store).
  void reserve(std::size_t samples);

  std::size_t size() const;
  bool empty() const { return size() == 0; }
  /// Whether the samples are in a temporary file.
  bool spilled() const { return spill_ != nullptr; }

 private:
  friend class SampleWindow;
  struct Spill;  // the file, its name and the samples not yet written

  std::vector<SensorAngles> memory_;
  std::unique_ptr<Spill> spill_;
};

/// A forward walk over a store's samples: sample i stays readable until the walk releases the
/// samples before it (release_before), so that a spilled store is read once, in order, through a
/// buffer the size of what is still wanted. A store in memory is read in place. The store must
/// outlive the window and not be appended to while it is open; windows on one store may be read
/// on different threads at once.
class SampleWindow {
 public:
  /// Reads a spilled store `read_chunk` samples (0 taken as 1) beyond the one asked at a time: 8192
  /// (256 KiB) keeps the buffer in a core's cache.
  explicit SampleWindow(const SampleStore& store, std::size_t read_chunk = 8192);

  std::size_t size() const { return size_; }

  /// Sample i, i < size() and not released. The reference is valid until the next call that
  /// reads a sample not yet in the window. Throws InputError naming the file when it cannot be
  /// read.
  const SensorAngles& operator[](std::size_t i) {
    const std::size_t offset = i - first_;  // wraps above view_.size() when i < first_
    return offset < view_.size() ? view_[offset] : load(i);
  }

  /// Samples before i are not asked for again (a window never released keeps what it has read).
  void release_before(std::size_t i) {
    if (i > released_) released_ = i;
  }

 private:
  const SensorAngles& load(std::size_t i);

  const SampleStore* store_;
  std::size_t size_;
  std::size_t read_chunk_;
  std::span<const SensorAngles> view_;  // samples first_, first_ + 1, ...
  std::size_t first_ = 0;
  std::size_t released_ = 0;
  std::vector<SensorAngles> buffer_;  // what view_ shows, for a spilled store
};

}  // namespace attcal::calibration
