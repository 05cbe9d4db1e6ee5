// SPDX-License-Identifier: MIT
// The attitude-sensor log: valid checksums except the injected corruptions, counted as
// truth.json says; the documented sign conventions; the latency applied in the right direction;
// the stamps on UTC, the dropouts silent.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "attcal/core/angle.hpp"
#include "attcal/sim/simulate.hpp"
#include "attcal/sim/trajectory.hpp"
#include "sim/sim_test_support.hpp"

namespace attcal::sim {
namespace {

/// True when a line's NMEA sentence (after an optional logger tag) ends in '*hh' and hh is the
/// XOR of the characters between '$' and '*'. Written here, independent of the simulator.
bool checksum_ok(const std::string& line) {
  const std::size_t dollar = line.find('$');
  const std::size_t star = line.rfind('*');
  if (dollar == std::string::npos || star == std::string::npos || star < dollar || star + 3 != line.size()) return false;
  unsigned x = 0;
  for (std::size_t i = dollar + 1; i < star; ++i) x ^= static_cast<unsigned char>(line[i]);
  return std::stoul(line.substr(star + 1), nullptr, 16) == x;
}

/// The sentence's comma fields (without the checksum).
std::vector<std::string> fields(const std::string& line) {
  const std::size_t dollar = line.find('$');
  return testing::split(line.substr(dollar + 1, line.rfind('*') - dollar - 1), ',');
}

nlohmann::json truth_json(const std::string& dir) { return nlohmann::json::parse(testing::read_text(dir + "/truth.json")); }

Scenario still_vessel(double roll_deg, double pitch_deg) {
  Scenario sc = testing::noiseless(5.0);
  sc.motion.roll.clear();
  sc.motion.pitch.clear();
  sc.motion.yaw.clear();
  sc.motion.roll_offset_deg = roll_deg;
  sc.motion.pitch_offset_deg = pitch_deg;
  return sc;
}

TEST(SimSensorFile, ChecksumsAreValidExceptTheCountedCorruptions) {
  for (const SensorFormat f : {SensorFormat::psxn, SensorFormat::pashr}) {
    Scenario sc = testing::short_scenario(600.0);
    sc.sensor.format = f;
    sc.sensor.corrupted_fraction = 0.01;
    const std::string dir = testing::fresh_dir(std::string(to_string(f)));
    const SimulationSummary summary = simulate(sc, dir);
    const auto lines = testing::read_lines(dir + "/mru/mru.nmea");
    std::size_t bad = 0;
    for (const std::string& l : lines) bad += !checksum_ok(l);
    const nlohmann::json truth = truth_json(dir);
    const auto& counts = truth["sensor"]["lines"];
    EXPECT_EQ(lines.size(), counts["written"].get<std::size_t>());
    EXPECT_EQ(bad, counts["corrupted"]["total"].get<std::size_t>());
    EXPECT_EQ(bad, summary.sensor.corrupted());
    EXPECT_EQ(counts["corrupted"]["bad_checksum"].get<std::size_t>() + counts["corrupted"]["truncated"].get<std::size_t>(), bad);
    EXPECT_GT(counts["corrupted"]["bad_checksum"].get<std::size_t>(), 0u);
    EXPECT_GT(counts["corrupted"]["truncated"].get<std::size_t>(), 0u);
    // 600 s at 0.030 s: 20000 stamps, 2 gaps of 1.5 s (50 stamps each).
    EXPECT_EQ(counts["stamps"].get<std::size_t>(), 20000u);
    EXPECT_EQ(counts["in_dropouts"].get<std::size_t>(), 100u);
    EXPECT_NEAR(static_cast<double>(bad), 0.01 * 19900.0, 4.5 * std::sqrt(199.0));
  }
}

TEST(SimSensorFile, TruncatedLinesLoseTheirLastAngle) {
  Scenario sc = testing::short_scenario(300.0);
  sc.sensor.corrupted_fraction = 0.05;
  const std::string dir = testing::fresh_dir();
  simulate(sc, dir);
  std::size_t truncated = 0;
  for (const std::string& l : testing::read_lines(dir + "/mru/mru.nmea")) {
    if (l.find('*') != std::string::npos) continue;
    ++truncated;
    EXPECT_LT(testing::split(l.substr(l.find('$')), ',').size(), 5u) << l;  // $PSXN,23,roll,pitch at most
  }
  const nlohmann::json truth = truth_json(dir);
  EXPECT_EQ(truncated, truth["sensor"]["lines"]["corrupted"]["truncated"].get<std::size_t>());
}

TEST(SimSensorFile, PsxnAndTss1WriteRollPortUpAndPitchBowUp) {
  // Marine roll +5 = starboard down = port up; pitch +2 = bow up.
  Scenario sc = still_vessel(5.0, 2.0);
  sc.sensor.format = SensorFormat::psxn;
  std::string dir = testing::fresh_dir("psxn");
  simulate(sc, dir);
  const std::string psxn = testing::read_lines(dir + "/mru/mru.nmea").front();
  EXPECT_EQ(psxn.substr(0, 28), "2018-11-20T06:30:00.011000Z ") << psxn;
  const auto f = fields(psxn);
  ASSERT_EQ(f.size(), 6u) << psxn;
  EXPECT_EQ(f[0], "PSXN");
  EXPECT_EQ(f[1], "23");
  EXPECT_EQ(f[2], "5.00");  // roll, port up
  EXPECT_EQ(f[3], "2.00");  // pitch, bow up
  EXPECT_EQ(f[5], "0.00");  // heave

  sc.sensor.format = SensorFormat::tss1;
  dir = testing::fresh_dir("tss1");
  simulate(sc, dir);
  const std::string tss = testing::read_lines(dir + "/mru/mru.tss").front();
  const std::string s = tss.substr(28);
  ASSERT_EQ(s.size(), 25u) << tss;
  EXPECT_EQ(s, ":000000  0000F 0500  0200");

  sc = still_vessel(-3.25, -1.5);
  dir = testing::fresh_dir("tss1_negative");
  sc.sensor.format = SensorFormat::tss1;
  simulate(sc, dir);
  EXPECT_EQ(testing::read_lines(dir + "/mru/mru.tss").front().substr(28), ":000000  0000F-0325 -0150");
}

TEST(SimSensorFile, TssRollDefinitionIsMeasuredFromTheHorizontal) {
  Scenario sc = still_vessel(10.0, 10.0);
  sc.sensor.format = SensorFormat::csv;
  sc.sensor.decimals = 4;
  sc.sensor.roll_definition = RollDefinition::tss;
  const std::string dir = testing::fresh_dir();
  simulate(sc, dir);
  const auto row = testing::split(testing::read_lines(dir + "/mru/mru.csv")[1], ',');
  EXPECT_NEAR(std::stod(row[3]), rad_to_deg(std::asin(std::sin(deg_to_rad(10.0)) * std::cos(deg_to_rad(10.0)))), 1e-4);
  EXPECT_NE(testing::read_text(dir + "/survey.toml").find("roll_definition = \"tss\""), std::string::npos);
}

TEST(SimSensorFile, ReadingStampedTShowsTheTruthAtTMinusLatency) {
  Scenario sc = testing::noiseless(30.0);
  sc.sensor.format = SensorFormat::csv;
  sc.sensor.decimals = 6;
  sc.sensor.latency_s = 0.25;
  const std::string dir = testing::fresh_dir();
  simulate(sc, dir);
  const auto lines = testing::read_lines(dir + "/mru/mru.csv");
  ASSERT_EQ(lines[0], "time_utc,heading_deg,pitch_deg,roll_deg");
  const Trajectory truth(sc);
  Time start;
  ASSERT_TRUE(parse_iso("2018-11-20T06:30:00", TimeScale::utc, start));
  for (const std::size_t j : {100u, 333u, 700u}) {
    const auto row = testing::split(lines[1 + j], ',');
    Time stamp;
    ASSERT_TRUE(parse_iso(row[0], TimeScale::utc, stamp));
    const double t = seconds_between(stamp, start);
    EXPECT_NEAR(t, 0.011 + 0.030 * static_cast<double>(j), 1e-9);
    const double roll = std::stod(row[3]);
    const double late = rad_to_deg(truth.attitude(t - 0.25).roll_rad);
    EXPECT_NEAR(roll, late, 2e-6) << "row " << j;
    // And not the truth at t or t + latency: roll moves by about 0.1 deg in 0.25 s.
    EXPECT_GT(std::abs(roll - rad_to_deg(truth.attitude(t).roll_rad)), 1e-3);
    EXPECT_GT(std::abs(roll - rad_to_deg(truth.attitude(t + 0.25).roll_rad)), 1e-3);
    EXPECT_NEAR(std::stod(row[1]), rad_to_deg(truth.attitude(t - 0.25).heading_rad), 2e-6);
  }
}

TEST(SimSensorFile, BiasMisalignmentAndScaleShowInTheReadings) {
  Scenario sc = still_vessel(2.0, 1.0);
  sc.sensor.format = SensorFormat::csv;
  sc.sensor.decimals = 6;
  sc.sensor.bias_deg = {0.3, -0.1, 0.05};
  sc.sensor.misalignment_deg = {0.0, 0.0, 0.0};
  sc.sensor.scale_error = 0.01;
  const std::string dir = testing::fresh_dir();
  simulate(sc, dir);
  const auto row = testing::split(testing::read_lines(dir + "/mru/mru.csv")[1], ',');
  const double course = sc.route.legs.front().heading_deg;
  EXPECT_NEAR(std::stod(row[1]), course + 0.3, 2e-6);
  EXPECT_NEAR(std::stod(row[2]), 1.0 * 1.01 - 0.1, 2e-6);
  EXPECT_NEAR(std::stod(row[3]), 2.0 * 1.01 + 0.05, 2e-6);

  // A misalignment at a level vessel adds to the angles exactly.
  sc = still_vessel(0.0, 0.0);
  sc.sensor.format = SensorFormat::csv;
  sc.sensor.decimals = 6;
  sc.sensor.misalignment_deg = {0.5, -0.2, 0.3};
  const std::string dir2 = testing::fresh_dir("level");
  simulate(sc, dir2);
  const auto level = testing::split(testing::read_lines(dir2 + "/mru/mru.csv")[1], ',');
  EXPECT_NEAR(std::stod(level[1]), course + 0.5, 2e-6);
  EXPECT_NEAR(std::stod(level[2]), -0.2, 2e-6);
  EXPECT_NEAR(std::stod(level[3]), 0.3, 2e-6);
}

TEST(SimSensorFile, PashrCarriesItsOwnUtcTimeOfDay) {
  Scenario sc = testing::noiseless(5.0);
  sc.sensor.format = SensorFormat::pashr;
  const std::string dir = testing::fresh_dir();
  simulate(sc, dir);
  const auto lines = testing::read_lines(dir + "/mru/mru.nmea");
  ASSERT_GT(lines.size(), 3u);
  for (const std::string& l : lines) EXPECT_TRUE(checksum_ok(l)) << l;
  const auto f = fields(lines[2]);
  ASSERT_EQ(f.size(), 12u);
  EXPECT_EQ(f[0], "PASHR");
  EXPECT_EQ(f[1], "063000.071");  // UTC, GPST - 18 s: the .pos epochs read 06:30:18
  EXPECT_EQ(f[3], "T");
  EXPECT_EQ(testing::read_pos(dir + "/gnss/A1.pos").front().time, "06:30:18.000");
}

TEST(SimSensorFile, DropoutsLeaveGapsOfTheirLength) {
  Scenario sc = testing::noiseless(300.0);
  sc.sensor.format = SensorFormat::csv;
  sc.sensor.dropout_count = 3;
  sc.sensor.dropout_length_s = 2.0;
  const std::string dir = testing::fresh_dir();
  simulate(sc, dir);
  const auto lines = testing::read_lines(dir + "/mru/mru.csv");
  Time previous;
  std::size_t gaps = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    Time t;
    ASSERT_TRUE(parse_iso(testing::split(lines[i], ',')[0], TimeScale::utc, t));
    if (i > 1) {
      const double dt = seconds_between(t, previous);
      if (dt > 0.031) {
        ++gaps;
        EXPECT_NEAR(dt, 2.0 + 0.03, 0.031);
      } else {
        EXPECT_NEAR(dt, 0.030, 1e-9);
      }
    }
    previous = t;
  }
  EXPECT_EQ(gaps, 3u);
  const nlohmann::json truth = truth_json(dir);
  EXPECT_EQ(truth["sensor"]["dropouts"].size(), 3u);
}

}  // namespace
}  // namespace attcal::sim
