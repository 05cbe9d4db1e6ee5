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
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "attcal/attitude/conventions.hpp"
#include "attcal/attitude/epoch_attitude.hpp"
#include "attcal/calibration/alignment.hpp"
#include "attcal/calibration/statistics.hpp"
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

/// Tables 2 and 3 of one trial.
struct Comparison {
  AngleComparison heading, pitch, roll;
  AngleStatistics gnss_sigma_heading, gnss_sigma_pitch, gnss_sigma_roll;
};

/// Streaming comparison: fed once per GNSS epoch, in any order; memory grows with the number of
/// compared epochs (their differences are kept for comparison.csv), statistics in one pass.
class ComparisonAccumulator {
 public:
  /// Throws InputError unless every nominal accuracy is positive and finite.
  explicit ComparisonAccumulator(const NominalAccuracy& nominal);

  /// Adds one GNSS epoch: its time, its attitude (marine, radians), its standard deviations,
  /// and the sensor aligned to it (nullopt where the sensor did not cover the epoch: the epoch
  /// then counts for Table 2 only). An angle enters Table 3 where both attitudes have it.
  void add(const Time& time, const attitude::MarineAttitude& gnss, const AttitudeSigma& sigma,
           const std::optional<AlignedSample>& sensor);
  /// The same for a solved epoch of the attitude solution: its attitude and the standard
  /// deviations of its covariance (EpochAttitude::sd_rad()).
  void add(const attitude::EpochAttitude& epoch, const std::optional<AlignedSample>& sensor);

  /// The compared epochs, in the order added (those with a sensor sample).
  const std::vector<EpochDifference>& differences() const { return differences_; }
  /// The same, moved out (the statistics stay).
  std::vector<EpochDifference> take_differences() { return std::move(differences_); }
  /// Room for `epochs` compared epochs.
  void reserve(std::size_t epochs) { differences_.reserve(epochs); }

  /// Tables 2 and 3 over everything added so far.
  Comparison result() const;

 private:
  NominalAccuracy nominal_;
  RunningStatistics d_heading_, d_pitch_, d_roll_;
  RunningStatistics sigma_heading_, sigma_pitch_, sigma_roll_;
  std::vector<EpochDifference> differences_;
};

}  // namespace attcal::calibration
