// SPDX-License-Identifier: MIT
#include "attcal/plan/precision_table.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/plan/trial_plan.hpp"
#include "plan/plan_fixture.hpp"

namespace attcal::plan {
namespace {

using testing::survey_text;
using testing::table1;

io::Survey survey(const std::string& plan_extra,
                  const std::vector<Eigen::Vector3d>& bf = table1()) {
  return io::parse_survey(
      survey_text(bf, 0.003, Eigen::Vector3d(0.006, 0.002, 0.008), "correlated", plan_extra),
      "table.toml");
}

TEST(PrecisionTable, HeadingsCoverTheCircleInSteps) {
  const io::Survey s15 = survey("");
  const PrecisionTable t15 = precision_table(plan_model(s15), *s15.plan);
  ASSERT_EQ(t15.rows.size(), 24u);
  EXPECT_DOUBLE_EQ(rad_to_deg(t15.rows.back().heading_rad), 345.0);
  const io::Survey s25 = survey("heading_step_deg = 25\n");
  const PrecisionTable t25 = precision_table(plan_model(s25), *s25.plan);
  ASSERT_EQ(t25.rows.size(), 15u);  // 0, 25, .., 350
  EXPECT_DOUBLE_EQ(rad_to_deg(t25.rows.back().heading_rad), 350.0);
}

TEST(PrecisionTable, TiltedColumnIsTheWorstOfTheEightTiltedAttitudes) {
  const io::Survey s =
      survey("heading_step_deg = 45\npitch_amplitude_deg = 6\nroll_amplitude_deg = 12\n");
  const PlanModel model = plan_model(s);
  const PrecisionTable t = precision_table(model, *s.plan);
  const PrecisionRow& row = t.rows[3];  // heading 135
  EXPECT_DOUBLE_EQ(rad_to_deg(row.heading_rad), 135.0);
  Eigen::Vector3d worst = Eigen::Vector3d::Zero();
  for (const double p : {-6.0, 0.0, 6.0}) {
    for (const double r : {-12.0, 0.0, 12.0}) {
      if (p == 0.0 && r == 0.0) continue;
      const PredictedPrecision x =
          predict_precision(model, {row.heading_rad, deg_to_rad(p), deg_to_rad(r)});
      ASSERT_TRUE(x.ok);
      worst = worst.cwiseMax(x.sd_rad());
    }
  }
  EXPECT_EQ(row.tilted_sd_rad, worst);
  EXPECT_EQ(row.level_sd_rad, predict_precision(model, {row.heading_rad, 0.0, 0.0}).sd_rad());
  // Tilting the array changes the prediction (roll 12 deg moves the athwartships baseline).
  EXPECT_GT((row.tilted_sd_rad - row.level_sd_rad).cwiseAbs().maxCoeff(),
            1e-3 * row.level_sd_rad.minCoeff());
}

TEST(PrecisionTable, NoAmplitudeMeansTiltedIsLevel) {
  const io::Survey s =
      survey("heading_step_deg = 90\npitch_amplitude_deg = 0\nroll_amplitude_deg = 0\n");
  const PrecisionTable t = precision_table(plan_model(s), *s.plan);
  for (const PrecisionRow& r : t.rows) EXPECT_EQ(r.tilted_sd_rad, r.level_sd_rad);
}

TEST(PrecisionTable, SummaryIsOfTheRows) {
  const io::Survey s = survey("heading_step_deg = 30\n");
  const PrecisionTable t = precision_table(plan_model(s), *s.plan);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Zero(),
                  sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  for (const PrecisionRow& r : t.rows) {
    lo = lo.cwiseMin(r.level_sd_rad);
    hi = hi.cwiseMax(r.level_sd_rad);
    sum += r.level_sd_rad;
    sum2 += r.level_sd_rad.cwiseAbs2();
  }
  EXPECT_EQ(t.level.min_rad, lo);
  EXPECT_EQ(t.level.max_rad, hi);
  EXPECT_LT((t.level.mean_rad - sum / 12.0).norm(), 1e-15);
  EXPECT_LT((t.level.rms_rad - (sum2 / 12.0).cwiseSqrt()).norm(), 1e-15);
  // e = 6 mm, n = 2 mm: the heading precision varies around the circle.
  EXPECT_GT(t.level.max_rad.x(), 1.1 * t.level.min_rad.x());
}

TEST(PrecisionTable, CollinearAntennasAreAnInputErrorAtTheAntennas) {
  const std::vector<Eigen::Vector3d> line = {{0, 0, 0}, {0, 10, 0}, {0, 20, 0}};
  const io::Survey s = survey("", line);
  try {
    plan_trial(s);
    FAIL() << "collinear antennas accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), s.antennas.front().line);
    EXPECT_THAT(e.what(),
                ::testing::HasSubstr(
                    "table.toml:3: the antennas' geometry gives no attitude at heading 0 deg"));
  }
}

TEST(TrialPlan, BiasUsesTheLevelRmsOverHeadings) {
  const io::Survey s = survey("duration_s = 900\nsensor_noise_arcsec = { heading = 40 }\n");
  const TrialPlan p = plan_trial(s);
  EXPECT_EQ(p.bias.gnss_sd_rad, p.table.level.rms_rad);
  EXPECT_DOUBLE_EQ(p.bias.epochs, 900.0);
  const double h = std::hypot(p.table.level.rms_rad.x(), arcsec_to_rad(40.0));
  EXPECT_NEAR(p.bias.resolvable_rad.x(), two_sided_z(0.95) * h / 30.0, 1e-12);
}

}  // namespace
}  // namespace attcal::plan
