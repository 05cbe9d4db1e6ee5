// SPDX-License-Identifier: MIT
// Carrier-phase baseline of the real GEONET pair 3040 -> 0759 (../shared/data/gnss-real/
// geonet-0759-3040-3km: RINEX 2.10, GPS L1/L2 with C1 and P2, 30 s, 1 h, Trimble 5700, static,
// 3.3 km apart) against RTKLIB 2.4.3's static solution of the same files (rtklib-reference/
// geo_static.pos: 0759 as rover, 3040 as base at its RINEX header position, Saastamoinen,
// continuous fixing, ratio 3; 115 epochs, all fixed, final length 3335.3892 m). 3040 is antenna
// 1 here, so the baseline b = x_0759 - x_3040 is RTKLIB's rover less its base position.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "attcal/geodesy/geodetic.hpp"
#include "attcal/gnss/baseline_filter.hpp"
#include "attcal/gnss/time_systems.hpp"
#include "gnss/rinex_text.hpp"

namespace attcal::gnss {
namespace {

using testing::shared_path;

const std::string kDir = "data/gnss-real/geonet-0759-3040-3km/";
// geo_static.pos's "ref pos" (3040's APPROX POSITION XYZ), ECEF, m.
const Eigen::Vector3d kBase(-3978242.4348, 3382841.1715, 3649902.7667);

struct Peer {
  Eigen::Vector3d b;
  Eigen::Vector3d sd;  // sdx sdy sdz, m
  int q = 0;
};
// GPS time of week -> RTKLIB's baseline.
std::map<long, Peer> rtklib() {
  std::map<long, Peer> out;
  std::ifstream in(shared_path("data/gnss-real/rtklib-reference/geo_static.pos"));
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '%') continue;
    std::istringstream s(line);
    int week = 0, q = 0, ns = 0;
    double tow = 0, x = 0, y = 0, z = 0, sx = 0, sy = 0, sz = 0;
    s >> week >> tow >> x >> y >> z >> q >> ns >> sx >> sy >> sz;
    if (s) out[std::lround(tow)] = {Eigen::Vector3d(x, y, z) - kBase, Eigen::Vector3d(sx, sy, sz), q};
  }
  return out;
}

BaselineRun run(const BaselineFilterOptions& o, double* seconds = nullptr) {
  const auto t0 = std::chrono::steady_clock::now();
  BaselineRun r = process_baselines({shared_path(kDir + "30400920.05o"), shared_path(kDir + "07590920.05o")},
                                    {shared_path(kDir + "30400920.05n"), shared_path(kDir + "07590920.05n")}, o);
  if (seconds) *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

BaselineFilterOptions static_gps() {
  BaselineFilterOptions o;
  o.kinematic = false;
  o.systems = {true, false, false, false, false, false, false};
  return o;
}

// Every epoch accounted for: 120 in each file, all paired; the 5 without a single-point
// solution at 3040 (five satellites above 15 degrees, GDOP above 30: spp_real_test) are the
// five RTKLIB leaves out too.
void expect_accounting(const BaselineRun& r) {
  EXPECT_EQ(r.counts.observation_epochs, (std::vector<std::size_t>{120, 120}));
  EXPECT_EQ(r.counts.without_antenna1_partner[0], 0u);
  EXPECT_EQ(r.counts.antenna1_without_partner[0], 0u);
  EXPECT_EQ(r.counts.no_position_antenna1 + r.counts.no_position[0] + r.counts.processed, 120u);
  EXPECT_EQ(r.epochs.size(), r.counts.processed);
}

TEST(BaselineGeonet, RtklibsModelGivesRtklibsBaselineEpochByEpoch) {
  // Troposphere modelled (automatic: 3.3 km >= 1 km), ionosphere left out: RTKLIB's relative
  // model (Saastamoinen, no ionosphere). The RINEX 2 L1/C1 and L2/P2 pairs are the signals
  // G1C and G2P, both used: as many code as phase DDs, half of them per band.
  BaselineFilterOptions o = static_gps();
  o.ionosphere_sigma_m_per_km = 0.0;
  o.ambiguity_mode = AmbiguityMode::continuous;  // as geo_static.pos
  const BaselineRun r = run(o);
  expect_accounting(r);
  EXPECT_TRUE(r.troposphere);
  const auto peer = rtklib();
  std::size_t fixed = 0, compared = 0;
  double worst_ratio = 0.0, worst_mm = 0.0;
  for (const BaselineEpoch& e : r.epochs) {
    EXPECT_EQ(e.code_dd, e.phase_dd);
    EXPECT_GT(e.phase_dd, 0);
    if (!e.fixed) continue;
    ++fixed;
    const auto p = peer.find(std::lround(gps_week_seconds(e.time).seconds));
    if (p == peer.end() || p->second.q != 1) continue;
    ++compared;
    // Two estimates of the same baseline from the same observations with the same model and
    // integers: per axis their difference has a standard deviation of at most sd_attcal +
    // sd_RTKLIB (|corr| <= 1), 3 of those; plus half a unit of the .pos's 0.1 mm.
    for (int k = 0; k < 3; ++k) {
      const double d = std::abs(e.fixed_ecef_m[0](k) - p->second.b(k));
      const double sd = std::sqrt(e.fixed_covariance_m2(k, k)) + p->second.sd(k);
      const double bound = 3.0 * sd + 0.5e-4;
      EXPECT_LE(d, bound) << "tow " << gps_week_seconds(e.time).seconds << " axis " << k;
      worst_ratio = std::max(worst_ratio, d / bound);
      worst_mm = std::max(worst_mm, 1e3 * d);
    }
  }
  std::printf("RTKLIB's model: %zu/%zu fixed, %zu compared with RTKLIB's fixed epochs; worst axis difference %.2f mm "
              "(%.2f of its bound); final length %.4f m (RTKLIB 3335.3892)\n",
              fixed, r.epochs.size(), compared, worst_mm, worst_ratio, r.epochs.back().fixed_ecef_m[0].norm());
  // RTKLIB fixes all its 115 epochs: so must attcal.
  EXPECT_EQ(fixed, peer.size());
  EXPECT_EQ(compared, peer.size());
  ASSERT_TRUE(r.epochs.back().fixed);
  EXPECT_NEAR(r.epochs.back().fixed_ecef_m[0].norm(), 3335.3892, 0.01);  // issue 9
}

TEST(BaselineGeonet, IonosphereEstimatedStaysFixedWithinOneCentimetre) {
  // The default for 3.3 km: troposphere and ionosphere states (6), 2 mm/km; continuous
  // fixing, in which the test below was derived (fix-and-hold: the last test).
  BaselineFilterOptions with = static_gps();
  with.ambiguity_mode = AmbiguityMode::continuous;
  double seconds = 0.0;
  const BaselineRun r = run(with, &seconds);
  expect_accounting(r);
  EXPECT_TRUE(r.troposphere);
  BaselineFilterOptions without = with;
  without.ionosphere_sigma_m_per_km = 0.0;
  const BaselineRun r0 = run(without);
  ASSERT_EQ(r.epochs.size(), r0.epochs.size());
  const auto peer = rtklib();
  std::size_t fixed = 0;
  double mean_len = 0.0;
  for (const BaselineEpoch& e : r.epochs) {
    if (!e.fixed) continue;
    ++fixed;
    mean_len += e.fixed_ecef_m[0].norm();
  }
  mean_len /= static_cast<double>(fixed);
  const BaselineEpoch& last = r.epochs.back();
  const BaselineEpoch& last0 = r0.epochs.back();
  ASSERT_TRUE(last.fixed && last0.fixed);
  const geodesy::Geodetic g = geodesy::geodetic_from_ecef(kBase);
  const Eigen::Matrix3d enu = geodesy::enu_from_ecef(g.lat_rad, g.lon_rad);
  const Eigen::Vector3d d_rtk = enu * (last.fixed_ecef_m[0] - peer.rbegin()->second.b);
  // The model without the ionosphere is the one with its states held at 0: under it (no
  // differential ionosphere) the difference of the two fixed solutions has the covariance
  // P_with - P_without (the less efficient less the efficient estimator's, Hausman 1978), so
  // its Mahalanobis square is chi-square with 3 degrees of freedom: 99.9 % quantile 16.27. A
  // differential ionosphere far beyond the prior would fail it.
  const Eigen::Vector3d diff = last.fixed_ecef_m[0] - last0.fixed_ecef_m[0];
  const Eigen::Matrix3d cov = last.fixed_covariance_m2 - last0.fixed_covariance_m2;
  const double m2 = diff.dot(cov.ldlt().solve(diff));
  std::printf("ionosphere estimated: %zu/%zu fixed, final length %.4f m (RTKLIB 3335.3892), mean %.4f m; final ENU - "
              "RTKLIB's (%.1f, %.1f, %.1f) mm; Mahalanobis^2 against the model without ionosphere %.2f; %.3f s\n",
              fixed, r.epochs.size(), last.fixed_ecef_m[0].norm(), mean_len, 1e3 * d_rtk.x(), 1e3 * d_rtk.y(),
              1e3 * d_rtk.z(), m2, seconds);
  EXPECT_EQ(fixed, peer.size());
  EXPECT_NEAR(last.fixed_ecef_m[0].norm(), 3335.3892, 0.01);  // issue 9
  EXPECT_LT(m2, 16.27);
}

// The defaults as they stand (ionospheric states, fix-and-hold): every epoch RTKLIB fixes
// fixed, the final length within the centimetre of RTKLIB's static answer.
TEST(BaselineGeonet, FixAndHoldFixesEveryEpochWithinOneCentimetre) {
  const BaselineRun r = run(static_gps());
  expect_accounting(r);
  std::size_t fixed = 0;
  for (const BaselineEpoch& e : r.epochs) fixed += e.fixed ? 1 : 0;
  ASSERT_TRUE(r.epochs.back().fixed);
  std::printf("fix-and-hold: %zu/%zu fixed, final length %.4f m (RTKLIB 3335.3892)\n", fixed, r.epochs.size(),
              r.epochs.back().fixed_ecef_m[0].norm());
  EXPECT_EQ(fixed, rtklib().size());
  EXPECT_NEAR(r.epochs.back().fixed_ecef_m[0].norm(), 3335.3892, 0.01);  // issue 9
}

// The reading reported for a progress display: after every antenna-1 epoch and at the end,
// never going back, all the observation files' bytes at the end.
TEST(BaselineGeonet, ProgressReachesEveryByteOfTheObservationFiles) {
  std::vector<std::pair<std::uint64_t, std::uint64_t>> calls;
  const BaselineRun r = process_baselines(
      {shared_path(kDir + "30400920.05o"), shared_path(kDir + "07590920.05o")},
      {shared_path(kDir + "30400920.05n"), shared_path(kDir + "07590920.05n")}, static_gps(),
      [&](std::uint64_t read, std::uint64_t total) { calls.emplace_back(read, total); });
  const std::uint64_t sizes = std::filesystem::file_size(shared_path(kDir + "30400920.05o")) +
                              std::filesystem::file_size(shared_path(kDir + "07590920.05o"));
  ASSERT_EQ(calls.size(), r.counts.observation_epochs[0] + 1);
  for (std::size_t k = 0; k < calls.size(); ++k) {
    EXPECT_EQ(calls[k].second, sizes);
    if (k > 0) {
      EXPECT_GE(calls[k].first, calls[k - 1].first);
    }
  }
  EXPECT_EQ(calls.back().first, sizes);
}

}  // namespace
}  // namespace attcal::gnss
