// SPDX-License-Identifier: MIT
// The Gauss-Helmert adjustment against independent references: numerical derivatives of the
// conditions, a brute-force minimisation of the same weighted objective, and the paper's
// reproduction figure.

#include "attcal/attitude/gauss_helmert.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "attitude_fixture.hpp"
#include "brute_force.hpp"
#include "support/attitude_matchers.hpp"

namespace attcal::attitude {
namespace {

using testing::full_covariance;
using testing::isotropic;
using testing::noiseless_epoch;
using testing::table1_bf;
using testing::with_noise;

PaperAngles degrees(double h, double p, double r) { return {deg_to_rad(h), deg_to_rad(p), deg_to_rad(r)}; }

/// f(x, L) = R(x) l_i - b_i stacked, straight from eq. 8.
Eigen::VectorXd conditions(const Eigen::Vector3d& x, const Eigen::Matrix3Xd& ll, const Eigen::Matrix3Xd& bf) {
  return (rotation_ll_to_bf(PaperAngles::from_vector(x)) * ll - bf).reshaped();
}

TEST(GaussHelmertLinearization, JacobiansMatchCentralDifferences) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Vector3d x(3.0 * u(rng), 1.3 * u(rng), 3.0 * u(rng));
    const Eigen::Matrix3Xd bf = table1_bf(4) + 0.01 * Eigen::Matrix3Xd::Ones(3, 3) * u(rng);
    const Eigen::Matrix3Xd ll = rotation_ll_to_bf(PaperAngles::from_vector(x)).transpose() * table1_bf(4) +
                                0.02 * Eigen::Matrix3Xd::Constant(3, 3, u(rng));
    const ConditionLinearization lin = linearize_conditions(PaperAngles::from_vector(x), ll, bf);
    EXPECT_LT((lin.misclosure_m - conditions(x, ll, bf)).norm(), 1e-14);

    // Central differences with step h: truncation h^2 |f'''| / 6 ~ 3e-12 and rounding
    // |f| eps / h ~ 20 m * 2.2e-16 / 1e-6 = 4e-9 on entries of |f| ~ 20 m: 1e-8 bounds both.
    const double h = 1e-6;
    const double tolerance = 1e-8;
    for (int j = 0; j < 3; ++j) {
      Eigen::Vector3d plus = x, minus = x;
      plus[j] += h;
      minus[j] -= h;
      const Eigen::VectorXd numeric = (conditions(plus, ll, bf) - conditions(minus, ll, bf)) / (2.0 * h);
      EXPECT_LT((lin.a.col(j) - numeric).cwiseAbs().maxCoeff(), tolerance) << "A column " << j;
    }
    for (Eigen::Index j = 0; j < 18; ++j) {
      Eigen::Matrix3Xd ll_plus = ll, ll_minus = ll, bf_plus = bf, bf_minus = bf;
      if (j < 9) {
        ll_plus.reshaped()[j] += h;
        ll_minus.reshaped()[j] -= h;
      } else {
        bf_plus.reshaped()[j - 9] += h;
        bf_minus.reshaped()[j - 9] -= h;
      }
      const Eigen::VectorXd numeric = (conditions(x, ll_plus, bf_plus) - conditions(x, ll_minus, bf_minus)) / (2.0 * h);
      EXPECT_LT((lin.b.col(j) - numeric).cwiseAbs().maxCoeff(), tolerance) << "B column " << j;
    }
  }
}

TEST(GaussHelmertLinearization, MisclosureCovarianceIsBCBTransposed) {
  // Against the dense product B C B^T with B from linearize_conditions (itself checked against
  // central differences above) and C = diag(C_ll, C_bf), both fully correlated and anisotropic.
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 10; ++trial) {
    const int baselines = 2 + trial % 2;
    const Eigen::Index m = 3 * baselines;
    const Eigen::Vector3d x(3.0 * g(rng), 0.5 * g(rng), 2.0 * g(rng));
    const Eigen::Matrix3Xd bf = table1_bf(baselines + 1);
    const Eigen::Matrix3Xd ll = rotation_ll_to_bf(PaperAngles::from_vector(x)).transpose() * bf;
    auto spd = [&](Eigen::Index size, double scale_m2) {
      Eigen::MatrixXd f(size, size);
      for (Eigen::Index i = 0; i < f.size(); ++i) f.data()[i] = g(rng);
      return Eigen::MatrixXd(scale_m2 * (f * f.transpose() + Eigen::MatrixXd::Identity(size, size)));
    };
    const Eigen::MatrixXd cov_ll = spd(m, 1e-5), cov_bf = spd(m, 4e-6);
    const ConditionLinearization lin = linearize_conditions(PaperAngles::from_vector(x), ll, bf);
    Eigen::MatrixXd c = Eigen::MatrixXd::Zero(2 * m, 2 * m);
    c.topLeftCorner(m, m) = cov_ll;
    c.bottomRightCorner(m, m) = cov_bf;
    const Eigen::MatrixXd dense = lin.b * c * lin.b.transpose();
    const Eigen::MatrixXd blocks = misclosure_covariance(rotation_ll_to_bf(PaperAngles::from_vector(x)), cov_ll, cov_bf);
    // Entries ~ 1e-4 m^2 from sums of ~ 20 products: rounding ~ 1e-19; 1e-17 bounds it.
    EXPECT_LT((blocks - dense).cwiseAbs().maxCoeff(), 1e-17) << "trial " << trial;
    EXPECT_EQ(blocks, blocks.transpose());
  }
}

struct BruteForceCase {
  int antennas;
  PaperAngles truth;
  double ll_sd_m;  // per-coordinate sd of the antenna positions
  double bf_sd_m;  // per-coordinate sd of the survey
  bool isotropic_survey = false;  // the survey's covariance S (x) I_3 (full_covariance)
};

// The adjustment stops at |dx| < 1e-10 rad (2e-5"), the reference at |dz| < 1e-13: both sit on
// the same minimum to about 1e-10 rad, and 1e-4" = 5e-10 rad allows for that. This is far
// tighter than the 0.01" that would be negligible against the attitude's 10" precision, so
// that a subtly wrong fixed point (A taken at the observed instead of the adjusted l's, whose
// effect grows as |v| / |l| times the precision) shows at the centimetre noise of float GNSS.
constexpr double kSameMinimumArcsec = 1e-4;

void PrintTo(const BruteForceCase& c, std::ostream* os) {
  *os << c.antennas << " antennas at h, p, r = " << rad_to_deg(c.truth.h_rad) << ", " << rad_to_deg(c.truth.p_rad) << ", "
      << rad_to_deg(c.truth.r_rad) << " deg, sd " << c.ll_sd_m << " m (LL), " << c.bf_sd_m << " m (BF"
      << (c.isotropic_survey ? ", isotropic)" : ")");
}

class GaussHelmertBruteForce : public ::testing::TestWithParam<BruteForceCase> {};

TEST_P(GaussHelmertBruteForce, EqualsTheMinimumOfTheWeightedObjective) {
  const BruteForceCase& c = GetParam();
  std::mt19937 rng(static_cast<unsigned>(1000 * c.antennas + 17));
  for (int trial = 0; trial < 5; ++trial) {
    const testing::FullCovariance cov = full_covariance(rng, c.antennas, c.ll_sd_m, c.bf_sd_m, c.isotropic_survey);
    const EpochObservations obs = with_noise(noiseless_epoch(c.truth, table1_bf(c.antennas), cov.ll_m2, cov.bf_m2), rng);
    const GaussHelmertSolution gh = solve_gauss_helmert(obs);
    ASSERT_TRUE(gh.ok()) << to_string(gh.rejection) << ", " << to_string(gh.termination);

    // A different start from the adjustment's closed-form one: 0.5 deg off in every angle.
    const PaperAngles start{c.truth.h_rad + 0.009, c.truth.p_rad - 0.009, c.truth.r_rad + 0.009};
    const testing::BruteForceMinimum ref = testing::BruteForceAdjustment(obs).minimise(start);
    EXPECT_ANGLE_NEAR(gh.angles.h_rad, ref.angles.h_rad, kSameMinimumArcsec);
    EXPECT_ANGLE_NEAR(gh.angles.p_rad, ref.angles.p_rad, kSameMinimumArcsec);
    EXPECT_ANGLE_NEAR(gh.angles.r_rad, ref.angles.r_rad, kSameMinimumArcsec);
    // The residuals are the same point in observation space: 1e-10 rad on 20 m is 2 nm.
    EXPECT_LT((gh.residuals_m - ref.residuals_m).cwiseAbs().maxCoeff(), 1e-8);
    // v^T C^-1 v computed as k^T M k equals the objective at the minimum.
    EXPECT_NEAR(gh.vtpv, ref.objective, 1e-6 * ref.objective + 1e-12);
    EXPECT_EQ(gh.redundancy, 3 * (c.antennas - 1) - 3);
    EXPECT_DOUBLE_EQ(gh.variance_factor, gh.vtpv / gh.redundancy);
  }
}

INSTANTIATE_TEST_SUITE_P(
    AntennasAttitudesAndNoise, GaussHelmertBruteForce,
    ::testing::Values(BruteForceCase{4, degrees(-30, 1, 2), 2e-3, 5e-3},      // the paper's set-up
                      BruteForceCase{3, degrees(-30, 1, 2), 2e-3, 5e-3},      // minimal redundancy
                      BruteForceCase{5, degrees(120, -4, 7), 2e-3, 5e-3},     //
                      BruteForceCase{6, degrees(-75, 3, -5), 2e-3, 5e-3},     // dynamic-size path
                      BruteForceCase{4, degrees(-30, 1, 2), 2e-2, 1e-2},      // float-GNSS noise
                      BruteForceCase{4, degrees(1e-5, 2, -3), 2e-3, 5e-3},    // just west of north
                      BruteForceCase{4, degrees(-1e-5, 2, -3), 2e-3, 5e-3},   // just east of north
                      BruteForceCase{4, degrees(179.999, 5, 5), 2e-3, 5e-3},  // paper h near +180
                      BruteForceCase{4, degrees(-179.999, 5, 5), 2e-3, 5e-3},
                      BruteForceCase{4, degrees(45, 80, 10), 2e-3, 5e-3},  // steep pitch
                      BruteForceCase{4, degrees(45, -80, -10), 2e-3, 5e-3},
                      BruteForceCase{3, degrees(170, -80, 60), 2e-3, 5e-3},
                      // The survey's covariance S (x) I_3, as a trial builds it (sigma^2 I and a
                      // common error of the origin).
                      BruteForceCase{4, degrees(-30, 1, 2), 2e-3, 5e-3, true},
                      BruteForceCase{3, degrees(-30, 1, 2), 2e-3, 5e-3, true},
                      BruteForceCase{5, degrees(120, -4, 7), 2e-3, 5e-3, true},
                      BruteForceCase{6, degrees(-75, 3, -5), 2e-3, 5e-3, true},
                      BruteForceCase{4, degrees(-30, 1, 2), 2e-2, 1e-2, true},
                      BruteForceCase{4, degrees(45, 80, 10), 2e-3, 5e-3, true}));

// method.md, "A reproduction figure": Table 1, 1 mm isotropic on every LL and BF coordinate,
// independent between antennas, h = -30 deg, p = 1 deg, r = 2 deg: 10.0", 16.7", 16.0".
TEST(GaussHelmert, ReproducesThePapersPrecisionFigure) {
  const PaperAngles truth = degrees(-30, 1, 2);
  const EpochObservations obs = noiseless_epoch(truth, table1_bf(4), isotropic(9, 1e-3), isotropic(9, 1e-3));
  const GaussHelmertSolution s = solve_gauss_helmert(obs);
  ASSERT_TRUE(s.ok());
  EXPECT_NEAR(rad_to_arcsec(std::sqrt(s.covariance_rad2(0, 0))), 10.0, 0.1);
  EXPECT_NEAR(rad_to_arcsec(std::sqrt(s.covariance_rad2(1, 1))), 16.7, 0.1);
  EXPECT_NEAR(rad_to_arcsec(std::sqrt(s.covariance_rad2(2, 2))), 16.0, 0.1);
}

TEST(GaussHelmert, ExactAndImmediateOnNoiselessData) {
  for (const PaperAngles& truth : {degrees(0, 0, 0), degrees(-30, 1, 2), degrees(180, 80, -170), degrees(-90, -80, 45)}) {
    const EpochObservations obs = noiseless_epoch(truth, table1_bf(4), isotropic(9, 2e-3), isotropic(9, 5e-3));
    const GaussHelmertSolution s = solve_gauss_helmert(obs);
    ASSERT_TRUE(s.ok());
    EXPECT_ANGLE_NEAR(s.angles.h_rad, truth.h_rad, 1e-6);
    EXPECT_ANGLE_NEAR(s.angles.p_rad, truth.p_rad, 1e-6);
    EXPECT_ANGLE_NEAR(s.angles.r_rad, truth.r_rad, 1e-6);
    EXPECT_LE(s.iterations, 2);
    EXPECT_LT(s.residuals_m.cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(GaussHelmert, ReportedAnglesAreWrapped) {
  // Paper heading just below +180 deg: the iteration may step across it; the report is in (-pi, pi].
  std::mt19937 rng(99);
  for (double h_deg : {179.99999, -179.99999}) {
    const testing::FullCovariance cov = full_covariance(rng, 4, 2e-3, 5e-3);
    for (int trial = 0; trial < 20; ++trial) {
      const GaussHelmertSolution s = solve_gauss_helmert(
          with_noise(noiseless_epoch(degrees(h_deg, 2, 3), table1_bf(4), cov.ll_m2, cov.bf_m2), rng));
      ASSERT_TRUE(s.ok());
      EXPECT_GT(s.angles.h_rad, -kPi);
      EXPECT_LE(s.angles.h_rad, kPi);
      EXPECT_ANGLE_NEAR(s.angles.h_rad, deg_to_rad(h_deg), 6.0 * rad_to_arcsec(std::sqrt(s.covariance_rad2(0, 0))));
    }
  }
}

TEST(GaussHelmert, CovarianceIsSymmetricPositiveDefiniteAndScaleEquivariant) {
  // Scaling every covariance by 4 leaves the estimate, scales C_x by 4 and divides v^T C^-1 v
  // by 4: a units check of eq. 19-21.
  std::mt19937 rng(4);
  const testing::FullCovariance cov = full_covariance(rng, 4, 2e-3, 5e-3);
  const EpochObservations obs = with_noise(noiseless_epoch(degrees(-30, 1, 2), table1_bf(4), cov.ll_m2, cov.bf_m2), rng);
  EpochObservations scaled = obs;
  scaled.cov_ll_m2 *= 4.0;
  scaled.cov_bf_m2 *= 4.0;
  const GaussHelmertSolution a = solve_gauss_helmert(obs), b = solve_gauss_helmert(scaled);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_LT((a.covariance_rad2 - a.covariance_rad2.transpose()).norm(), 1e-12 * a.covariance_rad2.norm());
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(a.covariance_rad2).eigenvalues().minCoeff(), 0.0);
  EXPECT_LT((b.covariance_rad2 - 4.0 * a.covariance_rad2).norm(), 1e-9 * a.covariance_rad2.norm());
  EXPECT_NEAR(b.vtpv, a.vtpv / 4.0, 1e-9 * a.vtpv);
  EXPECT_ANGLE_NEAR(a.angles.h_rad, b.angles.h_rad, 1e-6);
}

TEST(GaussHelmert, TheSurveySensitivityIsTheSurveysShareOfTheCovariance) {
  // From eq. 19 with w = R l - b: dx/db = J = N^-1 A^T M^-1 and dx/dl = J_l = -J Rb, so that
  // J_l C_l J_l^T + J C_b J^T = N^-1 A^T M^-1 (Rb C_l Rb^T + C_b) M^-1 A N^-1 = N^-1. J belongs to
  // the linearisation covariance_rad2 comes from, whose rotation is that of the iterate before
  // the last step (up to 1e-8 rad; the angles of the same adjustment stopped one iteration
  // earlier). The identity then holds to rounding: sums of ~40 products, 1e-12 relative bounds it.
  std::mt19937 rng(12);
  for (const int antennas : {3, 4, 6}) {
    for (const bool isotropic_survey : {false, true}) {
      const testing::FullCovariance cov = full_covariance(rng, antennas, 2e-3, 5e-3, isotropic_survey);
      const EpochObservations obs =
          with_noise(noiseless_epoch(degrees(-30, 3, -5), table1_bf(antennas), cov.ll_m2, cov.bf_m2), rng);
      const GaussHelmertSolution s = solve_gauss_helmert(obs);
      ASSERT_TRUE(s.ok());
      const Eigen::Index rows = 3 * (antennas - 1);
      ASSERT_EQ(s.bf_sensitivity.rows(), 3);
      ASSERT_EQ(s.bf_sensitivity.cols(), rows);
      ASSERT_GE(s.iterations, 2);
      GaussHelmertOptions one_fewer;
      one_fewer.max_iterations = s.iterations - 1;
      const GaussHelmertSolution before = solve_gauss_helmert(obs, one_fewer);
      ASSERT_EQ(before.termination, Termination::max_iterations);
      const Eigen::Matrix3d r = rotation_ll_to_bf(before.angles);
      Eigen::MatrixXd j_l(3, rows);
      for (Eigen::Index k = 0; k < rows; k += 3) j_l.middleCols<3>(k) = -s.bf_sensitivity.middleCols<3>(k) * r;
      const Eigen::Matrix3d shares =
          j_l * cov.ll_m2 * j_l.transpose() + s.bf_sensitivity * cov.bf_m2 * s.bf_sensitivity.transpose();
      EXPECT_LT((shares - s.covariance_rad2).norm(), 1e-12 * s.covariance_rad2.norm())
          << antennas << " antennas, isotropic survey " << isotropic_survey;
    }
  }
}

TEST(GaussHelmert, TheDefaultToleranceLeavesTheFixedPointUnchanged) {
  // The convergence test's bound on the remaining distance holds: the angles are within the
  // default tolerance (1e-10 rad, 2e-5") of where an iteration run until |dx| < 1e-15 rad ends,
  // across noise levels from GNSS-fixed to float; covariance and v^T P v agree to 1e-6.
  std::mt19937 rng(31);
  for (const double sigma_m : {2e-3, 2e-2, 1e-1}) {
    const testing::FullCovariance cov = full_covariance(rng, 4, sigma_m, 5e-3);
    GaussHelmertOptions tight;
    tight.tolerance_rad = 1e-15;
    tight.max_iterations = 50;
    for (int trial = 0; trial < 50; ++trial) {
      const EpochObservations obs = with_noise(noiseless_epoch(degrees(-30, 1, 2), table1_bf(4), cov.ll_m2, cov.bf_m2), rng);
      const GaussHelmertSolution a = solve_gauss_helmert(obs), b = solve_gauss_helmert(obs, tight);
      ASSERT_TRUE(a.ok() && b.ok());
      EXPECT_LT((a.angles.vector() - b.angles.vector()).norm(), GaussHelmertOptions{}.tolerance_rad) << sigma_m;
      EXPECT_LT((a.covariance_rad2 - b.covariance_rad2).norm(), 1e-6 * b.covariance_rad2.norm()) << sigma_m;
      EXPECT_NEAR(a.vtpv, b.vtpv, 1e-6 * b.vtpv + 1e-12) << sigma_m;
    }
  }
}

TEST(GaussHelmert, StopsAtMaxIterationsAndReportsTheLastIterate) {
  std::mt19937 rng(8);
  const testing::FullCovariance cov = full_covariance(rng, 4, 2e-3, 5e-3);
  const EpochObservations obs = with_noise(noiseless_epoch(degrees(-30, 1, 2), table1_bf(4), cov.ll_m2, cov.bf_m2), rng);
  GaussHelmertOptions options;
  options.max_iterations = 1;  // the first step from the closed form is far above the tolerance
  const GaussHelmertSolution s = solve_gauss_helmert(obs, options);
  EXPECT_EQ(s.rejection, Rejection::none);
  EXPECT_EQ(s.termination, Termination::max_iterations);
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.iterations, 1);
  EXPECT_TRUE(std::isfinite(s.angles.h_rad));
  const GaussHelmertSolution converged = solve_gauss_helmert(obs);
  ASSERT_TRUE(converged.ok());
  EXPECT_LE(converged.iterations, 4);
  EXPECT_ANGLE_NEAR(s.angles.h_rad, converged.angles.h_rad, 0.1);  // one step gets within 0.1"
}

TEST(GaussHelmertOptions, ValidatesEveryOption) {
  std::string why;
  EXPECT_TRUE(GaussHelmertOptions{}.IsValid(&why));
  GaussHelmertOptions o;
  o.max_iterations = 0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("max_iterations"), std::string::npos);
  o = {};
  o.tolerance_rad = 0.0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("tolerance_rad"), std::string::npos);
  o = {};
  o.significance = 1.0;
  EXPECT_FALSE(o.IsValid(&why));
  EXPECT_NE(why.find("significance"), std::string::npos);
  o = {};
  o.outlier_significance = std::nan("");
  EXPECT_FALSE(o.IsValid(nullptr));
}

TEST(GaussHelmert, TerminationHasText) {
  EXPECT_EQ(to_string(Termination::converged), "converged");
  EXPECT_EQ(to_string(Termination::max_iterations), "maximum iterations reached");
  EXPECT_EQ(to_string(Termination::non_finite), "non-finite iterate");
}

}  // namespace
}  // namespace attcal::attitude
