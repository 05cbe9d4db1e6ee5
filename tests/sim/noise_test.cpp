// SPDX-License-Identifier: MIT
// The position errors written to the .pos files have the configured statistics: white noise with
// its sigmas and axis correlations, Gauss-Markov multipath with its correlation time, a common
// mode shared by every antenna, float and missing epochs at their rates.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "attcal/core/angle.hpp"
#include "attcal/geodesy/geodetic.hpp"
#include "attcal/sim/antenna_errors.hpp"
#include "attcal/sim/simulate.hpp"
#include "attcal/sim/truth.hpp"
#include "sim/sim_test_support.hpp"

namespace attcal::sim {
namespace {

/// Errors (ENU at the true position, m) of every written line of every antenna, with the truth.
struct Scatter {
  std::vector<Eigen::Vector3d> errors;                 // all antennas, all written epochs
  std::vector<std::vector<Eigen::Vector3d>> per_antenna;  // [antenna][epoch]
  std::vector<std::vector<testing::PosLine>> lines;
};

Scatter scatter(const Scenario& sc, const std::string& dir) {
  const std::vector<EpochTruth> truth = truth_epochs(sc);
  Scatter s;
  for (std::size_t i = 0; i < sc.antennas.antennas.size(); ++i) {
    s.lines.push_back(testing::read_pos(dir + "/gnss/" + sc.antennas.antennas[i].name + ".pos"));
    EXPECT_EQ(s.lines.back().size(), truth.size());
    s.per_antenna.emplace_back();
    for (std::size_t k = 0; k < s.lines.back().size() && k < truth.size(); ++k) {
      const testing::PosLine& p = s.lines.back()[k];
      const Eigen::Vector3d x = truth[k].antenna_ecef_m.col(static_cast<Eigen::Index>(i));
      const geodesy::Geodetic g = geodesy::geodetic_from_ecef(x);
      const Eigen::Vector3d written = geodesy::ecef_from_geodetic({deg_to_rad(p.lat_deg), deg_to_rad(p.lon_deg), p.height_m});
      const Eigen::Vector3d e = geodesy::enu_from_ecef(g.lat_rad, g.lon_rad) * (written - x);
      s.errors.push_back(e);
      s.per_antenna.back().push_back(e);
    }
  }
  return s;
}

/// n s^2 / sigma^2 lies in the chi-square(n) band n -+ 4.5 sqrt(2 n) (normal approximation; the
/// seed is fixed, the band leaves room for any seed but one in about 10^5).
void expect_variance(double sum_sq, std::size_t n, double sigma, const char* what) {
  const double chi2 = sum_sq / (sigma * sigma);
  const double nn = static_cast<double>(n);
  EXPECT_NEAR(chi2, nn, 4.5 * std::sqrt(2.0 * nn)) << what << ": sample sd " << std::sqrt(sum_sq / nn) << " vs " << sigma;
}

TEST(SimNoise, WhiteScatterMatchesConfiguredSigmasAndCorrelations) {
  Scenario sc = testing::noiseless(1500.0);
  GnssErrorConfig& g = sc.gnss_errors;
  g.sigma_enu_m = {0.003, 0.004, 0.008};
  g.correlation_ne = -0.2;
  g.correlation_eu = 0.3;
  g.correlation_un = -0.4;
  const std::string dir = testing::fresh_dir();
  simulate(sc, dir);
  const Scatter s = scatter(sc, dir);
  const std::size_t n = s.errors.size();
  ASSERT_EQ(n, 4u * 1501u);
  Eigen::Vector3d sum_sq = Eigen::Vector3d::Zero();
  Eigen::Vector3d cross = Eigen::Vector3d::Zero();  // ne, eu, un
  for (const Eigen::Vector3d& e : s.errors) {
    sum_sq += e.cwiseAbs2();
    cross += Eigen::Vector3d(e.y() * e.x(), e.x() * e.z(), e.z() * e.y());
  }
  expect_variance(sum_sq.x(), n, 0.003, "east");
  expect_variance(sum_sq.y(), n, 0.004, "north");
  expect_variance(sum_sq.z(), n, 0.008, "up");
  // Sample correlations within 4.5 / sqrt(n) of the configured ones.
  const double tol = 4.5 / std::sqrt(static_cast<double>(n));
  EXPECT_NEAR(cross[0] / std::sqrt(sum_sq.y() * sum_sq.x()), -0.2, tol);
  EXPECT_NEAR(cross[1] / std::sqrt(sum_sq.x() * sum_sq.z()), 0.3, tol);
  EXPECT_NEAR(cross[2] / std::sqrt(sum_sq.z() * sum_sq.y()), -0.4, tol);
  // The sd columns report the configuration, off-diagonals as RTKLIB's signed square roots.
  const testing::PosLine& p = s.lines[1][10];
  EXPECT_DOUBLE_EQ(p.sdn, 0.004);
  EXPECT_DOUBLE_EQ(p.sde, 0.003);
  EXPECT_DOUBLE_EQ(p.sdu, 0.008);
  EXPECT_NEAR(p.sdne, -std::sqrt(0.2 * 0.004 * 0.003), 0.5e-4);
  EXPECT_NEAR(p.sdeu, std::sqrt(0.3 * 0.003 * 0.008), 0.5e-4);
  EXPECT_NEAR(p.sdun, -std::sqrt(0.4 * 0.008 * 0.004), 0.5e-4);
}

TEST(SimNoise, MultipathIsGaussMarkovWithItsCorrelationTime) {
  GnssErrorConfig g = testing::noiseless().gnss_errors;
  g.multipath_sigma_enu_m = {0.002, 0.002, 0.005};
  g.multipath_correlation_time_s = 20.0;
  const double dt = 0.5;
  GnssErrorModel model(g, 1, dt, 7);
  const std::size_t n = 200000;
  std::vector<double> up(n);
  for (std::size_t k = 0; k < n; ++k) up[k] = model.next_epoch()[0].enu_m.z();
  double s0 = 0.0, s1 = 0.0, s40 = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    s0 += up[k] * up[k];
    if (k + 1 < n) s1 += up[k] * up[k + 1];
    if (k + 40 < n) s40 += up[k] * up[k + 40];
  }
  const double phi = std::exp(-dt / 20.0);
  // n_eff = n (1 - phi) / (1 + phi) independent samples: the variance is known to ~1.5 %.
  EXPECT_NEAR(std::sqrt(s0 / static_cast<double>(n)), 0.005, 0.005 * 0.05);
  EXPECT_NEAR(s1 / s0, phi, 0.01);
  EXPECT_NEAR(s40 / s0, std::exp(-40.0 * dt / 20.0), 0.05);
}

TEST(SimNoise, CommonModeIsSharedByEveryAntenna) {
  Scenario sc = testing::noiseless(300.0);
  sc.gnss_errors.common_mode_sigma_enu_m = {0.02, 0.02, 0.05};
  sc.gnss_errors.common_mode_correlation_time_s = 100.0;
  const std::string dir = testing::fresh_dir();
  simulate(sc, dir);
  const Scatter s = scatter(sc, dir);
  double largest = 0.0;
  for (std::size_t k = 0; k < s.per_antenna[0].size(); ++k) {
    largest = std::max(largest, s.per_antenna[0][k].cwiseAbs().maxCoeff());
    for (std::size_t i = 1; i < s.per_antenna.size(); ++i) {
      EXPECT_LT((s.per_antenna[i][k] - s.per_antenna[0][k]).cwiseAbs().maxCoeff(), 1.2e-4) << k;
    }
  }
  EXPECT_GT(largest, 0.01);
  // Not in the reported sd: it cancels in baselines.
  EXPECT_EQ(s.lines[0][0].sdu, 0.0);
}

TEST(SimNoise, FloatAndMissingEpochsComeAtTheirRatesAndAreCounted) {
  Scenario sc = testing::short_scenario(2000.0);
  sc.gnss_errors.float_fraction = 0.1;
  sc.gnss_errors.missing_fraction = 0.05;
  const std::string dir = testing::fresh_dir();
  const SimulationSummary summary = simulate(sc, dir);
  const auto truth = nlohmann::json::parse(testing::read_text(dir + "/truth.json"));
  const auto rows = testing::read_csv_rows(dir + "/truth.csv");
  const double epochs = 2001.0;
  for (std::size_t i = 0; i < sc.antennas.antennas.size(); ++i) {
    const std::string& name = sc.antennas.antennas[i].name;
    const auto lines = testing::read_pos(dir + "/gnss/" + name + ".pos");
    std::size_t floats = 0;
    for (const auto& p : lines) {
      EXPECT_TRUE(p.q == 1 || p.q == 2);
      if (p.q == 2) {
        ++floats;
        EXPECT_GT(p.sdu, 0.09);  // the float sigma is reported
        EXPECT_LT(p.ratio, 3.0);
      } else {
        EXPECT_GE(p.ratio, 3.0);
      }
    }
    const auto& epochs_json = truth["antennas"]["antenna"][i]["epochs"];
    const std::size_t missing = 2001 - lines.size();
    EXPECT_EQ(epochs_json["missing"].get<std::size_t>(), missing);
    EXPECT_EQ(epochs_json["float"].get<std::size_t>(), floats);
    EXPECT_EQ(epochs_json["written"].get<std::size_t>(), lines.size());
    EXPECT_EQ(summary.antennas[i].missing, missing);
    // Binomial bands, 4.5 sigma.
    EXPECT_NEAR(static_cast<double>(missing), 0.05 * epochs, 4.5 * std::sqrt(epochs * 0.05 * 0.95));
    EXPECT_NEAR(static_cast<double>(floats), 0.1 * 0.95 * epochs, 4.5 * std::sqrt(epochs * 0.095 * 0.905));
    // truth.csv marks the same epochs.
    std::size_t marked_missing = 0, marked_float = 0;
    for (const auto& row : rows) {
      marked_missing += row[9 + i] == "0";
      marked_float += row[9 + i] == "2";
    }
    EXPECT_EQ(marked_missing, missing);
    EXPECT_EQ(marked_float, floats);
  }
}

}  // namespace
}  // namespace attcal::sim
