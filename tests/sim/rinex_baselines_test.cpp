// SPDX-License-Identifier: MIT
// The project's baseline filter on the simulator's four RINEX files: fixes, errors of the fixed
// baselines against the truth (reception.csv), and the injected cycle slips found.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <optional>

#include "attcal/geodesy/geodetic.hpp"
#include "attcal/gnss/baseline_filter.hpp"
#include "attcal/gnss/constants.hpp"
#include "rinex_sim_support.hpp"

namespace attcal::sim {
namespace {

using namespace testing;

struct SimRun {
  SimulationSummary summary;
  gnss::BaselineRun run;
  std::map<std::pair<std::string, std::string>, Reception> truth;
};

SimRun run_filter(const Scenario& sc, const std::string& dir, const gnss::BaselineFilterOptions& options) {
  SimRun r;
  r.summary = simulate(sc, dir);
  std::vector<std::string> obs;
  for (const auto& a : r.summary.antennas) obs.push_back(dir + "/" + a.file);
  r.run = gnss::process_baselines(obs, {nav_path()}, options);
  r.truth = read_reception(dir);
  return r;
}

// The paper's vessel with every error on (white noise, multipath, receiver clocks, slips).
// Fixed baselines against the truth b_a = x_a - x_1, each antenna at its own reception instant
// (what the filter estimates: its geometry is at each receiver's single-point reception time).
// The filter is weighted as the simulation's noise: phase sqrt(sigma^2 + sigma_mp^2) / sin(el)
// (its (3) with a = 0), code alike, so that its fixed 3x3 covariance P of each baseline is the
// epoch's true one and e^T P^-1 e is chi-square(3). A fixed baseline is counted wrong when
// e^T P^-1 e exceeds the chi-square(3) 1e-6 quantile 30.7 (a wrong integer, a wavelength of
// 19-25 cm in a DD, gives far more).
struct Evaluation {
  std::size_t epochs = 0, fixed = 0, right = 0, wrong = 0;
  double mean_q = 0.0, worst_m = 0.0;  // worst_m: the largest error of a fixed baseline
  Eigen::Vector3d rms_m = Eigen::Vector3d::Zero(), rms_at_tag_m = Eigen::Vector3d::Zero();
};

Evaluation evaluate(const SimRun& r, const char* label) {
  constexpr double kChi2Bound = 30.7;
  Evaluation ev;
  ev.epochs = r.run.epochs.size();
  double sum_q = 0.0;
  Eigen::Vector3d sum_sq = Eigen::Vector3d::Zero(), sum_sq_tag = Eigen::Vector3d::Zero();
  int rejections = 0;
  for (const gnss::BaselineEpoch& e : r.run.epochs) {
    rejections += e.rigid_body_rejections;
    if (!e.fixed) continue;
    ++ev.fixed;
    const std::string tag = format_iso(e.time, 3);
    const Reception& r1 = r.truth.at({tag, r.summary.antennas[0].name});
    const geodesy::Geodetic g = geodesy::geodetic_from_ecef(r1.x);
    const Eigen::Matrix3d enu = geodesy::enu_from_ecef(g.lat_rad, g.lon_rad);
    // An antenna's velocity from its neighbouring epochs' positions (central difference).
    auto velocity = [&](const std::string& name) -> std::optional<Eigen::Vector3d> {
      const auto before = r.truth.find({format_iso(e.time.plus_seconds(-1.0), 3), name});
      const auto after = r.truth.find({format_iso(e.time.plus_seconds(1.0), 3), name});
      if (before == r.truth.end() || after == r.truth.end()) return std::nullopt;
      return (after->second.x - before->second.x) / 2.0;
    };
    for (int a = 1; a < static_cast<int>(r.summary.antennas.size()); ++a) {
      if (!e.baseline_fixed[static_cast<std::size_t>(a - 1)]) continue;
      const std::string& name = r.summary.antennas[static_cast<std::size_t>(a)].name;
      const auto it = r.truth.find({tag, name});
      EXPECT_NE(it, r.truth.end());
      if (it == r.truth.end()) continue;
      const Eigen::Vector3d b = e.fixed_ecef_m[static_cast<std::size_t>(a - 1)];
      const Eigen::Vector3d err = b - (it->second.x - r1.x);
      const Eigen::Matrix3d p = e.fixed_covariance_m2.block<3, 3>(3 * (a - 1), 3 * (a - 1));
      const double q = err.dot(p.llt().solve(err));
      ev.worst_m = std::max(ev.worst_m, err.norm());
      if (q > kChi2Bound) {
        ++ev.wrong;
        std::printf("%s: wrong fix at %s, antenna %s: error ENU %.1f %.1f %.1f mm, e'P^-1 e %.0f, %d of %d "
                    "ambiguities, ratio %.2f\n", label, tag.c_str(), name.c_str(), (enu * err).x() * 1e3,
                    (enu * err).y() * 1e3, (enu * err).z() * 1e3, q, e.ambiguities_fixed, e.ambiguities, e.fixed_ratio);
        continue;
      }
      sum_q += q;
      sum_sq += (enu * err).cwiseAbs2();
      ++ev.right;
      // Against the baseline at the tag instant (truth.csv's epoch): x(t) = x(t - dt) + v dt.
      const auto v1 = velocity(r.summary.antennas[0].name), va = velocity(name);
      if (v1 && va) {
        const Eigen::Vector3d at_tag = (it->second.x + *va * it->second.clock_s) - (r1.x + *v1 * r1.clock_s);
        sum_sq_tag += (enu * (b - at_tag)).cwiseAbs2();
      }
    }
  }
  const double n = static_cast<double>(ev.right);
  ev.mean_q = sum_q / n;
  ev.rms_m = (sum_sq / n).cwiseSqrt();
  ev.rms_at_tag_m = (sum_sq_tag / n).cwiseSqrt();
  const gnss::SlipCounts& c = r.run.counts.slips;
  std::printf("%s: %zu epochs, %zu fixed (%.2f %%), %zu fixed baselines right, %zu wrong, %d candidate sets refused "
              "by the rigid body; RMS error E %.2f N %.2f U %.2f mm (against the baseline at the tag instant E %.2f "
              "N %.2f U %.2f mm); e'P^-1 e mean %.2f; worst error %.1f mm; slips found %zu (lli %zu gf %zu doppler %zu outage %zu), "
              "injected %zu\n",
              label, ev.epochs, ev.fixed, 100.0 * static_cast<double>(ev.fixed) / static_cast<double>(ev.epochs),
              ev.right, ev.wrong, rejections, ev.rms_m.x() * 1e3, ev.rms_m.y() * 1e3, ev.rms_m.z() * 1e3,
              ev.rms_at_tag_m.x() * 1e3, ev.rms_at_tag_m.y() * 1e3, ev.rms_at_tag_m.z() * 1e3, ev.mean_q, ev.worst_m * 1e3,
              c.lli + c.geometry_free + c.doppler, c.lli, c.geometry_free, c.doppler, c.outage,
              r.summary.rinex.slips.size());
  return ev;
}

gnss::BaselineFilterOptions weighted_as(const RinexErrors& errors) {
  gnss::BaselineFilterOptions o;
  o.weighting.phase_a_m = 0.0;
  o.weighting.phase_b_m = std::hypot(errors.phase_sigma_m, errors.phase_multipath_m);
  o.weighting.code_a_m = 0.0;
  o.weighting.code_b_m = std::hypot(errors.code_sigma_m, errors.code_multipath_m);
  return o;
}

const RinexErrors kAllErrors{0.3, 0.002, 0.5, 0.003, 3};

// The defaults (fix-and-hold, no hull). Bounds:
//   - the fix rate at least 99 % (the target on the real pair);
//   - no fixed baseline wrong: held integers resolve each reset ambiguity against its
//     neighbours (in continuous mode a partial set of 24 of 78 ambiguities passes the ratio 3
//     here at 08:22:06, just after A3's slip on G05, with A3 5 cm off; the next test);
//   - the mean of e^T P^-1 e over the right ones: 3, its standard error sqrt(6 / N_eff) with
//     the multipath correlated over 60 s, N_eff = 3 baselines x 180 s / 120 s = 4.5 at the
//     least: below 3 + 3 sqrt(6 / 4.5) = 6.5.
TEST(RinexSimulationBaselines, FixedBaselinesAtTheNoiseLevel) {
  const Scenario sc = rinex_scenario(180.0, kAllErrors, 5);
  const Evaluation ev = evaluate(run_filter(sc, fresh_dir(), weighted_as(kAllErrors)), "fix-and-hold");
  ASSERT_GE(ev.epochs, 179U);
  EXPECT_GE(static_cast<double>(ev.fixed), 0.99 * static_cast<double>(ev.epochs));
  EXPECT_EQ(ev.wrong, 0U);
  EXPECT_LT(ev.mean_q, 3.0 + 3.0 * std::sqrt(6.0 / 4.5));
}

// Continuous fixing on the shipped 15-minute scenario (data/scenarios/rinex.toml, default
// weights), where resets after its 12 slips leave partial sets. A fixed baseline is right
// within a few centimetres or wrong by a DD wavelength's order (19-25 cm): the bound is half
// the shortest, 9.5 cm. A baseline whose fixed ambiguities span fewer than 4 satellite pairs is
// fixed in fewer directions than its 3 coordinates, and the float's error stays in the rest:
// accepted, such sets were 25-48 cm off here (12-13 ambiguities: 2 pairs on 2 signals).
TEST(RinexSimulationBaselines, ContinuousPartialFixesFixEveryDirection) {
  const Scenario sc = read_scenario(std::string(ATTCAL_SOURCE_DIR) + "/data/scenarios/rinex.toml");
  gnss::BaselineFilterOptions o;  // attcal baselines' defaults, 15 degree mask
  o.ambiguity_mode = gnss::AmbiguityMode::continuous;
  const Evaluation ev = evaluate(run_filter(sc, fresh_dir(), o), "continuous");
  ASSERT_GE(ev.epochs, 899U);
  EXPECT_GE(static_cast<double>(ev.fixed), 0.98 * static_cast<double>(ev.epochs));
  EXPECT_LT(ev.worst_m, 0.5 * gnss::constants::kSpeedOfLight / gnss::constants::kFreqL1);
}

// Slips without noise or multipath: nothing else moves the geometry-free combination (the
// ionosphere by millimetres per second against the 5 cm threshold) or the phase against the
// Doppler (the trapezoid's error over 1 s of the vessel's motion, a few tenths of a cycle
// against 1), so the filter, with the simulation's elevation mask, must find exactly the
// injected slips: each LLI slip by its flag, each silent one by the geometry-free test (a jump
// of n cycles on one signal moves it by n lambda >= 19 cm) or the Doppler test. Each is counted
// once per receiver, satellite and epoch.
TEST(RinexSimulationBaselines, InjectedSlipsAreFound) {
  const Scenario sc = rinex_scenario(120.0, {0.0, 0.0, 0.0, 0.0, 6, 0.5}, 11);
  gnss::BaselineFilterOptions o;
  o.elevation_mask_rad = deg_to_rad(sc.rinex.elevation_mask_deg);
  const SimRun r = run_filter(sc, fresh_dir(), o);
  std::size_t with_lli = 0, silent = 0;
  for (const SlipOutcome& s : r.summary.rinex.slips) ++(s.lli ? with_lli : silent);
  EXPECT_EQ(with_lli + silent, 4U * 6U);
  EXPECT_GT(with_lli, 0U);
  EXPECT_GT(silent, 0U);
  const gnss::SlipCounts& c = r.run.counts.slips;
  std::printf("slips injected %zu with LLI, %zu silent; found lli %zu gf %zu doppler %zu outage %zu\n", with_lli,
              silent, c.lli, c.geometry_free, c.doppler, c.outage);
  EXPECT_EQ(c.lli, with_lli);
  EXPECT_EQ(c.geometry_free + c.doppler, silent);
  EXPECT_EQ(c.outage, 0U);
}

}  // namespace
}  // namespace attcal::sim
