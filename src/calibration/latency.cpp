// SPDX-License-Identifier: MIT
#include "attcal/calibration/latency.hpp"

#include <algorithm>
#include <cmath>

#include "attcal/calibration/autocorrelation.hpp"
#include "attcal/core/error.hpp"
#include "parallel_ranges.hpp"

namespace attcal::calibration {
namespace {

constexpr std::size_t kMinEpochs = 10;

// Sums of one angle over the epochs with a rate and a difference.
struct AngleSums {
  std::size_t n = 0;
  double d_mean = 0.0, w_mean = 0.0;
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
};

// The three angles' sums, each over the epochs with a rate and that angle's difference: the
// means, then the centred sums; the rates formed epoch by epoch (attitude_rate), never kept.
void angle_sums(const GnssSeries& series, std::span<const Eigen::Vector3d> difference, double limit_ns,
                AngleSums (&s)[3]) {
  for (std::size_t k = 0; k < difference.size(); ++k) {
    const std::optional<Eigen::Vector3d> rate = attitude_rate(series, k, limit_ns);
    for (int a = 0; rate && a < 3; ++a) {
      if (std::isnan(difference[k][a])) continue;
      ++s[a].n;
      s[a].d_mean += difference[k][a];
      s[a].w_mean += (*rate)[a];
    }
  }
  for (AngleSums& t : s) {
    if (t.n == 0) continue;
    t.d_mean /= static_cast<double>(t.n);
    t.w_mean /= static_cast<double>(t.n);
  }
  for (std::size_t k = 0; k < difference.size(); ++k) {
    const std::optional<Eigen::Vector3d> rate = attitude_rate(series, k, limit_ns);
    for (int a = 0; rate && a < 3; ++a) {
      if (s[a].n == 0 || std::isnan(difference[k][a])) continue;
      const double y = difference[k][a] - s[a].d_mean, x = (*rate)[a] - s[a].w_mean;
      s[a].sxy += x * y;
      s[a].sxx += x * x;
      s[a].syy += y * y;
    }
  }
}

// Pooled pitch/roll correlation of sensor and GNSS with the sensor aligned at each of `at`, in one
// walk without keeping the alignments. Every epoch is aligned at all of `at` before the next, so
// that the samples near it, which each of the shifted alignments reads, are read once (through
// one window) instead of once per shift; each shift's sums add the same terms in the same order as
// a walk of its own. The sums are of the angles less a shift K_a, the series' first GNSS angle
// (sensor and GNSS agree to within the sensor's error), and the centred sums follow from them,
//     S_xy = sum x'y' - (sum x')(sum y') / n,   x' = x - K_a, y' = y - K_a,
// which loses eps (1 + (mean - K_a)^2 / variance) relative: the angles' spread is of the order of
// their distance from K_a.
std::vector<double> pooled_correlations(const GnssSeries& series, const SampleStore& sensor,
                                        std::span<const AlignOptions> at) {
  const auto gnss_angle = [&](std::size_t k, int a) {
    return a == 0 ? series.attitude[k].pitch_rad : series.attitude[k].roll_rad;
  };
  const auto sensor_angle = [](const AlignedSample& s, int a) { return a == 0 ? s.pitch_rad : s.roll_rad; };
  struct Sums {
    std::size_t n[2] = {};
    double x[2] = {}, y[2] = {}, xy[2] = {}, xx[2] = {}, yy[2] = {};
  };
  std::vector<Sums> sums(at.size());
  if (series.size() == 0) return std::vector<double>(at.size(), LatencyFit::kNaN);
  const double shift[2] = {gnss_angle(0, 0), gnss_angle(0, 1)};
  SampleWindow window(sensor);
  std::vector<AlignmentCursor> cursors;
  cursors.reserve(at.size());
  for (const AlignOptions& o : at) cursors.emplace_back(window, o);
  for (std::size_t k = 0; k < series.size(); ++k) {
    // The samples the slowest of the cursors may still read.
    std::size_t first = window.size();
    for (const AlignmentCursor& cursor : cursors) first = std::min(first, cursor.first_needed());
    window.release_before(first);
    for (std::size_t c = 0; c < at.size(); ++c) {
      const std::optional<AlignedSample> s = cursors[c].at(series.time[k]);
      Sums& m = sums[c];
      for (int a = 0; s && a < 2; ++a) {
        if (std::isnan(sensor_angle(*s, a))) continue;
        const double x = sensor_angle(*s, a) - shift[a], y = gnss_angle(k, a) - shift[a];
        ++m.n[a];
        m.x[a] += x;
        m.y[a] += y;
        m.xy[a] += x * y;
        m.xx[a] += x * x;
        m.yy[a] += y * y;
      }
    }
  }
  // Each angle enters only with at least three epochs.
  std::vector<double> correlation(at.size(), LatencyFit::kNaN);
  for (std::size_t c = 0; c < at.size(); ++c) {
    const Sums& m = sums[c];
    std::size_t used = 0;
    double cov = 0.0, v_s = 0.0, v_g = 0.0;
    for (int a = 0; a < 2; ++a) {
      if (m.n[a] < 3) continue;
      const double n = static_cast<double>(m.n[a]);
      used += m.n[a];
      cov += m.xy[a] - m.x[a] * m.y[a] / n;
      v_s += m.xx[a] - m.x[a] * m.x[a] / n;
      v_g += m.yy[a] - m.y[a] * m.y[a] / n;
    }
    if (used >= 3 && v_s > 0.0 && v_g > 0.0) correlation[c] = cov / std::sqrt(v_s * v_g);
  }
  return correlation;
}

// fit_latency with the series' rate spacing limit and grid indices formed by the caller, once for
// every fit of an estimate.
LatencyFit fit_on_grid(const GnssSeries& series, std::span<const Eigen::Vector3d> difference, double limit_ns,
                       std::span<const std::int64_t> grid_index) {
  LatencyFit fit;
  AngleSums sums[3];
  angle_sums(series, difference, limit_ns, sums);

  // Weights: first from each angle's spread about its mean, then from its residuals.
  double weight[3];
  for (int a = 0; a < 3; ++a) {
    const double var = sums[a].n >= 3 ? sums[a].syy / static_cast<double>(sums[a].n) : 0.0;
    weight[a] = var > 0.0 ? 1.0 / var : 0.0;
  }
  double tau = 0.0, d = 0.0;
  for (int pass = 0; pass < 2; ++pass) {
    double num = 0.0;
    d = 0.0;
    for (int a = 0; a < 3; ++a) {
      num += weight[a] * sums[a].sxy;
      d += weight[a] * sums[a].sxx;
    }
    if (!(d > 0.0)) return fit;
    tau = -num / d;
    for (int a = 0; a < 3; ++a) {
      // Residual sum of squares: syy + 2 tau sxy + tau^2 sxx (e = y + tau x).
      const double rss = sums[a].syy + 2.0 * tau * sums[a].sxy + tau * tau * sums[a].sxx;
      const double var = sums[a].n >= 3 ? rss / static_cast<double>(sums[a].n) : 0.0;
      weight[a] = var > 0.0 ? 1.0 / var : 0.0;
      fit.residual_sd_rad[a] = sums[a].n >= 3 ? std::sqrt(std::max(var, 0.0)) : LatencyFit::kNaN;
    }
  }
  d = 0.0;
  for (int a = 0; a < 3; ++a) d += weight[a] * sums[a].sxx;
  if (!(d > 0.0)) return fit;
  double num = 0.0;
  for (int a = 0; a < 3; ++a) num += weight[a] * sums[a].sxy;
  tau = -num / d;

  // Influence of each epoch, on the grid.
  std::vector<double> psi;
  std::vector<std::int64_t> index;
  psi.reserve(difference.size());  // at most one per epoch: never grown by doubling
  index.reserve(difference.size());
  for (std::size_t k = 0; k < difference.size(); ++k) {
    const std::optional<Eigen::Vector3d> rate = attitude_rate(series, k, limit_ns);
    if (!rate) continue;
    double p = 0.0;
    bool any = false;
    for (int a = 0; a < 3; ++a) {
      if (std::isnan(difference[k][a]) || weight[a] == 0.0) continue;
      const double x = (*rate)[a] - sums[a].w_mean;
      const double e = (difference[k][a] - sums[a].d_mean) + tau * x;
      p += -weight[a] * x * e / d;
      any = true;
    }
    if (!any) continue;
    psi.push_back(p);
    index.push_back(grid_index[k]);
  }
  fit.epochs = psi.size();
  if (fit.epochs < kMinEpochs) return fit;
  fit.bandwidth = effective_sample_size(psi, index).truncation_lag;
  fit.ok = true;
  fit.tau_s = tau;
  fit.sd_s = std::sqrt(hac_variance(psi, index, fit.bandwidth));
  fit.sd_white_s = 1.0 / std::sqrt(d);
  for (int a = 0; a < 3; ++a) {
    fit.bias_rad[a] = sums[a].n > 0 ? sums[a].d_mean + tau * sums[a].w_mean : LatencyFit::kNaN;
  }
  return fit;
}

}  // namespace

LatencyFit fit_latency(const GnssSeries& series, std::span<const Eigen::Vector3d> difference) {
  return fit_on_grid(series, difference, rate_spacing_limit_ns(series), time_grid(series.time).index);
}

LatencyEstimate estimate_latency(const GnssSeries& series, const SampleStore& sensor,
                                 const AlignOptions& configured, const LatencyOptions& options) {
  std::string why;
  if (!configured.is_valid(&why)) throw InputError("latency estimate: " + why);
  if (options.max_iterations < 1 || !(options.tolerance_s > 0.0) || !(options.max_abs_s > 0.0) ||
      !(options.curve_step_s > 0.0) || !(options.curve_half_width_s >= 0.0)) {
    throw InputError("latency estimate: options out of range");
  }
  LatencyEstimate est;
  const double limit_ns = rate_spacing_limit_ns(series);
  const std::vector<std::int64_t> grid_index = time_grid(series.time).index;
  AlignOptions at = configured;

  double tau = 0.0;
  LatencyFit fit;
  for (int it = 0; it < options.max_iterations; ++it) {
    at.latency_s = configured.latency_s + tau;
    fit = fit_on_grid(series, aligned_differences(series, sensor, at), limit_ns, grid_index);
    est.iterations = it + 1;
    if (!fit.ok) {
      est.why = "too few compared epochs with a GNSS rate, or no motion";
      break;
    }
    tau += fit.tau_s;
    if (std::abs(tau) > options.max_abs_s) {
      est.why = "estimate beyond the plausible range";
      fit.ok = false;
      break;
    }
    if (std::abs(fit.tau_s) < options.tolerance_s) break;
  }
  if (fit.ok) {
    est.ok = true;
    est.estimate_s = tau;
    est.sd_s = fit.sd_s;
    est.sd_white_s = fit.sd_white_s;
    est.epochs = fit.epochs;
    est.bandwidth = fit.bandwidth;
    est.bias_rad = fit.bias_rad;
  }

  // The shifts are independent re-alignments: walked together, a range of them per hardware thread.
  const auto half = static_cast<int>(std::llround(options.curve_half_width_s / options.curve_step_s));
  est.curve.resize(static_cast<std::size_t>(2 * half + 1));
  std::vector<AlignOptions> shifted(est.curve.size(), configured);
  for (std::size_t k = 0; k < est.curve.size(); ++k) {
    est.curve[k].lag_s = (static_cast<int>(k) - half) * options.curve_step_s;
    shifted[k].latency_s = configured.latency_s + est.curve[k].lag_s;
  }
  detail::parallel_ranges(est.curve.size(), [&](std::size_t begin, std::size_t end) {
    const std::vector<double> r =
        pooled_correlations(series, sensor, std::span<const AlignOptions>(shifted).subspan(begin, end - begin));
    for (std::size_t k = begin; k < end; ++k) est.curve[k].correlation = r[k - begin];
  }, 1);
  std::size_t best = est.curve.size();
  for (std::size_t i = 0; i < est.curve.size(); ++i) {
    if (std::isnan(est.curve[i].correlation)) continue;
    if (best == est.curve.size() || est.curve[i].correlation > est.curve[best].correlation) best = i;
  }
  if (best < est.curve.size()) {
    est.curve_peak_s = est.curve[best].lag_s;
    if (best > 0 && best + 1 < est.curve.size()) {
      const double y0 = est.curve[best - 1].correlation, y1 = est.curve[best].correlation,
                   y2 = est.curve[best + 1].correlation;
      const double den = y0 - 2.0 * y1 + y2;
      if (std::isfinite(den) && den < 0.0) est.curve_peak_s += 0.5 * options.curve_step_s * (y0 - y2) / den;
    }
  }
  return est;
}

}  // namespace attcal::calibration
