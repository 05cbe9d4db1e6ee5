// SPDX-License-Identifier: MIT
#include "attcal/io/survey.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "attcal/core/error.hpp"

namespace attcal::io {
namespace {

using ::testing::HasSubstr;

constexpr const char* kPaperSurvey = R"(
[antennas]
frame = "xstbd-yfwd-zup"
sigma_m = 0.005

[[antennas.antenna]]
name = "A1"
xyz_m = [0.0, 0.0, 0]
positions = "gnss/A1.pos"

[[antennas.antenna]]
name = "A2"
xyz_m = [0.1993, 14.3875, -0.0024]
positions = "gnss/A2.pos"

[[antennas.antenna]]
name = "A3"
xyz_m = [15.0519, 0.1483, -0.1075]
positions = "/abs/A3.pos"

[gnss]
format = "rtklib-pos"
min_quality = "float"
max_time_offset_s = 0.01

[sensor]
file = "mru/mru.nmea"
format = "nmea"
time_scale = "utc"
latency_s = 0.02
max_gap_s = 0.2
nominal_arcsec = { heading = 360, pitch = 180, roll = 180 }

[output]
dir = "out"
)";

TEST(Survey, ReadsTheDesignContract) {
  const Survey s = parse_survey(kPaperSurvey, "trial/survey.toml");
  ASSERT_EQ(s.antennas.size(), 3u);
  EXPECT_EQ(s.antennas[1].name, "A2");
  EXPECT_DOUBLE_EQ(s.antennas[1].xyz_m.x(), 0.1993);
  EXPECT_EQ(s.antennas[0].positions, "trial/gnss/A1.pos");
  EXPECT_EQ(s.antennas[2].positions, "/abs/A3.pos");
  EXPECT_DOUBLE_EQ(s.sigma_m, 0.005);
  EXPECT_EQ(s.gnss.min_quality, PositionQuality::floating);
  EXPECT_DOUBLE_EQ(s.gnss.max_time_offset_s, 0.01);
  ASSERT_TRUE(s.sensor.has_value());
  EXPECT_EQ(s.sensor->file, "trial/mru/mru.nmea");
  EXPECT_DOUBLE_EQ(s.sensor->latency_s, 0.02);
  EXPECT_DOUBLE_EQ(s.sensor->nominal_heading_arcsec, 360.0);
  EXPECT_EQ(s.output_dir, "trial/out");
}

TEST(Survey, MarineBodyFrameIsConverted) {
  const std::string text = R"([antennas]
frame = "xfwd-ystbd-zdown"
[[antennas.antenna]]
name = "A1"
xyz_m = [0, 0, 0]
positions = "a"
[[antennas.antenna]]
name = "A2"
xyz_m = [14.0, 0.2, 0.1]
positions = "b"
[[antennas.antenna]]
name = "A3"
xyz_m = [0.1, 15.0, -0.3]
positions = "c"
)";
  const Survey s = parse_survey(text, "s.toml");
  EXPECT_EQ(s.antennas[1].xyz_m, Eigen::Vector3d(0.2, 14.0, -0.1));
  EXPECT_EQ(s.antennas[2].xyz_m, Eigen::Vector3d(15.0, 0.1, 0.3));
}

void expect_error(const std::string& text, const std::string& located_message) {
  try {
    parse_survey(text, "s.toml");
    FAIL() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr(located_message));
  }
}

TEST(Survey, ErrorsNameFileLineAndWhat) {
  std::string text = kPaperSurvey;
  expect_error(text + "[extra]\n", "s.toml:36: unknown key 'extra' in the top level");
  std::string typo = kPaperSurvey;
  typo.replace(typo.find("max_gap_s"), 9, "max_gap_x");
  expect_error(typo, "s.toml:31: unknown key 'max_gap_x' in [sensor]");
  std::string wrong_type = kPaperSurvey;
  wrong_type.replace(wrong_type.find("latency_s = 0.02"), 16, "latency_s = \"0\"");
  expect_error(wrong_type, "s.toml:30: [sensor].latency_s must be a number");
  std::string bad_word = kPaperSurvey;
  bad_word.replace(bad_word.find("\"float\""), 7, "\"best\"");
  expect_error(bad_word, "s.toml:23: [gnss].min_quality = \"best\" is not one of: fix, float");
  expect_error("[antennas\n", "s.toml:1:");
  expect_error("[gnss]\n", "s.toml: no [antennas] section");
}

TEST(Survey, TwoAntennasAreNotEnough) {
  const std::string text = R"([antennas]
[[antennas.antenna]]
name = "A1"
xyz_m = [0, 0, 0]
positions = "a"
[[antennas.antenna]]
name = "A2"
xyz_m = [0, 14, 0]
positions = "b"
)";
  expect_error(text, "at least three antennas are needed, the file names 2");
}

TEST(Survey, DuplicateNamesAndBadCoordinatesAreRejected) {
  const std::string dup = R"([antennas]
[[antennas.antenna]]
name = "A1"
xyz_m = [0, 0, 0]
positions = "a"
[[antennas.antenna]]
name = "A1"
xyz_m = [0, 14, 0]
positions = "b"
)";
  expect_error(dup, "s.toml:6: antenna name 'A1' used twice");
  const std::string two = R"([antennas]
[[antennas.antenna]]
name = "A1"
xyz_m = [0, 0]
positions = "a"
)";
  expect_error(two, "s.toml:4: xyz_m must have three numbers");
}

}  // namespace
}  // namespace attcal::io
