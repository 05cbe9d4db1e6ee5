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

// The paper's survey with raw observations: [gnss] format = "rinex", one observation file per
// antenna and the navigation files (design.md).
std::string rinex_survey() {
  std::string t = kPaperSurvey;
  for (const char* name : {"gnss/A1", "gnss/A2", "/abs/A3"}) {
    const std::string from = std::string("positions = \"") + name + ".pos\"";
    t.replace(t.find(from), from.size(), std::string("observations = \"") + name + ".obs\"");
  }
  const std::string format = "format = \"rtklib-pos\"";
  t.replace(t.find(format), format.size(),
            "format = \"rinex\"\nnavigation = [\"nav/brdc.nav\", \"/abs/glo.nav\"]\nsystems = \"GE\"\n"
            "signals = [\"G1C\", \"E1C\"]\nmotion = \"static\"\nelevation_mask_deg = 10\nratio_threshold = 2.5\n"
            "ambiguity_mode = \"continuous\"\nrigid_body = false");
  return t;
}

TEST(Survey, RawObservations) {
  const Survey s = parse_survey(rinex_survey(), "dir/s.toml");
  EXPECT_EQ(s.gnss.format, GnssFormat::rinex);
  EXPECT_EQ(s.antennas[0].observations, "dir/gnss/A1.obs");
  EXPECT_EQ(s.antennas[2].observations, "/abs/A3.obs");
  EXPECT_TRUE(s.antennas[0].positions.empty());
  EXPECT_EQ(s.gnss.navigation, (std::vector<std::string>{"dir/nav/brdc.nav", "/abs/glo.nav"}));
  EXPECT_EQ(s.gnss.systems, "GE");
  EXPECT_EQ(s.gnss.signals, (std::vector<std::string>{"G1C", "E1C"}));
  EXPECT_FALSE(s.gnss.kinematic);
  EXPECT_EQ(s.gnss.elevation_mask_deg, 10.0);
  EXPECT_EQ(s.gnss.ratio_threshold, 2.5);
  EXPECT_FALSE(s.gnss.hold_ambiguities);
  EXPECT_FALSE(s.gnss.rigid_body);
  EXPECT_EQ(s.gnss.line, 21u);
}

// A static start at the dock, then kinematic.
TEST(Survey, RawObservationsStaticStart) {
  std::string t = rinex_survey();
  const std::string motion = "motion = \"static\"";
  t.replace(t.find(motion), motion.size(), "motion = \"kinematic\"\nstatic_start_s = 1200");
  const Survey s = parse_survey(t, "dir/s.toml");
  EXPECT_TRUE(s.gnss.kinematic);
  EXPECT_EQ(s.gnss.static_start_s, 1200.0);
  EXPECT_EQ(parse_survey(rinex_survey(), "dir/s.toml").gnss.static_start_s, 0.0);
}

TEST(Survey, RawObservationErrorsNameTheLine) {
  auto with = [](const std::string& from, const std::string& to) {
    std::string t = rinex_survey();
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  // Each antenna names the file its format needs.
  expect_error(with("observations = \"gnss/A2.obs\"", "observations = \"gnss/A2.obs\"\npositions = \"gnss/A2.pos\""),
               "s.toml:11: antenna 'A2': positions = is for position formats; [gnss] format is \"rinex\"");
  expect_error(with("observations = \"gnss/A2.obs\"", ""), "s.toml:11: antenna 'A2' needs observations = \"file\"");
  std::string positions = kPaperSurvey;
  positions.replace(positions.find("positions = \"gnss/A1.pos\""), 25, "observations = \"gnss/A1.obs\"");
  expect_error(positions, "s.toml:6: antenna 'A1': observations = needs [gnss] format = \"rinex\"");
  // The raw-observation keys belong to that format.
  std::string stray = kPaperSurvey;
  stray.replace(stray.find("min_quality"), 0, "elevation_mask_deg = 10\n");
  expect_error(stray, "s.toml:23: [gnss].elevation_mask_deg is for format = \"rinex\" (raw observations) only");
  expect_error(with("navigation = [\"nav/brdc.nav\", \"/abs/glo.nav\"]\n", ""),
               "s.toml:21: [gnss] format = \"rinex\" needs navigation");
  expect_error(with("systems = \"GE\"", "systems = \"GS\""), "s.toml:24: [gnss].systems: 'S' is not one of G R E C J I");
  expect_error(with("systems = \"GE\"", "systems = \"GX\""), "s.toml:24: [gnss].systems: 'X' is not one of G R E C J I");
  expect_error(with("\"E1C\"]", "\"L1C\"]"), "s.toml:25: [gnss].signals: \"L1C\" is not a signal code");
  expect_error(with("\"E1C\"]", "1]"), "s.toml:25: [gnss].signals must be signal codes");
  expect_error(with("motion = \"static\"", "motion = \"static\"\nstatic_start_s = 60"),
               "s.toml:27: [gnss].static_start_s is for motion = \"kinematic\" (a static run is static throughout)");
  expect_error(with("\"continuous\"", "\"hold\""),
               "s.toml:29: [gnss].ambiguity_mode = \"hold\" is not one of: fix-and-hold, continuous");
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

// [reference] (docs/survey-file.md): the sensor against another attitude source, instead of
// the antennas.
constexpr const char* kReferenceSurvey = R"([sensor]
file = "gyro.log"
max_gap_s = 0.5

[reference]
file = "logs/ins.log"
time_source = "logger"
latency_s = -0.1
flip_roll = true
heading_offset_deg = 0.5
date = "2014-08-01"
clock_files = ["logs/gps.log", "/abs/zda.log"]
)";

TEST(Survey, ReferenceReadsEveryKey) {
  const Survey s = parse_survey(kReferenceSurvey, "trial/survey.toml");
  EXPECT_TRUE(s.antennas.empty());
  ASSERT_TRUE(s.sensor && s.reference);
  EXPECT_EQ(s.sensor->file, "trial/gyro.log");
  const SensorSection& r = s.reference->source;
  EXPECT_EQ(r.file, "trial/logs/ins.log");
  EXPECT_EQ(r.time_source, SensorTimeSource::logger);
  EXPECT_DOUBLE_EQ(r.latency_s, -0.1);
  EXPECT_TRUE(r.flip_roll);
  EXPECT_FALSE(r.flip_pitch);
  EXPECT_DOUBLE_EQ(r.heading_offset_deg, 0.5);
  ASSERT_TRUE(r.date);
  EXPECT_EQ(r.date->month, 8);
  EXPECT_EQ(s.reference->clock_files, (std::vector<std::string>{"trial/logs/gps.log", "/abs/zda.log"}));
}

TEST(Survey, AntennasOrReference) {
  expect_error("[sensor]\nfile = \"a\"\n", "s.toml: no [antennas] section (nor a [reference] to compare the sensor with)");
  const std::string reference = kReferenceSurvey;
  expect_error(std::string(kPaperSurvey) + reference.substr(reference.find("[reference]")),
               "s.toml:2: [antennas] and [reference] cannot both be given");
  for (const char* section : {"gnss", "adjustment", "soundings", "plan"}) {
    expect_error(reference + "[" + section + "]\n", "s.toml:13: [" + std::string(section) + "] and [reference] cannot both be given");
  }
  expect_error(reference.substr(reference.find("[reference]")), "s.toml:1: [reference] needs a [sensor] section");
  expect_error(reference + "max_gap_s = 1\n", "s.toml:13: unknown key 'max_gap_s' in [reference]");
  auto replaced = [&](std::string_view from, std::string_view to) {
    const std::size_t at = reference.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? reference : reference.substr(0, at) + std::string(to) + reference.substr(at + from.size());
  };
  expect_error(replaced("file = \"logs/ins.log\"", "format = \"nmea\""), "s.toml:5: [reference] needs file = ");
  expect_error(replaced("\"/abs/zda.log\"", "3"), "s.toml:12: [reference].clock_files must be file names");
}

// [plan] (docs/survey-file.md): the inputs of attcal plan.
TEST(Survey, PlanSectionIsOptionalWithDocumentedDefaults) {
  EXPECT_FALSE(parse_survey(kPaperSurvey, "s.toml").plan.has_value());
  EXPECT_EQ(parse_survey(kPaperSurvey, "s.toml").last_line, 35u);
  const Survey s = parse_survey(std::string(kPaperSurvey) + "[plan]\ngnss_sigma_enu_m = [0.004, 0.003, 0.008]\n", "s.toml");
  ASSERT_TRUE(s.plan.has_value());
  EXPECT_EQ(s.plan->line, 36u);
  EXPECT_EQ(s.plan->gnss_sigma_enu_m, Eigen::Vector3d(0.004, 0.003, 0.008));
  EXPECT_DOUBLE_EQ(s.plan->heading_step_deg, 15.0);
  EXPECT_DOUBLE_EQ(s.plan->pitch_amplitude_deg, 5.0);
  EXPECT_DOUBLE_EQ(s.plan->roll_amplitude_deg, 10.0);
  EXPECT_DOUBLE_EQ(s.plan->duration_s, 3600.0);
  EXPECT_DOUBLE_EQ(s.plan->rate_hz, 1.0);
  EXPECT_DOUBLE_EQ(s.plan->correlation_time_s, 0.0);
  EXPECT_DOUBLE_EQ(s.plan->confidence, 0.95);
  EXPECT_DOUBLE_EQ(s.plan->sensor_noise_heading_arcsec, 0.0);
}

TEST(Survey, PlanSectionReadsEveryKey) {
  const Survey s = parse_survey(std::string(kPaperSurvey) + R"([plan]
gnss_sigma_enu_m = [0.004, 0.003, 1]
heading_step_deg = 30
pitch_amplitude_deg = 3
roll_amplitude_deg = 0
duration_s = 1200
rate_hz = 5
correlation_time_s = 20
confidence = 0.99
sensor_noise_arcsec = { heading = 60, pitch = 20, roll = 25 }
)",
                                "s.toml");
  ASSERT_TRUE(s.plan.has_value());
  EXPECT_EQ(s.plan->gnss_sigma_enu_m, Eigen::Vector3d(0.004, 0.003, 1.0));
  EXPECT_DOUBLE_EQ(s.plan->heading_step_deg, 30.0);
  EXPECT_DOUBLE_EQ(s.plan->pitch_amplitude_deg, 3.0);
  EXPECT_DOUBLE_EQ(s.plan->roll_amplitude_deg, 0.0);
  EXPECT_DOUBLE_EQ(s.plan->duration_s, 1200.0);
  EXPECT_DOUBLE_EQ(s.plan->rate_hz, 5.0);
  EXPECT_DOUBLE_EQ(s.plan->correlation_time_s, 20.0);
  EXPECT_DOUBLE_EQ(s.plan->confidence, 0.99);
  EXPECT_DOUBLE_EQ(s.plan->sensor_noise_heading_arcsec, 60.0);
  EXPECT_DOUBLE_EQ(s.plan->sensor_noise_pitch_arcsec, 20.0);
  EXPECT_DOUBLE_EQ(s.plan->sensor_noise_roll_arcsec, 25.0);
}

TEST(Survey, BadPlanValuesNameFileAndLine) {
  const std::string base = std::string(kPaperSurvey) + "[plan]\n";  // [plan] on line 36
  expect_error(base + "heading_step_deg = 10\n", "s.toml:36: [plan] needs gnss_sigma_enu_m = [e, n, u]");
  const std::string sigma = "gnss_sigma_enu_m = [0.005, 0.005, 0.01]\n";  // line 37
  expect_error(base + sigma + "colour = 1\n", "s.toml:38: unknown key 'colour' in [plan]");
  expect_error(base + "gnss_sigma_enu_m = [0.005, 0.005]\n", "s.toml:37: [plan].gnss_sigma_enu_m must have three numbers");
  expect_error(base + "gnss_sigma_enu_m = [0.005, \"a\", 0.01]\n", "s.toml:37: [plan].gnss_sigma_enu_m must have three");
  expect_error(base + "gnss_sigma_enu_m = [0.005, 0.0, 0.01]\n", "s.toml:37: [plan].gnss_sigma_enu_m[1] = 0.000000 is out");
  expect_error(base + "gnss_sigma_enu_m = 0.005\n", "s.toml:37: [plan].gnss_sigma_enu_m must be an array");
  expect_error(base + sigma + "heading_step_deg = 0\n", "s.toml:38: [plan].heading_step_deg = 0.000000 is out of range");
  expect_error(base + sigma + "heading_step_deg = 91\n", "s.toml:38: [plan].heading_step_deg");
  expect_error(base + sigma + "pitch_amplitude_deg = -1\n", "s.toml:38: [plan].pitch_amplitude_deg");
  expect_error(base + sigma + "roll_amplitude_deg = 46\n", "s.toml:38: [plan].roll_amplitude_deg");
  expect_error(base + sigma + "duration_s = 0\n", "s.toml:38: [plan].duration_s");
  expect_error(base + sigma + "rate_hz = -1\n", "s.toml:38: [plan].rate_hz");
  expect_error(base + sigma + "duration_s = 0.5\n", "s.toml:38: [plan] duration_s * rate_hz = 0.5");
  expect_error(base + sigma + "correlation_time_s = -2\n", "s.toml:38: [plan].correlation_time_s");
  expect_error(base + sigma + "confidence = 1\n", "s.toml:38: [plan].confidence");
  expect_error(base + sigma + "confidence = \"high\"\n", "s.toml:38: [plan].confidence must be a number");
  expect_error(base + sigma + "sensor_noise_arcsec = { heading = -5 }\n", "s.toml:38: [plan.sensor_noise_arcsec].heading");
  expect_error(base + sigma + "sensor_noise_arcsec = { yaw = 5 }\n", "s.toml:38: unknown key 'yaw' in [plan.sensor_noise_arcsec]");
}

TEST(MotionDescription, NamesStaticKinematicAndAStaticStart) {
  EXPECT_EQ(motion_description(false, 0.0), "static");
  EXPECT_EQ(motion_description(false, 600.0), "static");  // a static start means nothing without motion
  EXPECT_EQ(motion_description(true, 0.0), "kinematic");
  EXPECT_EQ(motion_description(true, 600.0), "static for the first 600 s, then kinematic");
  EXPECT_EQ(motion_description(true, 0.5), "static for the first 0.5 s, then kinematic");
}

}  // namespace
}  // namespace attcal::io
