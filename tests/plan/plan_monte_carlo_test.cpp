// SPDX-License-Identifier: MIT
// The predicted precision against the scatter of actual Gauss-Helmert solutions of epochs drawn
// with the noise of the same model (plan_fixture.hpp draws it independently of the plan module).
//
// Tolerances from the number of draws N: for normal errors the sample sd s of N draws has
// relative standard error 1/sqrt(2 (N - 1)); each check allows 4 of those (a false failure has
// probability 6e-5 per check; the seed is fixed, so the outcome is reproducible). The prediction
// is first order in the noise, and the neglected terms are of relative size (sigma / L)^2 ~ 1e-7
// for millimetres on 15 m baselines, far below that tolerance.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "attcal/attitude/gauss_helmert.hpp"
#include "attcal/core/angle.hpp"
#include "attcal/io/survey.hpp"
#include "attcal/plan/plan_model.hpp"
#include "attcal/plan/predicted_precision.hpp"
#include "plan/plan_fixture.hpp"

namespace attcal::plan {
namespace {

using testing::EpochDrawer;
using testing::survey_text;
using testing::table1;

constexpr int kDraws = 20000;

struct Scatter {
  Eigen::Vector3d sd_rad;    ///< sample sd of marine heading, pitch, roll about the truth's mean
  Eigen::Vector3d mean_rad;  ///< mean error (solution - truth), marine
};

/// Solves kDraws drawn epochs and returns the scatter of the marine angles about the truth.
Scatter monte_carlo(const std::vector<Eigen::Vector3d>& bf, double sigma_m,
                    const Eigen::Vector3d& gnss_sigma, bool correlated,
                    const attitude::MarineAttitude& truth, unsigned seed) {
  EpochDrawer drawer(bf, sigma_m, gnss_sigma, correlated, attitude::to_paper(truth), seed);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero(), sum2 = Eigen::Vector3d::Zero();
  for (int i = 0; i < kDraws; ++i) {
    const attitude::GaussHelmertSolution s = attitude::solve_gauss_helmert(drawer.draw());
    EXPECT_TRUE(s.ok());
    const attitude::MarineAttitude m = attitude::to_marine(s.angles);
    const Eigen::Vector3d e(wrap_pi(m.heading_rad - truth.heading_rad),
                            m.pitch_rad - truth.pitch_rad, wrap_pi(m.roll_rad - truth.roll_rad));
    sum += e;
    sum2 += e.cwiseAbs2();
  }
  Scatter out;
  out.mean_rad = sum / kDraws;
  out.sd_rad = ((sum2 - kDraws * out.mean_rad.cwiseAbs2()) / (kDraws - 1)).cwiseSqrt();
  return out;
}

PredictedPrecision predicted(const std::vector<Eigen::Vector3d>& bf, double sigma_m,
                             const Eigen::Vector3d& gnss_sigma, bool correlated,
                             const attitude::MarineAttitude& truth) {
  const PlanModel model = plan_model(io::parse_survey(
      survey_text(bf, sigma_m, gnss_sigma, correlated ? "correlated" : "independent"), "mc.toml"));
  return predict_precision(model, truth);
}

/// |s / sigma - 1| within 4 relative standard errors, and the mean within 4 sigma / sqrt(N).
void expect_scatter_matches(const Scatter& mc, const PredictedPrecision& p, const char* what) {
  const double rel_tol = 4.0 / std::sqrt(2.0 * (kDraws - 1));
  const Eigen::Vector3d sd = p.sd_rad();
  const char* names[] = {"heading", "pitch", "roll"};
  std::printf(
      "%s: predicted %.3f\" %.3f\" %.3f\", Monte Carlo (%d draws) %.3f\" %.3f\" %.3f\", tolerance "
      "%.1f %%\n",
      what, rad_to_arcsec(sd.x()), rad_to_arcsec(sd.y()), rad_to_arcsec(sd.z()), kDraws,
      rad_to_arcsec(mc.sd_rad.x()), rad_to_arcsec(mc.sd_rad.y()), rad_to_arcsec(mc.sd_rad.z()),
      100 * rel_tol);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(mc.sd_rad[a] / sd[a], 1.0, rel_tol)
        << what << " " << names[a] << ": Monte Carlo " << rad_to_arcsec(mc.sd_rad[a])
        << "\", predicted " << rad_to_arcsec(sd[a]) << "\"";
    EXPECT_LT(std::abs(mc.mean_rad[a]), 4.0 * sd[a] / std::sqrt(kDraws))
        << what << " " << names[a] << " mean";
  }
}

attitude::MarineAttitude marine_deg(double heading, double pitch, double roll) {
  return {deg_to_rad(heading), deg_to_rad(pitch), deg_to_rad(roll)};
}

// Correlated baselines (the default model), typical RTK sigmas, a tilted attitude.
TEST(PlanMonteCarlo, PredictionMatchesTheScatterOfSolutions) {
  const Eigen::Vector3d gnss(0.003, 0.003, 0.006);
  const attitude::MarineAttitude truth = marine_deg(30, 1, 2);
  const PredictedPrecision p = predicted(table1(), 0.002, gnss, true, truth);
  ASSERT_TRUE(p.ok);
  expect_scatter_matches(monte_carlo(table1(), 0.002, gnss, true, truth, 11), p, "correlated");
}

// The paper's block-diagonal model, as in its reproduction figure, scaled to 3 mm.
TEST(PlanMonteCarlo, PredictionMatchesTheScatterUnderTheIndependentModel) {
  const Eigen::Vector3d gnss = Eigen::Vector3d::Constant(0.003 / std::sqrt(2.0));
  const attitude::MarineAttitude truth = marine_deg(200, -4, 8);
  const PredictedPrecision p = predicted(table1(), 0.003, gnss, false, truth);
  ASSERT_TRUE(p.ok);
  expect_scatter_matches(monte_carlo(table1(), 0.003, gnss, false, truth, 12), p, "independent");
}

// Anisotropic horizontal GNSS sigma (e != n): the prediction depends on the heading, and the
// Monte Carlo follows it at two headings. A three-antenna array long fore-and-aft and narrow
// athwartships resolves heading mainly from the forward baseline's cross-track error: bow north
// (heading 0), that is the east error (5 mm); bow east (heading 90), the north error (1 mm).
TEST(PlanMonteCarlo, HeadingDependenceWithAnisotropicSigmaMatchesMonteCarlo) {
  const std::vector<Eigen::Vector3d> narrow = {{0, 0, 0}, {0.1, 20.0, 0.0}, {3.0, 10.0, 0.2}};
  const Eigen::Vector3d gnss(0.005, 0.001, 0.004);
  const attitude::MarineAttitude north = marine_deg(0, 0, 0), east = marine_deg(90, 0, 0);
  const PredictedPrecision p_north = predicted(narrow, 0.001, gnss, true, north);
  const PredictedPrecision p_east = predicted(narrow, 0.001, gnss, true, east);
  ASSERT_TRUE(p_north.ok && p_east.ok);
  // The dependence is real at the Monte Carlo's resolution: many times its relative tolerance.
  const double rel_tol = 4.0 / std::sqrt(2.0 * (kDraws - 1));
  EXPECT_GT(p_north.sd_rad().x() / p_east.sd_rad().x(), 1.0 + 10.0 * rel_tol);
  expect_scatter_matches(monte_carlo(narrow, 0.001, gnss, true, north, 21), p_north, "heading 0");
  expect_scatter_matches(monte_carlo(narrow, 0.001, gnss, true, east, 22), p_east, "heading 90");
}

}  // namespace
}  // namespace attcal::plan
