// SPDX-License-Identifier: MIT
#include "attcal/calibration/comparison.hpp"

#include <cassert>
#include <cmath>

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"

namespace attcal::calibration {
namespace {

void add_if_present(RunningStatistics& s, double x) {
  if (!std::isnan(x)) s.add(x);
}

AngleComparison compare(const RunningStatistics& d, double nominal_rad) {
  AngleComparison c;
  c.difference = angle_statistics(d);
  c.correction_rad = -c.difference.mean;
  c.nominal_rad = nominal_rad;
  c.pass = c.difference.n > 0 && c.difference.rmse <= nominal_rad;
  return c;
}

bool valid_accuracy(double rad) { return std::isfinite(rad) && rad > 0.0; }

}  // namespace

AngleStatistics angle_statistics(const RunningStatistics& s) {
  return {s.count(), s.mean(), s.standard_deviation(), s.min(), s.max(), s.rms()};
}

ComparisonAccumulator::ComparisonAccumulator(const NominalAccuracy& nominal) : nominal_(nominal) {
  if (!valid_accuracy(nominal.heading_rad) || !valid_accuracy(nominal.pitch_rad) ||
      !valid_accuracy(nominal.roll_rad)) {
    throw InputError("nominal accuracy: every angle's must be a positive number");
  }
}

void ComparisonAccumulator::add(const attitude::MarineAttitude& gnss, const AttitudeSigma& sigma,
                                const std::optional<AlignedSample>& sensor) {
  add_if_present(sigma_heading_, sigma.heading_rad);
  add_if_present(sigma_pitch_, sigma.pitch_rad);
  add_if_present(sigma_roll_, sigma.roll_rad);
  if (!sensor) return;
  const EpochDifference e = epoch_difference({}, gnss, *sensor);
  add_if_present(d_heading_, e.heading_rad);
  add_if_present(d_pitch_, e.pitch_rad);
  add_if_present(d_roll_, e.roll_rad);
}

void ComparisonAccumulator::add(const attitude::EpochAttitude& epoch, const std::optional<AlignedSample>& sensor) {
  assert(epoch.solved && "only solved epochs have an attitude to compare");
  const Eigen::Vector3d sd = epoch.sd_rad();
  add(epoch.attitude, {sd[0], sd[1], sd[2]}, sensor);
}

Comparison ComparisonAccumulator::result() const {
  Comparison c;
  c.heading = compare(d_heading_, nominal_.heading_rad);
  c.pitch = compare(d_pitch_, nominal_.pitch_rad);
  c.roll = compare(d_roll_, nominal_.roll_rad);
  c.gnss_sigma_heading = angle_statistics(sigma_heading_);
  c.gnss_sigma_pitch = angle_statistics(sigma_pitch_);
  c.gnss_sigma_roll = angle_statistics(sigma_roll_);
  return c;
}

}  // namespace attcal::calibration
