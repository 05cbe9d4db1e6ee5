// SPDX-License-Identifier: MIT
#include "attcal/core/chi_square.hpp"

#include <cmath>
#include <limits>

namespace attcal {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
// Both expansions need O(sqrt(a)) terms near x = a; this bound covers a up to about 1e8.
constexpr int kMaxTerms = 100000;

/// log(x^a e^-x / Gamma(a)), the common factor of both expansions.
double log_prefactor(double a, double x) { return a * std::log(x) - x - std::lgamma(a); }

/// P(a, x) by the series x^a e^-x / Gamma(a + 1) * sum_n x^n / ((a + 1) ... (a + n)) (A&S 6.5.29),
/// for x < a + 1 where its terms shrink from the start.
double gamma_p_series(double a, double x) {
  double denominator = a;
  double term = 1.0 / a;
  double sum = term;
  for (int n = 0; n < kMaxTerms; ++n) {
    denominator += 1.0;
    term *= x / denominator;
    sum += term;
    if (std::abs(term) < std::abs(sum) * kEpsilon) break;
  }
  return sum * std::exp(log_prefactor(a, x));
}

/// Q(a, x) by the continued fraction (A&S 6.5.31) in its even form
///     Q = x^a e^-x / Gamma(a) * 1 / (x + 1 - a - 1 (1 - a) / (x + 3 - a - 2 (2 - a) / (x + 5 - a - ...))),
/// evaluated by the modified Lentz method, for x >= a + 1.
double gamma_q_continued_fraction(double a, double x) {
  constexpr double kTiny = std::numeric_limits<double>::min() / kEpsilon;
  double b = x + 1.0 - a;
  double c = 1.0 / kTiny;
  double d = 1.0 / b;
  double h = d;
  for (int i = 1; i < kMaxTerms; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < kTiny) d = kTiny;
    c = b + an / c;
    if (std::abs(c) < kTiny) c = kTiny;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < kEpsilon) break;
  }
  return std::exp(log_prefactor(a, x)) * h;
}

bool valid_gamma_arguments(double a, double x) { return a > 0.0 && x >= 0.0 && std::isfinite(a); }

/// Density of the chi-square distribution with 2a degrees of freedom at x > 0.
double chi_square_pdf(double x, double a) {
  return std::exp((a - 1.0) * std::log(x) - 0.5 * x - a * std::log(2.0) - std::lgamma(a));
}

}  // namespace

double regularized_gamma_p(double a, double x) {
  if (!valid_gamma_arguments(a, x)) return kNaN;
  if (x == 0.0) return 0.0;
  if (std::isinf(x)) return 1.0;
  return x < a + 1.0 ? gamma_p_series(a, x) : 1.0 - gamma_q_continued_fraction(a, x);
}

double regularized_gamma_q(double a, double x) {
  if (!valid_gamma_arguments(a, x)) return kNaN;
  if (x == 0.0) return 1.0;
  if (std::isinf(x)) return 0.0;
  return x < a + 1.0 ? 1.0 - gamma_p_series(a, x) : gamma_q_continued_fraction(a, x);
}

double chi_square_cdf(double x, double dof) {
  if (!(dof > 0.0) || !(x >= 0.0)) return kNaN;
  return regularized_gamma_p(0.5 * dof, 0.5 * x);
}

double chi_square_quantile(double probability, double dof) {
  if (!(dof > 0.0) || !std::isfinite(dof) || !(probability >= 0.0 && probability <= 1.0)) return kNaN;
  if (probability == 0.0) return 0.0;
  if (probability == 1.0) return kInf;
  const double a = 0.5 * dof;
  // Solve in the tail that keeps relative accuracy: log P(x) = log p below the median,
  // log Q(x) = log(1 - p) above it. Both logs are monotonic in x and nearly linear in the
  // respective tail (log P ~ a log x, log Q ~ -x / 2), so Newton converges in a few steps.
  const bool lower = probability <= 0.5;
  const double log_target = lower ? std::log(probability) : std::log1p(-probability);
  auto log_tail = [&](double x) {
    return lower ? std::log(regularized_gamma_p(a, 0.5 * x)) : std::log(regularized_gamma_q(a, 0.5 * x));
  };
  // g(x) = log_tail(x) - log_target increases with x in the lower tail, decreases in the upper.
  auto g = [&](double x) { return lower ? log_tail(x) - log_target : log_target - log_tail(x); };

  // Bracket [lo, hi] with g(lo) < 0 <= g(hi).
  double lo = 0.0;
  double hi = dof > 1.0 ? dof : 1.0;
  while (g(hi) < 0.0) {
    lo = hi;
    hi *= 2.0;
    if (std::isinf(hi)) return kInf;
  }

  double x = 0.5 * (lo + hi);
  for (int iteration = 0; iteration < 400; ++iteration) {
    const double gx = g(x);
    if (gx == 0.0) return x;
    if (gx < 0.0) {
      lo = x;
    } else {
      hi = x;
    }
    // g'(x) = f(x) / P(x) in the lower tail, f(x) / Q(x) in the upper (f the density).
    const double tail = std::exp(log_tail(x));
    const double slope = chi_square_pdf(x, a) / tail;
    double next = x - gx / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);  // Newton left the bracket: bisect
    const double step = std::abs(next - x);
    x = next;
    if (step <= 4.0 * kEpsilon * x || hi - lo <= 4.0 * kEpsilon * hi) break;
  }
  return x;
}

}  // namespace attcal
