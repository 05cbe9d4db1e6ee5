// SPDX-License-Identifier: MIT
// Scenario files: the shipped example is the documented defaults; unknown keys and wrong types
// are errors naming file and line; values out of range are rejected, never replaced.
#include <gtest/gtest.h>

#include <fstream>

#include "attcal/core/error.hpp"
#include "attcal/sim/scenario.hpp"
#include "sim/sim_test_support.hpp"

namespace attcal::sim {
namespace {

std::string write_scenario(const std::string& text) {
  const std::string path = testing::fresh_dir() + "/scenario.toml";
  std::ofstream(path) << text;
  return path;
}

/// The InputError read_scenario throws for a text, as "file:line: message".
InputError error_of(const std::string& text) {
  const std::string path = write_scenario(text);
  try {
    read_scenario(path);
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path);
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return InputError("none");
}

TEST(SimScenario, DefaultsAreValid) {
  std::string why;
  EXPECT_TRUE(Scenario{}.IsValid(&why)) << why;
}

TEST(SimScenario, ShippedPaperExampleIsTheDefaults) {
  const Scenario s = read_scenario(std::string(ATTCAL_SOURCE_DIR) + "/data/scenarios/paper.toml");
  EXPECT_TRUE(s == Scenario{});
  EXPECT_EQ(s.route.legs, Scenario{}.route.legs);
  EXPECT_EQ(s.antennas, Scenario{}.antennas);
  EXPECT_EQ(s.sensor, Scenario{}.sensor);
  EXPECT_EQ(s.gnss_errors, Scenario{}.gnss_errors);
  EXPECT_EQ(s.motion, Scenario{}.motion);
  EXPECT_EQ(s.trial, Scenario{}.trial);
}

TEST(SimScenario, KeysLeftOutKeepTheirDefaultsAndListsReplaceThem) {
  const Scenario s = read_scenario(write_scenario(R"(
[trial]
seed = 7
start_utc = 2021-03-04T05:06:07Z
duration_s = 100
[route]
legs = [ { heading_deg = 90.0, speed_kn = 6, length_m = 500.0 } ]
[sensor]
format = "tss1"
bias_deg = { heading = 0.0, pitch = 0.1, roll = -0.2 }
)"));
  EXPECT_EQ(s.trial.seed, 7u);
  EXPECT_EQ(format_iso(s.trial.start_utc, 3), "2021-03-04T05:06:07.000");
  EXPECT_EQ(s.trial.duration_s, 100.0);
  EXPECT_EQ(s.trial.gnss_rate_hz, 1.0);
  ASSERT_EQ(s.route.legs.size(), 1u);
  EXPECT_EQ(s.route.legs[0].length_m, 500.0);
  EXPECT_EQ(s.sensor.format, SensorFormat::tss1);
  EXPECT_EQ(s.sensor.bias_deg, (AngleTriple{0.0, 0.1, -0.2}));
  EXPECT_EQ(s.antennas, AntennaConfig{});
}

TEST(SimScenario, UnknownKeyNamesFileAndLine) {
  const InputError e = error_of("[trial]\nseed = 3\n\nduraton_s = 10.0\n");
  EXPECT_EQ(e.line(), 4u);
  EXPECT_NE(e.message().find("unknown key 'duraton_s' in trial"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("scenario.toml:4: "), std::string::npos) << e.what();

  const InputError in_leg = error_of("[route]\nlegs = [\n  { heading_deg = 1.0, speed_kn = 6.0, duration_s = 5.0 },\n"
                                     "  { heading_deg = 2.0, speed_kn = 6.0, duration_s = 5.0, knots = 3 },\n]\n");
  EXPECT_EQ(in_leg.line(), 4u);
  EXPECT_NE(in_leg.message().find("unknown key 'knots' in route.legs[2]"), std::string::npos) << in_leg.what();

  EXPECT_EQ(error_of("\n\n[sensors]\nformat = \"csv\"\n").line(), 3u);
  EXPECT_EQ(error_of("[sensor]\nbias_deg = { heading = 1.0, pitch = 0.0, roll = 0.0, yaw = 1.0 }\n").line(), 2u);
}

TEST(SimScenario, WrongTypeNamesFileAndLine) {
  const InputError e = error_of("[trial]\nseed = 3\nduration_s = \"long\"\n");
  EXPECT_EQ(e.line(), 3u);
  EXPECT_NE(e.message().find("trial.duration_s must be a number, not a string"), std::string::npos) << e.what();

  const InputError seed = error_of("[trial]\nseed = 1.5\n");
  EXPECT_EQ(seed.line(), 2u);
  EXPECT_NE(seed.message().find("trial.seed must be an integer"), std::string::npos) << seed.what();

  const InputError xyz = error_of("[[antennas.antenna]]\nname = \"A1\"\nxyz_m = [0.0, 0.0]\n");
  EXPECT_EQ(xyz.line(), 3u);

  const InputError fmt = error_of("[sensor]\n\nformat = \"em3000\"\n");
  EXPECT_EQ(fmt.line(), 3u);
  EXPECT_NE(fmt.message().find("pashr | psxn | tss1 | csv"), std::string::npos) << fmt.what();

  const InputError flag = error_of("[antennas]\nsurvey_error = 1\n");
  EXPECT_EQ(flag.line(), 2u);
  EXPECT_EQ(error_of("[trial]\nstart_utc = \"yesterday\"\n").line(), 2u);
  EXPECT_EQ(error_of("[trial\nseed = 1\n").line(), 1u);  // malformed TOML
}

TEST(SimScenario, ValuesOutOfRangeAreRejected) {
  const InputError speed = error_of("[route]\nlegs = [ { heading_deg = 10.0, speed_kn = 45.0, duration_s = 5.0 } ]\n");
  EXPECT_NE(speed.message().find("route.legs[1].speed_kn"), std::string::npos) << speed.what();
  EXPECT_NE(error_of("[route]\nturn_rate_deg_s = 4.0\n").message().find("turn_rate_deg_s"), std::string::npos);
  EXPECT_NE(error_of("[trial]\ngnss_rate_hz = 3.0\n").message().find("whole number of milliseconds"), std::string::npos);
  EXPECT_NE(error_of("[route]\nlegs = [ { heading_deg = 10.0, speed_kn = 5.0, duration_s = 5.0, length_m = 10.0 } ]\n")
                .message()
                .find("exactly one of duration_s, length_m"),
            std::string::npos);
  EXPECT_NE(error_of("[gnss_errors]\ncorrelation = { ne = 0.9, eu = 0.9, un = -0.9 }\n").message().find("positive-definite"),
            std::string::npos);

  Scenario s;
  std::string why;
  s.antennas.antennas.resize(2);
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("at least three"), std::string::npos);
  s = Scenario{};
  s.antennas.antennas[0].xyz_m.x() = 0.1;
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("origin"), std::string::npos);
  s = Scenario{};
  s.motion.roll.push_back({44.0, 8.0, 0.0});
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("motion.roll"), std::string::npos);
  s = Scenario{};
  s.sensor.dropout_count = 300;
  s.sensor.dropout_length_s = 2.0;
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("half the trial"), std::string::npos);
  EXPECT_FALSE(s.IsValid(nullptr));
}

}  // namespace
}  // namespace attcal::sim
