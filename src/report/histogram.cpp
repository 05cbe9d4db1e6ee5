// SPDX-License-Identifier: MIT
#include "attcal/report/histogram.hpp"

#include <algorithm>
#include <cmath>

namespace attcal::report {
namespace {

// Quantile q of the values, type 7: linear between the order statistics at (n - 1) q, found by
// selection (the values are reordered).
double quantile(std::vector<double>& v, double q) {
  const double h = static_cast<double>(v.size() - 1) * q;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const auto at = v.begin() + static_cast<std::ptrdiff_t>(lo);
  std::nth_element(v.begin(), at, v.end());
  const double below = *at;
  const double above = lo + 1 < v.size() ? *std::min_element(at + 1, v.end()) : below;
  return below + (h - static_cast<double>(lo)) * (above - below);
}

}  // namespace

Histogram histogram(std::span<const double> values) {
  std::vector<double> v;
  v.reserve(values.size());
  for (double x : values) {
    if (!std::isnan(x)) v.push_back(x);
  }
  Histogram h;
  if (v.empty()) return h;
  const auto [min_it, max_it] = std::minmax_element(v.begin(), v.end());
  const double lo = *min_it, hi = *max_it;
  const double n = static_cast<double>(v.size());
  const double q1 = quantile(v, 0.25);
  const double iqr = quantile(v, 0.75) - q1;
  std::size_t bins = 1;
  if (hi > lo) {
    const double width = 2.0 * iqr * std::cbrt(1.0 / n);
    const double wanted = width > 0.0 ? std::ceil((hi - lo) / width) : std::ceil(std::log2(n)) + 1.0;
    bins = static_cast<std::size_t>(std::clamp(wanted, 1.0, static_cast<double>(kMaxHistogramBins)));
  }
  h.edges.resize(bins + 1);
  for (std::size_t k = 0; k <= bins; ++k) {
    h.edges[k] = lo + (hi - lo) * static_cast<double>(k) / static_cast<double>(bins);
  }
  h.edges.back() = hi;
  h.counts.assign(bins, 0);
  // Bin k holds edges[k] <= x < edges[k + 1] (the last also hi): the index from the value's
  // place in [lo, hi], then moved to the bin whose edges (rounded as above) hold it.
  const double per_unit = hi > lo ? static_cast<double>(bins) / (hi - lo) : 0.0;
  for (double x : v) {
    auto k = static_cast<std::size_t>(std::clamp((x - lo) * per_unit, 0.0, static_cast<double>(bins - 1)));
    while (k > 0 && x < h.edges[k]) --k;
    while (k + 1 < bins && x >= h.edges[k + 1]) ++k;
    ++h.counts[k];
  }
  return h;
}

}  // namespace attcal::report
