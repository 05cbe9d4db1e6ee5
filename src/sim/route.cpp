// SPDX-License-Identifier: MIT
#include "attcal/sim/route.hpp"

#include <algorithm>
#include <cmath>

#include "attcal/core/angle.hpp"

namespace attcal::sim {

Route::Route(const RouteConfig& config) {
  const double rate = deg_to_rad(config.turn_rate_deg_s);
  double t = 0.0;
  double course = deg_to_rad(config.legs.front().heading_deg);
  for (std::size_t i = 0; i < config.legs.size(); ++i) {
    const RouteLeg& leg = config.legs[i];
    const double v = leg.speed_kn * kMetresPerSecondPerKnot;
    if (i > 0) {
      // Turn the shorter way from the previous leg's course to this one's (a half turn: starboard).
      const double delta = wrap_pi(deg_to_rad(leg.heading_deg) - course);  // (-pi, pi]
      const Segment& prev = segments_.back();
      const double duration = std::abs(delta) / rate;
      segments_.push_back({t, t + duration, course, course + delta, prev.speed1_mps, v, true});
      t += duration;
      course += delta;
    }
    const double duration = leg.duration_s > 0.0 ? leg.duration_s : leg.length_m / v;
    segments_.push_back({t, t + duration, course, course, v, v, false});
    t += duration;
  }
}

const Route::Segment& Route::segment_at(double t_s) const {
  // First segment ending at or after t; the last one beyond the plan.
  const auto it = std::lower_bound(segments_.begin(), segments_.end(), t_s,
                                   [](const Segment& s, double t) { return s.t1_s < t; });
  return it == segments_.end() ? segments_.back() : *it;
}

namespace {
/// Position of t within a segment, clamped to [0, 1] (0 for a zero-length turn).
double fraction(const Route::Segment& s, double t_s) {
  const double length = s.t1_s - s.t0_s;
  if (!(length > 0.0)) return 1.0;
  return std::clamp((t_s - s.t0_s) / length, 0.0, 1.0);
}
}  // namespace

double Route::unwrapped_course_rad(double t_s) const {
  const Segment& s = segment_at(t_s);
  const double f = fraction(s, t_s);
  return s.course0_rad + f * (s.course1_rad - s.course0_rad);
}

double Route::course_rad(double t_s) const { return wrap_two_pi(unwrapped_course_rad(t_s)); }

double Route::speed_mps(double t_s) const {
  const Segment& s = segment_at(t_s);
  const double f = fraction(s, t_s);
  return s.speed0_mps + f * (s.speed1_mps - s.speed0_mps);
}

double Route::course_rate_rad_s(double t_s) const {
  const Segment& s = segment_at(t_s);
  if (!s.turn || t_s < s.t0_s || t_s > s.t1_s || !(s.t1_s > s.t0_s)) return 0.0;
  return (s.course1_rad - s.course0_rad) / (s.t1_s - s.t0_s);
}

}  // namespace attcal::sim
