// SPDX-License-Identifier: MIT
// survey.toml follows design.md's schema exactly and points at the files written beside it.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <toml++/toml.h>

#include "attcal/sim/simulate.hpp"
#include "sim/sim_test_support.hpp"

namespace attcal::sim {
namespace {

std::set<std::string> keys(const toml::table& t) {
  std::set<std::string> k;
  for (const auto& [key, value] : t) k.insert(std::string(key.str()));
  return k;
}

TEST(SimSurveyFile, FollowsTheDesignSchemaAndPointsAtTheWrittenFiles) {
  Scenario sc = testing::short_scenario(20.0);
  sc.sensor.nominal_arcsec = {360.0, 180.0, 180.0};
  const std::string dir = testing::fresh_dir();
  simulate(sc, dir);
  const toml::table t = toml::parse_file(dir + "/survey.toml");
  EXPECT_EQ(keys(t), (std::set<std::string>{"antennas", "gnss", "sensor", "output"}));

  const toml::table& antennas = *t["antennas"].as_table();
  EXPECT_EQ(keys(antennas), (std::set<std::string>{"frame", "sigma_m", "antenna"}));
  EXPECT_EQ(antennas["frame"].value<std::string>(), "xstbd-yfwd-zup");
  EXPECT_EQ(antennas["sigma_m"].as_floating_point()->get(), 0.005);
  const toml::array& list = *antennas["antenna"].as_array();
  ASSERT_EQ(list.size(), 4u);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const toml::table& a = *list.get(i)->as_table();
    EXPECT_EQ(keys(a), (std::set<std::string>{"name", "xyz_m", "positions"}));
    EXPECT_EQ(a["name"].value<std::string>(), sc.antennas.antennas[i].name);
    const toml::array& xyz = *a["xyz_m"].as_array();
    ASSERT_EQ(xyz.size(), 3u);
    for (std::size_t j = 0; j < 3; ++j) {
      ASSERT_TRUE(xyz.get(j)->is_floating_point());
      EXPECT_EQ(xyz.get(j)->as_floating_point()->get(), sc.antennas.antennas[i].xyz_m[static_cast<Eigen::Index>(j)]);
    }
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + *a["positions"].value<std::string>()));
  }

  const toml::table& gnss = *t["gnss"].as_table();
  EXPECT_EQ(keys(gnss), (std::set<std::string>{"format", "min_quality", "max_time_offset_s"}));
  EXPECT_EQ(gnss["format"].value<std::string>(), "rtklib-pos");
  EXPECT_EQ(gnss["min_quality"].value<std::string>(), "fix");
  EXPECT_EQ(gnss["max_time_offset_s"].value<double>(), 0.005);

  const toml::table& sensor = *t["sensor"].as_table();
  EXPECT_EQ(keys(sensor),
            (std::set<std::string>{"file", "format", "time_scale", "latency_s", "max_gap_s", "nominal_arcsec"}));
  EXPECT_EQ(sensor["file"].value<std::string>(), "mru/mru.nmea");
  EXPECT_TRUE(std::filesystem::exists(dir + "/mru/mru.nmea"));
  EXPECT_EQ(sensor["format"].value<std::string>(), "nmea");
  EXPECT_EQ(sensor["time_scale"].value<std::string>(), "utc");
  EXPECT_EQ(sensor["latency_s"].value<double>(), 0.0);
  EXPECT_EQ(sensor["max_gap_s"].value<double>(), 0.2);
  const toml::table& nominal = *sensor["nominal_arcsec"].as_table();
  EXPECT_EQ(keys(nominal), (std::set<std::string>{"heading", "pitch", "roll"}));
  EXPECT_EQ(nominal["heading"].value<double>(), 360.0);
  EXPECT_EQ(nominal["pitch"].value<double>(), 180.0);

  EXPECT_EQ(keys(*t["output"].as_table()), (std::set<std::string>{"dir"}));
  EXPECT_EQ(t["output"]["dir"].value<std::string>(), "out");
}

TEST(SimSurveyFile, SurveyErrorIsDrawnWithSigmaAndRecorded) {
  Scenario sc = testing::short_scenario(5.0);
  sc.antennas.survey_error = true;
  sc.antennas.sigma_m = 0.01;
  const std::string dir = testing::fresh_dir();
  const SimulationSummary s = simulate(sc, dir);
  EXPECT_EQ(s.antennas[0].survey_xyz_m, Eigen::Vector3d::Zero());  // the origin stays exact
  double sum_sq = 0.0;
  for (std::size_t i = 1; i < s.antennas.size(); ++i) {
    const Eigen::Vector3d e = s.antennas[i].survey_xyz_m - s.antennas[i].true_xyz_m;
    EXPECT_GT(e.norm(), 0.0);
    EXPECT_LT(e.cwiseAbs().maxCoeff(), 0.05);
    sum_sq += e.squaredNorm();
  }
  EXPECT_LT(std::sqrt(sum_sq / 9.0), 0.02);
  const toml::table t = toml::parse_file(dir + "/survey.toml");
  const toml::array& xyz = *t["antennas"]["antenna"][1]["xyz_m"].as_array();
  EXPECT_EQ(xyz.get(0)->as_floating_point()->get(), s.antennas[1].survey_xyz_m.x());
  EXPECT_NE(testing::read_text(dir + "/truth.json").find("survey_error_m"), std::string::npos);
}

TEST(SimSurveyFile, FormatsMapToTheSurveyFormatNames) {
  for (const auto& [format, file, name] : {std::tuple{SensorFormat::tss1, "mru/mru.tss", "tss1"},
                                          std::tuple{SensorFormat::csv, "mru/mru.csv", "csv"},
                                          std::tuple{SensorFormat::pashr, "mru/mru.nmea", "nmea"}}) {
    Scenario sc = testing::short_scenario(2.0);
    sc.sensor.format = format;
    const std::string dir = testing::fresh_dir(name);
    simulate(sc, dir);
    const toml::table t = toml::parse_file(dir + "/survey.toml");
    EXPECT_EQ(t["sensor"]["file"].value<std::string>(), file);
    EXPECT_EQ(t["sensor"]["format"].value<std::string>(), name);
    EXPECT_TRUE(std::filesystem::exists(dir + "/" + file));
  }
}

}  // namespace
}  // namespace attcal::sim
