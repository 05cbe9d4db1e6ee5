// SPDX-License-Identifier: MIT
#include "attcal/calibration/gnss_series.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>

#include "attcal/core/angle.hpp"

namespace attcal::calibration {

Eigen::Vector3d attitude_difference(const AlignedSample& s, const attitude::MarineAttitude& g) {
  // NaN in either attitude carries through to that difference.
  return {wrap_pi(s.heading_rad - g.heading_rad), s.pitch_rad - g.pitch_rad, s.roll_rad - g.roll_rad};
}

std::vector<Eigen::Vector3d> aligned_differences(const GnssSeries& series, const SampleStore& sensor,
                                                 const AlignOptions& options) {
  SampleWalk walk(sensor, options);
  std::vector<Eigen::Vector3d> out(series.size(), Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN()));
  for (std::size_t k = 0; k < series.size(); ++k) {
    if (const std::optional<AlignedSample> s = walk.at(series.time[k])) out[k] = attitude_difference(*s, series.attitude[k]);
  }
  return out;
}

double rate_spacing_limit_ns(const GnssSeries& series) {
  const std::size_t n = series.size();
  if (n < 3) return std::numeric_limits<double>::quiet_NaN();
  std::vector<std::int64_t> steps;
  steps.reserve(n - 1);
  for (std::size_t k = 1; k < n; ++k) steps.push_back(series.time[k].ns() - series.time[k - 1].ns());
  std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2), steps.end());
  return 1.5 * static_cast<double>(steps[steps.size() / 2]);
}

std::optional<Eigen::Vector3d> attitude_rate(const GnssSeries& series, std::size_t k, double limit_ns) {
  if (k == 0 || k + 1 >= series.size()) return std::nullopt;
  const std::int64_t before = series.time[k].ns() - series.time[k - 1].ns();
  const std::int64_t after = series.time[k + 1].ns() - series.time[k].ns();
  // (A NaN limit fails every comparison below: no rate.)
  if (before <= 0 || after <= 0 || !(static_cast<double>(before) <= limit_ns) || !(static_cast<double>(after) <= limit_ns)) {
    return std::nullopt;
  }
  const double dt = static_cast<double>(before + after) * 1e-9;
  const attitude::MarineAttitude& a = series.attitude[k - 1];
  const attitude::MarineAttitude& b = series.attitude[k + 1];
  return Eigen::Vector3d(wrap_pi(b.heading_rad - a.heading_rad) / dt, (b.pitch_rad - a.pitch_rad) / dt,
                         (b.roll_rad - a.roll_rad) / dt);
}

}  // namespace attcal::calibration
