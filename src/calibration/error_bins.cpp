// SPDX-License-Identifier: MIT
#include "attcal/calibration/error_bins.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <map>
#include <stdexcept>
#include <utility>

#include "attcal/calibration/autocorrelation.hpp"
#include "attcal/core/angle.hpp"

namespace attcal::calibration {
namespace {

constexpr double kKnotMps = 1852.0 / 3600.0;  // metres per second in one knot (exact)

/// Bins one variable: value[i] for difference i (not finite where unknown).
BinnedVariable bin_variable(std::string name, std::string unit, double width, bool circular,
                            std::span<const double> value, const Differences& d, std::span<const std::int64_t> grid) {
  BinnedVariable out;
  out.name = std::move(name);
  out.unit = std::move(unit);
  out.width = width;
  const auto bins_per_turn = circular ? static_cast<long long>(std::llround(360.0 / width)) : 0LL;
  const auto bin_of = [&](double v) {
    const long long k = std::llround(v / width);
    return circular ? ((k % bins_per_turn) + bins_per_turn) % bins_per_turn : k;
  };
  // A bin's entry in a map (made where new), the last one found kept: consecutive epochs mostly
  // fall in the same bin.
  const auto entries = [](std::map<long long, std::size_t>& m) {
    return [&m, key = 0LL, entry = static_cast<std::size_t*>(nullptr)](long long k) mutable -> std::size_t& {
      if (entry == nullptr || k != key) {
        entry = &m[k];
        key = k;
      }
      return *entry;
    };
  };
  // The differences of each bin, in order: counted per bin, then placed (a counting sort), one
  // index per difference with a value.
  std::map<long long, std::size_t> first;  // bin -> its count, then where its members begin
  {
    auto count = entries(first);
    for (const double v : value) {
      if (std::isfinite(v)) ++count(bin_of(v));
    }
  }
  std::size_t with_value = 0;
  for (auto& [k, count] : first) with_value += std::exchange(count, with_value);
  out.epochs_without_value = value.size() - with_value;
  std::vector<std::size_t> members(with_value);
  {
    std::map<long long, std::size_t> next = first;
    auto place = entries(next);
    for (std::size_t i = 0; i < value.size(); ++i) {
      if (std::isfinite(value[i])) members[place(bin_of(value[i]))++] = i;
    }
  }
  for (auto at = first.begin(); at != first.end(); ++at) {
    const long long k = at->first;
    const std::size_t end = std::next(at) == first.end() ? with_value : std::next(at)->second;
    const std::span<const std::size_t> idx(members.data() + at->second, end - at->second);
    ErrorBin b;
    b.centre = static_cast<double>(k) * width;
    b.low = b.centre - 0.5 * width;
    if (!circular) b.low = std::max(b.low, 0.0);  // speed and |rates|, |angles| are never negative
    b.high = b.centre + 0.5 * width;
    b.epochs = idx.size();
    if (circular) {
      double s = 0.0, c = 0.0;
      for (std::size_t i : idx) {
        s += std::sin(deg_to_rad(value[i]));
        c += std::cos(deg_to_rad(value[i]));
      }
      double m = rad_to_deg(std::atan2(s, c));
      if (m < 0.0) m += 360.0;
      b.variable_mean = m;
    } else {
      double sum = 0.0;
      for (std::size_t i : idx) sum += value[i];
      b.variable_mean = sum / static_cast<double>(idx.size());
    }
    for (int a = 0; a < 3; ++a) {
      std::vector<double> x;
      std::vector<std::int64_t> g;
      x.reserve(idx.size());  // at most one per member: never grown by doubling
      g.reserve(idx.size());
      for (std::size_t i : idx) {
        const double v = a == 0 ? d[i].heading_rad : a == 1 ? d[i].pitch_rad : d[i].roll_rad;
        if (!std::isfinite(v)) continue;
        x.push_back(v);
        g.push_back(grid[i]);
      }
      (a == 0 ? b.heading : a == 1 ? b.pitch : b.roll) = bin_statistics(x, g);
    }
    out.bins.push_back(b);
  }
  return out;
}

}  // namespace

BinAngleStatistics bin_statistics(std::span<const double> values, std::span<const std::int64_t> index) {
  BinAngleStatistics s;
  s.n = values.size();
  if (values.empty()) return s;
  double mean = 0.0;
  for (double v : values) mean += v;
  mean /= static_cast<double>(values.size());
  double ss = 0.0;
  for (double v : values) ss += (v - mean) * (v - mean);
  s.mean_rad = mean;
  s.std_rad = std::sqrt(ss / static_cast<double>(values.size()));
  if (values.size() < 2) return s;
  s.se_white_rad = s.std_rad / std::sqrt(static_cast<double>(values.size()));
  s.n_eff = effective_sample_size(values, index).n_eff;
  s.se_rad = s.std_rad / std::sqrt(s.n_eff);
  return s;
}

ErrorBins bin_errors(const Differences& differences, const GnssSeries& series,
                     std::span<const double> speed_mps, const ErrorBinOptions& o,
                     std::string speed_source) {
  for (double w : {o.heading_width_deg, o.turn_rate_width_deg_s, o.speed_width_kn, o.roll_width_deg, o.pitch_width_deg}) {
    if (!(w > 0.0) || !std::isfinite(w)) throw std::invalid_argument("bin_errors: bin widths must be positive");
  }
  const double per_turn = 360.0 / o.heading_width_deg;
  if (std::abs(per_turn - std::round(per_turn)) > 1e-9) {
    throw std::invalid_argument("bin_errors: the heading bin width must divide 360");
  }
  if (!speed_mps.empty() && speed_mps.size() != series.size()) {
    throw std::invalid_argument("bin_errors: speed_mps must have one value per epoch of the series");
  }

  // The series epoch of each difference (both in time order), for the rate and the speed; each
  // variable's values formed and binned in turn.
  const std::size_t n = differences.size();
  const std::vector<std::int64_t> grid_index = time_grid(n, [&differences](std::size_t i) { return differences.time(i).ns(); }).index;
  auto of_difference = [&](auto value) {
    std::vector<double> v(n);
    for (std::size_t i = 0; i < n; ++i) v[i] = value(differences[i]);
    return v;
  };
  // at_series(value): value(j) at the series epoch j of each difference, where there is one
  // (NaN where not).
  auto at_series = [&](auto value) {
    std::vector<double> v(n, std::numeric_limits<double>::quiet_NaN());
    std::size_t j = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const Time& t = differences.time(i);
      while (j < series.size() && seconds_between(series.time[j], t) < 0.0) ++j;
      if (j < series.size() && series.time[j] == t) v[i] = value(j);
    }
    return v;
  };

  ErrorBins out;
  out.heading = bin_variable("heading", "deg", o.heading_width_deg, true,
                             of_difference([](const EpochDifference& d) { return rad_to_deg(d.gnss.heading_rad); }),
                             differences, grid_index);
  {
    const double limit_ns = rate_spacing_limit_ns(series);
    out.turn_rate = bin_variable("turn_rate", "deg/s", o.turn_rate_width_deg_s, false,
                                 at_series([&](std::size_t j) {
                                   const std::optional<Eigen::Vector3d> rate = attitude_rate(series, j, limit_ns);
                                   return rate ? std::abs(rad_to_deg((*rate)[0])) : std::numeric_limits<double>::quiet_NaN();
                                 }),
                                 differences, grid_index);
  }
  out.speed = bin_variable("speed", "kn", o.speed_width_kn, false,
                           at_series([&](std::size_t j) {
                             return speed_mps.empty() ? std::numeric_limits<double>::quiet_NaN() : speed_mps[j] / kKnotMps;
                           }),
                           differences, grid_index);
  out.roll = bin_variable("roll", "deg", o.roll_width_deg, false,
                          of_difference([](const EpochDifference& d) { return std::abs(rad_to_deg(d.gnss.roll_rad)); }),
                          differences, grid_index);
  out.pitch = bin_variable("pitch", "deg", o.pitch_width_deg, false,
                           of_difference([](const EpochDifference& d) { return std::abs(rad_to_deg(d.gnss.pitch_rad)); }),
                           differences, grid_index);
  out.speed_source = speed_mps.empty() ? std::string() : std::move(speed_source);
  return out;
}

}  // namespace attcal::calibration
