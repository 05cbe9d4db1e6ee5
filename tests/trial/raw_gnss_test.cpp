// SPDX-License-Identifier: MIT
// Raw GNSS into the attitude estimator (trial/raw_gnss.hpp): a carrier-phase run written by
// hand becomes position records at antenna 1's tag with every epoch record accounted for, and
// the observations carry the filter's joint covariance, rotated into the local level at antenna
// 1 block by block (checked against the explicit rotation of the whole stacked matrix).
#include "attcal/trial/raw_gnss.hpp"

#include <gtest/gtest.h>

#include "attcal/geodesy/local_level.hpp"
#include "attcal/trial/epoch_observations.hpp"

namespace attcal::trial {
namespace {

const Eigen::Vector3d kAntenna1{-3961904.0, 3348993.0, 3698211.0};  // m, ECEF, about 35.7 N 139.8 E

// A symmetric positive definite 6 x 6 with correlations between the two baselines.
Eigen::MatrixXd joint(double scale) {
  Eigen::MatrixXd a(6, 6);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) a(i, j) = scale * (1.0 + 0.1 * i + 0.07 * j * j - 0.05 * i * j);
  return a * a.transpose() + Eigen::MatrixXd::Identity(6, 6) * scale * scale;
}

gnss::BaselineRun hand_run() {
  gnss::BaselineRun run;
  for (int k = 0; k < 3; ++k) {
    gnss::BaselineEpoch e;
    e.time = Time(0, TimeScale::gpst).plus_seconds(100.0 + k);
    e.antenna1_ecef_m = kAntenna1 + Eigen::Vector3d(0.5 * k, 0.0, 0.0);
    e.present = {true, k != 1};  // antenna 3 has no epoch record at the second epoch
    e.lines = {20u + 10u * k, 30u + 10u * k, k != 1 ? 40u + 10u * k : 0u};
    e.float_ecef_m = {Eigen::Vector3d(1.0, 14.0, 0.1), Eigen::Vector3d(15.0, 0.2, -0.1)};
    e.float_covariance_m2 = joint(0.01);
    e.fixed = k != 2;  // the third epoch float
    if (e.fixed) {
      e.baseline_fixed = {true, k == 0};  // antenna 3 float at the second
      e.fixed_ecef_m = {Eigen::Vector3d(1.001, 14.002, 0.099), Eigen::Vector3d(15.003, 0.199, -0.101)};
      e.fixed_covariance_m2 = joint(0.001);
    } else {
      e.baseline_fixed = {false, false};
    }
    run.epochs.push_back(e);
  }
  run.counts.unused.resize(3);
  run.counts.unused[2].add(gnss::kNoAntenna1Partner, 45);
  run.counts.unused[1].add(gnss::kEventRecord, 12);
  run.counts.reports.resize(3);
  run.counts.reports[0].rejected.add("malformed epoch line", 7);
  return run;
}

io::Survey three_antennas() {
  io::Survey s;
  s.gnss.format = io::GnssFormat::rinex;
  for (int k = 0; k < 3; ++k) {
    io::SurveyAntenna a;
    a.name = "A" + std::to_string(k + 1);
    a.observations = a.name + ".obs";
    s.antennas.push_back(a);
  }
  return s;
}

TEST(RawGnss, EveryEpochRecordIsARecordOrCounted) {
  const gnss::BaselineRun run = hand_run();
  const std::vector<io::PositionLog> logs = baseline_positions(run, three_antennas());
  ASSERT_EQ(logs.size(), 3u);
  EXPECT_EQ(logs[0].source, "A1.obs");
  EXPECT_EQ(logs[0].records.size(), 3u);
  EXPECT_EQ(logs[1].records.size(), 3u);
  EXPECT_EQ(logs[2].records.size(), 2u);
  // Each file's epoch records as the hand run describes them: antenna 1 three epochs and a
  // malformed record, antenna 2 three and an event record, antenna 3 two and one unpaired.
  EXPECT_EQ(logs[0].data_lines, 4u);
  EXPECT_EQ(logs[1].data_lines, 4u);
  EXPECT_EQ(logs[2].data_lines, 3u);
  EXPECT_EQ(logs[0].rejected.count("malformed epoch line"), 1u);
  EXPECT_EQ(logs[1].rejected.count(gnss::kEventRecord), 1u);
  EXPECT_EQ(logs[2].rejected.count(gnss::kNoAntenna1Partner), 1u);
  // Antenna 1 at its single-point position, fixed; the others at x_1 + b (fixed where fixed).
  EXPECT_EQ(logs[0].records[2].quality, io::PositionQuality::fixed);
  EXPECT_EQ(logs[0].records[1].line, 30u);
  // (ECEF coordinates of 6e6 m round to 1e-9 m.)
  EXPECT_LT((logs[1].records[0].ecef_m - run.epochs[0].antenna1_ecef_m - run.epochs[0].fixed_ecef_m[0]).norm(), 1e-8);
  EXPECT_EQ(logs[1].records[2].quality, io::PositionQuality::floating);
  EXPECT_LT((logs[1].records[2].ecef_m - run.epochs[2].antenna1_ecef_m - run.epochs[2].float_ecef_m[0]).norm(), 1e-8);
  EXPECT_EQ(logs[2].records[1].quality, io::PositionQuality::floating);  // the third epoch
  EXPECT_EQ(logs[2].records[0].line, 40u);
  for (const io::PositionLog& log : logs)
    for (const io::PositionRecord& r : log.records) EXPECT_EQ(r.time, run.epochs[static_cast<std::size_t>(r.time.seconds() - 100.0)].time);
}

TEST(RawGnss, ObservationsCarryTheJointCovariance) {
  AttitudeRun run;
  run.baselines = std::make_shared<const gnss::BaselineRun>(hand_run());
  run.positions = baseline_positions(*run.baselines, three_antennas());
  AssembledEpochs epochs = assemble_epochs(run.positions, 0.005);
  ASSERT_EQ(epochs.epochs.size(), 3u);
  attach_baseline_covariances(epochs, run);
  AntennaGeometry geometry{{"A1", "A2", "A3"}, {{0, 0, 0}, {0.2, 14.4, 0.0}, {15.1, 0.1, -0.1}}, 0.004};

  const GnssEpoch& g = epochs.epochs[0];
  ASSERT_EQ(g.baseline_covariance_ecef_m2, &run.baselines->epochs[0].fixed_covariance_m2);
  EXPECT_EQ(epochs.epochs[2].baseline_covariance_ecef_m2, &run.baselines->epochs[2].float_covariance_m2);
  const std::vector<std::size_t> all{0, 1, 2};
  const attitude::EpochObservations obs = epoch_observations(g, all, geometry, io::BaselineCovariance::correlated);
  // The whole 6 x 6 turned at once by blockdiag(R, R), R the local level at antenna 1.
  const geodesy::LocalLevelFrame ll(run.baselines->epochs[0].antenna1_ecef_m);
  Eigen::MatrixXd r2 = Eigen::MatrixXd::Zero(6, 6);
  r2.topLeftCorner<3, 3>() = ll.ll_from_ecef();
  r2.bottomRightCorner<3, 3>() = ll.ll_from_ecef();
  const Eigen::MatrixXd expected = r2 * run.baselines->epochs[0].fixed_covariance_m2 * r2.transpose();
  EXPECT_LT((obs.cov_ll_m2 - expected).norm(), 1e-15 * expected.norm());
  EXPECT_LT((obs.ll_m.col(1) - ll.ll_from_ecef() * run.baselines->epochs[0].fixed_ecef_m[1]).norm(), 1e-8);
  EXPECT_LT((obs.bf_m.col(1) - geometry.bf_m[2]).norm(), 1e-15);
  EXPECT_NEAR(obs.cov_bf_m2(4, 4), 0.004 * 0.004, 1e-18);

  // Antennas 1 and 3 only: the (3, 3) block alone.
  const std::vector<std::size_t> two{0, 2};
  const attitude::EpochObservations o13 = epoch_observations(g, two, geometry, io::BaselineCovariance::correlated);
  ASSERT_EQ(o13.cov_ll_m2.rows(), 3);
  EXPECT_LT((o13.cov_ll_m2 - expected.block(3, 3, 3, 3)).norm(), 1e-15 * expected.norm());

  // Without the joint covariance the records' own blocks: no correlation between baselines.
  GnssEpoch plain = g;
  plain.baseline_covariance_ecef_m2 = nullptr;
  const attitude::EpochObservations op = epoch_observations(plain, all, geometry, io::BaselineCovariance::correlated);
  EXPECT_LT((op.cov_ll_m2.block(0, 3, 3, 3)).norm(), 1e-18);
  EXPECT_LT((op.cov_ll_m2.block(0, 0, 3, 3) - expected.block(0, 0, 3, 3)).norm(), 1e-15 * expected.norm());
}

}  // namespace
}  // namespace attcal::trial
