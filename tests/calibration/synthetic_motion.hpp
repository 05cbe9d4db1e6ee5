// SPDX-License-Identifier: MIT
#pragma once
// A synthetic vessel motion for the calibration unit tests (no simulator): heading, pitch and
// roll as sums of sinusoids (marine, radians) at any time, a GNSS series sampled from it, and a
// sensor that reads it late by tau, through a mounting rotation, plus bias and white noise.

#include <cmath>
#include <random>
#include <vector>

#include "attcal/attitude/conventions.hpp"
#include "attcal/attitude/sample.hpp"
#include "attcal/calibration/gnss_series.hpp"
#include "attcal/core/angle.hpp"

namespace attcal::calibration::testing {

inline attitude::MarineAttitude motion(double t) {
  const double two_pi = 2.0 * kPi;
  return {wrap_two_pi(deg_to_rad(40.0 + 0.05 * t + 0.6 * std::sin(two_pi * t / 10.5))),
          deg_to_rad(1.0 * std::sin(two_pi * t / 6.2 + 0.3) + 0.4 * std::sin(two_pi * t / 4.1 + 1.9)),
          deg_to_rad(2.5 * std::sin(two_pi * t / 7.5) + 0.8 * std::sin(two_pi * t / 4.6 + 0.6))};
}

inline Time start() { return Time::from_calendar({2021, 5, 3, 9, 0, 0.0}, TimeScale::gpst); }

/// GNSS epochs every dt_s over duration_s, the truth plus white noise sigma_rad per angle.
inline GnssSeries gnss_series(double duration_s, double dt_s, double sigma_rad, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, sigma_rad);
  GnssSeries s;
  for (double t = 0.0; t < duration_s; t += dt_s) {
    attitude::MarineAttitude a = motion(t);
    a.heading_rad = wrap_two_pi(a.heading_rad + g(rng));
    a.pitch_rad += g(rng);
    a.roll_rad += g(rng);
    s.time.push_back(start().plus_seconds(t));
    s.attitude.push_back(a);
  }
  return s;
}

struct SensorErrors {
  double tau_s = 0.0;
  Eigen::Matrix3d mounting = Eigen::Matrix3d::Identity();  ///< R_mis, BF -> S
  Eigen::Vector3d bias_rad = Eigen::Vector3d::Zero();
  Eigen::Vector3d noise_rad = Eigen::Vector3d::Zero();
};

/// Sensor samples every dt_s, stamped t, showing the truth at t - tau.
inline std::vector<attitude::AttitudeSample> sensor_log(double duration_s, double dt_s, const SensorErrors& e,
                                                        unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<attitude::AttitudeSample> out;
  std::size_t line = 1;
  for (double t = -1.0; t < duration_s + 1.0; t += dt_s) {
    const Eigen::Matrix3d r = e.mounting * attitude::rotation_ll_to_bf(attitude::to_paper(motion(t - e.tau_s)));
    const attitude::MarineAttitude m = attitude::to_marine(attitude::paper_angles_from_rotation(r));
    attitude::AttitudeSample s;
    s.time = start().plus_seconds(t);
    s.heading_rad = wrap_two_pi(m.heading_rad + e.bias_rad[0] + e.noise_rad[0] * g(rng));
    s.pitch_rad = m.pitch_rad + e.bias_rad[1] + e.noise_rad[1] * g(rng);
    s.roll_rad = m.roll_rad + e.bias_rad[2] + e.noise_rad[2] * g(rng);
    s.line = line++;
    out.push_back(s);
  }
  return out;
}

}  // namespace attcal::calibration::testing
