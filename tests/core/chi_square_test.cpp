// SPDX-License-Identifier: MIT
#include "attcal/core/chi_square.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace attcal {
namespace {

// Published tables give chi-square quantiles to 4 decimals (Abramowitz & Stegun table 26.8;
// NIST/SEMATECH e-Handbook 1.3.6.7.4), so agreement is checked to half a unit of the last digit.
constexpr double kTableTolerance = 0.5e-4;

struct TableValue {
  double probability;  // lower-tail probability
  double dof;
  double quantile;
};

TEST(ChiSquare, QuantileMatchesPublishedTables) {
  const TableValue table[] = {
      {0.95, 6, 12.5916},  {0.999, 3, 16.2662}, {0.95, 1, 3.8415},  {0.01, 10, 2.5582},
      {0.95, 3, 7.8147},   {0.99, 1, 6.6349},   {0.999, 1, 10.8276}, {0.05, 1, 0.0039},
      {0.975, 2, 7.3778},  {0.90, 5, 9.2364},   {0.99, 6, 16.8119},  {0.95, 100, 124.3421},
      {0.05, 100, 77.9295}, {0.001, 30, 11.5880}, {0.999, 30, 59.7031}, {0.5, 4, 3.3567},
  };
  for (const TableValue& t : table) {
    EXPECT_NEAR(chi_square_quantile(t.probability, t.dof), t.quantile, kTableTolerance)
        << "p = " << t.probability << ", dof = " << t.dof;
  }
}

// Closed forms give independent references to full precision: F(x; 2) = 1 - e^(-x/2) and
// F(x; 1) = erf(sqrt(x / 2)); P(1, x) = 1 - e^-x.
TEST(ChiSquare, CdfMatchesClosedFormsForOneAndTwoDegreesOfFreedom) {
  for (double x : {1e-8, 0.01, 0.5, 1.0, 2.0, 3.8415, 10.0, 30.0, 60.0}) {
    EXPECT_NEAR(chi_square_cdf(x, 2.0), -std::expm1(-0.5 * x), 1e-15) << x;
    EXPECT_NEAR(chi_square_cdf(x, 1.0), std::erf(std::sqrt(0.5 * x)), 1e-15) << x;
    EXPECT_NEAR(regularized_gamma_p(1.0, x), -std::expm1(-x), 1e-15) << x;
  }
}

TEST(ChiSquare, UpperTailKeepsRelativeAccuracy) {
  // Q(1, x) = e^-x exactly; at x = 300 that is 5e-131, far below 1 - P's resolution.
  for (double x : {5.0, 50.0, 300.0}) {
    EXPECT_NEAR(regularized_gamma_q(1.0, x) / std::exp(-x), 1.0, 1e-13) << x;
  }
  // Q(1/2, x) = erfc(sqrt(x)).
  for (double x : {0.1, 2.0, 20.0, 200.0}) {
    EXPECT_NEAR(regularized_gamma_q(0.5, x) / std::erfc(std::sqrt(x)), 1.0, 1e-12) << x;
  }
}

TEST(ChiSquare, LowerAndUpperTailsAddToOne) {
  for (double a : {0.5, 1.5, 3.0, 7.5, 50.0, 3000.0}) {
    for (double ratio : {0.1, 0.9, 1.0, 1.1, 3.0}) {
      const double x = a * ratio;
      EXPECT_NEAR(regularized_gamma_p(a, x) + regularized_gamma_q(a, x), 1.0, 1e-13) << a << " " << x;
    }
  }
}

TEST(ChiSquare, QuantileInvertsTheCdfForRealAndLargeDof) {
  for (double dof : {0.5, 1.0, 2.5, 3.0, 6.0, 17.3, 600.0, 6000.0}) {
    for (double p : {1e-9, 0.001, 0.005, 0.05, 0.5, 0.95, 0.995}) {
      const double x = chi_square_quantile(p, dof);
      EXPECT_NEAR(chi_square_cdf(x, dof) / p, 1.0, 1e-10) << "dof " << dof << " p " << p;
    }
    // Upper tail checked through Q so that 1 - p keeps its digits.
    for (double upper : {1e-3, 1e-8, 1e-14}) {
      const double x = chi_square_quantile(1.0 - upper, dof);
      const double q = regularized_gamma_q(0.5 * dof, 0.5 * x);
      // 1 - upper is itself rounded to within 1.1e-16 of the intended value.
      EXPECT_NEAR(q, upper, 1e-10 * upper + 2.3e-16) << "dof " << dof << " upper " << upper;
    }
  }
}

TEST(ChiSquare, LargeDofApproachesTheNormalApproximation) {
  // Wilson-Hilferty (A&S 26.4.17): cube root of chi2 / nu is normal with mean 1 - 2 / (9 nu),
  // variance 2 / (9 nu); its relative error at nu = 6000 is below 1e-6. z_0.995 = 2.5758293.
  const double nu = 6000.0;
  const double z = 2.5758293035489;
  const double wh = nu * std::pow(1.0 - 2.0 / (9.0 * nu) + z * std::sqrt(2.0 / (9.0 * nu)), 3.0);
  EXPECT_NEAR(chi_square_quantile(0.995, nu) / wh, 1.0, 1e-6);
}

TEST(ChiSquare, EdgesAndDomainErrors) {
  EXPECT_EQ(chi_square_quantile(0.0, 3.0), 0.0);
  EXPECT_TRUE(std::isinf(chi_square_quantile(1.0, 3.0)));
  EXPECT_EQ(chi_square_cdf(0.0, 3.0), 0.0);
  EXPECT_EQ(chi_square_cdf(std::numeric_limits<double>::infinity(), 3.0), 1.0);
  EXPECT_TRUE(std::isnan(chi_square_quantile(1.5, 3.0)));
  EXPECT_TRUE(std::isnan(chi_square_quantile(0.5, 0.0)));
  EXPECT_TRUE(std::isnan(chi_square_quantile(std::nan(""), 3.0)));
  EXPECT_TRUE(std::isnan(chi_square_cdf(-1.0, 3.0)));
  EXPECT_TRUE(std::isnan(regularized_gamma_p(-1.0, 1.0)));
  EXPECT_TRUE(std::isnan(regularized_gamma_q(1.0, std::nan(""))));
}

}  // namespace
}  // namespace attcal
