// SPDX-License-Identifier: MIT
// The simulated geometry is self-consistent: positions read back from the written .pos files,
// resolved in the LL frame at antenna 1 of each epoch and rotated by the truth attitude, give
// back the body-frame coordinates to the print precision of the files.
#include <gtest/gtest.h>

#include <cmath>

#include "attcal/attitude/conventions.hpp"
#include "attcal/core/angle.hpp"
#include "attcal/geodesy/local_level.hpp"
#include "attcal/sim/simulate.hpp"
#include "sim/sim_test_support.hpp"

namespace attcal::sim {
namespace {

using testing::PosLine;

// WGS84 (NIMA TR8350.2): semi-major axis and flattening.
constexpr double kA = 6378137.0;
constexpr double kF = 1.0 / 298.257223563;

/// Largest difference the print precision allows in a baseline between two written positions,
/// per LL axis (m). Each position is rounded to 1e-9 deg in latitude and longitude and 1e-4 m in
/// height, so each end is off by at most half of that: 0.5e-9 deg times the meridian radius
/// (north) or the parallel radius (east), and 0.5e-4 m (up); a baseline takes two ends.
Eigen::Vector3d print_bound_m(double lat_rad, double height_m) {
  const double e2 = kF * (2.0 - kF);
  const double w = std::sqrt(1.0 - e2 * std::sin(lat_rad) * std::sin(lat_rad));
  const double meridian = kA * (1.0 - e2) / (w * w * w) + height_m;
  const double parallel = (kA / w + height_m) * std::cos(lat_rad);
  const double half_quantum_rad = deg_to_rad(0.5e-9);
  const double slack = 1e-7;  // ECEF <-> geodetic round trips and the 1e-9 deg truth angles
  return {2.0 * half_quantum_rad * parallel + slack, 2.0 * half_quantum_rad * meridian + slack, 2.0 * 0.5e-4 + slack};
}

attitude::MarineAttitude truth_attitude(const std::vector<std::string>& row) {
  return {deg_to_rad(std::stod(row[1])), deg_to_rad(std::stod(row[2])), deg_to_rad(std::stod(row[3]))};
}

Eigen::Vector3d ecef(const PosLine& p) {
  return geodesy::ecef_from_geodetic({deg_to_rad(p.lat_deg), deg_to_rad(p.lon_deg), p.height_m});
}

TEST(SimGeometry, NoiselessBaselinesReproduceBodyFrameToPrintPrecision) {
  const Scenario sc = testing::noiseless(600.0);  // the default route: about 2.6 km travelled
  const std::string dir = testing::fresh_dir();
  simulate(sc, dir);
  const auto truth = testing::read_csv_rows(dir + "/truth.csv");
  std::vector<std::vector<PosLine>> pos;
  for (const AntennaSpec& a : sc.antennas.antennas) pos.push_back(testing::read_pos(dir + "/gnss/" + a.name + ".pos"));
  ASSERT_EQ(truth.size(), 601u);
  for (const auto& p : pos) ASSERT_EQ(p.size(), truth.size());

  const Eigen::Vector3d bound = print_bound_m(deg_to_rad(sc.trial.lat_deg), sc.trial.height_m);
  EXPECT_NEAR(bound.x(), 1.0e-4, 0.05e-4);  // ~0.05 mm per end east, ~0.055 mm north, 0.05 mm up
  EXPECT_NEAR(bound.y(), 1.11e-4, 0.05e-4);
  Eigen::Vector3d worst = Eigen::Vector3d::Zero();
  Eigen::Vector3d sum_sq = Eigen::Vector3d::Zero();
  double worst_bf = 0.0;
  std::size_t n = 0;
  for (std::size_t k = 0; k < truth.size(); ++k) {
    const geodesy::LocalLevelFrame ll(ecef(pos[0][k]));  // LL at antenna 1 of this epoch
    const Eigen::Matrix3d r = attitude::rotation_ll_to_bf(attitude::to_paper(truth_attitude(truth[k])));
    for (std::size_t i = 1; i < pos.size(); ++i) {
      ASSERT_EQ(pos[i][k].time, pos[0][k].time);
      const Eigen::Vector3d l = ll.to_ll(ecef(pos[i][k]));
      const Eigen::Vector3d& b = sc.antennas.antennas[i].xyz_m;
      const Eigen::Vector3d d = l - r.transpose() * b;
      for (int axis = 0; axis < 3; ++axis) {
        ASSERT_LE(std::abs(d[axis]), bound[axis]) << "epoch " << k << " antenna " << i << " axis " << axis;
      }
      worst = worst.cwiseMax(d.cwiseAbs());
      sum_sq += d.cwiseAbs2();
      worst_bf = std::max(worst_bf, (r * l - b).norm());
      ++n;
    }
  }
  // The differences are rounding only: uniform rounding of both ends gives an RMS of
  // quantum / sqrt(6) per axis, about 0.045 mm.
  const Eigen::Vector3d rms = (sum_sq / static_cast<double>(n)).cwiseSqrt();
  EXPECT_LT(rms.maxCoeff(), 0.06e-3);
  EXPECT_LT(worst_bf, bound.norm());
  RecordProperty("worst_ll_um", ::testing::PrintToString(1e6 * worst.transpose()));
  RecordProperty("worst_bf_um", ::testing::PrintToString(1e6 * worst_bf));
}

TEST(SimGeometry, StarboardDownRollLowersTheStarboardAntennas) {
  Scenario sc = testing::noiseless(10.0);
  sc.motion.roll.clear();
  sc.motion.pitch.clear();
  sc.motion.yaw.clear();
  sc.motion.roll_offset_deg = 5.0;  // marine roll + = starboard down
  const std::string dir = testing::fresh_dir();
  simulate(sc, dir);
  const PosLine a1 = testing::read_pos(dir + "/gnss/A1.pos").front();
  const PosLine a3 = testing::read_pos(dir + "/gnss/A3.pos").front();
  // A3 is 15.05 m to starboard, 0.11 m below A1: it sinks by about 15.05 sin 5 deg = 1.31 m.
  const double expected = -15.0519 * std::sin(deg_to_rad(5.0)) - 0.1075 * std::cos(deg_to_rad(5.0));
  EXPECT_NEAR(a3.height_m - a1.height_m, expected, 2e-3);
}

TEST(SimGeometry, BowUpPitchRaisesTheBowAntennas) {
  Scenario sc = testing::noiseless(10.0);
  sc.motion.roll.clear();
  sc.motion.pitch.clear();
  sc.motion.yaw.clear();
  sc.motion.pitch_offset_deg = 3.0;
  const std::string dir = testing::fresh_dir();
  simulate(sc, dir);
  const PosLine a1 = testing::read_pos(dir + "/gnss/A1.pos").front();
  const PosLine a2 = testing::read_pos(dir + "/gnss/A2.pos").front();
  EXPECT_NEAR(a2.height_m - a1.height_m, 14.3875 * std::sin(deg_to_rad(3.0)) - 0.0024 * std::cos(deg_to_rad(3.0)), 2e-3);
}

}  // namespace
}  // namespace attcal::sim
