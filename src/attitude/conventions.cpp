// SPDX-License-Identifier: MIT
#include "attcal/attitude/conventions.hpp"

#include <algorithm>
#include <cmath>

#include "attcal/core/angle.hpp"

namespace attcal::attitude {

Eigen::Matrix3d r1(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d m;
  m << 1, 0, 0, 0, c, s, 0, -s, c;
  return m;
}

Eigen::Matrix3d r2(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d m;
  m << c, 0, -s, 0, 1, 0, s, 0, c;
  return m;
}

Eigen::Matrix3d r3(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d m;
  m << c, s, 0, -s, c, 0, 0, 0, 1;
  return m;
}

RotationDerivatives rotation_and_derivatives(const PaperAngles& a) {
  const double ch = std::cos(a.h_rad), sh = std::sin(a.h_rad);
  const double cp = std::cos(a.p_rad), sp = std::sin(a.p_rad);
  const double cr = std::cos(a.r_rad), sr = std::sin(a.r_rad);
  RotationDerivatives d;
  // Eq. 2 multiplied out (method.md).
  d.r << cr * ch - sr * sp * sh, cr * sh + sr * sp * ch, -sr * cp,  //
      -cp * sh, cp * ch, sp,                                        //
      sr * ch + cr * sp * sh, sr * sh - cr * sp * ch, cr * cp;
  d.d_h << -cr * sh - sr * sp * ch, cr * ch - sr * sp * sh, 0,  //
      -cp * ch, -cp * sh, 0,                                    //
      -sr * sh + cr * sp * ch, sr * ch + cr * sp * sh, 0;
  d.d_p << -sr * cp * sh, sr * cp * ch, sr * sp,  //
      sp * sh, -sp * ch, cp,                      //
      cr * cp * sh, -cr * cp * ch, -cr * sp;
  d.d_r << -sr * ch - cr * sp * sh, -sr * sh + cr * sp * ch, -cr * cp,  //
      0, 0, 0,                                                          //
      cr * ch - sr * sp * sh, cr * sh + sr * sp * ch, -sr * cp;
  return d;
}

Eigen::Matrix3d rotation_ll_to_bf(const PaperAngles& a) { return rotation_and_derivatives(a).r; }

PaperAngles paper_angles_from_rotation(const Eigen::Matrix3d& m) {
  // Row 2 of eq. 2 is (-cos p sin h, cos p cos h, sin p); column 3 is (-sin r cos p, ., cos r cos p).
  PaperAngles a;
  // cos p >= 0; the entries are at most 1, so the plain root of the squares cannot overflow
  // (std::hypot's care costs more than the rest of this function).
  const double cp = std::sqrt(m(1, 0) * m(1, 0) + m(1, 1) * m(1, 1));
  a.p_rad = std::atan2(m(1, 2), cp);
  if (cp > 1e-12) {
    a.h_rad = std::atan2(-m(1, 0), m(1, 1));
    a.r_rad = std::atan2(-m(0, 2), m(2, 2));
  } else {
    // Gimbal lock: with r = 0, R = R1(+-pi/2) R3(h) and row 1 is (cos h, sin h, 0).
    a.r_rad = 0.0;
    a.h_rad = std::atan2(m(0, 1), m(0, 0));
  }
  a.h_rad = wrap_pi(a.h_rad);
  a.r_rad = wrap_pi(a.r_rad);
  return a;
}

MarineAttitude to_marine(const PaperAngles& a) {
  return {wrap_two_pi(-a.h_rad), a.p_rad, a.r_rad};
}

PaperAngles to_paper(const MarineAttitude& m) { return {wrap_pi(-m.heading_rad), m.pitch_rad, m.roll_rad}; }

Eigen::Quaterniond quaternion_ll_to_bf(const PaperAngles& a) {
  return Eigen::Quaterniond(rotation_ll_to_bf(a)).normalized();
}

PaperAngles paper_angles_from_quaternion(const Eigen::Quaterniond& q) {
  return paper_angles_from_rotation(q.normalized().toRotationMatrix());
}

double rotation_angle_between(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) {
  const Eigen::Matrix3d d = a.transpose() * b;
  // Robust for small and large angles: angle from both sin (skew part) and cos (trace).
  const Eigen::Vector3d axis_sin(d(2, 1) - d(1, 2), d(0, 2) - d(2, 0), d(1, 0) - d(0, 1));
  const double cos_angle = std::clamp((d.trace() - 1.0) / 2.0, -1.0, 1.0);
  return std::atan2(0.5 * axis_sin.norm(), cos_angle);
}

}  // namespace attcal::attitude
