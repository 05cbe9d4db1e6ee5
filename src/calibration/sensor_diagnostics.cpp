// SPDX-License-Identifier: MIT
#include "attcal/calibration/sensor_diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "attcal/calibration/autocorrelation.hpp"
#include "parallel_ranges.hpp"

namespace attcal::calibration {
namespace {

// The differences sensor - GNSS at the configured latency, one column per angle (heading,
// pitch, roll; radians, NaN where absent or not aligned): aligned_differences' values, in the
// form the truncation lags read.
struct DifferenceColumns {
  std::vector<double> angle[3];
  Eigen::Vector3d at(std::size_t k) const { return {angle[0][k], angle[1][k], angle[2][k]}; }
};

DifferenceColumns differences_at(const GnssSeries& series, const SampleStore& sensor, const AlignOptions& options) {
  DifferenceColumns d;
  for (std::vector<double>& c : d.angle) c.assign(series.size(), std::numeric_limits<double>::quiet_NaN());
  SampleWalk walk(sensor, options);
  for (std::size_t k = 0; k < series.size(); ++k) {
    if (const std::optional<AlignedSample> s = walk.at(series.time[k])) {
      const Eigen::Vector3d e = attitude_difference(*s, series.attitude[k]);
      for (int a = 0; a < 3; ++a) d.angle[a][k] = e[a];
    }
  }
  return d;
}

// Systematic standard deviation of each angle's mean difference (SensitivityMean::systematic_sd).
Eigen::Vector3d systematic_sd(const SurveyPropagation& survey, const DifferenceColumns& difference) {
  Eigen::Vector3d sd;
  if (survey.mean) {
    for (int a = 0; a < 3; ++a) sd[a] = survey.mean->systematic_sd(a, survey.sigma_m);
    return sd;
  }
  SensitivityMean mean;
  const Eigen::MatrixXd unknown;
  const std::size_t n = difference.angle[0].size();
  for (std::size_t k = 0; k < n; ++k) mean.add(k < survey.sensitivity.size() ? survey.sensitivity[k] : unknown, difference.at(k));
  for (int a = 0; a < 3; ++a) sd[a] = mean.systematic_sd(a, survey.sigma_m);
  return sd;
}

// The correction uncertainty of each angle from the differences at the configured latency (its
// columns consumed); `has_systematic` says whether the systematic part was propagated for every
// angle.
CorrectionUncertainty uncertainty_at(DifferenceColumns at_configured, std::span<const std::int64_t> grid_index,
                                     const SurveyPropagation* survey, bool& has_systematic) {
  CorrectionUncertainty out;
  AngleUncertainty* rows[3] = {&out.heading, &out.pitch, &out.roll};
  const Eigen::Vector3d sys = survey ? systematic_sd(*survey, at_configured) : Eigen::Vector3d::Constant(AngleUncertainty::kNaN);
  // The three angles are independent: one thread each where there are threads. An angle present
  // at every epoch is read in place; otherwise its values move to the front of its column, with
  // their grid indices beside them.
  bool systematic_known[3] = {true, true, true};
  detail::parallel_ranges(3, [&](std::size_t begin, std::size_t end) {
    for (int a = static_cast<int>(begin); a < static_cast<int>(end); ++a) {
      std::vector<double>& d = at_configured.angle[a];
      std::span<const std::int64_t> index = grid_index;
      std::vector<std::int64_t> present;
      const auto kept =
          static_cast<std::size_t>(std::count_if(d.begin(), d.end(), [](double v) { return !std::isnan(v); }));
      if (kept < d.size()) {
        present.reserve(kept);
        for (std::size_t k = 0; k < d.size(); ++k) {
          if (std::isnan(d[k])) continue;
          d[present.size()] = d[k];
          present.push_back(grid_index[k]);
        }
        d.resize(kept);
        index = present;
      }
      systematic_known[a] = !(survey && std::isnan(sys[a]) && !d.empty());
      *rows[a] = correction_uncertainty(d, index, sys[a]);
      std::vector<double>().swap(d);
    }
  }, 1);
  has_systematic = survey != nullptr;
  for (const bool known : systematic_known) has_systematic = has_systematic && known;
  return out;
}

}  // namespace

void SensitivityMean::add(const Eigen::MatrixXd& j, const Eigen::Vector3d& difference) {
  if (j.size() != 0) {
    if (sum_.size() == 0) sum_.setZero(3, j.cols());
    if (!difference.hasNaN()) {  // every angle's row at once, the common case (an unknown one stays unknown)
      sum_ += j;
      for (std::size_t& n : n_) ++n;
      return;
    }
  }
  for (int a = 0; a < 3; ++a) {
    if (std::isnan(difference[a]) || unknown_[a]) continue;
    if (j.size() == 0) {
      unknown_[a] = true;
      continue;
    }
    sum_.row(a) += j.row(a);
    ++n_[a];
  }
}

// sigma |Jbar_a|, Jbar_a the mean of the rows over the epochs where that difference is present.
double SensitivityMean::systematic_sd(int a, double sigma_m) const {
  if (unknown_[a] || n_[a] == 0) return AngleUncertainty::kNaN;
  return sigma_m * (sum_.row(a) / static_cast<double>(n_[a])).norm();
}

SensorDiagnostics diagnose_sensor(const GnssSeries& series, SampleStore sensor, const AlignOptions& configured,
                                  const SurveyPropagation* survey, const std::function<void()>& before_misalignment) {
  SensorDiagnostics out;
  out.latency = estimate_latency(series, sensor, configured);
  const TimeGrid grid = time_grid(series.time);  // after the latency, which forms its own
  out.uncertainty = uncertainty_at(differences_at(series, sensor, configured), grid.index, survey, out.has_systematic);

  if (before_misalignment) before_misalignment();
  AlignOptions corrected = configured;
  if (out.latency.ok) corrected.latency_s += out.latency.estimate_s;
  // The misalignment needs the sensor at the epochs alone, not the differences: aligned as it
  // asks, walking the samples once; after the last epoch they are not needed (the window reads
  // nothing more).
  SampleWalk walk(sensor, corrected);
  out.misalignment = estimate_misalignment(series.attitude, [&](std::size_t k) {
    const std::optional<AlignedSample> a = walk.at(series.time[k]);
    if (k + 1 == series.size()) sensor = SampleStore();
    return a;
  }, grid.index);
  return out;
}

}  // namespace attcal::calibration
