// SPDX-License-Identifier: MIT
// The real logger-tagged logs of ../shared/data/sensor-real/ read completely: every line
// accounted for, the sample counts of its README, times from the logger tags.
#include <gtest/gtest.h>

#include <algorithm>

#include "attcal/io/sensor_log.hpp"
#include "sensor_test_support.hpp"

namespace attcal::io {
namespace {

using testing::deg;
using testing::real_log;

struct RealLog {
  const char* path;
  std::size_t full_samples;     // $PSXN,23
  std::size_t heading_samples;  // $--HDT
  std::size_t quality_lines;    // $PSXN,20, all followed by a $PSXN,23
};

class SensorRealLog : public ::testing::TestWithParam<RealLog> {};

TEST_P(SensorRealLog, ReadsCompletely) {
  const RealLog& p = GetParam();
  const SensorLog log = read_sensor_log(real_log(p.path), {});
  EXPECT_EQ(log.lines_read, 5000u);
  EXPECT_LINES_ACCOUNTED(log);
  const auto full = static_cast<std::size_t>(std::count_if(log.samples.begin(), log.samples.end(), [](const auto& s) {
    return s.has_heading() && s.has_pitch() && s.has_roll();
  }));
  const auto heading_only = static_cast<std::size_t>(std::count_if(
      log.samples.begin(), log.samples.end(), [](const auto& s) { return s.has_heading() && !s.has_roll(); }));
  EXPECT_EQ(full, p.full_samples);
  EXPECT_EQ(heading_only, p.heading_samples);
  EXPECT_EQ(log.samples.size(), full + heading_only);
  EXPECT_EQ(log.lines_used, log.samples.size() + p.quality_lines);
  EXPECT_EQ(log.rejected.total(), log.rejected.count("not an attitude sentence"));
  EXPECT_EQ(log.unchecked, 0u);
  EXPECT_EQ(log.angles_voided, 0u);
  for (std::size_t i = 1; i < log.samples.size(); ++i) {
    ASSERT_FALSE(earlier(log.samples[i].time, log.samples[i - 1].time)) << "line " << log.samples[i].line;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Logs, SensorRealLog,
    ::testing::Values(RealLog{"nbp1406-palmer/NBP1406_seap-2014-08-01", 714, 714, 714},
                      RealLog{"nbp1406-palmer/NBP1406_s330-2014-08-01", 625, 625, 625},
                      RealLog{"nbp1406-palmer/NBP1406_gyr1-2014-08-01", 0, 5000, 0},
                      RealLog{"nbp1406-palmer/NBP1406_PCOD-2014-08-01", 0, 0, 0},
                      RealLog{"nbp1406-palmer/NBP1406_gp02-2014-08-01", 0, 0, 0},
                      RealLog{"nbp1406-palmer/NBP1406_adcp-2014-08-01", 0, 0, 0},
                      RealLog{"skq201822s-sikuliaq/SKQ201822S_gyro_1-2018-12-06", 0, 2000, 0},
                      RealLog{"skq201822s-sikuliaq/SKQ201822S_gyro_2-2018-12-06", 0, 2000, 0},
                      RealLog{"skq201822s-sikuliaq/SKQ201822S_ins_seapath_position-2018-12-06", 500, 500, 500},
                      RealLog{"skq201822s-sikuliaq/SKQ201822S_gnss_cnav-2018-12-06", 0, 0, 0}));

TEST(SensorRealLogValues, SeapathNbp1406) {
  const SensorLog log = read_sensor_log(real_log("nbp1406-palmer/NBP1406_seap-2014-08-01"), {});
  std::vector<attitude::AttitudeSample> psxn;
  for (const auto& s : log.samples) {
    if (s.has_roll()) psxn.push_back(s);
  }
  ASSERT_EQ(psxn.size(), 714u);
  // 2014-08-01T00:00:00.951000Z $PSXN,23,0.58,-1.09,218.83,0.78*1F
  EXPECT_EQ(format_iso(psxn.front().time, 6), "2014-08-01T00:00:00.951000");
  EXPECT_EQ(psxn.front().time.scale(), TimeScale::utc);
  EXPECT_NEAR(deg(psxn.front().roll_rad), 0.58, 1e-12);
  EXPECT_NEAR(deg(psxn.front().pitch_rad), -1.09, 1e-12);
  EXPECT_NEAR(deg(psxn.front().heading_rad), 218.83, 1e-12);
  // 2014-08-01T00:11:53.858000Z $PSXN,23,-0.43,-1.70,219.10,1.39*39 (line 4998)
  EXPECT_EQ(format_iso(psxn.back().time, 3), "2014-08-01T00:11:53.858");
  EXPECT_EQ(psxn.back().line, 4998u);
  EXPECT_NEAR(deg(psxn.back().roll_rad), -0.43, 1e-12);
  // 1 Hz: 714 s between the first and the last, give or take the logger's jitter.
  EXPECT_NEAR(seconds_between(psxn.back().time, psxn.front().time), 713.0, 0.1);
  // README: roll -1.3..+1.9, pitch -5.5..+6.2, heading 217.4..221.1 deg.
  for (const auto& s : psxn) {
    EXPECT_GE(deg(s.roll_rad), -1.35);
    EXPECT_LE(deg(s.roll_rad), 1.95);
    EXPECT_GE(deg(s.pitch_rad), -5.55);
    EXPECT_LE(deg(s.pitch_rad), 6.25);
    EXPECT_GE(deg(s.heading_rad), 217.35);
    EXPECT_LE(deg(s.heading_rad), 221.15);
  }
}

TEST(SensorRealLogValues, SikuliaqStartsMidCycleAndGyroIsZeroPadded) {
  const SensorLog ins = read_sensor_log(real_log("skq201822s-sikuliaq/SKQ201822S_ins_seapath_position-2018-12-06"), {});
  // 2018-12-06T00:00:00.1910Z $PSXN,23,0.16,0.41,92.05,-0.00*29 (line 5)
  ASSERT_GE(ins.samples.size(), 2u);
  EXPECT_EQ(ins.samples[1].line, 5u);
  EXPECT_EQ(format_iso(ins.samples[1].time, 4), "2018-12-06T00:00:00.1910");
  EXPECT_NEAR(deg(ins.samples[1].roll_rad), 0.16, 1e-12);
  const SensorLog gyro = read_sensor_log(real_log("skq201822s-sikuliaq/SKQ201822S_gyro_1-2018-12-06"), {});
  // 2018-12-06T00:00:00.0117Z $HEHDT,092.34,T*13
  ASSERT_FALSE(gyro.samples.empty());
  EXPECT_NEAR(deg(gyro.samples[0].heading_rad), 92.34, 1e-12);
  EXPECT_EQ(format_iso(gyro.samples[0].time, 4), "2018-12-06T00:00:00.0117");
}

}  // namespace
}  // namespace attcal::io
