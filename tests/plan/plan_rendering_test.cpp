// SPDX-License-Identifier: MIT
#include "attcal/plan/plan_rendering.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "attcal/core/angle.hpp"
#include "plan/plan_fixture.hpp"

namespace attcal::plan {
namespace {

using ::testing::HasSubstr;
using testing::survey_text;
using testing::table1;

io::Survey paper_survey(const std::string& extra = "") {
  return io::parse_survey(
      survey_text(table1(), 0.005, Eigen::Vector3d(0.005, 0.005, 0.01), "correlated", extra),
      "r.toml");
}

TEST(PlanRendering, PrecisionJsonIsExactlyTheThreeKeys) {
  const PlanModel model = plan_model(paper_survey());
  const PredictedPrecision p =
      predict_precision(model, {deg_to_rad(30), deg_to_rad(1), deg_to_rad(2)});
  const std::string json = precision_json(p);
  EXPECT_TRUE(std::regex_match(
      json, std::regex(R"(\{"sd_heading_arcsec": [0-9]+\.[0-9]{3}, "sd_pitch_arcsec": )"
                       R"([0-9]+\.[0-9]{3}, "sd_roll_arcsec": [0-9]+\.[0-9]{3}\}\n)")))
      << json;
  const nlohmann::json j = nlohmann::json::parse(json);
  ASSERT_EQ(j.size(), 3u);
  const Eigen::Vector3d sd = p.sd_arcsec();
  EXPECT_NEAR(j.at("sd_heading_arcsec").get<double>(), sd.x(), 5e-4);
  EXPECT_NEAR(j.at("sd_pitch_arcsec").get<double>(), sd.y(), 5e-4);
  EXPECT_NEAR(j.at("sd_roll_arcsec").get<double>(), sd.z(), 5e-4);
}

TEST(PlanRendering, PlanJsonCarriesTheTableAndTheBias) {
  const TrialPlan p = plan_trial(paper_survey("heading_step_deg = 90\n"));
  const nlohmann::json j = nlohmann::json::parse(plan_json(p));
  ASSERT_EQ(j.at("headings").size(), 4u);
  EXPECT_DOUBLE_EQ(j["headings"][1]["heading_deg"].get<double>(), 90.0);
  EXPECT_NEAR(j["headings"][1]["level_sd_arcsec"]["heading"].get<double>(),
              rad_to_arcsec(p.table.rows[1].level_sd_rad.x()), 1e-9);
  EXPECT_NEAR(j["summary_arcsec"]["tilted"]["max"]["roll"].get<double>(),
              rad_to_arcsec(p.table.tilted.max_rad.z()), 1e-9);
  EXPECT_NEAR(j["bias"]["resolvable_arcsec"]["pitch"].get<double>(),
              rad_to_arcsec(p.bias.resolvable_rad.y()), 1e-9);
  EXPECT_EQ(j["bias"]["epochs"].get<double>(), 3600.0);
  EXPECT_EQ(j["model"]["covariance"], "correlated");
  EXPECT_EQ(j["model"]["antennas"].size(), 4u);
}

TEST(PlanRendering, TextShowsTheTableAndStatesTheBiasModel) {
  const TrialPlan p = plan_trial(paper_survey());
  const std::string text = plan_text(p);
  EXPECT_THAT(text, HasSubstr("4 antennas: A1 A2 (14.39 m) A3 (15.05 m) A4 (20.64 m)"));
  EXPECT_THAT(
      text, HasSubstr("GNSS sd per antenna (east, north, up): 5, 5, 10 mm; baselines correlated"));
  EXPECT_THAT(text, HasSubstr("worst of pitch +-5, roll +-10 deg"));
  EXPECT_THAT(text, HasSubstr("   345.0  "));
  EXPECT_THAT(text, HasSubstr("n = 3600 epochs"));
  EXPECT_THAT(text, HasSubstr("white errors assumed"));
  EXPECT_THAT(text, HasSubstr("need a longer trial"));
}

}  // namespace
}  // namespace attcal::plan
