// SPDX-License-Identifier: MIT
// The .pos files attcal spp writes are read back by the project's RTKLIB reader
// (io/rtklib_pos.hpp): every solution's time, position, quality, satellite count and covariance,
// to the printed resolution.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "attcal/gnss/pos_writer.hpp"
#include "attcal/gnss/rinex_nav_reader.hpp"
#include "attcal/gnss/rinex_obs_reader.hpp"
#include "attcal/io/rtklib_pos.hpp"
#include "gnss/rinex_text.hpp"

namespace attcal::gnss {
namespace {

using testing::shared_path;

TEST(PosWriter, SolutionsReadBackByTheRtklibReader) {
  const std::string dir = shared_path("data/gnss-real/mosaic-x5-1m-static/");
  const NavData nav = read_rinex_nav(dir + "base.nav");
  const EphemerisStore store(nav);
  const SinglePointPositioning spp(store);
  RinexObsReader reader = RinexObsReader::open(dir + "base.obs");
  std::vector<SppSolution> solutions;
  ObsEpoch e;
  while (reader.next(e) && solutions.size() < 60) {
    SppSolution s = spp.solve(reader.header(), e, reader.header().approx_position_ecef_m);
    ASSERT_TRUE(s.valid);
    solutions.push_back(std::move(s));
  }
  PosFileInfo info;
  info.inputs = {dir + "base.obs", dir + "base.nav"};
  info.first = solutions.front().time;
  info.last = solutions.back().time;
  info.systems = "GPS GLONASS Galileo BeiDou QZSS";
  std::string text = format_pos_header(info);
  for (const auto& s : solutions) text += format_pos_line(s);

  const io::PositionLog log = io::parse_rtklib_pos(text, "spp.pos");
  ASSERT_EQ(log.records.size(), solutions.size());
  EXPECT_EQ(log.rejected.total(), 0u);
  EXPECT_EQ(log.covariances_repaired, 0u);
  for (std::size_t i = 0; i < solutions.size(); ++i) {
    const io::PositionRecord& r = log.records[i];
    const SppSolution& s = solutions[i];
    EXPECT_EQ(r.time.ns() / 1'000'000, (s.time.ns() + 500'000) / 1'000'000);  // printed to the ms
    // 1e-9 degrees of latitude and longitude (0.1 mm) and 0.1 mm of height.
    EXPECT_LT((r.ecef_m - s.position_ecef_m).norm(), 3e-4);
    EXPECT_EQ(r.quality, io::PositionQuality::single);
    EXPECT_EQ(r.satellites, s.satellites_used);
    // sd columns to 0.1 mm: variances of ~10 m^2 to 2 sd 5e-5 m.
    EXPECT_LT((r.cov_ecef_m2 - s.covariance_ecef_m2).cwiseAbs().maxCoeff(), 1e-3) << i;
  }
}

}  // namespace
}  // namespace attcal::gnss
