// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Per-epoch series reduced for drawing in report.html: never for statistics (those come from
/// every epoch, in the calibration module), only so that a long trial's page stays small and
/// draws quickly while every excursion a screen could show stays visible.
///
/// Reduction (min/max per bucket, "M2"): when there are more epochs than `buckets`, the time
/// span [x_first, x_last] is cut into `buckets` equal intervals. Each interval that holds epochs
/// is drawn as two points, at the times of its first and of its last epoch, carrying per series
/// the interval's minimum and maximum in the order they occurred (a series with no value in the
/// interval is NaN at both). A line through the points then covers, in every interval, exactly
/// the range of values the full series takes there: with intervals no wider than a device pixel
/// the drawing is the one the full series would give. With `buckets` or fewer epochs every epoch
/// is kept as it is.
///
/// Gaps: where consecutive kept points (or intervals) are farther apart than 2.5 median epoch
/// spacings, a point of NaN values is inserted between them, so that a chart breaks its line
/// across the gap instead of bridging it.

#include <cstddef>
#include <functional>
#include <span>
#include <vector>

namespace attcal::report {

/// Points across a full-width chart at twice a 1900-pixel screen's density: every bucket at most
/// one device pixel wide.
inline constexpr std::size_t kDisplayBuckets = 4000;

struct DisplaySeries {
  std::vector<double> x;               ///< increasing, the caller's unit (report.html: seconds)
  std::vector<std::vector<double>> y;  ///< per series, one value per x; NaN: no value
  std::size_t epochs = 0;              ///< epochs given
  bool reduced = false;                ///< true when min/max buckets replaced the epochs
};

/// Series given one at a time, so that only one of them is ever whole in memory: fills `column`
/// (as long as x) with the values of series s (NaN: no value).
using ColumnFill = std::function<void(std::size_t s, std::span<double> column)>;

/// Reduces `series` series sampled at x (increasing; NaN: no value) as described above, to at
/// most 2 * buckets points plus gap breaks. buckets >= 1.
DisplaySeries reduce_for_display(std::span<const double> x, std::size_t series, const ColumnFill& fill,
                                 std::size_t buckets = kDisplayBuckets);
/// The same for series already whole (every one as long as x).
DisplaySeries reduce_for_display(std::span<const double> x, const std::vector<std::vector<double>>& y,
                                 std::size_t buckets = kDisplayBuckets);

/// For scatter plots (the track): with more epochs than `buckets`, each interval that holds
/// epochs becomes one point, at the mean x, carrying per series the mean of its values (NaN
/// skipped; NaN when none); with `buckets` or fewer every epoch is kept. No gap breaks.
DisplaySeries mean_per_bucket(std::span<const double> x, std::size_t series, const ColumnFill& fill,
                              std::size_t buckets = kDisplayBuckets);
/// The same for series already whole (every one as long as x).
DisplaySeries mean_per_bucket(std::span<const double> x, const std::vector<std::vector<double>>& y,
                              std::size_t buckets = kDisplayBuckets);

}  // namespace attcal::report
