// SPDX-License-Identifier: MIT
#include "attcal/calibration/gnss_series.hpp"

#include <algorithm>
#include <limits>

#include "attcal/core/angle.hpp"

namespace attcal::calibration {

Eigen::Vector3d attitude_difference(const AlignedSample& s, const attitude::MarineAttitude& g) {
  // NaN in either attitude carries through to that difference.
  return {wrap_pi(s.heading_rad - g.heading_rad), s.pitch_rad - g.pitch_rad, s.roll_rad - g.roll_rad};
}

AlignedSeries align_series(const GnssSeries& series, std::span<const SensorAngles> sensor, const AlignOptions& options) {
  AlignedSeries out;
  out.sensor = aligned_at(series.time, sensor, options);
  out.difference.assign(series.size(), Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
  for (std::size_t k = 0; k < series.size(); ++k) {
    if (out.sensor[k]) out.difference[k] = attitude_difference(*out.sensor[k], series.attitude[k]);
  }
  return out;
}

std::vector<std::optional<Eigen::Vector3d>> attitude_rates(const GnssSeries& series) {
  const std::size_t n = series.size();
  std::vector<std::optional<Eigen::Vector3d>> rates(n);
  if (n < 3) return rates;
  std::vector<std::int64_t> steps;
  for (std::size_t k = 1; k < n; ++k) steps.push_back(series.time[k].ns() - series.time[k - 1].ns());
  std::vector<std::int64_t> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double limit_ns = 1.5 * static_cast<double>(sorted[sorted.size() / 2]);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    const std::int64_t before = steps[k - 1], after = steps[k];
    if (before <= 0 || after <= 0 || static_cast<double>(before) > limit_ns || static_cast<double>(after) > limit_ns) {
      continue;
    }
    const double dt = static_cast<double>(before + after) * 1e-9;
    const attitude::MarineAttitude& a = series.attitude[k - 1];
    const attitude::MarineAttitude& b = series.attitude[k + 1];
    rates[k] = Eigen::Vector3d(wrap_pi(b.heading_rad - a.heading_rad) / dt, (b.pitch_rad - a.pitch_rad) / dt,
                               (b.roll_rad - a.roll_rad) / dt);
  }
  return rates;
}

}  // namespace attcal::calibration
