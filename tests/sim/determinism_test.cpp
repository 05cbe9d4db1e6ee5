// SPDX-License-Identifier: MIT
// The same scenario and seed give byte-identical files; another seed gives other files.
#include <gtest/gtest.h>

#include "attcal/sim/random.hpp"
#include "attcal/sim/simulate.hpp"
#include "sim/sim_test_support.hpp"

namespace attcal::sim {
namespace {

TEST(SimDeterminism, SameSeedGivesByteIdenticalFiles) {
  const Scenario sc = testing::short_scenario(120.0);
  const std::string a = testing::fresh_dir("a");
  const std::string b = testing::fresh_dir("b");
  const SimulationSummary sa = simulate(sc, a);
  const SimulationSummary sb = simulate(sc, b);
  ASSERT_EQ(sa.files, sb.files);
  ASSERT_EQ(sa.files.size(), 1u + 4u + 1u + 2u);  // survey, four .pos, sensor log, truth.csv and .json
  for (const std::string& f : sa.files) {
    const std::string text = testing::read_text(a + "/" + f);
    EXPECT_FALSE(text.empty()) << f;
    EXPECT_EQ(text, testing::read_text(b + "/" + f)) << f;
  }
}

TEST(SimDeterminism, AnotherSeedGivesOtherErrorsOnTheSameTruth) {
  Scenario sc = testing::short_scenario(60.0);
  const std::string a = testing::fresh_dir("a");
  simulate(sc, a);
  sc.trial.seed = 2;
  const std::string b = testing::fresh_dir("b");
  simulate(sc, b);
  for (const char* f : {"gnss/A1.pos", "gnss/A4.pos", "mru/mru.nmea"}) {
    EXPECT_NE(testing::read_text(a + "/" + f), testing::read_text(b + "/" + f)) << f;
  }
  // The motion does not depend on the seed (the q_ columns, missing and float epochs, do).
  const auto ta = testing::read_csv_rows(a + "/truth.csv");
  const auto tb = testing::read_csv_rows(b + "/truth.csv");
  ASSERT_EQ(ta.size(), tb.size());
  for (std::size_t k = 0; k < ta.size(); ++k) {
    EXPECT_EQ(std::vector<std::string>(ta[k].begin(), ta[k].begin() + 9), std::vector<std::string>(tb[k].begin(), tb[k].begin() + 9));
  }
}

TEST(SimRandom, StreamsAreReproducibleAndDistinct) {
  Random a(42, stream_id(Stream::antenna_white, 0));
  Random b(42, stream_id(Stream::antenna_white, 0));
  Random c(42, stream_id(Stream::antenna_white, 1));
  Random d(43, stream_id(Stream::antenna_white, 0));
  for (int i = 0; i < 100; ++i) {
    const std::uint64_t x = a.next_u64();
    EXPECT_EQ(x, b.next_u64());
    EXPECT_NE(x, c.next_u64());
    EXPECT_NE(x, d.next_u64());
  }
}

TEST(SimRandom, DistributionsAreOurOwnAndPinned) {
  // The engine is std::mt19937_64 (sequence fixed by the standard); the distributions are built
  // here, so these values hold on every standard library.
  std::mt19937_64 engine(splitmix64(splitmix64(1) ^ splitmix64(3 ^ 0xA5A5A5A5A5A5A5A5ULL)));
  Random r(1, 3);
  const std::uint64_t w = engine();
  EXPECT_EQ(r.next_u64(), w);
  const double u = r.uniform();
  EXPECT_EQ(u, static_cast<double>(engine() >> 11) / 9007199254740992.0);
  EXPECT_GE(u, 0.0);
  EXPECT_LT(u, 1.0);
  double sum = 0.0, sum_sq = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double z = r.normal();
    sum += z;
    sum_sq += z * z;
  }
  EXPECT_NEAR(sum / n, 0.0, 4.5 / std::sqrt(n));
  EXPECT_NEAR(sum_sq / n, 1.0, 4.5 * std::sqrt(2.0 / n));
}

}  // namespace
}  // namespace attcal::sim
