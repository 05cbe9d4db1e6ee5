// SPDX-License-Identifier: MIT
#include "attcal/calibration/statistics.hpp"

#include <cassert>
#include <cmath>

namespace attcal::calibration {

void RunningStatistics::add(double x) {
  assert(!std::isnan(x) && "NaN fed to running statistics: filter absent values first");
  ++n_;
  if (n_ == 1) {
    shift_ = x;
    min_ = x;
    max_ = x;
  }
  const double y = x - shift_;
  const double d = y - shifted_mean_;
  shifted_mean_ += d / static_cast<double>(n_);
  m2_ += d * (y - shifted_mean_);
  if (n_ > 1) {
    if (x < min_) min_ = x;
    if (x > max_) max_ = x;
  }
}

double RunningStatistics::mean() const { return n_ == 0 ? kNaN : shift_ + shifted_mean_; }

double RunningStatistics::variance() const { return n_ == 0 ? kNaN : m2_ / static_cast<double>(n_); }

double RunningStatistics::standard_deviation() const { return std::sqrt(variance()); }

double RunningStatistics::min() const { return min_; }

double RunningStatistics::max() const { return max_; }

double RunningStatistics::rms() const { return std::hypot(mean(), standard_deviation()); }

}  // namespace attcal::calibration
