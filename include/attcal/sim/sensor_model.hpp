// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The attitude sensor under test (SensorConfig): what it reads for a true attitude, and when it
/// is silent.
///
/// A reading stamped t (seconds from the start) is made from the truth at t - latency_s:
///   1. mounting misalignment, on SO(3): R_ll->S = R(mis) R_ll->bf, with R = rotation_ll_to_bf
///      of the misalignment angles (marine, the sensor frame's attitude in BF) and of the truth;
///      the sensor's angles are those of R_ll->S. At small attitude they are truth + mis.
///   2. roll definition: for "tss", roll = asin(sin(roll) cos(pitch)) (FORMATS.md §5.2);
///   3. scale: pitch and roll times (1 + scale_error);
///   4. bias: + bias_deg per angle;
///   5. white noise: + noise_deg * N(0, 1) per angle (three normals per stamp, drawn whatever
///      happens to the line);
/// heading wrapped to [0, 2 pi). All angles marine, radians.

#include <cstdint>
#include <vector>

#include "attcal/attitude/conventions.hpp"
#include "attcal/sim/random.hpp"
#include "attcal/sim/scenario.hpp"

namespace attcal::sim {

class SensorModel {
 public:
  explicit SensorModel(const SensorConfig& config);

  /// Steps 1-4 for the truth (marine, radians) at the reading's instant t - latency.
  attitude::MarineAttitude systematic(const attitude::MarineAttitude& truth) const;
  /// Steps 1-5.
  attitude::MarineAttitude reading(const attitude::MarineAttitude& truth, Random& noise) const;

  double latency_s() const { return latency_s_; }

 private:
  Eigen::Matrix3d misalignment_;
  RollDefinition roll_definition_;
  double scale_;
  attitude::MarineAttitude bias_;
  attitude::MarineAttitude noise_;
  double latency_s_;
};

/// A gap in the sensor's output: no line is stamped in [start_s, end_s) (seconds from start).
struct Dropout {
  double start_s = 0.0;
  double end_s = 0.0;
  friend bool operator==(const Dropout&, const Dropout&) = default;
};

/// The dropouts of a trial of duration_s: the trial is cut into dropout_count equal slots and
/// one gap of dropout_length_s lies uniformly at random inside each, so gaps never overlap.
std::vector<Dropout> draw_dropouts(const SensorConfig& config, double duration_s, std::uint64_t seed);

}  // namespace attcal::sim
