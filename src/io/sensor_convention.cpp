// SPDX-License-Identifier: MIT
#include "attcal/io/sensor_convention.hpp"

#include "attcal/core/angle.hpp"

namespace attcal::io {

double tss_to_euler_roll(double roll_tss_rad, double pitch_rad) {
  const double s = std::sin(roll_tss_rad) / std::cos(pitch_rad);
  if (!(std::abs(s) <= 1.0)) return std::numeric_limits<double>::quiet_NaN();
  return std::asin(s);
}

double euler_to_tss_roll(double roll_euler_rad, double pitch_rad) {
  return std::asin(std::sin(roll_euler_rad) * std::cos(pitch_rad));
}

AttitudeAngles apply_sensor_convention(const AttitudeAngles& reading, const SensorConvention& c) {
  AttitudeAngles out = reading;
  if (c.roll == RollDefinition::tss) out.roll_rad = tss_to_euler_roll(reading.roll_rad, reading.pitch_rad);
  if (c.flip_heading) out.heading_rad = -out.heading_rad;
  if (c.flip_pitch) out.pitch_rad = -out.pitch_rad;
  if (c.flip_roll) out.roll_rad = -out.roll_rad;
  out.heading_rad = wrap_two_pi(out.heading_rad + c.heading_offset_rad);
  return out;
}

AttitudeAngles remove_sensor_convention(const AttitudeAngles& marine, const SensorConvention& c) {
  AttitudeAngles out = marine;
  out.heading_rad = marine.heading_rad - c.heading_offset_rad;
  if (c.flip_heading) out.heading_rad = -out.heading_rad;
  out.heading_rad = wrap_two_pi(out.heading_rad);
  if (c.flip_pitch) out.pitch_rad = -out.pitch_rad;
  if (c.flip_roll) out.roll_rad = -out.roll_rad;
  if (c.roll == RollDefinition::tss) out.roll_rad = euler_to_tss_roll(out.roll_rad, out.pitch_rad);
  return out;
}

}  // namespace attcal::io
