// SPDX-License-Identifier: MIT
#include "attcal/report/histogram.hpp"

#include <algorithm>
#include <cmath>

namespace attcal::report {
namespace {

// Quantile q of sorted values, type 7: linear between order statistics at (n - 1) q.
double quantile(const std::vector<double>& sorted, double q) {
  const double h = static_cast<double>(sorted.size() - 1) * q;
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (h - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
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
  std::sort(v.begin(), v.end());
  const double lo = v.front(), hi = v.back();
  const double n = static_cast<double>(v.size());
  const double iqr = quantile(v, 0.75) - quantile(v, 0.25);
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
  // Sorted values: walk the bins once; a value on an inner edge opens the next bin.
  std::size_t k = 0;
  for (double x : v) {
    while (k + 1 < bins && x >= h.edges[k + 1]) ++k;
    ++h.counts[k];
  }
  return h;
}

}  // namespace attcal::report
