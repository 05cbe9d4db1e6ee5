// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// The simulator's random numbers, reproducible for a seed on every platform.
///
/// std::mt19937_64's output sequence for a seed is fixed by the C++ standard, but the standard
/// distributions (std::normal_distribution, std::uniform_real_distribution, ...) are not: each
/// standard library implements them its own way. Random therefore takes only the raw 64-bit words
/// of the engine and builds its distributions here:
///   uniform():  the top 53 bits of one word times 2^-53, in [0, 1);
///   normal():   Box-Muller on two uniforms, u1 in (0, 1], z0 = sqrt(-2 ln u1) cos(2 pi u2),
///               z1 = sqrt(-2 ln u1) sin(2 pi u2); z1 is kept for the next call.
/// What remains platform-dependent is the last bit of std::log, std::sin and std::cos, far below
/// the precision any output file is printed with.
///
/// Each concern of the simulation (each antenna's white noise, its multipath, the sensor noise,
/// ...) draws from its own stream: an engine seeded from (seed, stream id) through SplitMix64.
/// Turning one error source on or off therefore leaves the draws of every other source unchanged.

#include <cstdint>
#include <random>

namespace attcal::sim {

/// Stream identifiers: one per concern, so streams never overlap by construction.
enum class Stream : std::uint64_t {
  survey_error = 1,
  common_mode = 2,
  sensor_noise = 3,
  sensor_corruption = 4,
  sensor_dropouts = 5,
  rinex_clock = 6,          ///< receiver clock biases and drifts
  rinex_bias = 7,           ///< keyed draws (keyed_uniform): ambiguities, fractional phase offsets
  antenna_white = 100,      ///< + antenna index
  antenna_multipath = 200,  ///< + antenna index
  antenna_float = 300,      ///< + antenna index
  antenna_quality = 400,    ///< + antenna index (missing / float decisions, ratio)
  rinex_noise = 500,        ///< + antenna index (white code and phase noise)
  rinex_multipath = 600,    ///< + antenna index
  rinex_slips = 700,        ///< + antenna index (when, where and how large)
};

/// The stream of a per-antenna concern for antenna `index` (0-based).
constexpr std::uint64_t stream_id(Stream s, std::uint64_t index = 0) {
  return static_cast<std::uint64_t>(s) + index;
}

class Random {
 public:
  /// An engine for stream `stream` of the simulation seeded with `seed`.
  Random(std::uint64_t seed, std::uint64_t stream);

  /// The next raw 64-bit word of the engine.
  std::uint64_t next_u64() { return engine_(); }
  /// Uniform in [0, 1), 53 random bits.
  double uniform();
  /// Standard normal N(0, 1) by Box-Muller (two uniforms per pair of values).
  double normal();
  /// True with probability p (p in [0, 1]).
  bool bernoulli(double p) { return uniform() < p; }
  /// Uniform integer in [0, n), n > 0 (bias below 2^-53 * n).
  std::uint64_t below(std::uint64_t n);

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// A uniform value in [0, 1) that depends only on (seed, stream, key), not on the order of
/// the calls: 53 bits of splitmix64(splitmix64(seed ^ splitmix64(stream)) ^ key).
double keyed_uniform(std::uint64_t seed, std::uint64_t stream, std::uint64_t key);

/// SplitMix64 finaliser (Steele, Lea, Flood 2014): a bijective mix of a 64-bit word.
std::uint64_t splitmix64(std::uint64_t x);

}  // namespace attcal::sim
