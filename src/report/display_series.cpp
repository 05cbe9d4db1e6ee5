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

// The fill of series already whole.
ColumnFill whole(const std::vector<std::vector<double>>& y) {
  return [&y](std::size_t s, std::span<double> column) {
    assert(y[s].size() == column.size());
    std::copy(y[s].begin(), y[s].end(), column.begin());
  };
}

}  // namespace

DisplaySeries reduce_for_display(std::span<const double> x, std::size_t series, const ColumnFill& fill,
                                 std::size_t buckets) {
  assert(buckets >= 1);
  const std::vector<Group> groups = bucket_groups(x, buckets);
  // Per series, the values each group is drawn with: its minimum and maximum in the order they
  // occurred (a group of one epoch: its value, twice).
  std::vector<std::vector<double>> first(series, std::vector<double>(groups.size())), second = first;
  std::vector<double> y(x.size());
  for (std::size_t s = 0; s < series; ++s) {
    fill(s, y);
    for (std::size_t k = 0; k < groups.size(); ++k) {
      const Group& g = groups[k];
      std::size_t lo = g.last + 1, hi = g.last + 1;  // indices of the minimum and maximum
      for (std::size_t i = g.first; i <= g.last; ++i) {
        const double v = y[i];
        if (std::isnan(v)) continue;
        if (lo > g.last || v < y[lo]) lo = i;
        if (hi > g.last || v > y[hi]) hi = i;
      }
      if (g.first == g.last) {
        first[s][k] = second[s][k] = y[g.first];
      } else if (lo > g.last) {
        first[s][k] = second[s][k] = kNaN;
      } else {
        first[s][k] = y[std::min(lo, hi)];
        second[s][k] = y[std::max(lo, hi)];
      }
    }
  }

  DisplaySeries out;
  out.epochs = x.size();
  out.reduced = x.size() > buckets;
  out.y.resize(series);
  const double gap = 2.5 * median_step(x);
  const std::vector<double> breaks(series, kNaN);
  std::vector<double> values(series);
  const auto point = [&](double at, const std::vector<std::vector<double>>& v, std::size_t k) {
    for (std::size_t s = 0; s < series; ++s) values[s] = v[s][k];
    append(out, at, values);
  };
  for (std::size_t k = 0; k < groups.size(); ++k) {
    const Group& g = groups[k];
    if (k > 0 && x[g.first] - x[groups[k - 1].last] > gap) append(out, 0.5 * (x[g.first] + x[groups[k - 1].last]), breaks);
    point(x[g.first], first, k);
    if (g.first != g.last) point(x[g.last], second, k);
  }
  return out;
}

DisplaySeries reduce_for_display(std::span<const double> x, const std::vector<std::vector<double>>& y,
                                 std::size_t buckets) {
  return reduce_for_display(x, y.size(), whole(y), buckets);
}

DisplaySeries mean_per_bucket(std::span<const double> x, std::size_t series, const ColumnFill& fill,
                              std::size_t buckets) {
  assert(buckets >= 1);
  const std::vector<Group> groups = bucket_groups(x, buckets);
  std::vector<std::vector<double>> means(series, std::vector<double>(groups.size()));
  std::vector<double> y(x.size());
  for (std::size_t s = 0; s < series; ++s) {
    fill(s, y);
    for (std::size_t k = 0; k < groups.size(); ++k) {
      double sum = 0.0;
      std::size_t n = 0;
      for (std::size_t i = groups[k].first; i <= groups[k].last; ++i) {
        if (!std::isnan(y[i])) {
          sum += y[i];
          ++n;
        }
      }
      means[s][k] = n > 0 ? sum / static_cast<double>(n) : kNaN;
    }
  }
  DisplaySeries out;
  out.epochs = x.size();
  out.reduced = x.size() > buckets;
  out.y.resize(series);
  std::vector<double> values(series);
  for (std::size_t k = 0; k < groups.size(); ++k) {
    double sx = 0.0;
    for (std::size_t i = groups[k].first; i <= groups[k].last; ++i) sx += x[i];
    for (std::size_t s = 0; s < series; ++s) values[s] = means[s][k];
    append(out, sx / static_cast<double>(groups[k].last - groups[k].first + 1), values);
  }
  return out;
}

DisplaySeries mean_per_bucket(std::span<const double> x, const std::vector<std::vector<double>>& y,
                              std::size_t buckets) {
  return mean_per_bucket(x, y.size(), whole(y), buckets);
}

}  // namespace attcal::report
