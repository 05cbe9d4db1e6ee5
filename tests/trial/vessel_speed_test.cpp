// SPDX-License-Identifier: MIT
// Speed over ground from antenna 1's positions (vessel_speed.hpp): a straight track at a known
// speed comes back at that speed; epochs next to a gap, beyond the time offset or outside the
// records have none; and the streaming form fed records and epochs interleaved, as a streamed run
// feeds it, gives exactly the speeds of the whole-log function.

#include "attcal/trial/vessel_speed.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "attcal/core/angle.hpp"
#include "attcal/geodesy/geodetic.hpp"

namespace attcal::trial {
namespace {

constexpr double kSpeedMps = 5.0;
constexpr std::int64_t kStepNs = 100'000'000;  // 10 Hz

// 200 records eastwards at kSpeedMps from 26.5 N 54 E, record `gap` left out; times from
// 2018-11-20 06:30:18 GPST.
io::PositionLog track(std::size_t gap) {
  io::PositionLog log;
  const Eigen::Vector3d origin = geodesy::ecef_from_geodetic({deg_to_rad(26.5), deg_to_rad(54.0), 0.0});
  const Eigen::Matrix3d ecef_from_enu = geodesy::enu_from_ecef(deg_to_rad(26.5), deg_to_rad(54.0)).transpose();
  const Time t0 = Time::from_calendar({2018, 11, 20, 6, 30, 18.0}, TimeScale::gpst);
  for (std::size_t k = 0; k < 200; ++k) {
    if (k == gap) continue;
    io::PositionRecord r;
    r.time = Time(t0.ns() + static_cast<std::int64_t>(k) * kStepNs, TimeScale::gpst);
    r.ecef_m = origin + ecef_from_enu * Eigen::Vector3d(kSpeedMps * 0.1 * static_cast<double>(k), 0.0, 0.0);
    r.cov_ecef_m2 = Eigen::Matrix3d::Identity() * 1e-6;
    r.quality = io::PositionQuality::fixed;
    r.line = k + 1;
    log.records.push_back(r);
  }
  return log;
}

std::vector<Time> epochs_of(const io::PositionLog& log) {
  std::vector<Time> t;
  for (const io::PositionRecord& r : log.records) t.push_back(r.time);
  return t;
}

TEST(VesselSpeed, AStraightTrackComesBackAtItsSpeed) {
  const io::PositionLog log = track(1000);
  const std::vector<Time> epochs = epochs_of(log);
  const std::vector<double> v = vessel_speed_mps(log, epochs, 0.005, io::PositionQuality::fixed);
  ASSERT_EQ(v.size(), epochs.size());
  EXPECT_TRUE(std::isnan(v.front()));  // no record before the first
  EXPECT_TRUE(std::isnan(v.back()));   // nor after the last
  for (std::size_t i = 1; i + 1 < v.size(); ++i) {
    ASSERT_FALSE(std::isnan(v[i])) << i;
    // Over 100 m the ENU frame at each record turns by 1.6e-5 rad from the track's: the horizontal
    // speed differs from 5 m/s by 5 (1 - cos) ~ 1e-9 m/s; 1e-6 covers the rounding of the ECEF
    // coordinates (1e-9 m over 0.2 s) too.
    EXPECT_NEAR(v[i], kSpeedMps, 1e-6) << i;
  }
}

TEST(VesselSpeed, TheHorizontalIsThatOfTheCoordinatesARecordWasReadAs) {
  // Records read as latitude, longitude and height carry them: the ENU frame comes from them, not
  // from converting the ECEF point back. Their own coordinates (those GeographicLib gives back,
  // as without them) give the same speeds; coordinates of another place, that place's horizontal.
  io::PositionLog own = track(1000), elsewhere = track(1000);
  for (io::PositionRecord& r : own.records) r.geodetic = geodesy::geodetic_from_ecef(r.ecef_m);
  const geodesy::Geodetic equator{0.0, 0.0, 0.0};
  for (io::PositionRecord& r : elsewhere.records) r.geodetic = equator;
  const io::PositionLog plain = track(1000);
  const std::vector<Time> epochs = epochs_of(plain);
  const std::vector<double> v_plain = vessel_speed_mps(plain, epochs, 0.005, io::PositionQuality::fixed);
  const std::vector<double> v_own = vessel_speed_mps(own, epochs, 0.005, io::PositionQuality::fixed);
  const std::vector<double> v_elsewhere = vessel_speed_mps(elsewhere, epochs, 0.005, io::PositionQuality::fixed);
  const Eigen::Matrix3d enu_at_equator = geodesy::enu_from_ecef(0.0, 0.0);
  for (std::size_t i = 1; i + 1 < epochs.size(); ++i) {
    EXPECT_EQ(v_own[i], v_plain[i]) << i;
    const Eigen::Vector3d step = plain.records[i + 1].ecef_m - plain.records[i - 1].ecef_m;
    const double expected = (enu_at_equator * step).head<2>().norm() / 0.2;
    EXPECT_NEAR(v_elsewhere[i], expected, 1e-9) << i;
    EXPECT_GT(std::abs(v_elsewhere[i] - kSpeedMps), 0.1) << i;  // the frames differ enough to tell
  }
}

TEST(VesselSpeed, NoSpeedNextToAGapOrAwayFromTheRecords) {
  const io::PositionLog log = track(100);
  std::vector<Time> epochs = epochs_of(log);
  const Time off = epochs[20].plus_seconds(0.05);  // between two records, 50 ms from each
  epochs.insert(epochs.begin() + 21, off);
  const std::vector<double> v = vessel_speed_mps(log, epochs, 0.005, io::PositionQuality::fixed);
  // From epoch 22 on, epoch i is at record i - 1, and record 100 is missing.
  EXPECT_TRUE(std::isnan(v[21]));   // 50 ms from the nearest record
  EXPECT_FALSE(std::isnan(v[99]));   // record 98
  EXPECT_TRUE(std::isnan(v[100]));  // record 99: its next neighbour is 0.2 s away, beyond 1.5 median spacings
  EXPECT_TRUE(std::isnan(v[101]));  // record 101, whose previous neighbour is 0.2 s away
  EXPECT_FALSE(std::isnan(v[102]));  // record 102
}

TEST(VesselSpeed, StreamedInTimeOrderGivesTheWholeLogsSpeeds) {
  io::PositionLog log = track(57);
  // A float record (not used at fixed quality) and an epoch without antenna 1 in the middle.
  log.records[30].quality = io::PositionQuality::floating;
  std::vector<Time> epochs = epochs_of(log);
  epochs.insert(epochs.begin() + 41, epochs[40].plus_seconds(0.03));
  const std::vector<double> whole = vessel_speed_mps(log, epochs, 0.005, io::PositionQuality::fixed);

  VesselSpeed streamed(0.005);
  std::size_t e = 0;
  for (const io::PositionRecord& r : log.records) {
    // Epochs are known once a record after them has been read, as in a streamed run.
    while (e < epochs.size() && earlier(epochs[e], r.time)) streamed.add_epoch(epochs[e++]);
    if (r.quality == io::PositionQuality::fixed) streamed.add_record(r);
  }
  while (e < epochs.size()) streamed.add_epoch(epochs[e++]);
  const std::vector<double> v = streamed.finish();
  ASSERT_EQ(v.size(), whole.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    ASSERT_EQ(std::isnan(v[i]), std::isnan(whole[i])) << i;
    if (!std::isnan(v[i])) {
      EXPECT_EQ(v[i], whole[i]) << i;
    }
  }
  EXPECT_TRUE(std::isnan(v[29]));  // the float record's neighbours
  EXPECT_TRUE(std::isnan(v[41]));  // 30 ms from any record
}

}  // namespace
}  // namespace attcal::trial
