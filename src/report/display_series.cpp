// SPDX-License-Identifier: MIT
#include "attcal/report/display_series.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace attcal::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Epochs [first, last] of one kept group: a single epoch, or one bucket.
struct Group {
  std::size_t first, last;
};

double median_step(std::span<const double> x) {
  std::vector<double> steps;
  steps.reserve(x.size());
  for (std::size_t i = 1; i < x.size(); ++i) steps.push_back(x[i] - x[i - 1]);
  if (steps.empty()) return 0.0;
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
  return steps[steps.size() / 2];
}

std::vector<Group> bucket_groups(std::span<const double> x, std::size_t buckets) {
  std::vector<Group> groups;
  if (x.size() <= buckets) {
    for (std::size_t i = 0; i < x.size(); ++i) groups.push_back({i, i});
    return groups;
  }
  const double span = x.back() - x.front();
  std::size_t start = 0;
  std::size_t bucket = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double f = span > 0.0 ? (x[i] - x.front()) / span : 0.0;
    const std::size_t b = std::min(buckets - 1, static_cast<std::size_t>(f * static_cast<double>(buckets)));
    if (i > start && b != bucket) {
      groups.push_back({start, i - 1});
      start = i;
    }
    bucket = b;
  }
  groups.push_back({start, x.size() - 1});
  return groups;
}

void append(DisplaySeries& out, double x, std::span<const double> values) {
  out.x.push_back(x);
  for (std::size_t s = 0; s < values.size(); ++s) out.y[s].push_back(values[s]);
}

}  // namespace

DisplaySeries reduce_for_display(std::span<const double> x, const std::vector<std::vector<double>>& y,
                                 std::size_t buckets) {
  assert(buckets >= 1);
  for ([[maybe_unused]] const std::vector<double>& s : y) assert(s.size() == x.size());
  DisplaySeries out;
  out.epochs = x.size();
  out.reduced = x.size() > buckets;
  out.y.resize(y.size());
  const double gap = 2.5 * median_step(x);
  const std::vector<double> breaks(y.size(), kNaN);
  std::vector<double> first(y.size()), second(y.size());
  std::size_t previous_last = 0;
  bool any = false;
  for (const Group& g : bucket_groups(x, buckets)) {
    if (any && x[g.first] - x[previous_last] > gap) append(out, 0.5 * (x[g.first] + x[previous_last]), breaks);
    any = true;
    previous_last = g.last;
    if (g.first == g.last) {
      for (std::size_t s = 0; s < y.size(); ++s) first[s] = y[s][g.first];
      append(out, x[g.first], first);
      continue;
    }
    for (std::size_t s = 0; s < y.size(); ++s) {
      std::size_t lo = g.last + 1, hi = g.last + 1;  // indices of the minimum and maximum
      for (std::size_t i = g.first; i <= g.last; ++i) {
        const double v = y[s][i];
        if (std::isnan(v)) continue;
        if (lo > g.last || v < y[s][lo]) lo = i;
        if (hi > g.last || v > y[s][hi]) hi = i;
      }
      if (lo > g.last) {
        first[s] = second[s] = kNaN;
      } else {
        first[s] = y[s][std::min(lo, hi)];
        second[s] = y[s][std::max(lo, hi)];
      }
    }
    append(out, x[g.first], first);
    append(out, x[g.last], second);
  }
  return out;
}

DisplaySeries mean_per_bucket(std::span<const double> x, const std::vector<std::vector<double>>& y,
                              std::size_t buckets) {
  assert(buckets >= 1);
  DisplaySeries out;
  out.epochs = x.size();
  out.reduced = x.size() > buckets;
  out.y.resize(y.size());
  std::vector<double> means(y.size());
  for (const Group& g : bucket_groups(x, buckets)) {
    double sx = 0.0;
    for (std::size_t i = g.first; i <= g.last; ++i) sx += x[i];
    for (std::size_t s = 0; s < y.size(); ++s) {
      double sum = 0.0;
      std::size_t n = 0;
      for (std::size_t i = g.first; i <= g.last; ++i) {
        if (!std::isnan(y[s][i])) {
          sum += y[s][i];
          ++n;
        }
      }
      means[s] = n > 0 ? sum / static_cast<double>(n) : kNaN;
    }
    append(out, sx / static_cast<double>(g.last - g.first + 1), means);
  }
  return out;
}

}  // namespace attcal::report
