// SPDX-License-Identifier: MIT
#include "attcal/sim/sea_state.hpp"

#include <cmath>

#include "attcal/core/angle.hpp"

namespace attcal::sim {

SeaState::SeaState(const MotionConfig& config)
    : roll_offset_rad_(deg_to_rad(config.roll_offset_deg)),
      pitch_offset_rad_(deg_to_rad(config.pitch_offset_deg)),
      roll_(waves(config.roll)),
      pitch_(waves(config.pitch)),
      yaw_(waves(config.yaw)) {}

std::vector<SeaState::Wave> SeaState::waves(const std::vector<MotionComponent>& components) {
  std::vector<Wave> w;
  w.reserve(components.size());
  for (const MotionComponent& c : components) {
    w.push_back({deg_to_rad(c.amplitude_deg), 2.0 * kPi / c.period_s, deg_to_rad(c.phase_deg)});
  }
  return w;
}

double SeaState::sum(const std::vector<Wave>& w, double t_s) {
  double s = 0.0;
  for (const Wave& x : w) s += x.amplitude_rad * std::sin(x.omega_rad_s * t_s + x.phase_rad);
  return s;
}

double SeaState::roll_rad(double t_s) const { return roll_offset_rad_ + sum(roll_, t_s); }
double SeaState::pitch_rad(double t_s) const { return pitch_offset_rad_ + sum(pitch_, t_s); }
double SeaState::yaw_rad(double t_s) const { return sum(yaw_, t_s); }

double SeaState::yaw_rate_rad_s(double t_s) const {
  double s = 0.0;
  for (const Wave& x : yaw_) s += x.amplitude_rad * x.omega_rad_s * std::cos(x.omega_rad_s * t_s + x.phase_rad);
  return s;
}

}  // namespace attcal::sim
