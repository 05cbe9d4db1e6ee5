// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Errors of the simulated antenna positions (GnssErrorConfig), east-north-up at each antenna,
/// metres, one epoch at a time.
///
/// For antenna i at epoch k:
///   e_ik = D rho^(1/2) w_ik          white, D = diag(sigma_enu), rho the axis correlation
///        + m_ik                      multipath: first-order Gauss-Markov per axis, own process
///        + c_k                       common mode: one Gauss-Markov process for all antennas
///        + [float] D_f rho^(1/2) f_ik   extra white error on a float epoch (Q = 2)
/// with w, f standard normal triples and rho^(1/2) the Cholesky factor of rho. A first-order
/// Gauss-Markov process with standard deviation s and correlation time tau, sampled every dt, is
///   x_0 ~ N(0, s^2),  x_k = phi x_(k-1) + s sqrt(1 - phi^2) n_k,  phi = exp(-dt / tau),
/// stationary, with autocorrelation phi^|j| at lag j; tau = 0 gives white noise (phi = 0).
/// Missing and float epochs are independent draws per antenna and epoch. Every draw is taken at
/// every epoch whatever the outcome, from the stream of its concern (random.hpp).

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "attcal/sim/random.hpp"
#include "attcal/sim/scenario.hpp"

namespace attcal::sim {

/// Three independent first-order Gauss-Markov processes (one per axis).
class GaussMarkov {
 public:
  GaussMarkov(const Eigen::Vector3d& sigma, double correlation_time_s, double interval_s);
  /// The next sample; the first is drawn from the stationary distribution. Three normals per call.
  Eigen::Vector3d next(Random& rng);
  double phi() const { return phi_; }

 private:
  Eigen::Vector3d sigma_;
  double phi_;
  Eigen::Vector3d x_ = Eigen::Vector3d::Zero();
  bool started_ = false;
};

/// One antenna's error at one epoch.
struct AntennaEpochError {
  Eigen::Vector3d enu_m = Eigen::Vector3d::Zero();  ///< total error, ENU at the antenna, metres
  /// The covariance reported in the .pos file (ENU, m^2): white + multipath, plus the float part
  /// on a float epoch; the common mode is not reported.
  Eigen::Matrix3d reported_cov_enu_m2 = Eigen::Matrix3d::Zero();
  int quality = 1;       ///< RTKLIB Q: 1 fix, 2 float
  bool missing = false;  ///< no line for this antenna at this epoch
  double ratio = 0.0;    ///< ambiguity ratio written in the ratio column
};

class GnssErrorModel {
 public:
  /// Errors for `antennas` antennas every `interval_s` seconds, from the streams of `seed`.
  GnssErrorModel(const GnssErrorConfig& config, std::size_t antennas, double interval_s, std::uint64_t seed);

  /// The errors of every antenna at the next epoch.
  std::vector<AntennaEpochError> next_epoch();

  /// Reported covariance of a fixed and of a float epoch (ENU, m^2).
  const Eigen::Matrix3d& fix_covariance() const { return fix_cov_; }
  const Eigen::Matrix3d& float_covariance() const { return float_cov_; }

 private:
  struct PerAntenna {
    Random white;
    Random multipath_rng;
    Random float_rng;
    Random quality;
    GaussMarkov multipath;
  };

  GnssErrorConfig config_;
  Eigen::Matrix3d white_factor_;  ///< D rho^(1/2)
  Eigen::Matrix3d float_factor_;  ///< D_f rho^(1/2)
  Eigen::Matrix3d fix_cov_;
  Eigen::Matrix3d float_cov_;
  Random common_rng_;
  GaussMarkov common_;
  std::vector<PerAntenna> antennas_;
};

}  // namespace attcal::sim
