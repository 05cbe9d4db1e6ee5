// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The chi-square distribution, for the statistical tests of the Gauss-Helmert adjustment (the
/// global test of the variance factor and data snooping).
///
/// Background. The regularized lower incomplete gamma function is
///     P(a, x) = gamma(a, x) / Gamma(a) = 1 / Gamma(a) * integral_0^x t^(a-1) e^-t dt,
/// with Q(a, x) = 1 - P(a, x). The chi-square CDF with nu degrees of freedom is
///     F(x; nu) = P(nu / 2, x / 2).
/// P is evaluated by its power series for x < a + 1 and Q by its continued fraction (modified
/// Lentz) otherwise, each accurate to a few units of 1e-15 relative (Press et al., Numerical
/// Recipes, 3rd ed., sec. 6.2; Abramowitz & Stegun 6.5.29 and 6.5.31). The quantile solves
/// log P(x / 2) = log p below the median, log Q(x / 2) = log(1 - p) above it, by Newton steps
/// kept inside a bracket by bisection; the logarithm of the tail keeps the relative accuracy of
/// tiny tail probabilities.
///
/// Domain errors (a <= 0, x < 0, nu <= 0, p outside [0, 1], NaN) give NaN, never an exception.

namespace attcal {

/// Regularized lower incomplete gamma function P(a, x), a > 0, x >= 0; in [0, 1].
double regularized_gamma_p(double a, double x);

/// Regularized upper incomplete gamma function Q(a, x) = 1 - P(a, x), computed directly so that
/// small upper tails keep their relative accuracy.
double regularized_gamma_q(double a, double x);

/// Chi-square cumulative distribution function: probability that a chi-square variable with
/// `dof` degrees of freedom (dof > 0, not necessarily an integer) is at most x (x >= 0).
double chi_square_cdf(double x, double dof);

/// Chi-square quantile (inverse CDF): the x >= 0 with chi_square_cdf(x, dof) = probability.
/// probability in [0, 1]: 0 gives 0 and 1 gives +infinity. Accurate to about 1e-12 relative.
double chi_square_quantile(double probability, double dof);

}  // namespace attcal
