// SPDX-License-Identifier: MIT
#include "attcal/sim/trajectory.hpp"

#include <cassert>
#include <cmath>

#include "attcal/core/angle.hpp"
#include "attcal/geodesy/local_level.hpp"

namespace attcal::sim {

Trajectory::Trajectory(const Scenario& scenario)
    : route_(scenario.route),
      sea_(scenario.motion),
      height_m_(scenario.trial.height_m),
      position_{deg_to_rad(scenario.trial.lat_deg), deg_to_rad(scenario.trial.lon_deg), scenario.trial.height_m} {}

attitude::MarineAttitude Trajectory::attitude(double t_s) const {
  return {wrap_two_pi(route_.unwrapped_course_rad(t_s) + sea_.yaw_rad(t_s)), sea_.pitch_rad(t_s), sea_.roll_rad(t_s)};
}

double Trajectory::heading_rate_rad_s(double t_s) const {
  return route_.course_rate_rad_s(t_s) + sea_.yaw_rate_rad_s(t_s);
}

const geodesy::Geodetic& Trajectory::advance_to(double t_s) {
  assert(t_s >= t_s_ && "the track integrates forward only");
  const double span = t_s - t_s_;
  const auto steps = static_cast<int>(std::ceil(span / kMaxStepS - 1e-9));
  const double dt = steps > 0 ? span / steps : 0.0;
  for (int i = 0; i < steps; ++i) {
    const double mid = t_s_ + (i + 0.5) * dt;
    const double c = route_.course_rad(mid);
    const double v = route_.speed_mps(mid);
    const Eigen::Vector3d velocity_enu(v * std::sin(c), v * std::cos(c), 0.0);
    const Eigen::Matrix3d enu_from_ecef = geodesy::enu_from_ecef(position_.lat_rad, position_.lon_rad);
    const Eigen::Vector3d moved = geodesy::ecef_from_geodetic(position_) + enu_from_ecef.transpose() * velocity_enu * dt;
    position_ = geodesy::geodetic_from_ecef(moved);
    position_.height_m = height_m_;
  }
  t_s_ = t_s;
  return position_;
}

Eigen::Matrix3Xd antenna_positions_ecef(const Eigen::Vector3d& antenna1_ecef_m,
                                        const attitude::MarineAttitude& attitude,
                                        const Eigen::Matrix3Xd& bf_m) {
  const geodesy::LocalLevelFrame ll(antenna1_ecef_m);
  const Eigen::Matrix3d r_ll_to_bf = attitude::rotation_ll_to_bf(attitude::to_paper(attitude));
  const Eigen::Matrix3d ecef_from_bf = ll.ll_from_ecef().transpose() * r_ll_to_bf.transpose();
  return (ecef_from_bf * bf_m).colwise() + antenna1_ecef_m;
}

}  // namespace attcal::sim
