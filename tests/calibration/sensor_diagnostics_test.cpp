// SPDX-License-Identifier: MIT
// diagnose_sensor's correction uncertainty: each angle's from the differences at the configured
// latency over the epochs that have it, whether the angle is present at every epoch (read in
// place) or not (gathered with its grid indices); the misalignment, which asks for the samples
// epoch by epoch, against the same estimate from them aligned in advance.

#include "attcal/calibration/sensor_diagnostics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include "attcal/calibration/autocorrelation.hpp"
#include "synthetic_motion.hpp"

namespace attcal::calibration {
namespace {

void expect_same(const AngleUncertainty& got, const AngleUncertainty& want) {
  // The same values through the same functions: equal bit for bit.
  EXPECT_EQ(got.samples.n, want.samples.n);
  EXPECT_EQ(got.samples.n_eff, want.samples.n_eff);
  EXPECT_EQ(got.samples.truncation_lag, want.samples.truncation_lag);
  EXPECT_EQ(got.correction_rad, want.correction_rad);
  EXPECT_EQ(got.random_rad, want.random_rad);
  EXPECT_EQ(got.ci95_low_rad, want.ci95_low_rad);
}

// Each angle's uncertainty in `got` against correction_uncertainty of that angle's differences
// `d` at the epochs where it is present, with those epochs' grid indices; `missing[a]` epochs
// lack angle a.
void expect_from_present(const CorrectionUncertainty& got, const std::vector<Eigen::Vector3d>& d,
                         std::span<const std::int64_t> grid, const std::size_t (&missing)[3]) {
  const AngleUncertainty* rows[3] = {&got.heading, &got.pitch, &got.roll};
  for (int a = 0; a < 3; ++a) {
    SCOPED_TRACE(a);
    std::vector<double> x;
    std::vector<std::int64_t> index;
    for (std::size_t k = 0; k < d.size(); ++k) {
      if (std::isnan(d[k][a])) continue;
      x.push_back(d[k][a]);
      index.push_back(grid[k]);
    }
    ASSERT_EQ(x.size(), d.size() - missing[a]);
    expect_same(*rows[a], correction_uncertainty(x, index, AngleUncertainty::kNaN));
  }
}

TEST(SensorDiagnostics, EachAnglesUncertaintyIsFromTheEpochsThatHaveIt) {
  const double duration_s = 400.0;
  const GnssSeries gnss = testing::gnss_series(duration_s, 0.2, arcsec_to_rad(20.0), 3);
  testing::SensorErrors e;
  e.noise_rad = {arcsec_to_rad(36.0), arcsec_to_rad(30.0), arcsec_to_rad(30.0)};
  std::vector<attitude::AttitudeSample> log = testing::sensor_log(duration_s, 0.03, e, 103);
  // A gap of 3 s (no epoch in it is aligned) and a stretch without heading: pitch and roll at
  // every aligned epoch, heading at fewer.
  log.erase(log.begin() + 4000, log.begin() + 4100);
  for (std::size_t i = 7000; i < 8000; ++i) log[i].heading_rad = std::numeric_limits<double>::quiet_NaN();
  const SampleStore samples = sensor_angles(log);
  const AlignOptions options{0.2, 0.0};

  const SensorDiagnostics out = diagnose_sensor(gnss, sensor_angles(log), options, nullptr);
  const std::vector<Eigen::Vector3d> d = aligned_differences(gnss, samples, options);
  const std::vector<std::int64_t> grid = time_grid(gnss.time).index;
  std::size_t missing[3] = {0, 0, 0};
  for (const Eigen::Vector3d& v : d) {
    for (int a = 0; a < 3; ++a) missing[a] += std::isnan(v[a]) ? 1 : 0;
  }
  EXPECT_GT(missing[1], 0U);
  EXPECT_GT(missing[0], missing[1]);
  expect_from_present(out.uncertainty, d, grid, missing);
  EXPECT_FALSE(out.has_systematic);
  // The misalignment walks the samples at the configured latency plus the estimated one.
  ASSERT_TRUE(out.latency.ok) << out.latency.why;
  ASSERT_TRUE(out.misalignment.ok) << out.misalignment.why;
  AlignOptions corrected = options;
  corrected.latency_s += out.latency.estimate_s;
  const std::vector<std::optional<AlignedSample>> at = aligned_at(gnss.time, samples, corrected);
  const MisalignmentEstimate whole = estimate_misalignment(gnss.attitude, at, grid);
  EXPECT_EQ(out.misalignment.epochs, whole.epochs);
  for (int a = 0; a < 3; ++a) {
    EXPECT_EQ(out.misalignment.sd_rad[a], whole.sd_rad[a]) << a;
    EXPECT_EQ(out.misalignment.std_after_rad[a], whole.std_after_rad[a]) << a;
  }
  EXPECT_EQ(out.misalignment.angles.heading_rad, whole.angles.heading_rad);
}

TEST(SensorDiagnostics, AnAnglePresentAtEveryEpochIsReadWhole) {
  const double duration_s = 200.0;
  const GnssSeries gnss = testing::gnss_series(duration_s, 0.2, arcsec_to_rad(20.0), 4);
  testing::SensorErrors e;
  e.noise_rad = {arcsec_to_rad(36.0), arcsec_to_rad(30.0), arcsec_to_rad(30.0)};
  const std::vector<attitude::AttitudeSample> log = testing::sensor_log(duration_s, 0.03, e, 104);
  const AlignOptions options{0.2, 0.0};

  const SensorDiagnostics out = diagnose_sensor(gnss, sensor_angles(log), options, nullptr);
  const std::vector<Eigen::Vector3d> d = aligned_differences(gnss, sensor_angles(log), options);
  const std::vector<std::int64_t> grid = time_grid(gnss.time).index;
  for (const Eigen::Vector3d& v : d) ASSERT_FALSE(v.array().isNaN().any());
  const std::size_t none[3] = {0, 0, 0};
  expect_from_present(out.uncertainty, d, grid, none);
}

}  // namespace
}  // namespace attcal::calibration
