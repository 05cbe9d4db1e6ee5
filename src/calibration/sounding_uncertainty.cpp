// SPDX-License-Identifier: MIT
#include "attcal/calibration/sounding_uncertainty.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace attcal::calibration {
namespace {

constexpr double kZ975 = 1.959963984540054;  // two-sided 95 % point of the standard normal

/// P(x^2 + y^2 <= R^2), x ~ N(0, sx^2), y ~ N(0, sy^2), sx, sy > 0. With x = R sin(phi):
///   P = int_{-pi/2}^{pi/2} phi_sx(R sin phi) erf(R cos phi / (sy sqrt 2)) R cos phi dphi,
/// a smooth integrand (no square-root end point), composite Simpson on 512 intervals.
double probability_within(double r, double sx, double sy) {
  constexpr int kIntervals = 512;
  const double h = std::numbers::pi / kIntervals;
  double sum = 0.0;
  for (int i = 0; i <= kIntervals; ++i) {
    const double phi = -0.5 * std::numbers::pi + i * h;
    const double x = r * std::sin(phi);
    const double c = r * std::cos(phi);
    const double f = std::exp(-0.5 * x * x / (sx * sx)) / (sx * std::sqrt(2.0 * std::numbers::pi)) *
                     std::erf(c / (sy * std::numbers::sqrt2)) * c;
    const double w = (i == 0 || i == kIntervals) ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0);
    sum += w * f;
  }
  return sum * h / 3.0;
}

AttitudeErrorSigma installed_sigma(const Comparison& c) {
  return {c.heading.difference.rmse, c.pitch.difference.rmse, c.roll.difference.rmse};
}

double after_correction(const AngleComparison& a, const AngleUncertainty& u) {
  const double corr = std::isfinite(u.combined_rad) ? u.combined_rad : 0.0;
  return std::hypot(a.difference.std, corr);
}

}  // namespace

double horizontal_radius_95(double sx, double sy) {
  if (!(sx >= 0.0) || !(sy >= 0.0)) return std::numeric_limits<double>::quiet_NaN();
  const double big = std::max(sx, sy), small = std::min(sx, sy);
  if (big == 0.0) return 0.0;
  if (small <= 1e-12 * big) return kZ975 * big;  // one-dimensional
  // R95 lies in [1.96 big, 2.4477 big] (one axis alone, and the circular case).
  double lo = kZ975 * big, hi = 2.5 * big;
  while (hi - lo > 1e-10 * big) {
    const double mid = 0.5 * (lo + hi);
    (probability_within(mid, sx, sy) < 0.95 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

SoundingError propagate_to_sounding(const SoundingGeometry& g, const AttitudeErrorSigma& s) {
  if (!(g.depth_m > 0.0) || !std::isfinite(g.depth_m)) throw std::invalid_argument("sounding depth must be positive");
  if (!(g.beam_angle_rad >= 0.0) || !(g.beam_angle_rad <= 85.0 * std::numbers::pi / 180.0)) {
    throw std::invalid_argument("beam angle must be within [0, 85] degrees");
  }
  const double z = g.depth_m, t = std::tan(g.beam_angle_rad);
  SoundingError e;
  e.depth_m = z * t * s.roll_rad;                        // roll swings the beam: dz = z tan(theta) d_roll
  e.across_m = z * s.roll_rad;                           // and moves the footprint across track by z d_roll
  e.along_m = z * std::hypot(s.pitch_rad, t * s.heading_rad);  // pitch: z d_pitch; heading: z tan(theta) d_heading
  e.tvu95_m = kZ975 * e.depth_m;
  e.thu95_m = (std::isfinite(e.across_m) && std::isfinite(e.along_m)) ? horizontal_radius_95(e.across_m, e.along_m)
                                                                      : SoundingError::kNaN;
  return e;
}

const std::array<S44Order, 4>& s44_orders() {
  // IHO S-44 Ed. 6.0.0 (2020), Table 1.
  static const std::array<S44Order, 4> orders = {{
      {"Exclusive", 0.15, 0.0075, 1.0, 0.0},
      {"Special", 0.25, 0.0075, 2.0, 0.0},
      {"1a", 0.5, 0.013, 5.0, 0.05},
      {"2", 1.0, 0.023, 20.0, 0.10},
  }};
  return orders;
}

double s44_tvu_m(const S44Order& o, double d) { return std::hypot(o.tvu_a_m, o.tvu_b * d); }
double s44_thu_m(const S44Order& o, double d) { return o.thu_constant_m + o.thu_depth_fraction * d; }

SoundingAssessment assess_soundings(const SoundingGeometry& g, const Comparison& c, const CorrectionUncertainty& u) {
  SoundingAssessment a;
  a.geometry = g;
  a.installed_sigma = installed_sigma(c);
  a.corrected_sigma = {after_correction(c.heading, u.heading), after_correction(c.pitch, u.pitch),
                       after_correction(c.roll, u.roll)};
  a.installed = propagate_to_sounding(g, a.installed_sigma);
  a.corrected = propagate_to_sounding(g, a.corrected_sigma);
  for (std::size_t i = 0; i < a.orders.size(); ++i) {
    const S44Order& o = s44_orders()[i];
    SoundingOrderCheck& k = a.orders[i];
    k.order = o.name;
    k.tvu_limit_m = s44_tvu_m(o, g.depth_m);
    k.thu_limit_m = s44_thu_m(o, g.depth_m);
    k.installed_tvu_share = a.installed.tvu95_m / k.tvu_limit_m;
    k.installed_thu_share = a.installed.thu95_m / k.thu_limit_m;
    k.corrected_tvu_share = a.corrected.tvu95_m / k.tvu_limit_m;
    k.corrected_thu_share = a.corrected.thu95_m / k.thu_limit_m;
  }
  return a;
}

}  // namespace attcal::calibration
