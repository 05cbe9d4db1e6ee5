// SPDX-License-Identifier: MIT
// Carrier-phase baselines of the real mosaic-X5 pair (../shared/data/gnss-real/
// mosaic-x5-1m-static, two receivers 0.99 m apart, static, 301 epochs at 1 Hz) against:
//   - the truth: rover_position.txt - base_position.txt, the data author's reference
//     coordinates (0.9902 m). Their rounding: the rover's latitude and longitude to 1e-8 deg
//     (1.1 mm north, 0.9 mm east), the base's height to 1 mm: half a unit is 0.55, 0.45 and
//     0.5 mm, 0.87 mm as a vector;
//   - RTKLIB 2.4.3's kinematic solutions of the same files (rtklib-reference/mat_kin_cont.pos,
//     all systems, and mat_kin_L1GPS.pos, GPS L1 only), epoch by epoch: rover ECEF less the
//     base position of kinematic.conf (the same base_position.txt).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "attcal/core/angle.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "attcal/gnss/baseline_filter.hpp"
#include "attcal/gnss/time_systems.hpp"
#include "gnss/reference_position.hpp"
#include "gnss/rinex_text.hpp"

namespace attcal::gnss {
namespace {

using testing::position_file;
using testing::shared_path;

const std::string kDir = "data/gnss-real/mosaic-x5-1m-static/";

Eigen::Vector3d base() { return position_file(shared_path(kDir + "base_position.txt")); }
Eigen::Vector3d truth() { return position_file(shared_path(kDir + "rover_position.txt")) - base(); }

// RTKLIB's xyz .pos: GPS time of week -> (baseline ECEF, Q).
std::map<long, std::pair<Eigen::Vector3d, int>> rtklib(const std::string& file) {
  std::map<long, std::pair<Eigen::Vector3d, int>> out;
  std::ifstream in(shared_path("data/gnss-real/rtklib-reference/" + file));
  std::string line;
  const Eigen::Vector3d b = base();
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '%') continue;
    std::istringstream s(line);
    int week = 0, q = 0;
    double tow = 0, x = 0, y = 0, z = 0;
    s >> week >> tow >> x >> y >> z >> q;
    if (s) out[std::lround(tow)] = {Eigen::Vector3d(x, y, z) - b, q};
  }
  return out;
}

struct Stats {
  double mean = 0.0, sd = 0.0;
  std::size_t n = 0;
};
Stats stats(const std::vector<double>& v) {
  Stats s;
  s.n = v.size();
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.sd += (x - s.mean) * (x - s.mean);
  s.sd = std::sqrt(s.sd / static_cast<double>(v.size() - 1));
  return s;
}

BaselineRun run(const BaselineFilterOptions& o, double* seconds = nullptr) {
  const auto t0 = std::chrono::steady_clock::now();
  BaselineRun r = process_baselines({shared_path(kDir + "base.obs"), shared_path(kDir + "rover.obs")},
                                    {shared_path(kDir + "base.nav")}, o);
  if (seconds) *seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

// Every epoch of both files is accounted for: all 301 pair up (both receivers tag the same
// GPST seconds).
void expect_accounting(const BaselineRun& r) {
  EXPECT_EQ(r.counts.observation_epochs, (std::vector<std::size_t>{301, 301}));
  EXPECT_EQ(r.counts.without_antenna1_partner[0], 0u);
  EXPECT_EQ(r.counts.antenna1_without_partner[0], 0u);
  EXPECT_EQ(r.counts.no_position_antenna1, 0u);
  EXPECT_EQ(r.counts.no_position[0], 0u);
  EXPECT_EQ(r.counts.processed, 301u);
  EXPECT_EQ(r.epochs.size(), 301u);
}

TEST(BaselineReal, StaticFloatConvergesToTruth) {
  BaselineFilterOptions o;
  o.kinematic = false;
  const BaselineRun r = run(o);
  expect_accounting(r);
  const BaselineEpoch& first = r.epochs.front();
  const BaselineEpoch& last = r.epochs.back();
  const Eigen::Vector3d err0 = first.float_ecef_m[0] - truth(), err = last.float_ecef_m[0] - truth();
  const Eigen::Matrix3d cov0 = first.float_covariance_m2, cov = last.float_covariance_m2;
  const double m2_first = err.dot(cov0.ldlt().solve(err)), m2_own = err.dot(cov.ldlt().solve(err));
  std::printf("static float: first epoch error %.4f m (sd %.4f m 3D); after 301 epochs %.4f m (sd %.4f m 3D); "
              "Mahalanobis^2 of the final error against the first epoch's covariance %.2f, against its own %.2f\n",
              err0.norm(), std::sqrt(cov0.trace()), err.norm(), std::sqrt(cov.trace()), m2_first, m2_own);
  // The float baseline rests on the code DDs through the ambiguities. The code errors of static
  // antennas (multipath) repeat with the geometry, which moves about 1 degree in these 5
  // minutes: the epochs bring no independent code information, so the final float error is
  // bounded by one epoch's float covariance, not by the filter's white-noise one (which it
  // exceeds). Chi-square with 3 degrees of freedom, 99.9 % quantile 16.27; the truth's 0.1 mm
  // is negligible.
  EXPECT_LT(m2_first, 16.27);
  // Converging: the phases' slowly changing geometry takes the error below the first epoch's.
  EXPECT_LT(err.norm(), err0.norm());
  // Static too, the integers fix as in kinematic mode (issue 9: the static start at the dock).
  std::vector<double> len;
  for (const BaselineEpoch& e : r.epochs)
    if (e.fixed) len.push_back(e.fixed_ecef_m[0].norm());
  const Stats sl = stats(len);
  std::printf("static fixed: %zu/%zu, length %.5f m, sd %.2f mm\n", sl.n, r.epochs.size(), sl.mean, 1e3 * sl.sd);
  EXPECT_GE(static_cast<double>(sl.n), 0.99 * static_cast<double>(r.epochs.size()));
  EXPECT_NEAR(sl.mean, truth().norm(), 1e-3);
}

void fixed_run_checks(const BaselineFilterOptions& o, const std::string& rtk_file, const char* label,
                      double min_fixed_fraction, bool against_truth) {
  double seconds = 0.0;
  const BaselineRun r = run(o, &seconds);
  expect_accounting(r);
  const double t_len = truth().norm();
  std::vector<double> len, rtk_len, diff_len, len_minus_rtk;
  const auto peer = rtklib(rtk_file);
  // ENU at antenna 1 (its reference position) for the direction.
  const geodesy::Geodetic g = geodesy::geodetic_from_ecef(base());
  const Eigen::Matrix3d enu = geodesy::enu_from_ecef(g.lat_rad, g.lon_rad);
  Eigen::Vector3d mean_enu = Eigen::Vector3d::Zero(), rtk_mean_enu = Eigen::Vector3d::Zero();
  std::size_t fixed = 0;
  for (const BaselineEpoch& e : r.epochs) {
    if (!e.fixed) continue;
    ++fixed;
    len.push_back(e.fixed_ecef_m[0].norm());
    mean_enu += enu * e.fixed_ecef_m[0];
    const long tow = std::lround(gps_week_seconds(e.time).seconds);
    const auto p = peer.find(tow);
    if (p != peer.end() && p->second.second == 1) {
      rtk_len.push_back(p->second.first.norm());
      rtk_mean_enu += enu * p->second.first;
      diff_len.push_back((e.fixed_ecef_m[0] - p->second.first).norm());
      len_minus_rtk.push_back(e.fixed_ecef_m[0].norm() - p->second.first.norm());
    }
  }
  mean_enu /= static_cast<double>(fixed);
  rtk_mean_enu /= static_cast<double>(rtk_len.size());
  const Eigen::Vector3d truth_enu = enu * truth();
  std::printf("%s: mean ENU - truth (%.2f, %.2f, %.2f) mm; RTKLIB's (%.2f, %.2f, %.2f) mm\n", label,
              1e3 * (mean_enu - truth_enu).x(), 1e3 * (mean_enu - truth_enu).y(), 1e3 * (mean_enu - truth_enu).z(),
              1e3 * (rtk_mean_enu - truth_enu).x(), 1e3 * (rtk_mean_enu - truth_enu).y(), 1e3 * (rtk_mean_enu - truth_enu).z());
  const Stats s = stats(len), sr = stats(rtk_len), sd = stats(diff_len);
  std::printf("%s: %zu/%zu fixed, length %.5f m (truth %.5f) sd %.2f mm; RTKLIB %zu fixed %.5f m sd %.2f mm; "
              "|attcal - RTKLIB| mean %.2f mm; slips lli %zu gf %zu doppler %zu outage %zu; %.2f s\n",
              label, fixed, r.epochs.size(), s.mean, t_len, 1e3 * s.sd, sr.n, sr.mean, 1e3 * sr.sd, 1e3 * sd.mean,
              r.counts.slips.lli, r.counts.slips.geometry_free, r.counts.slips.doppler, r.counts.slips.outage, seconds);
  EXPECT_GE(static_cast<double>(fixed), min_fixed_fraction * static_cast<double>(r.epochs.size()));
  // Epoch by epoch against RTKLIB: the length differences scatter no more than those of two
  // independent solutions with these scatters would, sqrt(sd^2 + sd_RTKLIB^2) (the two share
  // the receivers' noise, so they agree better when both are right).
  const Stats dl = stats(len_minus_rtk);
  std::printf("%s: attcal - RTKLIB length per epoch: mean %.2f mm, sd %.2f mm\n", label, 1e3 * dl.mean, 1e3 * dl.sd);
  EXPECT_LE(dl.sd, std::hypot(s.sd, sr.sd));
  // Scatter no larger than RTKLIB's on the same epochs, up to the sampling uncertainty of a
  // standard deviation from n values, 1 / sqrt(2 (n - 1)) relative (4 % here).
  EXPECT_LE(s.sd, sr.sd * (1.0 + 1.0 / std::sqrt(2.0 * static_cast<double>(sr.n - 1))));
  if (against_truth) {
    EXPECT_NEAR(s.mean, t_len, 1e-3);  // issue 9: mean length within 1 mm of the truth
    // The direction too (a length cannot see a rotated or mirrored baseline): the mean vector
    // within the 1 mm plus the truth's rounding, 0.87 mm.
    EXPECT_LT((mean_enu - truth_enu).norm(), 1e-3 + 0.87e-3);
  } else {
    EXPECT_NEAR(s.mean, sr.mean, 1e-3);  // within 1 mm of RTKLIB's on the same signal
  }
}

TEST(BaselineReal, KinematicAllSystemsFixed) {
  // Issue 9: >= 99 % of the epochs fixed.
  fixed_run_checks(BaselineFilterOptions{}, "mat_kin_cont.pos", "GPS+GLO+GAL+BDS+QZS all signals", 0.99, true);
}

TEST(BaselineReal, KinematicGpsL1OnlyFixed) {
  BaselineFilterOptions o;
  o.systems = {true, false, false, false, false, false, false};
  o.signals = {"G1C"};
  // Issue 9: every epoch fixed, as RTKLIB manages. Its L1-only mean is 1.3 mm short of the
  // dual-frequency truth, as RTKLIB's is: compared with RTKLIB's instead.
  fixed_run_checks(o, "mat_kin_L1GPS.pos", "GPS L1 C/A only", 1.0, false);
}

// The paper's procedure: the antennas stand still at the dock, then the vessel sails. With a
// static start of 150 s the filter is the static one until then (the same arithmetic: the same
// epochs, bit for bit), and kinematic from the 151st epoch on, its baselines free again (the
// float covariance back at the kinematic level) but its integers held: every epoch fixed,
// both parts' means within the 1 mm of the truth, the moving part's scatter RTKLIB's
// kinematic one at most (0.495 mm, mat_kin_cont.pos).
TEST(BaselineReal, StaticStartThenKinematic) {
  BaselineFilterOptions o;
  o.static_start_s = 150.0;
  const BaselineRun r = run(o);
  expect_accounting(r);
  BaselineFilterOptions still;
  still.kinematic = false;
  const BaselineRun s = run(still);
  std::vector<double> at_dock, sailing;
  for (std::size_t k = 0; k < r.epochs.size(); ++k) {
    const BaselineEpoch& e = r.epochs[k];
    ASSERT_TRUE(e.fixed) << "epoch " << k;
    if (k < 150) {
      EXPECT_EQ(e.fixed_ecef_m[0], s.epochs[k].fixed_ecef_m[0]) << "epoch " << k;
      at_dock.push_back(e.fixed_ecef_m[0].norm());
    } else {
      sailing.push_back(e.fixed_ecef_m[0].norm());
    }
  }
  const double before = r.epochs[149].float_covariance_m2.trace(), after = r.epochs[150].float_covariance_m2.trace();
  const Stats d = stats(at_dock), v = stats(sailing);
  std::printf("static start: %zu epochs static, length %.5f m sd %.2f mm; %zu kinematic, %.5f m sd %.2f mm; float "
              "variance trace %.3g m^2 before the switch, %.3g after\n",
              d.n, d.mean, 1e3 * d.sd, v.n, v.mean, 1e3 * v.sd, before, after);
  EXPECT_GT(after, 10.0 * before);
  EXPECT_NEAR(d.mean, truth().norm(), 1e-3);
  EXPECT_NEAR(v.mean, truth().norm(), 1e-3);
  EXPECT_LE(v.sd, 0.495e-3);
}

TEST(BaselineReal, ThreeAntennasInOneEstimator) {
  // The rover's file as antennas 2 and 3: one joint filter for both baselines, which must come
  // out the same (the same observations, the same model) and fixed as with one baseline.
  const BaselineRun r3 = process_baselines(
      {shared_path(kDir + "base.obs"), shared_path(kDir + "rover.obs"), shared_path(kDir + "rover.obs")},
      {shared_path(kDir + "base.nav")}, BaselineFilterOptions{});
  EXPECT_EQ(r3.counts.observation_epochs, (std::vector<std::size_t>{301, 301, 301}));
  EXPECT_EQ(r3.counts.antenna1_without_partner, (std::vector<std::size_t>{0, 0}));
  ASSERT_EQ(r3.epochs.size(), 301u);
  std::size_t fixed = 0;
  double worst = 0.0;
  std::vector<double> len;
  for (const BaselineEpoch& e : r3.epochs) {
    ASSERT_EQ(e.float_covariance_m2.rows(), 6);
    if (!e.fixed) continue;
    ++fixed;
    EXPECT_TRUE(e.baseline_fixed[0] && e.baseline_fixed[1]);
    worst = std::max(worst, (e.best(1) - e.best(2)).norm());
    len.push_back(e.fixed_ecef_m[0].norm());
  }
  EXPECT_EQ(fixed, 301u);
  // Round-off only: the ambiguity states are 1e8 cycles, kept to 1e8 x 2.2e-16 = 2e-8 cycles
  // (4e-9 m) through each of a few operations an epoch.
  EXPECT_LT(worst, 1e-7);
  EXPECT_NEAR(stats(len).mean, truth().norm(), 1e-3);
}

// A copy of a RINEX 3 file without the epochs whose index (0-based) is in `drop`.
std::string without_epochs(const std::string& from, const std::string& name, const std::vector<int>& drop) {
  std::ifstream in(from);
  const std::string path = ::testing::TempDir() + name;
  std::ofstream out(path);
  std::string line;
  int index = -1;
  while (std::getline(in, line)) {
    if (!line.empty() && line[0] == '>') ++index;
    if (index < 0 || std::find(drop.begin(), drop.end(), index) == drop.end()) out << line << '\n';
  }
  return path;
}

TEST(BaselineReal, EpochsWithoutPartnerAreCounted) {
  // Base epochs 20 and 21 and rover epochs 100-102 removed: the rover's 20 and 21 have no
  // antenna-1 partner, antenna 1's 100-102 have no rover epoch (processed without baseline
  // observations, the filter predicting only).
  const std::string b = without_epochs(shared_path(kDir + "base.obs"), "base_gaps.obs", {20, 21});
  const std::string r = without_epochs(shared_path(kDir + "rover.obs"), "rover_gaps.obs", {100, 101, 102});
  const BaselineRun run_gaps = process_baselines({b, r}, {shared_path(kDir + "base.nav")}, BaselineFilterOptions{});
  EXPECT_EQ(run_gaps.counts.observation_epochs, (std::vector<std::size_t>{299, 298}));
  EXPECT_EQ(run_gaps.counts.without_antenna1_partner[0], 2u);
  EXPECT_EQ(run_gaps.counts.antenna1_without_partner[0], 3u);
  EXPECT_EQ(run_gaps.counts.processed, 299u);
  std::size_t absent = 0, fixed = 0;
  for (const BaselineEpoch& e : run_gaps.epochs) {
    absent += e.present[0] ? 0 : 1;
    fixed += e.fixed ? 1 : 0;
    EXPECT_EQ(e.baseline_fixed[0], e.fixed);
  }
  EXPECT_EQ(absent, 3u);
  EXPECT_EQ(fixed, 296u);  // every epoch with both receivers (no phases, nothing to fix without)
  // Every epoch record of both files is used or counted under its reason, with its line.
  EXPECT_EQ(run_gaps.counts.unused[0].total(), 0u);
  EXPECT_EQ(run_gaps.counts.unused[1].total(), 2u);
  EXPECT_EQ(run_gaps.counts.unused[1].count(kNoAntenna1Partner), 2u);
  EXPECT_EQ(run_gaps.counts.reports[0].rejected.total() + run_gaps.counts.reports[1].rejected.total(), 0u);
  for (const BaselineEpoch& e : run_gaps.epochs) {
    EXPECT_GT(e.lines[0], 0u);
    EXPECT_EQ(e.lines[1] > 0, e.present[0]);
  }
}

// The hull of the pair: antenna 2 at the truth's distance from antenna 1 (only the shape is
// used; a single baseline's shape is its length). sigma 1.5 mm: the truth's rounding, 0.87 mm
// as a vector, with margin.
RigidBody pair_hull(double length_m) { return {{Eigen::Vector3d::Zero(), Eigen::Vector3d(0.0, length_m, 0.0)}, 0.0015, 0.001}; }

TEST(BaselineReal, RigidBodyKeepsTheRightFixes) {
  // GPS L1 alone, the weakest set here: the rigid body must not cost a fix that is right, and
  // the fixes must be the same integers (the same baselines).
  BaselineFilterOptions o;
  o.systems = {true, false, false, false, false, false, false};
  o.signals = {"G1C"};
  const BaselineRun free = run(o);
  o.rigid_body = pair_hull(truth().norm());
  const BaselineRun held = run(o);
  ASSERT_EQ(free.epochs.size(), held.epochs.size());
  std::size_t fixed = 0, rejections = 0;
  for (std::size_t i = 0; i < held.epochs.size(); ++i) {
    const BaselineEpoch &a = free.epochs[i], &b = held.epochs[i];
    EXPECT_EQ(a.fixed, b.fixed);
    if (a.fixed && b.fixed) {
      EXPECT_LT((a.fixed_ecef_m[0] - b.fixed_ecef_m[0]).norm(), 1e-9);
    }
    fixed += b.fixed ? 1 : 0;
    rejections += static_cast<std::size_t>(b.rigid_body_rejections);
  }
  EXPECT_EQ(fixed, held.epochs.size());
  EXPECT_EQ(rejections, 0u);
}

TEST(BaselineReal, RigidBodyRejectsFixesThatBreakTheHull) {
  // A hull whose antenna 2 is 3 cm farther (a mistyped survey): the right integers give the
  // truth's length to a fraction of a millimetre, 20 of the test's standard deviations from
  // the hull, and are refused at every epoch. Partial fixing goes on down to 4 ambiguities;
  // what it may still accept is a set too weak to contradict the hull: none is precise (the
  // test at 0.1 % passes a length 3 cm off only with sqrt(u^T C u + sigma^2) >= 3 cm / 3.29).
  BaselineFilterOptions o;
  o.rigid_body = pair_hull(truth().norm() + 0.03);
  const BaselineRun r = run(o);
  std::size_t fixed = 0, rejections = 0;
  for (const BaselineEpoch& e : r.epochs) {
    rejections += static_cast<std::size_t>(e.rigid_body_rejections);
    EXPECT_GE(e.rigid_body_rejections, 1);  // the full set, at least
    if (!e.fixed) continue;
    ++fixed;
    const Eigen::Vector3d u = e.fixed_ecef_m[0].normalized();
    EXPECT_GT(std::sqrt(u.dot(e.fixed_covariance_m2 * u)), 0.005) << "a precise fix accepted against the hull";
  }
  std::printf("hull 3 cm long: %zu of %zu epochs fixed (on weak partial sets), %zu candidate sets refused\n", fixed,
              r.epochs.size(), rejections);
}

}  // namespace
}  // namespace attcal::gnss
