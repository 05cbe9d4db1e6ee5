// SPDX-License-Identifier: MIT
#include "attcal/sim/antenna_errors.hpp"

#include <Eigen/Cholesky>
#include <cmath>

namespace attcal::sim {
namespace {

Eigen::Vector3d normal3(Random& rng) {
  const double a = rng.normal();
  const double b = rng.normal();
  const double c = rng.normal();
  return {a, b, c};
}

Eigen::Matrix3d correlation_factor(const GnssErrorConfig& c) {
  Eigen::Matrix3d rho;
  rho << 1.0, c.correlation_ne, c.correlation_eu,  //
      c.correlation_ne, 1.0, c.correlation_un,     //
      c.correlation_eu, c.correlation_un, 1.0;
  return rho.llt().matrixL();
}

}  // namespace

GaussMarkov::GaussMarkov(const Eigen::Vector3d& sigma, double correlation_time_s, double interval_s)
    : sigma_(sigma), phi_(correlation_time_s > 0.0 ? std::exp(-interval_s / correlation_time_s) : 0.0) {}

Eigen::Vector3d GaussMarkov::next(Random& rng) {
  const Eigen::Vector3d n = normal3(rng);
  if (!started_) {
    x_ = sigma_.cwiseProduct(n);
    started_ = true;
  } else {
    x_ = phi_ * x_ + std::sqrt(1.0 - phi_ * phi_) * sigma_.cwiseProduct(n);
  }
  return x_;
}

GnssErrorModel::GnssErrorModel(const GnssErrorConfig& config, std::size_t antennas, double interval_s,
                               std::uint64_t seed)
    : config_(config),
      common_rng_(seed, stream_id(Stream::common_mode)),
      common_(config.common_mode_sigma_enu_m, config.common_mode_correlation_time_s, interval_s) {
  const Eigen::Matrix3d l = correlation_factor(config);
  white_factor_ = config.sigma_enu_m.asDiagonal() * l;
  float_factor_ = config.float_sigma_enu_m.asDiagonal() * l;
  const Eigen::Matrix3d white_cov = white_factor_ * white_factor_.transpose();
  fix_cov_ = white_cov;
  fix_cov_.diagonal() += config.multipath_sigma_enu_m.cwiseAbs2();
  float_cov_ = fix_cov_ + float_factor_ * float_factor_.transpose();
  antennas_.reserve(antennas);
  for (std::size_t i = 0; i < antennas; ++i) {
    antennas_.push_back({Random(seed, stream_id(Stream::antenna_white, i)),
                         Random(seed, stream_id(Stream::antenna_multipath, i)),
                         Random(seed, stream_id(Stream::antenna_float, i)),
                         Random(seed, stream_id(Stream::antenna_quality, i)),
                         GaussMarkov(config.multipath_sigma_enu_m, config.multipath_correlation_time_s, interval_s)});
  }
}

std::vector<AntennaEpochError> GnssErrorModel::next_epoch() {
  const Eigen::Vector3d common = common_.next(common_rng_);
  std::vector<AntennaEpochError> out(antennas_.size());
  for (std::size_t i = 0; i < antennas_.size(); ++i) {
    PerAntenna& a = antennas_[i];
    AntennaEpochError& e = out[i];
    const double u_missing = a.quality.uniform();
    const double u_float = a.quality.uniform();
    const double u_ratio = a.quality.uniform();
    const Eigen::Vector3d white = white_factor_ * normal3(a.white);
    const Eigen::Vector3d multipath = a.multipath.next(a.multipath_rng);
    const Eigen::Vector3d extra = float_factor_ * normal3(a.float_rng);
    e.missing = u_missing < config_.missing_fraction;
    e.quality = u_float < config_.float_fraction ? 2 : 1;
    e.enu_m = white + multipath + common;
    if (e.quality == 2) e.enu_m += extra;
    e.reported_cov_enu_m2 = e.quality == 2 ? float_cov_ : fix_cov_;
    // Fixed: ratio in [3, 30) (above RTKLIB's default validation threshold 3); float: [1, 2.9).
    e.ratio = e.quality == 1 ? 3.0 + 27.0 * u_ratio : 1.0 + 1.9 * u_ratio;
  }
  return out;
}

}  // namespace attcal::sim
