// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The GNSS attitude as a time series (the solved epochs of a trial, in time order) and the
/// attitude sensor aligned to it at a chosen latency: the input every diagnostic beyond the
/// paper's Table 3 works on (latency.hpp, misalignment.hpp, correction_uncertainty.hpp).
///
/// Angles are marine (conventions.hpp), radians; differences sensor - GNSS with the heading
/// wrapped to (-pi, pi], NaN where an angle is absent, exactly as in comparison.hpp.

#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

#include "attcal/attitude/conventions.hpp"
#include "attcal/calibration/alignment.hpp"
#include "attcal/time/time.hpp"

namespace attcal::calibration {

/// Solved GNSS epochs, strictly increasing times on one scale (GPST in a trial).
struct GnssSeries {
  std::vector<Time> time;
  std::vector<attitude::MarineAttitude> attitude;  ///< marine, radians

  std::size_t size() const { return time.size(); }
};

/// sensor - GNSS for one epoch (heading wrapped to (-pi, pi]); NaN where either angle is absent.
Eigen::Vector3d attitude_difference(const AlignedSample& sensor, const attitude::MarineAttitude& gnss);

/// Aligns the sensor (stamps on the series' scale, in stamp order) to the series with `options`
/// (its latency_s is the one tried) and differences it: (heading, pitch, roll) of sensor - GNSS
/// at every epoch of the series, radians, NaN where absent or not aligned. The aligned samples
/// themselves are not kept (aligned_at() gives them). Throws as aligned_at() does.
std::vector<Eigen::Vector3d> aligned_differences(const GnssSeries& series, const SampleStore& sensor,
                                                 const AlignOptions& options);

/// 1.5 times the series' median spacing, ns: the largest spacing to a neighbour across which
/// attitude_rate differences (NaN with fewer than three epochs).
double rate_spacing_limit_ns(const GnssSeries& series);

/// The angular rate of the GNSS attitude at epoch k of the series by central differences (rad/s,
/// marine angles: heading rate clockwise positive):
///     rate_k = (x_{k+1} - x_{k-1}) / (t_{k+1} - t_{k-1}),
/// the heading difference unwrapped (wrapped to (-pi, pi]) so that a turn across north is a
/// small rate. nullopt where either neighbour is missing: the first and last epochs, and every
/// epoch with a spacing to a neighbour above `limit_ns` (rate_spacing_limit_ns(series): a
/// rejected epoch or a gap between them). Formed epoch by epoch, never kept for the whole series.
/// The central difference of a sinusoid of angular frequency w is low by the factor
/// sin(w dt) / (w dt) (dt the spacing): 0.5 % at w dt = 0.17 (a 7.5 s roll period at 5 Hz), 11 %
/// at 1 Hz; latency.hpp iterates so that this error does not bias the estimate.
std::optional<Eigen::Vector3d> attitude_rate(const GnssSeries& series, std::size_t k, double limit_ns);

}  // namespace attcal::calibration
