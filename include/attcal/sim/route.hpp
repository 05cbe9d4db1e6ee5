// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The planned route as functions of time: course over ground and speed over ground of the
/// vessel (antenna 1) along straight legs joined by constant-rate turns (RouteConfig).
/// Time t is seconds from the start of the trial. Course is marine: radians clockwise from true
/// north.

#include <vector>

#include "attcal/sim/scenario.hpp"

namespace attcal::sim {

class Route {
 public:
  /// One piece of the plan: course and speed change linearly over [t0_s, t1_s]. The course is
  /// unwrapped (continuous across 0/360), radians.
  struct Segment {
    double t0_s = 0.0;
    double t1_s = 0.0;
    double course0_rad = 0.0;
    double course1_rad = 0.0;
    double speed0_mps = 0.0;
    double speed1_mps = 0.0;
    bool turn = false;
  };

  /// The plan of a validated route (RouteConfig's rules: the shorter way round, a half turn to
  /// starboard).
  explicit Route(const RouteConfig& config);

  /// Course over ground at t (radians, [0, 2 pi)). Before 0 the first leg's, after the plan the
  /// last leg's.
  double course_rad(double t_s) const;
  /// Unwrapped course at t (radians), continuous in t.
  double unwrapped_course_rad(double t_s) const;
  /// Speed over ground at t (m/s).
  double speed_mps(double t_s) const;
  /// Rate of change of the course at t (rad/s, + clockwise): +-turn rate in turns, else 0.
  double course_rate_rad_s(double t_s) const;
  /// End of the planned legs and turns (s); the last leg goes on after it.
  double plan_end_s() const { return segments_.back().t1_s; }

  const std::vector<Segment>& segments() const { return segments_; }

 private:
  const Segment& segment_at(double t_s) const;
  std::vector<Segment> segments_;
};

/// Metres per second in one knot (1852 m per hour, exact).
inline constexpr double kMetresPerSecondPerKnot = 1852.0 / 3600.0;

}  // namespace attcal::sim
