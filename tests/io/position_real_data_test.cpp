// SPDX-License-Identifier: MIT
// The real RTKLIB solutions in shared/data/gnss-real read completely, and agree with each other
// and with the published reference positions.
#include <gtest/gtest.h>

#include <string>

#include "attcal/core/error.hpp"
#include "attcal/io/rtklib_pos.hpp"
#include "io/position_test_support.hpp"

namespace attcal::io {
namespace {

using testing::lines_of;
using testing::reference_ecef;
using testing::reference_ecef_from_enu;
using testing::shared_path;

// base_position.txt of the mosaic-X5 pair (lat, lon deg, ellipsoidal height m).
const Eigen::Vector3d kBase = reference_ecef(35.134707705, 136.977577939, 104.853);

// Non-blank lines that are not '%' header lines, counted here independently of the reader.
std::size_t data_line_count(const std::string& text) {
  std::size_t n = 0;
  for (const std::string& line : lines_of(text)) {
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first != std::string::npos && line[first] != '%') ++n;
  }
  return n;
}

PositionReadOptions options_for(const std::string& name) {
  PositionReadOptions o;
  if (name.starts_with("mat_mb_")) o.enu_origin_ecef_m = kBase;  // moving base: no "% ref pos"
  return o;
}

class RealPosFile : public ::testing::TestWithParam<const char*> {};

TEST_P(RealPosFile, ReadsCompletely) {
  const std::string relative = GetParam();
  const std::string path = shared_path("data/gnss-real/" + relative);
  const std::string name = relative.substr(relative.rfind('/') + 1);
  const PositionLog log = read_rtklib_pos(path, options_for(name));
  const std::size_t expected = data_line_count(read_text_file(path));
  EXPECT_GT(expected, 100u);
  EXPECT_EQ(log.data_lines, expected);
  EXPECT_EQ(log.records.size(), expected);
  EXPECT_EQ(log.rejected.total(), 0u);
  EXPECT_ALL_LINES_ACCOUNTED_FOR(log);
  for (std::size_t i = 1; i < log.records.size(); ++i) {
    ASSERT_TRUE(earlier(log.records[i - 1].time, log.records[i].time)) << "line " << log.records[i].line;
  }
}

INSTANTIATE_TEST_SUITE_P(GnssReal, RealPosFile,
                         ::testing::Values("rtklib-reference/geo_kin_cont.pos", "rtklib-reference/geo_static.pos",
                                           "rtklib-reference/mat_kin_L1GPS.pos", "rtklib-reference/mat_kin_cont.pos",
                                           "rtklib-reference/mat_kin_inst.pos", "rtklib-reference/mat_kin_llh.pos",
                                           "rtklib-reference/mat_mb_cont.pos", "rtklib-reference/mat_mb_inst.pos",
                                           "rtklib-reference/mat_single.pos", "mosaic-x5-1m-static/rover_rtk.pos"));

TEST(RealPos, MovingBaseNeedsItsOrigin) {
  EXPECT_THROW(read_rtklib_pos(shared_path("data/gnss-real/rtklib-reference/mat_mb_cont.pos")), InputError);
}

TEST(RealPos, MovingBaseBaselineMatchesThePublishedOne) {
  // README: 0.9903 m, ENU (-0.223, -0.965, +0.010) m from the base.
  PositionReadOptions o;
  o.enu_origin_ecef_m = kBase;
  const PositionLog log = read_rtklib_pos(shared_path("data/gnss-real/rtklib-reference/mat_mb_cont.pos"), o);
  ASSERT_FALSE(log.records.empty());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const PositionRecord& r : log.records) mean += r.ecef_m - kBase;
  mean /= static_cast<double>(log.records.size());
  EXPECT_NEAR(mean.norm(), 0.9903, 0.001);
  const Eigen::Vector3d enu = reference_ecef_from_enu(35.134707705, 136.977577939).transpose() * mean;
  EXPECT_NEAR(enu.x(), -0.223, 0.002);
  EXPECT_NEAR(enu.y(), -0.965, 0.002);
  EXPECT_NEAR(enu.z(), 0.010, 0.003);
}

TEST(RealPos, LlhAndXyzOutputOfOneSolutionAgree) {
  // mat_kin_llh.pos and mat_kin_cont.pos: the same kinematic solution printed as llh and as xyz.
  const PositionLog llh = read_rtklib_pos(shared_path("data/gnss-real/rtklib-reference/mat_kin_llh.pos"));
  const PositionLog xyz = read_rtklib_pos(shared_path("data/gnss-real/rtklib-reference/mat_kin_cont.pos"));
  ASSERT_EQ(llh.records.size(), xyz.records.size());
  for (std::size_t i = 0; i < llh.records.size(); ++i) {
    ASSERT_EQ(llh.records[i].time, xyz.records[i].time);
    // Printed to 1e-9 deg (0.1 mm) and 0.1 mm.
    EXPECT_LT((llh.records[i].ecef_m - xyz.records[i].ecef_m).norm(), 0.003) << "epoch " << i;
  }
}

TEST(RealPos, RoverSolutionMatchesItsReferencePosition) {
  // rover_position.txt: 35.13469901 136.97757549 104.8626 (lat, lon deg, h m).
  const PositionLog log = read_rtklib_pos(shared_path("data/gnss-real/mosaic-x5-1m-static/rover_rtk.pos"));
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const PositionRecord& r : log.records) mean += r.ecef_m;
  mean /= static_cast<double>(log.records.size());
  EXPECT_LT((mean - reference_ecef(35.13469901, 136.97757549, 104.8626)).norm(), 0.01);
}

}  // namespace
}  // namespace attcal::io
