// SPDX-License-Identifier: MIT
#include "attcal/plan/predicted_precision.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>

#include "attcal/core/angle.hpp"
#include "attcal/core/error.hpp"
#include "attcal/io/survey.hpp"
#include "attcal/plan/plan_model.hpp"
#include "attcal/plan/plan_observations.hpp"
#include "plan/plan_fixture.hpp"

namespace attcal::plan {
namespace {

using testing::survey_text;
using testing::table1;

attitude::MarineAttitude marine_deg(double heading, double pitch, double roll) {
  return {deg_to_rad(heading), deg_to_rad(pitch), deg_to_rad(roll)};
}

PlanModel model_of(const std::string& text) {
  return plan_model(io::parse_survey(text, "plan.toml"));
}

// method.md, "A reproduction figure", through the survey file and attcal plan: Table 1, 1 mm on
// every LL and BF coordinate, independent between baselines (the paper's block-diagonal model:
// each baseline's C_1 + C_i = (1 mm)^2 I, so each antenna has 1 mm / sqrt(2) per axis), h = -30
// deg in the paper's convention (marine heading 30 deg), p = 1 deg, r = 2 deg: 10.0", 16.7", 16.0".
TEST(PredictedPrecision, ReproducesThePapersFigure) {
  const double per_antenna_m = 1e-3 / std::sqrt(2.0);
  const PlanModel model = model_of(
      survey_text(table1(), 1e-3, Eigen::Vector3d::Constant(per_antenna_m), "independent"));
  const PredictedPrecision p = predict_precision(model, marine_deg(30, 1, 2));
  ASSERT_TRUE(p.ok) << p.status;
  EXPECT_EQ(p.status, "ok");
  const Eigen::Vector3d sd = p.sd_arcsec();
  EXPECT_NEAR(sd.x(), 10.0, 0.1);
  EXPECT_NEAR(sd.y(), 16.7, 0.1);
  EXPECT_NEAR(sd.z(), 16.0, 0.1);
}

// The observations are those of the model (plan_model.hpp), built through the trial's code.
TEST(PlanObservations, AreNoiseFreeWithTheModelsCovariance) {
  const Eigen::Vector3d sigma(0.004, 0.002, 0.007);
  const attitude::PaperAngles truth{deg_to_rad(-123), deg_to_rad(4), deg_to_rad(-7)};
  const Eigen::Matrix3d c = sigma.cwiseAbs2().asDiagonal();
  for (const std::string covariance : {"correlated", "independent"}) {
    const PlanModel model = model_of(survey_text(table1(), 0.003, sigma, covariance));
    const attitude::EpochObservations obs = plan_observations(model, truth);
    ASSERT_EQ(obs.baselines(), 3);
    const Eigen::Matrix3d r = attitude::rotation_ll_to_bf(truth);
    for (Eigen::Index k = 0; k < 3; ++k) {
      const Eigen::Vector3d b = table1()[static_cast<std::size_t>(k + 1)];
      EXPECT_LT((obs.bf_m.col(k) - b).norm(), 1e-15);
      // Through ECEF 6378 km from the origin: rounding of a few nanometres.
      EXPECT_LT((r * obs.ll_m.col(k) - b).norm(), 1e-8) << covariance << " baseline " << k;
      for (Eigen::Index j = 0; j < 3; ++j) {
        const Eigen::Matrix3d expected =
            (covariance == "correlated" || j == k ? c : Eigen::Matrix3d::Zero()) +
            (j == k ? c : Eigen::Matrix3d::Zero());
        EXPECT_LT((obs.cov_ll_m2.block<3, 3>(3 * k, 3 * j) - expected).cwiseAbs().maxCoeff(), 1e-20)
            << covariance << " block " << k << "," << j;
      }
    }
    EXPECT_LT((obs.cov_bf_m2 - Eigen::MatrixXd::Identity(9, 9) * 9e-6).cwiseAbs().maxCoeff(),
              1e-20);
  }
}

// Rounding through ECEF does not move the prediction: the adjustment on observations formed
// directly in LL (l = R^T b exactly) gives the same covariance, with the heading's sign turned
// (marine heading = -h): heading-pitch and heading-roll covariances change sign, pitch-roll not.
TEST(PredictedPrecision, IsTheAdjustmentsCovarianceInMarineConvention) {
  const PlanModel model =
      model_of(survey_text(table1(), 0.002, Eigen::Vector3d(0.003, 0.005, 0.008), "correlated"));
  const attitude::MarineAttitude marine = marine_deg(250, -3, 6);
  const PredictedPrecision p = predict_precision(model, marine);
  ASSERT_TRUE(p.ok);
  attitude::EpochObservations direct = plan_observations(model, attitude::to_paper(marine));
  direct.ll_m = attitude::rotation_ll_to_bf(attitude::to_paper(marine)).transpose() * direct.bf_m;
  const attitude::GaussHelmertSolution s = attitude::solve_gauss_helmert(direct);
  ASSERT_TRUE(s.ok());
  const Eigen::Matrix3d& c = s.covariance_rad2;
  const double tol =
      1e-9 * c.diagonal().maxCoeff();  // relative rounding of the nanometre round trip
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double sign = (i == 0) != (j == 0) ? -1.0 : 1.0;
      EXPECT_NEAR(p.covariance_rad2(i, j), sign * c(i, j), tol) << i << "," << j;
    }
  }
  EXPECT_GT(std::abs(c(0, 1)), 1e3 * tol);  // the sign test is not vacuous
}

// With the horizontal GNSS sigma isotropic (e = n) the covariance in LL is invariant under
// rotations about the vertical, so the level precision cannot depend on the heading.
TEST(PredictedPrecision, IsotropicHorizontalSigmaGivesNoHeadingDependence) {
  const PlanModel model =
      model_of(survey_text(table1(), 0.005, Eigen::Vector3d(0.004, 0.004, 0.009), "correlated"));
  const Eigen::Vector3d at_0 = predict_precision(model, marine_deg(0, 0, 0)).sd_rad();
  for (double h = 10; h < 360; h += 37) {
    const Eigen::Vector3d sd = predict_precision(model, marine_deg(h, 0, 0)).sd_rad();
    EXPECT_LT(((sd - at_0).array() / at_0.array()).abs().maxCoeff(), 1e-7) << "heading " << h;
  }
}

// Collinear antennas give no attitude: the prediction says why instead of inventing numbers.
TEST(PredictedPrecision, CollinearAntennasHaveNoPrediction) {
  const std::vector<Eigen::Vector3d> line = {{0, 0, 0}, {0, 10, 0}, {0, 20, 0}};
  const PlanModel model =
      model_of(survey_text(line, 0.005, Eigen::Vector3d::Constant(0.005), "correlated"));
  const PredictedPrecision p = predict_precision(model, marine_deg(10, 0, 0));
  EXPECT_FALSE(p.ok);
  EXPECT_NE(p.status, "ok");
  EXPECT_TRUE(std::isnan(p.sd_rad().x()));
}

TEST(PlanModel, ASurveyWithoutPlanNamesItsLastLine) {
  std::string text = survey_text(table1(), 0.005, Eigen::Vector3d::Constant(0.005), "correlated");
  text = text.substr(0, text.find("[plan]"));
  const io::Survey survey = io::parse_survey(text, "trial.toml");
  try {
    plan_model(survey);
    FAIL() << "accepted a survey without [plan]";
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), survey.last_line);
    EXPECT_THAT(e.what(), ::testing::HasSubstr(
                              "trial.toml:" + std::to_string(survey.last_line) +
                              ": no [plan] section: attcal plan needs [plan] gnss_sigma_enu_m"));
  }
}

}  // namespace
}  // namespace attcal::plan
