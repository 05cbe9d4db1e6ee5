// SPDX-License-Identifier: MIT
#include "attcal/core/tally.hpp"

#include <gtest/gtest.h>

namespace attcal {
namespace {

TEST(RejectionTally, CountsByReasonAndKeepsFirstLines) {
  RejectionTally t;
  for (std::size_t line = 1; line <= 25; ++line) t.add("bad checksum", line);
  t.add("truncated");
  EXPECT_EQ(t.total(), 26u);
  EXPECT_EQ(t.count("bad checksum"), 25u);
  EXPECT_EQ(t.count("truncated"), 1u);
  EXPECT_EQ(t.count("nothing"), 0u);
  const auto& r = t.reasons().at("bad checksum");
  ASSERT_EQ(r.examples.size(), RejectionTally::kExamplesPerReason);
  EXPECT_EQ(r.examples.front(), 1u);
  EXPECT_TRUE(t.reasons().at("truncated").examples.empty());
}

TEST(RejectionTally, MergeAddsCounts) {
  RejectionTally a, b;
  a.add("x", 3);
  b.add("x", 9);
  b.add("y");
  a.merge(b);
  EXPECT_EQ(a.total(), 3u);
  EXPECT_EQ(a.count("x"), 2u);
  EXPECT_EQ(a.reasons().at("x").examples, (std::vector<std::size_t>{3, 9}));
}

TEST(RejectionTally, MergeRenumbersTheExamples) {
  // Epochs 2 and 4 of a subset whose members are the whole's 5, 9, 12, 30; one example past it.
  RejectionTally whole, subset;
  whole.add("x", 1);
  subset.add("x", 2);
  subset.add("y", 4);
  subset.add("y", 7);
  subset.add("y");
  const std::vector<std::size_t> number_of{5, 9, 12, 30};
  whole.merge(subset, number_of);
  EXPECT_EQ(whole.total(), 5u);
  EXPECT_EQ(whole.reasons().at("x").examples, (std::vector<std::size_t>{1, 9}));
  EXPECT_EQ(whole.count("y"), 3u);
  EXPECT_EQ(whole.reasons().at("y").examples, (std::vector<std::size_t>{30}));
}

}  // namespace
}  // namespace attcal
