// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// A sensor's own convention on top of its format's documented one: the per-sensor overrides of
/// the survey file (design.md, [sensor]). Every reader first maps its format's fields into the
/// marine convention (heading clockwise from true north, pitch bow up, roll starboard down =
/// port up; conventions.hpp); then these overrides describe how this installed sensor differs.
///
/// Order, from the sensor's reading to the marine Tate-Bryant angles (apply_sensor_convention):
///   1. format mapping (done by the reader, degrees -> radians);
///   2. TSS -> Euler roll when roll == tss: roll_euler = asin(sin(roll_tss) / cos(pitch))
///      (FORMATS.md §5.2; pitch is the same in both definitions);
///   3. flips: the flagged angles change sign;
///   4. heading offset added, heading wrapped to [0, 2 pi).
/// Flips commute with step 2 (cos is even, asin and sin are odd), so the order of 2 and 3 only
/// matters for the wording. remove_sensor_convention is the exact inverse.

#include <cmath>
#include <limits>

namespace attcal::io {

/// What a sensor's roll angle is.
enum class RollDefinition {
  euler,  ///< Tate-Bryant: about the pitched forward axis
  tss,    ///< TSS / Hippy 120: angle of the athwartships axis to the horizontal (FORMATS.md §5.2)
};

/// Per-sensor overrides, applied after the format's documented mapping (order above).
struct SensorConvention {
  bool flip_heading = false;  ///< the sensor's heading counts counter-clockwise
  bool flip_pitch = false;    ///< the sensor's pitch is positive bow down
  bool flip_roll = false;     ///< the sensor's roll is positive starboard up
  double heading_offset_rad = 0.0;  ///< added to the heading the sensor reports, radians
  RollDefinition roll = RollDefinition::euler;  ///< what the sensor's roll is
};

/// Three angles in radians; NaN where absent.
struct AttitudeAngles {
  double heading_rad = std::numeric_limits<double>::quiet_NaN();
  double pitch_rad = std::numeric_limits<double>::quiet_NaN();
  double roll_rad = std::numeric_limits<double>::quiet_NaN();
};

/// TSS roll -> Tate-Bryant roll, radians: asin(sin(roll_tss) / cos(pitch)). NaN when pitch is
/// NaN or |sin(roll_tss)| > |cos(pitch)| (no attitude has that TSS roll).
double tss_to_euler_roll(double roll_tss_rad, double pitch_rad);

/// Tate-Bryant roll -> TSS roll, radians: asin(sin(roll_euler) cos(pitch)) (FORMATS.md §5.2).
double euler_to_tss_roll(double roll_euler_rad, double pitch_rad);

/// Steps 2-4 above: the format-mapped reading (marine signs, radians, roll as the sensor defines
/// it) -> marine Tate-Bryant angles. NaN stays NaN; a TSS roll without pitch becomes NaN.
AttitudeAngles apply_sensor_convention(const AttitudeAngles& reading, const SensorConvention& c);

/// The inverse: marine Tate-Bryant angles -> what the sensor would report in the format's
/// mapping (heading in [0, 2 pi)). Used to write corrected readings back in the sensor's terms.
AttitudeAngles remove_sensor_convention(const AttitudeAngles& marine, const SensorConvention& c);

}  // namespace attcal::io
