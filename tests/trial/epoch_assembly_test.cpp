// SPDX-License-Identifier: MIT
#include "attcal/trial/epoch_assembly.hpp"

#include <gtest/gtest.h>

namespace attcal::trial {
namespace {

io::PositionLog log_at(std::initializer_list<double> seconds) {
  io::PositionLog log;
  std::size_t line = 1;
  for (double s : seconds) {
    io::PositionRecord r;
    r.ecef_m.setZero();
    r.cov_ecef_m2.setIdentity();
    r.time = Time(0, TimeScale::gpst).plus_seconds(s);
    r.line = line++;
    log.records.push_back(r);
  }
  log.data_lines = log.records.size();
  return log;
}

TEST(EpochAssembly, MatchesWithinTheOffsetAndKeepsEveryEpoch) {
  const std::vector<io::PositionLog> logs = {log_at({1.0, 2.0, 3.0}), log_at({1.003, 2.0, 4.0}),
                                             log_at({0.999, 2.01, 3.0})};
  const AssembledEpochs a = assemble_epochs(logs, 0.005);
  // Epoch opening at 0.999 takes 1.0 and 1.003; 2.0 takes 2.0 and 2.0 but not 2.01 (0.01 away).
  ASSERT_EQ(a.epochs.size(), 5u);
  EXPECT_NE(a.epochs[0].antenna[0], nullptr);
  EXPECT_NE(a.epochs[0].antenna[1], nullptr);
  EXPECT_NE(a.epochs[0].antenna[2], nullptr);
  EXPECT_DOUBLE_EQ(a.epochs[0].time.seconds(), 1.0);  // antenna 1's time
  EXPECT_EQ(a.epochs[1].antenna[2], nullptr);
  EXPECT_NE(a.epochs[2].antenna[2], nullptr);  // 2.01 alone
  EXPECT_EQ(a.epochs[2].antenna[0], nullptr);
  EXPECT_DOUBLE_EQ(a.epochs[2].time.seconds(), 2.01);  // no antenna 1: the epoch's earliest record
  EXPECT_EQ(a.epochs[4].antenna[1]->time.seconds(), 4.0);
  // Every record is in exactly one epoch.
  std::size_t placed = 0;
  for (const GnssEpoch& e : a.epochs) {
    for (const auto* r : e.antenna) placed += r != nullptr;
  }
  EXPECT_EQ(placed, 9u);
}

TEST(EpochAssembly, DuplicateRecordsAreCountedNotLost) {
  const std::vector<io::PositionLog> logs = {log_at({1.0, 1.001, 2.0}), log_at({1.0, 2.0}), log_at({1.0, 2.0})};
  const AssembledEpochs a = assemble_epochs(logs, 0.005);
  ASSERT_EQ(a.epochs.size(), 2u);
  EXPECT_EQ(a.duplicates[0].count("duplicate epoch"), 1u);
  EXPECT_EQ(a.duplicates[0].reasons().at("duplicate epoch").examples.front(), 2u);
  EXPECT_EQ(a.duplicates[1].total(), 0u);
}

TEST(EpochAssembly, OutOfOrderFilesAreMerged) {
  const std::vector<io::PositionLog> logs = {log_at({3.0, 1.0, 2.0}), log_at({1.0, 2.0, 3.0}), log_at({2.0, 3.0, 1.0})};
  const AssembledEpochs a = assemble_epochs(logs, 0.0);
  ASSERT_EQ(a.epochs.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    for (const auto* r : a.epochs[i].antenna) {
      ASSERT_NE(r, nullptr);
      EXPECT_DOUBLE_EQ(r->time.seconds(), static_cast<double>(i + 1));
    }
  }
}

}  // namespace
}  // namespace attcal::trial
