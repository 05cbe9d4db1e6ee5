// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Histograms of the differences for report.html, from every compared epoch.
///
/// Bin width by the Freedman-Diaconis rule (D. Freedman, P. Diaconis, "On the histogram as a
/// density estimator: L2 theory", Z. Wahrscheinlichkeitstheorie verw. Gebiete 57, 1981):
///     h = 2 IQR n^(-1/3),
/// IQR the interquartile range (quartiles by linear interpolation between order statistics,
/// Hyndman and Fan's type 7). It follows the bulk of the values and ignores the outliers that
/// stretch a range-based rule. The bins tile [min, max] in equal widths, their number
/// ceil((max - min) / h) held to [1, kMaxHistogramBins]; where the IQR is zero (fewer than four
/// distinct values in the middle half) Sturges' ceil(log2 n) + 1 bins are used instead. Bin k is
/// [edge_k, edge_k+1), the last one closed at max, so every value falls in exactly one bin.

#include <cstddef>
#include <span>
#include <vector>

namespace attcal::report {

inline constexpr std::size_t kMaxHistogramBins = 200;

struct Histogram {
  std::vector<double> edges;         ///< bins + 1 increasing edges, the values' unit
  std::vector<std::size_t> counts;   ///< values per bin; they sum to the values given
};

/// The histogram of `values` (NaN skipped); empty (no edges) when no value is left.
Histogram histogram(std::span<const double> values);

}  // namespace attcal::report
