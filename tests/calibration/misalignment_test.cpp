// SPDX-License-Identifier: MIT
// Mounting misalignment on SO(3): recovered from synthetic motion for a rotation about each axis
// and a combined one, with a covariance that matches the scatter; the coupling that per-angle
// means miss is explained.

#include "attcal/calibration/misalignment.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>
#include <optional>
#include <vector>

#include "attcal/calibration/autocorrelation.hpp"
#include "attcal/core/angle.hpp"
#include "synthetic_motion.hpp"

namespace attcal::calibration {
namespace {

using testing::SensorErrors;

MisalignmentEstimate run(const attitude::MarineAttitude& mounting, unsigned seed, double duration_s = 300.0) {
  const GnssSeries gnss = testing::gnss_series(duration_s, 0.2, arcsec_to_rad(20.0), seed);
  SensorErrors e;
  e.mounting = attitude::rotation_ll_to_bf(attitude::to_paper(mounting));
  e.noise_rad = {arcsec_to_rad(36.0), arcsec_to_rad(36.0), arcsec_to_rad(36.0)};
  const auto sensor = testing::sensor_log(duration_s, 0.03, e, seed + 100);
  return estimate_misalignment(gnss.attitude, aligned_at(gnss.time, sensor_angles(sensor), AlignOptions{}),
                               time_grid(gnss.time).index);
}

TEST(Misalignment, RecoversARotationAboutEachAxisAndACombinedOne) {
  const double m = deg_to_rad(0.2);
  const attitude::MarineAttitude cases[] = {{m, 0.0, 0.0}, {0.0, m, 0.0}, {0.0, 0.0, m}, {-m, 0.5 * m, -1.5 * m}};
  for (const attitude::MarineAttitude& mounting : cases) {
    SCOPED_TRACE(rad_to_arcsec(mounting.heading_rad));
    const MisalignmentEstimate est = run(mounting, 7);
    ASSERT_TRUE(est.ok) << est.why;
    // Each angle's error per epoch: sensor noise 36" and GNSS noise 20", white, over 1500 epochs
    // (5 Hz, 300 s): sd ~ sqrt(36^2 + 20^2) / sqrt(1500) = 1.06". The estimate within 4 of those;
    // the reported sd within 30 % of it (its own sampling error is a few per cent; the angles
    // are not exactly independent of each other off level).
    const double predicted = std::hypot(36.0, 20.0) / std::sqrt(1500.0);
    EXPECT_NEAR(rad_to_arcsec(est.angles.heading_rad), rad_to_arcsec(mounting.heading_rad), 4.0 * predicted);
    EXPECT_NEAR(rad_to_arcsec(est.angles.pitch_rad), rad_to_arcsec(mounting.pitch_rad), 4.0 * predicted);
    EXPECT_NEAR(rad_to_arcsec(est.angles.roll_rad), rad_to_arcsec(mounting.roll_rad), 4.0 * predicted);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(rad_to_arcsec(est.sd_rad[a]) / predicted, 1.0, 0.3) << a;
  }
}

TEST(Misalignment, AHeadingMisalignmentMovesPitchAndRollWithTheMotionAndTheRotationExplainsIt) {
  // 1 deg about the vertical: pitch picks up ~ -1 deg x roll (2.6 deg rms) ~ 160" rms, far above
  // its 36" noise; the rotation takes it out, leaving the noise.
  const MisalignmentEstimate est = run({deg_to_rad(1.0), 0.0, 0.0}, 9);
  ASSERT_TRUE(est.ok) << est.why;
  EXPECT_GT(rad_to_arcsec(est.std_before_rad[1]), 100.0);
  EXPECT_LT(rad_to_arcsec(est.std_after_rad[1]), 50.0);
  EXPECT_LT(rad_to_arcsec(est.std_after_rad[2]), 50.0);
}

TEST(Misalignment, TheExplainedSpreadIsThePopulationStdOfTheDifferencesAndOfTheResiduals) {
  // Over 5000 epochs (two of the estimator's chunks of 4096), each angle's spread formed here
  // directly, in two passes, from the differences sensor - GNSS and from the residuals against the
  // estimated rotation. Bound: the residuals here come from R(gnss) where the estimator uses the
  // matrix of its unit quaternion, a few units in the last place of 1 (1e-15 rad) per residual,
  // which moves a standard deviation by no more (it is 1-Lipschitz in the values' rms); 1e-14 rad
  // covers it, with the two summation orders' n eps of each value.
  const double duration_s = 1000.0;
  const GnssSeries gnss = testing::gnss_series(duration_s, 0.2, arcsec_to_rad(20.0), 5);
  SensorErrors e;
  e.mounting = attitude::rotation_ll_to_bf(attitude::to_paper({deg_to_rad(1.0), deg_to_rad(-0.2), 0.0}));
  e.noise_rad = {arcsec_to_rad(36.0), arcsec_to_rad(36.0), arcsec_to_rad(36.0)};
  const auto sensor = aligned_at(gnss.time, sensor_angles(testing::sensor_log(duration_s, 0.03, e, 105)), AlignOptions{});
  const MisalignmentEstimate est = estimate_misalignment(gnss.attitude, sensor, time_grid(gnss.time).index);
  ASSERT_TRUE(est.ok) << est.why;
  ASSERT_GT(est.epochs, 4096U);
  const auto population_sd = [](const std::vector<double>& v) {
    double mean = 0.0;
    for (const double x : v) mean += x;
    mean /= static_cast<double>(v.size());
    double ss = 0.0;
    for (const double x : v) ss += (x - mean) * (x - mean);
    return std::sqrt(ss / static_cast<double>(v.size()));
  };
  for (int a = 0; a < 3; ++a) {
    std::vector<double> before, after;
    for (std::size_t k = 0; k < gnss.size(); ++k) {
      if (!sensor[k] || std::isnan(sensor[k]->pitch_rad) || std::isnan(sensor[k]->roll_rad)) continue;
      const AlignedSample& s = *sensor[k];
      const attitude::MarineAttitude& g = gnss.attitude[k];
      const attitude::MarineAttitude p = predicted_sensor(est.rotation, g);
      before.push_back(a == 0 ? wrap_pi(s.heading_rad - g.heading_rad) : a == 1 ? s.pitch_rad - g.pitch_rad : s.roll_rad - g.roll_rad);
      after.push_back(a == 0 ? wrap_pi(s.heading_rad - p.heading_rad) : a == 1 ? s.pitch_rad - p.pitch_rad : s.roll_rad - p.roll_rad);
    }
    ASSERT_EQ(before.size(), est.epochs);
    EXPECT_NEAR(est.std_before_rad[a], population_sd(before), 1e-14) << a;
    EXPECT_NEAR(est.std_after_rad[a], population_sd(after), 1e-14) << a;
  }
  // The heading misalignment couples roll into pitch: explained by the rotation.
  EXPECT_GT(est.std_before_rad[1], 2.0 * est.std_after_rad[1]);
}

TEST(Misalignment, CovarianceMatchesTheScatterOverSeeds) {
  // Chi-square of the error against the reported covariance over 20 seeds: 60 degrees of
  // freedom, 99 % band [37.5, 88.4].
  const attitude::MarineAttitude mounting{deg_to_rad(0.1), deg_to_rad(-0.05), deg_to_rad(0.08)};
  double chi2 = 0.0;
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const MisalignmentEstimate est = run(mounting, 1000 + seed, 120.0);
    ASSERT_TRUE(est.ok) << est.why;
    const Eigen::Vector3d err(est.angles.heading_rad - mounting.heading_rad, est.angles.pitch_rad - mounting.pitch_rad,
                              est.angles.roll_rad - mounting.roll_rad);
    chi2 += err.dot(est.covariance_rad2.ldlt().solve(err));
  }
  EXPECT_GT(chi2, 37.5);
  EXPECT_LT(chi2, 88.4);
}

// The per-angle re-weighted Gauss-Newton iteration, written out here as the estimate's
// definition (misalignment.hpp): from the chordal mean, steps H^-1 g with the weights n_a / ss_a
// and the Jacobians by central differences (step 1e-6 rad: error ~1e-10 per entry, AngleJacobian
// below), until a step is below `stop`. Returns the rotation and the linearisations it took to
// reach a step below 1e-10 rad, the estimator's tolerance.
struct Reweighted {
  Eigen::Matrix3d rotation;
  int linearisations_to_tolerance = 0;
};

Reweighted reweighted_gauss_newton(const GnssSeries& gnss, const std::vector<std::optional<AlignedSample>>& sensor,
                                   double stop) {
  std::vector<std::size_t> used;
  Eigen::Matrix3d chordal = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < gnss.size(); ++k) {
    if (!sensor[k]) continue;
    used.push_back(k);
    const attitude::MarineAttitude s{sensor[k]->heading_rad, sensor[k]->pitch_rad, sensor[k]->roll_rad};
    chordal += attitude::rotation_ll_to_bf(attitude::to_paper(s)) *
               attitude::rotation_ll_to_bf(attitude::to_paper(gnss.attitude[k])).transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(chordal, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Reweighted out;
  out.rotation = svd.matrixU() * svd.matrixV().transpose();  // a proper rotation here: the mounting is small
  const auto residual = [&](const Eigen::Matrix3d& r, std::size_t k) {
    const attitude::MarineAttitude p = predicted_sensor(r, gnss.attitude[k]);
    return Eigen::Vector3d(wrap_pi(sensor[k]->heading_rad - p.heading_rad), sensor[k]->pitch_rad - p.pitch_rad,
                           sensor[k]->roll_rad - p.roll_rad);
  };
  const double h = 1e-6;
  for (int it = 1; it <= 200; ++it) {
    Eigen::Vector3d ss = Eigen::Vector3d::Zero();
    for (const std::size_t k : used) ss += residual(out.rotation, k).cwiseAbs2();
    const Eigen::Vector3d w = static_cast<double>(used.size()) * ss.cwiseInverse();
    Eigen::Matrix3d hessian = Eigen::Matrix3d::Zero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (const std::size_t k : used) {
      Eigen::Matrix3d j;  // d angles / d delta
      for (int c = 0; c < 3; ++c) {
        const Eigen::Vector3d axis = Eigen::Vector3d::Unit(c);
        const Eigen::Vector3d plus = residual(Eigen::AngleAxisd(h, axis).toRotationMatrix() * out.rotation, k);
        const Eigen::Vector3d minus = residual(Eigen::AngleAxisd(-h, axis).toRotationMatrix() * out.rotation, k);
        j.col(c) = -(plus - minus) / (2.0 * h);
      }
      hessian += j.transpose() * w.asDiagonal() * j;
      g += j.transpose() * w.asDiagonal() * residual(out.rotation, k);
    }
    const Eigen::Vector3d delta = hessian.ldlt().solve(g);
    if (out.linearisations_to_tolerance == 0 && delta.norm() < 1e-10) out.linearisations_to_tolerance = it;
    if (delta.norm() < stop) break;
    out.rotation = Eigen::AngleAxisd(delta.norm(), delta.normalized()).toRotationMatrix() * out.rotation;
  }
  return out;
}

TEST(Misalignment, IsTheFixedPointOfTheReweightedGaussNewtonReachedInFewerSteps) {
  // A heading far noisier than pitch and roll (600" against 36") with a bias of 0.2 deg, which
  // a rotation about the vertical would explain but the coupling of roll into pitch (2.5 deg of
  // roll) contradicts: the fit is a compromise that leaves heading residuals correlated with
  // their Jacobian, the per-angle weights move with the rotation, and the re-weighted steps
  // converge slowly (10 linearisations here). The estimate must be their fixed point, iterated
  // here to a step below 1e-14 rad: within the estimator's stopping step, 1e-10 rad, plus what
  // the difference Jacobians move the fixed point (their ~1e-10 relative error on residuals of
  // ~1e-3 rad: ~1e-13 rad). Its Newton steps reach that tolerance in fewer linearisations (4;
  // 13 with the sign of the weights' rank-one terms turned).
  const double duration_s = 600.0;
  const GnssSeries gnss = testing::gnss_series(duration_s, 0.2, arcsec_to_rad(20.0), 21);
  SensorErrors e;
  e.mounting = attitude::rotation_ll_to_bf(attitude::to_paper({deg_to_rad(0.5), deg_to_rad(-0.3), deg_to_rad(0.2)}));
  e.bias_rad = {deg_to_rad(0.2), 0.0, 0.0};
  e.noise_rad = {arcsec_to_rad(600.0), arcsec_to_rad(36.0), arcsec_to_rad(36.0)};
  const auto sensor = aligned_at(gnss.time, sensor_angles(testing::sensor_log(duration_s, 0.03, e, 121)), AlignOptions{});
  const MisalignmentEstimate est = estimate_misalignment(gnss.attitude, sensor, time_grid(gnss.time).index);
  ASSERT_TRUE(est.ok) << est.why;
  const Reweighted reference = reweighted_gauss_newton(gnss, sensor, 1e-14);
  const double apart = Eigen::AngleAxisd(reference.rotation.transpose() * est.rotation).angle();
  EXPECT_LT(apart, 1e-10 + 1e-12);
  ASSERT_GT(reference.linearisations_to_tolerance, 0);
  EXPECT_LT(est.iterations, reference.linearisations_to_tolerance);
}

TEST(AngleJacobian, IsTheCentralDifferenceOfTheAnglesOfALeftRotation) {
  // Attitudes across the heading wrap at north, steep pitch and roll, and a tilted mounting. The
  // central difference with step 1e-6 rad has truncation error ~ step^2 ~ 1e-12 (the angles'
  // third derivatives are O(1) away from pitch +-90 deg) and rounding ~ 1e-16 / step ~ 1e-10, so
  // 1e-8 rad/rad is far above both and far below the Jacobian's O(1) entries.
  const double step = 1e-6;
  const attitude::MarineAttitude cases[] = {{deg_to_rad(0.01), deg_to_rad(2.0), deg_to_rad(-3.0)},
                                            {deg_to_rad(359.99), deg_to_rad(-5.0), deg_to_rad(10.0)},
                                            {deg_to_rad(123.0), deg_to_rad(40.0), deg_to_rad(-60.0)},
                                            {deg_to_rad(250.0), deg_to_rad(-70.0), deg_to_rad(170.0)}};
  const Eigen::Matrix3d mounting = attitude::rotation_ll_to_bf(attitude::to_paper({0.02, -0.01, 0.015}));
  for (const attitude::MarineAttitude& a : cases) {
    const Eigen::Matrix3d r = mounting * attitude::rotation_ll_to_bf(attitude::to_paper(a));
    const Eigen::Matrix3d j = angle_jacobian(r);
    for (int c = 0; c < 3; ++c) {
      const Eigen::Vector3d axis = Eigen::Vector3d::Unit(c);
      const Eigen::Matrix3d plus = Eigen::AngleAxisd(step, axis).toRotationMatrix() * r;
      const Eigen::Matrix3d minus = Eigen::AngleAxisd(-step, axis).toRotationMatrix() * r;
      const attitude::MarineAttitude p = attitude::to_marine(attitude::paper_angles_from_rotation(plus));
      const attitude::MarineAttitude m = attitude::to_marine(attitude::paper_angles_from_rotation(minus));
      const Eigen::Vector3d numeric = Eigen::Vector3d(wrap_pi(p.heading_rad - m.heading_rad), p.pitch_rad - m.pitch_rad,
                                                      wrap_pi(p.roll_rad - m.roll_rad)) /
                                      (2.0 * step);
      EXPECT_LT((j.col(c) - numeric).norm(), 1e-8) << "axis " << c << " at heading " << rad_to_deg(a.heading_rad)
                                                    << ": " << j.col(c).transpose() << " against " << numeric.transpose();
    }
  }
}

}  // namespace
}  // namespace attcal::calibration
