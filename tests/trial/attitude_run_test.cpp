// SPDX-License-Identifier: MIT
#include "attcal/trial/attitude_run.hpp"

#include <gtest/gtest.h>

#include <optional>

#include <random>

#include "attcal/attitude/gauss_helmert.hpp"
#include "attcal/core/angle.hpp"
#include "attcal/geodesy/local_level.hpp"
#include "attcal/io/survey.hpp"
#include "attcal/trial/epoch_observations.hpp"
#include "attcal/trial/trial_run.hpp"
#include "support/attitude_matchers.hpp"

namespace attcal::trial {
namespace {

// The paper's Table 1, BF metres.
const std::vector<Eigen::Vector3d> kTable1 = {
    {0.0, 0.0, 0.0}, {0.1993, 14.3875, -0.0024}, {15.0519, 0.1483, -0.1075}, {14.8971, 14.2538, 0.8699}};

AntennaGeometry table1_geometry() {
  AntennaGeometry g;
  g.names = {"A1", "A2", "A3", "A4"};
  g.bf_m = kTable1;
  g.survey_sigma_m = 0.001;
  return g;
}

// Antenna ECEF positions for a vessel whose antenna 1 is at `a1` with marine attitude `m`:
// x_i = x_1 + R_ll^T R(h,p,r)^T b_i, the LL frame at antenna 1 of this epoch.
std::vector<Eigen::Vector3d> antenna_positions(const geodesy::Geodetic& a1, const attitude::MarineAttitude& m) {
  const Eigen::Vector3d x1 = geodesy::ecef_from_geodetic(a1);
  const geodesy::LocalLevelFrame ll(x1);
  const Eigen::Matrix3d r = attitude::rotation_ll_to_bf(attitude::to_paper(m));
  std::vector<Eigen::Vector3d> x;
  for (const Eigen::Vector3d& b : kTable1) x.push_back(x1 + ll.ll_from_ecef().transpose() * (r.transpose() * b));
  return x;
}

struct Track {
  std::vector<io::PositionLog> logs{4};
  std::vector<attitude::MarineAttitude> truth;
};

// A straight track heading 045 over `length_m`, one epoch per second, with a gentle motion.
// Positions carry noise of sigma_m per axis; their stated covariance is that, or 1 mm for
// noiseless tracks (a zero covariance is not a valid observation).
Track make_track(double length_m, int epochs, double sigma_m, std::uint64_t seed) {
  Track t;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  const geodesy::Geodetic start{deg_to_rad(26.5), deg_to_rad(54.0), 2.0};
  const double stated_sigma_m = sigma_m > 0.0 ? sigma_m : 0.001;
  const Eigen::Matrix3d cov = Eigen::Matrix3d::Identity() * stated_sigma_m * stated_sigma_m;
  for (int k = 0; k < epochs; ++k) {
    const double s = length_m * k / (epochs - 1);
    const double north = s * std::cos(deg_to_rad(45.0)), east = s * std::sin(deg_to_rad(45.0));
    const geodesy::Geodetic a1{start.lat_rad + north / 6378137.0,
                               start.lon_rad + east / (6378137.0 * std::cos(start.lat_rad)), 2.0};
    const attitude::MarineAttitude m{deg_to_rad(45.0 + 2.0 * std::sin(0.1 * k)), deg_to_rad(1.5 * std::sin(0.5 * k)),
                                     deg_to_rad(3.0 * std::cos(0.4 * k))};
    t.truth.push_back(m);
    const auto x = antenna_positions(a1, m);
    for (std::size_t i = 0; i < 4; ++i) {
      io::PositionRecord r;
      r.time = Time::from_gps_week_tow(2300, 1000.0 + k);
      r.ecef_m = x[i] + sigma_m * Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      r.cov_ecef_m2 = cov;
      r.quality = io::PositionQuality::fixed;
      r.line = static_cast<std::size_t>(k + 1);
      t.logs[i].records.push_back(r);
    }
  }
  for (auto& log : t.logs) log.data_lines = log.records.size();
  return t;
}

TEST(AttitudeRun, PerEpochLocalLevelFrameHasNoBiasOverTenKilometres) {
  Track t = make_track(10000.0, 11, 0.0, 1);
  const AttitudeRun run = solve_attitude(t.logs, table1_geometry(), SolveOptions{}, 0.005);
  ASSERT_EQ(run.solved, t.truth.size());
  for (std::size_t k = 0; k < t.truth.size(); ++k) {
    // Noiseless positions: exact up to round-off of ECEF coordinates (~1e-9 m over 15 m).
    EXPECT_ANGLE_NEAR(run.epochs[k].attitude.heading_rad, t.truth[k].heading_rad, 1e-3);
    EXPECT_ANGLE_NEAR(run.epochs[k].attitude.pitch_rad, t.truth[k].pitch_rad, 1e-3);
    EXPECT_ANGLE_NEAR(run.epochs[k].attitude.roll_rad, t.truth[k].roll_rad, 1e-3);
  }
  // The same last epoch resolved in a frame fixed at the track's start is off by arc minutes
  // (the normal turns by 10 km / R = 5.4'): this is what the per-epoch frame avoids.
  const geodesy::LocalLevelFrame fixed(t.logs[0].records.front().ecef_m);
  attitude::EpochObservations obs;
  std::vector<const io::PositionRecord*> last;
  for (const auto& log : t.logs) last.push_back(&log.records.back());
  obs = epoch_observations(last, kTable1, 0.001, io::BaselineCovariance::correlated);
  const geodesy::LocalLevelFrame moving(last[0]->ecef_m);
  for (Eigen::Index i = 0; i < obs.ll_m.cols(); ++i) {
    obs.ll_m.col(i) = fixed.vector_to_ll(moving.ll_from_ecef().transpose() * obs.ll_m.col(i));
  }
  const attitude::GaussHelmertSolution wrong = attitude::solve_gauss_helmert(obs);
  ASSERT_TRUE(wrong.ok());
  const Eigen::Matrix3d r_true = attitude::rotation_ll_to_bf(attitude::to_paper(t.truth.back()));
  EXPECT_GT(rad_to_arcsec(attitude::rotation_angle_between(attitude::rotation_ll_to_bf(wrong.angles), r_true)), 300.0);
}

TEST(AttitudeRun, EpochObservationsAreInTheFrameOfTheCoordinatesAntennaOneWasReadAs) {
  // A record read as latitude, longitude and height keeps them, and its local-level frame is
  // theirs: with antenna 1's own coordinates (those GeographicLib gives back from its ECEF
  // point) the observations are those without; with the coordinates of another place, the
  // baselines are resolved in that place's frame, and that place is what antenna1 reports.
  const Track t = make_track(200.0, 2, 0.0, 3);
  std::vector<io::PositionRecord> records;
  for (const auto& log : t.logs) records.push_back(log.records.back());
  const auto observations = [&](const std::optional<geodesy::Geodetic>& antenna1, geodesy::Geodetic* reported) {
    std::vector<io::PositionRecord> r = records;
    r[0].geodetic = antenna1;
    std::vector<const io::PositionRecord*> p;
    for (const io::PositionRecord& x : r) p.push_back(&x);
    return epoch_observations(p, kTable1, 0.001, io::BaselineCovariance::correlated, reported);
  };
  const attitude::EpochObservations plain = observations(std::nullopt, nullptr);
  const attitude::EpochObservations own = observations(geodesy::geodetic_from_ecef(records[0].ecef_m), nullptr);
  EXPECT_EQ(own.ll_m, plain.ll_m);
  EXPECT_EQ(own.cov_ll_m2, plain.cov_ll_m2);
  const geodesy::Geodetic other{deg_to_rad(-33.0), deg_to_rad(151.0), 10.0};
  geodesy::Geodetic reported;
  const attitude::EpochObservations moved = observations(other, &reported);
  EXPECT_EQ(reported.lat_rad, other.lat_rad);
  EXPECT_EQ(reported.lon_rad, other.lon_rad);
  const Eigen::Matrix3d r_other = geodesy::enu_from_ecef(other.lat_rad, other.lon_rad);
  for (Eigen::Index i = 0; i < moved.ll_m.cols(); ++i) {
    const Eigen::Vector3d baseline_ecef = records[static_cast<std::size_t>(i) + 1].ecef_m - records[0].ecef_m;
    EXPECT_LT((moved.ll_m.col(i) - r_other * baseline_ecef).norm(), 1e-9) << i;
    EXPECT_GT((moved.ll_m.col(i) - plain.ll_m.col(i)).norm(), 1.0) << i;
  }
}

// Per-antenna position errors make the baselines correlate through antenna 1. With that
// correlation modelled, the attitude error is consistent with its covariance (NEES ~ chi2(3));
// the paper's block-diagonal model misstates it.
double mean_nees(io::BaselineCovariance model, int trials) {
  Track t = make_track(200.0, trials, 0.005, 7);
  SolveOptions options;
  options.covariance = model;
  options.exclude_outliers = false;  // keep every epoch: false alarms would bias the sample
  AntennaGeometry g = table1_geometry();
  g.survey_sigma_m = 1e-6;  // the body frame known exactly: only GNSS noise
  const AttitudeRun run = solve_attitude(t.logs, g, options, 0.005);
  double sum = 0.0;
  for (std::size_t k = 0; k < t.truth.size(); ++k) {
    const auto& e = run.epochs[k];
    EXPECT_TRUE(e.solved) << e.status;
    const Eigen::Vector3d err(wrap_pi(e.attitude.heading_rad - t.truth[k].heading_rad),
                              e.attitude.pitch_rad - t.truth[k].pitch_rad, e.attitude.roll_rad - t.truth[k].roll_rad);
    sum += err.dot(e.covariance_rad2.ldlt().solve(err));
  }
  return sum / static_cast<double>(trials);
}

TEST(AttitudeRun, CorrelationThroughAntennaOneIsConsistent) {
  const int trials = 1500;
  // Mean of chi2(3) over 1500 trials: 3 +- 2.576 sqrt(6 / 1500) (99 %).
  const double band = 2.576 * std::sqrt(6.0 / trials);
  const double correlated = mean_nees(io::BaselineCovariance::correlated, trials);
  EXPECT_NEAR(correlated, 3.0, band);
  const double independent = mean_nees(io::BaselineCovariance::independent, trials);
  EXPECT_GT(std::abs(independent - 3.0), band) << independent;
}

TEST(AttitudeRun, EveryEpochIsSolvedOrCountedWithItsReason) {
  Track t = make_track(100.0, 20, 0.002, 3);
  t.logs[0].records.erase(t.logs[0].records.begin() + 3);  // antenna 1 missing at epoch 4
  t.logs[1].records[5].quality = io::PositionQuality::floating;
  t.logs[2].records[5].quality = io::PositionQuality::floating;  // two antennas float at epoch 6
  t.logs[0].records[8].quality = io::PositionQuality::single;
  const AttitudeRun run = solve_attitude(t.logs, table1_geometry(), SolveOptions{}, 0.005);
  EXPECT_EQ(run.epochs.size(), 20u);
  EXPECT_EQ(run.solved + run.rejected_epochs.total(), run.epochs.size());
  EXPECT_EQ(run.rejected_epochs.count(kAntenna1Missing), 1u);
  EXPECT_EQ(run.rejected_epochs.count(kTooFewAntennas), 1u);
  EXPECT_EQ(run.rejected_epochs.count(kAntenna1BelowQuality), 1u);
  EXPECT_EQ(run.solved, 17u);
}

// Regression (tests/bad_input survey_identical_coordinates): an adjustment that stops at its
// iteration limit has no rejection, and its epoch was reported unsolved with status "ok".
TEST(AttitudeRun, UnconvergedEpochIsCountedAsNotConverged) {
  Track t = make_track(100.0, 6, 0.003, 11);
  SolveOptions options;
  options.adjustment.max_iterations = 1;  // one step from the closed form cannot meet 1e-10 rad
  const AttitudeRun run = solve_attitude(t.logs, table1_geometry(), options, 0.005);
  EXPECT_EQ(run.solved, 0u);
  EXPECT_EQ(run.rejected_epochs.count(kNotConverged), 6u);
  EXPECT_EQ(run.rejected_epochs.count(kStatusOk), 0u);
  for (const attitude::EpochAttitude& e : run.epochs) EXPECT_EQ(e.status, kNotConverged);
}

// [adjustment] max_angle_sd_deg reaches the adjustment: 2 mm noise on 14-21 m baselines predicts
// sd of about 2e-3 / 14 rad = 29", so a 1" bound rejects every epoch as weak geometry and the
// default 1 degree none.
TEST(AttitudeRun, SurveyBoundOnPredictedPrecisionRejectsWeakEpochs) {
  const std::string antennas = R"(
[antennas]
[[antennas.antenna]]
name = "A1"
xyz_m = [0, 0, 0]
positions = "a1.pos"
[[antennas.antenna]]
name = "A2"
xyz_m = [0.2, 14.4, 0]
positions = "a2.pos"
[[antennas.antenna]]
name = "A3"
xyz_m = [15.1, 0.1, -0.1]
positions = "a3.pos"
)";
  const Track t = make_track(100.0, 8, 0.002, 17);
  const SolveOptions strict = solve_options(io::parse_survey(antennas + "[adjustment]\nmax_angle_sd_deg = 2.7778e-4\n", "s.toml"));
  const AttitudeRun weak = solve_attitude(t.logs, table1_geometry(), strict, 0.005);
  EXPECT_EQ(weak.solved, 0u);
  EXPECT_EQ(weak.rejected_epochs.count(attitude::to_string(attitude::Rejection::weak_geometry)), 8u);
  const AttitudeRun normal = solve_attitude(t.logs, table1_geometry(), solve_options(io::parse_survey(antennas, "s.toml")), 0.005);
  EXPECT_EQ(normal.solved, 8u);
}

TEST(AttitudeRun, ThreeAntennasStillSolve) {
  Track t = make_track(100.0, 5, 0.0, 3);
  t.logs[3].records.clear();
  const AttitudeRun run = solve_attitude(t.logs, table1_geometry(), SolveOptions{}, 0.005);
  ASSERT_EQ(run.solved, 5u);
  EXPECT_EQ(run.epochs[0].antennas, 3);
  EXPECT_ANGLE_NEAR(run.epochs[2].attitude.heading_rad, t.truth[2].heading_rad, 1e-3);
}

TEST(AttitudeRun, BlunderedAntennaIsExcludedByDataSnooping) {
  Track t = make_track(100.0, 10, 0.002, 5);
  t.logs[2].records[4].ecef_m += Eigen::Vector3d(0.06, -0.05, 0.04);  // A3 off by 9 cm
  const AttitudeRun run = solve_attitude(t.logs, table1_geometry(), SolveOptions{}, 0.005);
  ASSERT_TRUE(run.epochs[4].solved);
  EXPECT_EQ(run.epochs[4].excluded_antenna, "A3");
  EXPECT_EQ(run.epochs[4].antennas, 3);
  EXPECT_EQ(run.excluded_antennas.count("A3"), 1u);
}

TEST(AttitudeRun, SurveySensitivitiesFollowTheAntennasEachEpochWasSolvedWith) {
  // survey_sensitivities solves each epoch again: with the run's options it gives every epoch
  // its J, the excluded antenna's columns zero; with options that solve an epoch otherwise (no
  // data snooping: four antennas instead of three) that epoch has none, the others the same J;
  // with another covariance model (the same antennas, another attitude) no epoch has one.
  Track t = make_track(100.0, 10, 0.002, 5);
  t.logs[2].records[4].ecef_m += Eigen::Vector3d(0.06, -0.05, 0.04);  // A3 off by 9 cm
  const AttitudeRun run = solve_attitude(t.logs, table1_geometry(), SolveOptions{}, 0.005);
  ASSERT_EQ(run.epochs[4].excluded_antenna, "A3");
  const std::vector<Eigen::MatrixXd> j = survey_sensitivities(run, {SolveOptions{}, 0.005});
  ASSERT_EQ(j.size(), 10u);
  for (std::size_t i = 0; i < j.size(); ++i) {
    ASSERT_EQ(j[i].rows(), 3) << "epoch " << i;
    ASSERT_EQ(j[i].cols(), 9) << "epoch " << i;
    // Columns 3-5 are A3's: zero where it was excluded, its sensitivity elsewhere.
    EXPECT_EQ(j[i].middleCols<3>(3).isZero(0.0), i == 4) << "epoch " << i;
  }
  SolveOptions keep_all;
  keep_all.exclude_outliers = false;
  const std::vector<Eigen::MatrixXd> other = survey_sensitivities(run, {keep_all, 0.005});
  ASSERT_EQ(other.size(), 10u);
  for (std::size_t i = 0; i < other.size(); ++i) {
    if (i == 4) {
      EXPECT_EQ(other[i].size(), 0) << "solved with four antennas, not the run's three";
    } else {
      EXPECT_EQ(other[i], j[i]) << "epoch " << i;
    }
  }
  SolveOptions block_diagonal;
  block_diagonal.covariance = io::BaselineCovariance::independent;
  for (const Eigen::MatrixXd& m : survey_sensitivities(run, {block_diagonal, 0.005})) EXPECT_EQ(m.size(), 0);
}

}  // namespace
}  // namespace attcal::trial
