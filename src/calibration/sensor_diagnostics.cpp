// SPDX-License-Identifier: MIT
#include "attcal/calibration/sensor_diagnostics.hpp"

#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "attcal/calibration/autocorrelation.hpp"
#include "parallel_ranges.hpp"

namespace attcal::calibration {
namespace {

// Systematic standard deviation of angle a's mean difference (SensitivityMean::systematic_sd).
double systematic_sd(const SurveyPropagation& survey, std::span<const Eigen::Vector3d> difference, int a) {
  if (survey.mean) return survey.mean->systematic_sd(a, survey.sigma_m);
  SensitivityMean mean;
  const Eigen::MatrixXd unknown;
  for (std::size_t k = 0; k < difference.size(); ++k) {
    mean.add(k < survey.sensitivity.size() ? survey.sensitivity[k] : unknown, difference[k]);
  }
  return mean.systematic_sd(a, survey.sigma_m);
}

// The correction uncertainty of each angle from the differences at the configured latency;
// `has_systematic` says whether the systematic part was propagated for every angle.
CorrectionUncertainty uncertainty_at(const GnssSeries& series, std::span<const Eigen::Vector3d> at_configured,
                                     std::span<const std::int64_t> grid_index, const SurveyPropagation* survey,
                                     bool& has_systematic) {
  CorrectionUncertainty out;
  AngleUncertainty* rows[3] = {&out.heading, &out.pitch, &out.roll};
  // The three angles are independent: one thread each where there are threads.
  bool systematic_known[3] = {true, true, true};
  detail::parallel_ranges(3, [&](std::size_t begin, std::size_t end) {
    for (int a = static_cast<int>(begin); a < static_cast<int>(end); ++a) {
      std::vector<double> d;
      std::vector<std::int64_t> index;
      d.reserve(series.size());  // at most one per epoch: never grown by doubling
      index.reserve(series.size());
      for (std::size_t k = 0; k < series.size(); ++k) {
        if (std::isnan(at_configured[k][a])) continue;
        d.push_back(at_configured[k][a]);
        index.push_back(grid_index[k]);
      }
      const double sys = survey ? systematic_sd(*survey, at_configured, a) : AngleUncertainty::kNaN;
      systematic_known[a] = !(survey && std::isnan(sys) && !d.empty());
      *rows[a] = correction_uncertainty(d, index, sys);
    }
  }, 1);
  has_systematic = survey != nullptr;
  for (const bool known : systematic_known) has_systematic = has_systematic && known;
  return out;
}

}  // namespace

void SensitivityMean::add(const Eigen::MatrixXd& j, const Eigen::Vector3d& difference) {
  for (int a = 0; a < 3; ++a) {
    if (std::isnan(difference[a]) || unknown_[a]) continue;
    if (j.size() == 0) {
      unknown_[a] = true;
      continue;
    }
    if (n_[a] == 0) sum_[a] = Eigen::RowVectorXd::Zero(j.cols());
    sum_[a] += j.row(a);
    ++n_[a];
  }
}

// sigma |Jbar_a|, Jbar_a the mean of the rows over the epochs where that difference is present.
double SensitivityMean::systematic_sd(int a, double sigma_m) const {
  if (unknown_[a] || n_[a] == 0) return AngleUncertainty::kNaN;
  return sigma_m * (sum_[a] / static_cast<double>(n_[a])).norm();
}

SensorDiagnostics diagnose_sensor(const GnssSeries& series, SampleStore sensor,
                                  const AlignOptions& configured, const SurveyPropagation* survey) {
  SensorDiagnostics out;
  out.latency = estimate_latency(series, sensor, configured);
  const TimeGrid grid = time_grid(series.time);  // after the latency, which forms its own
  out.uncertainty = uncertainty_at(series, aligned_differences(series, sensor, configured), grid.index, survey,
                                   out.has_systematic);

  AlignOptions corrected = configured;
  if (out.latency.ok) corrected.latency_s += out.latency.estimate_s;
  // The misalignment needs the sensor at the epochs alone, not the differences: aligned as it
  // asks, walking the samples once; after the last epoch they are not needed (the window reads
  // nothing more).
  SampleWindow window(sensor);
  AlignmentCursor cursor(window, corrected);
  out.misalignment = estimate_misalignment(series.attitude, [&](std::size_t k) {
    const std::optional<AlignedSample> a = cursor.at(series.time[k]);
    window.release_before(cursor.first_needed());
    if (k + 1 == series.size()) sensor = SampleStore();
    return a;
  }, grid.index);
  return out;
}

}  // namespace attcal::calibration
