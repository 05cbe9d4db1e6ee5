// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// An attitude sample from a sensor or another attitude source, after its reader has mapped the
/// format's convention into the marine one (conventions.hpp). Angles a source does not carry
/// (a gyrocompass gives heading only) are NaN.

#include <cmath>
#include <cstddef>
#include <limits>

#include "attcal/time/time.hpp"

namespace attcal::attitude {

struct AttitudeSample {
  Time time;  ///< the sample's own time on its source's scale (no latency applied)
  double heading_rad = std::numeric_limits<double>::quiet_NaN();  ///< clockwise from north, [0, 2 pi)
  double pitch_rad = std::numeric_limits<double>::quiet_NaN();    ///< bow up
  double roll_rad = std::numeric_limits<double>::quiet_NaN();     ///< starboard down
  std::size_t line = 0;  ///< 1-based line of the source file

  bool has_heading() const { return !std::isnan(heading_rad); }
  bool has_pitch() const { return !std::isnan(pitch_rad); }
  bool has_roll() const { return !std::isnan(roll_rad); }
};

}  // namespace attcal::attitude
