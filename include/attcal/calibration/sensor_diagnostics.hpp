// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The diagnostics beyond the paper's Table 3, run together on one trial:
///   latency (latency.hpp) at the configured latency;
///   mounting misalignment (misalignment.hpp) on the sensor re-aligned at the configured latency
///     plus the estimated one (when the estimate is ok), so that the lag's -tau * rate terms do
///     not sit in its residuals;
///   correction uncertainty (correction_uncertainty.hpp) of Table 3's corrections, i.e. of the
///     differences at the configured latency, exactly the ones comparison.hpp averages.

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "attcal/calibration/alignment.hpp"
#include "attcal/calibration/correction_uncertainty.hpp"
#include "attcal/calibration/gnss_series.hpp"
#include "attcal/calibration/latency.hpp"
#include "attcal/calibration/misalignment.hpp"

namespace attcal::calibration {

/// The mean sensitivity of each angle's compared epochs, Jbar_a = mean over the epochs where
/// angle a's difference is present of row a of J_k, formed epoch by epoch (in series order) so
/// that a caller streaming the series need not keep every J_k.
class SensitivityMean {
 public:
  /// Adds epoch k: J_k (empty where unknown) and its differences sensor - GNSS at the
  /// configured latency (NaN where absent).
  void add(const Eigen::MatrixXd& j, const Eigen::Vector3d& difference);
  /// sigma_m |Jbar_a|: the systematic standard deviation of angle a's mean difference, rad; NaN
  /// where no epoch has the difference or one that has it has no J_k.
  double systematic_sd(int a, double sigma_m) const;

 private:
  Eigen::MatrixXd sum_;  // row a: the sum of the rows a added for angle a
  std::size_t n_[3] = {0, 0, 0};
  bool unknown_[3] = {false, false, false};
};

/// How the survey's BF error reaches each epoch of the series.
struct SurveyPropagation {
  /// Per epoch of the series: J_k (survey_sensitivity) with one column per coordinate of every
  /// antenna but the first (x, y, z of antenna 2, then 3, ...), zero columns for antennas the
  /// epoch did not use; rad/m. An empty matrix where unknown.
  std::vector<Eigen::MatrixXd> sensitivity;
  double sigma_m = 0.0;  ///< survey precision of each BF coordinate (1 sigma), m
  /// Instead of `sensitivity` (left empty): the means already formed over the series with the
  /// differences at the configured latency.
  std::optional<SensitivityMean> mean;
};

struct SensorDiagnostics {
  LatencyEstimate latency;
  MisalignmentEstimate misalignment;
  CorrectionUncertainty uncertainty;
  bool has_systematic = false;  ///< the systematic part was propagated (else it is NaN)
};

/// Runs the three diagnostics. sensor: stamps on the series' scale, in stamp order, released
/// once the last re-alignment has walked them (before the misalignment's iterations, the longest
/// step, so that a trial's largest vectors are not held at once); configured: the survey's
/// latency_s and max_gap_s; survey: nullptr when the propagation is not known;
/// before_misalignment (when given): called once the latency and the uncertainty are done, before
/// the misalignment starts, where a caller running other work beside the diagnostics can wait for
/// it, so that the two do not hold their largest vectors at once.
SensorDiagnostics diagnose_sensor(const GnssSeries& series, SampleStore sensor, const AlignOptions& configured,
                                  const SurveyPropagation* survey, const std::function<void()>& before_misalignment = {});

}  // namespace attcal::calibration
