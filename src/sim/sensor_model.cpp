// SPDX-License-Identifier: MIT
#include "attcal/sim/sensor_model.hpp"

#include <cmath>

#include "attcal/core/angle.hpp"

namespace attcal::sim {
namespace {
attitude::MarineAttitude radians(const AngleTriple& deg) {
  return {deg_to_rad(deg.heading), deg_to_rad(deg.pitch), deg_to_rad(deg.roll)};
}
}  // namespace

SensorModel::SensorModel(const SensorConfig& config)
    : misalignment_(attitude::rotation_ll_to_bf(attitude::to_paper(radians(config.misalignment_deg)))),
      roll_definition_(config.roll_definition),
      scale_(1.0 + config.scale_error),
      bias_(radians(config.bias_deg)),
      noise_(radians(config.noise_deg)),
      latency_s_(config.latency_s) {}

attitude::MarineAttitude SensorModel::systematic(const attitude::MarineAttitude& truth) const {
  const Eigen::Matrix3d r_sensor = misalignment_ * attitude::rotation_ll_to_bf(attitude::to_paper(truth));
  attitude::MarineAttitude s = attitude::to_marine(attitude::paper_angles_from_rotation(r_sensor));
  if (roll_definition_ == RollDefinition::tss) s.roll_rad = std::asin(std::sin(s.roll_rad) * std::cos(s.pitch_rad));
  s.pitch_rad *= scale_;
  s.roll_rad *= scale_;
  return {wrap_two_pi(s.heading_rad + bias_.heading_rad), s.pitch_rad + bias_.pitch_rad, s.roll_rad + bias_.roll_rad};
}

attitude::MarineAttitude SensorModel::reading(const attitude::MarineAttitude& truth, Random& noise) const {
  const double nh = noise.normal();
  const double np = noise.normal();
  const double nr = noise.normal();
  const attitude::MarineAttitude s = systematic(truth);
  return {wrap_two_pi(s.heading_rad + noise_.heading_rad * nh), s.pitch_rad + noise_.pitch_rad * np,
          s.roll_rad + noise_.roll_rad * nr};
}

std::vector<Dropout> draw_dropouts(const SensorConfig& config, double duration_s, std::uint64_t seed) {
  std::vector<Dropout> gaps;
  if (config.dropout_count <= 0 || !(config.dropout_length_s > 0.0)) return gaps;
  Random rng(seed, stream_id(Stream::sensor_dropouts));
  const double slot = duration_s / config.dropout_count;
  for (int i = 0; i < config.dropout_count; ++i) {
    const double start = slot * i + rng.uniform() * (slot - config.dropout_length_s);
    gaps.push_back({start, start + config.dropout_length_s});
  }
  return gaps;
}

}  // namespace attcal::sim
