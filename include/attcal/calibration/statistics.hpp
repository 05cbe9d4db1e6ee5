// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Running statistics of a stream of values: count, mean, variance, extremes and root mean
/// square, in one pass with memory independent of the number of values.
///
/// Algorithm: Welford's update (B. P. Welford, "Note on a method for calculating corrected sums
/// of squares and products", Technometrics 4(3), 1962), as analysed by Chan, Golub and LeVeque
/// ("Algorithms for computing the sample variance", The American Statistician 37(3), 1983):
///     d = x - mean_{k-1},  mean_k = mean_{k-1} + d / k,  M2_k = M2_{k-1} + d (x - mean_k),
/// where M2 is the sum of squared deviations from the mean. Unlike the textbook sum-of-squares
/// formula it does not cancel catastrophically when the mean is large against the spread. The
/// update runs on the values shifted by the first one, y = x - x_1 (exact when x is within a
/// factor 2 of x_1, Sterbenz's lemma), so that its rounding acts on the spread of the values
/// rather than on the size of their mean: on 1e6 values of mean 1e4 the mean and variance
/// keep a relative error below 1e-12 even when the spread is 1e-6 of the mean.
///
/// Which variance: the POPULATION variance M2 / n (divisor n, not n - 1). With it
///     rms^2 = mean^2 + variance
/// holds exactly (it is an algebraic identity for the divisor n), which is the relation the
/// paper's Table 3 uses between mean, standard deviation and RMSE (method.md, item 4).

#include <cstddef>
#include <limits>

namespace attcal::calibration {

class RunningStatistics {
 public:
  /// Adds one value (any unit; the statistics are in the same unit). Must not be NaN.
  void add(double x);

  /// Number of values added.
  std::size_t count() const { return n_; }
  /// Arithmetic mean; NaN when no value was added.
  double mean() const;
  /// Population variance M2 / n (unit squared); NaN when no value was added.
  double variance() const;
  /// Population standard deviation, sqrt(variance()); NaN when no value was added.
  double standard_deviation() const;
  /// Smallest and largest value; NaN when no value was added.
  double min() const;
  double max() const;
  /// Root mean square sqrt(sum x^2 / n), computed as sqrt(mean^2 + variance) from the
  /// accumulated mean and M2 (no separate sum of squares to lose precision); NaN when empty.
  double rms() const;

 private:
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

  std::size_t n_ = 0;
  double shift_ = 0.0;         // the first value
  double shifted_mean_ = 0.0;  // mean of x - shift_
  double m2_ = 0.0;            // sum of squared deviations from the mean
  double min_ = kNaN;
  double max_ = kNaN;
};

}  // namespace attcal::calibration
