// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Comparison of the attitude sensor with the GNSS attitude: the paper's Tables 2 and 3
/// (method.md, "The field test"), the correction and the pass/fail verdict.
///
/// Per angle, the difference at each compared epoch is d = sensor - GNSS, in the marine
/// convention; the heading difference is wrapped to (-pi, pi] (-180 to 180 deg] BEFORE any
/// statistic, so that 359.99 deg against 0.01 deg is -0.02 deg, not 359.98 deg. Over the epochs
/// where both angles are present (n of them):
///   mean, std, min, max, rmse of d, where std is the POPULATION standard deviation (divisor n),
///   so that rmse^2 = mean^2 + std^2 holds exactly, as in the paper's Table 3 (statistics.hpp);
///   correction = -mean: the value to ADD to the sensor's readings (design.md, summary.json);
///   pass = rmse <= nominal accuracy (the sensor as installed, before any correction); false
///   when n = 0, since no evidence is no pass. After the correction, what remains is std.
/// Table 2 is the same statistics (mean, std, min, max) of the GNSS attitude's own per-epoch
/// standard deviations, over every GNSS epoch fed, whether or not the sensor covered it.
/// Statistics of no values are NaN, with n = 0.

#include <cstddef>
#include <iterator>
#include <limits>
#include <optional>
#include <span>

#include "attcal/attitude/conventions.hpp"
#include "attcal/attitude/epoch_attitude.hpp"
#include "attcal/calibration/alignment.hpp"
#include "attcal/calibration/gnss_series.hpp"
#include "attcal/calibration/statistics.hpp"
#include "attcal/core/angle.hpp"
#include "attcal/time/time.hpp"

namespace attcal::calibration {

/// Statistics of one angle's values (radians); NaN fields when n = 0.
struct AngleStatistics {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  std::size_t n = 0;
  double mean = kNaN;
  double std = kNaN;  ///< population standard deviation (divisor n)
  double min = kNaN;
  double max = kNaN;
  double rmse = kNaN;  ///< sqrt(mean^2 + std^2), the root mean square of the values
};

/// The statistics of a running accumulator, field by field.
AngleStatistics angle_statistics(const RunningStatistics& s);

/// One angle's row of Table 3, with its verdict.
struct AngleComparison {
  AngleStatistics difference;  ///< of sensor - GNSS (radians)
  double correction_rad = AngleStatistics::kNaN;  ///< -difference.mean: add it to the sensor
  double nominal_rad = AngleStatistics::kNaN;     ///< the manufacturer's accuracy
  bool pass = false;                              ///< difference.rmse <= nominal_rad, n > 0
};

/// The sensor's nominal (manufacturer's) accuracy per angle, radians, > 0. The survey file's
/// sensor.nominal_arcsec.
struct NominalAccuracy {
  double heading_rad = 0.0;
  double pitch_rad = 0.0;
  double roll_rad = 0.0;
};

/// Standard deviations of one epoch's GNSS attitude (radians), NaN where not estimated. The
/// standard deviation of the marine heading is that of the paper's h (heading = -h).
struct AttitudeSigma {
  double heading_rad = AngleStatistics::kNaN;
  double pitch_rad = AngleStatistics::kNaN;
  double roll_rad = AngleStatistics::kNaN;
};

/// One compared epoch, for comparison.csv: both attitudes and their differences (radians,
/// marine convention). A difference is NaN where either angle is absent.
struct EpochDifference {
  Time time;
  attitude::MarineAttitude gnss;
  AlignedSample sensor;
  double heading_rad = AngleStatistics::kNaN;  ///< wrap_(-pi, pi](sensor - GNSS)
  double pitch_rad = AngleStatistics::kNaN;    ///< sensor - GNSS
  double roll_rad = AngleStatistics::kNaN;     ///< sensor - GNSS
};

/// The compared epoch at `time`: the differences sensor - GNSS formed by the rule above (NaN in
/// either attitude carries through to that difference). Inline: a reader of one difference of
/// many epochs (Differences) forms only that one.
inline EpochDifference epoch_difference(const Time& time, const attitude::MarineAttitude& gnss,
                                        const AlignedSample& sensor) {
  EpochDifference e;
  e.time = time;
  e.gnss = gnss;
  e.sensor = sensor;
  e.heading_rad = wrap_pi(sensor.heading_rad - gnss.heading_rad);
  e.pitch_rad = sensor.pitch_rad - gnss.pitch_rad;
  e.roll_rad = sensor.roll_rad - gnss.roll_rad;
  return e;
}

/// A compared epoch as a trial keeps it: its index in the GNSS series it was compared with, and
/// the sensor aligned there. 32 bytes against EpochDifference's 88: the rest is the series'.
struct ComparedEpoch {
  std::size_t epoch = 0;
  AlignedSample sensor;
};

/// The compared epochs of a series read as EpochDifferences, each formed when asked
/// (epoch_difference): a view of the series and of the compared epochs, which must outlive it.
class Differences {
 public:
  /// Reads compared epochs one at a time, by value.
  class Iterator {
   public:
    using value_type = EpochDifference;
    using difference_type = std::ptrdiff_t;
    Iterator() = default;
    Iterator(const Differences* view, std::size_t i) : view_(view), i_(i) {}
    EpochDifference operator*() const { return (*view_)[i_]; }
    Iterator& operator++() {
      ++i_;
      return *this;
    }
    Iterator operator++(int) {
      Iterator was = *this;
      ++i_;
      return was;
    }
    bool operator==(const Iterator& other) const { return i_ == other.i_; }

   private:
    const Differences* view_ = nullptr;
    std::size_t i_ = 0;
  };

  Differences() = default;
  /// Every compared epoch's `epoch` indexes the epochs' times and GNSS attitudes.
  Differences(std::span<const Time> time, std::span<const attitude::MarineAttitude> gnss,
              std::span<const ComparedEpoch> compared)
      : time_(time), gnss_(gnss), compared_(compared) {}
  /// The same over a series.
  Differences(const GnssSeries& series, std::span<const ComparedEpoch> compared)
      : Differences(series.time, series.attitude, compared) {}

  std::size_t size() const { return compared_.size(); }
  bool empty() const { return compared_.empty(); }
  EpochDifference operator[](std::size_t i) const {
    const ComparedEpoch& c = compared_[i];
    return epoch_difference(time_[c.epoch], gnss_[c.epoch], c.sensor);
  }
  EpochDifference front() const { return (*this)[0]; }
  EpochDifference back() const { return (*this)[size() - 1]; }
  /// The time of compared epoch i, without forming the rest.
  const Time& time(std::size_t i) const { return time_[compared_[i].epoch]; }
  Iterator begin() const { return {this, 0}; }
  Iterator end() const { return {this, size()}; }

 private:
  std::span<const Time> time_;
  std::span<const attitude::MarineAttitude> gnss_;
  std::span<const ComparedEpoch> compared_;
};

/// Tables 2 and 3 of one trial.
struct Comparison {
  AngleComparison heading, pitch, roll;
  AngleStatistics gnss_sigma_heading, gnss_sigma_pitch, gnss_sigma_roll;
};

/// Streaming comparison: fed once per GNSS epoch, in any order; statistics in one pass, in
/// constant memory (the compared epochs are the caller's to keep, as ComparedEpoch).
class ComparisonAccumulator {
 public:
  /// Throws InputError unless every nominal accuracy is positive and finite.
  explicit ComparisonAccumulator(const NominalAccuracy& nominal);

  /// Adds one GNSS epoch: its attitude (marine, radians), its standard deviations, and the
  /// sensor aligned to it (nullopt where the sensor did not cover the epoch: the epoch then
  /// counts for Table 2 only). An angle enters Table 3 where both attitudes have it.
  void add(const attitude::MarineAttitude& gnss, const AttitudeSigma& sigma, const std::optional<AlignedSample>& sensor);
  /// The same for a solved epoch of the attitude solution: its attitude and the standard
  /// deviations of its covariance (EpochAttitude::sd_rad()).
  void add(const attitude::EpochAttitude& epoch, const std::optional<AlignedSample>& sensor);

  /// Tables 2 and 3 over everything added so far.
  Comparison result() const;

 private:
  NominalAccuracy nominal_;
  RunningStatistics d_heading_, d_pitch_, d_roll_;
  RunningStatistics sigma_heading_, sigma_pitch_, sigma_roll_;
};

}  // namespace attcal::calibration
