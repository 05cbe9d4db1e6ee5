// SPDX-License-Identifier: MIT
#include "attcal/calibration/misalignment.hpp"

#include <Eigen/Geometry>
#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "attcal/calibration/autocorrelation.hpp"
#include "attcal/core/angle.hpp"
#include "parallel_ranges.hpp"

namespace attcal::calibration {
namespace {

constexpr std::size_t kMinEpochs = 10;
constexpr int kMaxIterations = 20;
constexpr double kTolerance = 1e-10;
constexpr std::size_t kChunk = 4096;  // epochs per partial sum: the sums do not depend on the threads

Eigen::Matrix3d so3_exp(const Eigen::Vector3d& delta) {
  const double angle = delta.norm();
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, delta / angle).toRotationMatrix();
}

// sensor - predicted, heading wrapped; NaN where the sensor lacks the angle.
Eigen::Vector3d residual(const attitude::MarineAttitude& s, const attitude::MarineAttitude& p) {
  return {wrap_pi(s.heading_rad - p.heading_rad), s.pitch_rad - p.pitch_rad, s.roll_rad - p.roll_rad};
}

// Mounting angles of a rotation: marine, heading in (-pi, pi].
attitude::MarineAttitude mounting_angles(const Eigen::Matrix3d& r) {
  attitude::MarineAttitude m = attitude::to_marine(attitude::paper_angles_from_rotation(r));
  m.heading_rad = wrap_pi(m.heading_rad);
  return m;
}

}  // namespace

attitude::MarineAttitude predicted_sensor(const Eigen::Matrix3d& r_mis, const attitude::MarineAttitude& gnss) {
  return attitude::to_marine(attitude::paper_angles_from_rotation(r_mis * attitude::rotation_ll_to_bf(attitude::to_paper(gnss))));
}

// d (marine angles of exp([delta]x) R) / d delta at delta = 0 (3x3, columns delta_x, delta_y,
// delta_z; rows heading, pitch, roll): for R = R_hat R_g the predicted sensor's angles, for
// R = R_hat the mounting angles. The chain rule through
// paper_angles_from_rotation's p = atan2(m12, c), c = sqrt(m10^2 + m11^2), h = atan2(-m10, m11),
// r = atan2(-m02, m22) with dR = [delta]x R, whose rows are
//   dR_0 = -dz R_1 + dy R_2,   dR_1 = dz R_0 - dx R_2,   dR_2 = -dy R_0 + dx R_1.
// At pitch +-90 deg (c below paper_angles_from_rotation's 1e-12) heading and roll
// are not differentiable; their rows are 0 there.
Eigen::Matrix3d angle_jacobian(const Eigen::Matrix3d& m) {
  const double c = std::sqrt(m(1, 0) * m(1, 0) + m(1, 1) * m(1, 1));  // as paper_angles_from_rotation
  Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
  for (int axis = 0; axis < 3; ++axis) {
    // d m(1, k), d m(0, 2), d m(2, 2) for delta along this axis.
    Eigen::RowVector3d d1 = axis == 0 ? Eigen::RowVector3d(-m.row(2)) : axis == 1 ? Eigen::RowVector3d::Zero() : Eigen::RowVector3d(m.row(0));
    const double d02 = axis == 0 ? 0.0 : axis == 1 ? m(2, 2) : -m(1, 2);
    const double d22 = axis == 0 ? m(1, 2) : axis == 1 ? -m(0, 2) : 0.0;
    const double dc = c > 0.0 ? (m(1, 0) * d1[0] + m(1, 1) * d1[1]) / c : 0.0;
    j(1, axis) = (c * d1[2] - m(1, 2) * dc) / (c * c + m(1, 2) * m(1, 2));
    if (!(c > 1e-12)) continue;
    const double dh = (-m(1, 1) * d1[0] + m(1, 0) * d1[1]) / (c * c);
    j(0, axis) = -dh;  // marine heading = -h
    j(2, axis) = (-m(2, 2) * d02 + m(0, 2) * d22) / (m(0, 2) * m(0, 2) + m(2, 2) * m(2, 2));
  }
  return j;
}

MisalignmentEstimate estimate_misalignment(std::span<const attitude::MarineAttitude> gnss,
                                           std::span<const std::optional<AlignedSample>> sensor,
                                           std::span<const std::int64_t> grid_index) {
  return estimate_misalignment(gnss, [&sensor](std::size_t k) { return sensor[k]; }, grid_index);
}

MisalignmentEstimate estimate_misalignment(std::span<const attitude::MarineAttitude> gnss, const SensorAtEpoch& sensor_at,
                                           std::span<const std::int64_t> grid_index) {
  MisalignmentEstimate est;
  // An epoch used: R_g as a unit quaternion (a third of the matrix's memory, the matrix formed
  // where it is used), the sensor's angles and the epoch's place in the inputs; its grid index is
  // in `index`. 64 bytes.
  struct Epoch {
    Eigen::Quaternion<double, Eigen::DontAlign> q_g;
    attitude::MarineAttitude sensor;
    std::size_t k;
    Eigen::Matrix3d r_g() const { return q_g.toRotationMatrix(); }
  };
  // The epochs used, in blocks of kChunk, the passes' chunks (256 KiB each: pieces the allocator
  // can place in what earlier steps of a trial have freed, where one vector of them all, the
  // largest here, would want new memory).
  std::vector<std::vector<Epoch>> blocks;
  std::vector<std::int64_t> index;
  index.reserve(gnss.size());  // at most one per epoch: never grown by doubling
  std::size_t n = 0;
  // The sensor asked for in epoch order (one walk), R_g formed after, block by block on every core.
  for (std::size_t k = 0; k < gnss.size(); ++k) {
    const std::optional<AlignedSample> a = sensor_at(k);
    if (!a || std::isnan(a->pitch_rad) || std::isnan(a->roll_rad)) continue;
    if (n++ % kChunk == 0) blocks.emplace_back().reserve(kChunk);
    blocks.back().push_back({Eigen::Quaterniond::Identity(), {a->heading_rad, a->pitch_rad, a->roll_rad}, k});
    index.push_back(grid_index[k]);
  }
  const auto epoch = [&blocks](std::size_t i) -> const Epoch& { return blocks[i / kChunk][i % kChunk]; };
  est.epochs = n;
  if (n < kMinEpochs) {
    est.why = "fewer than 10 epochs with the sensor's pitch and roll";
    return est;
  }
  const std::size_t chunks = blocks.size();

  // The sensor - GNSS difference of angle a at an epoch, before the rotation (NaN where the
  // sensor lacks the angle).
  const auto before = [&gnss](const Epoch& e, int a) {
    const attitude::MarineAttitude& g = gnss[e.k];
    const attitude::MarineAttitude& s = e.sensor;
    return a == 0 ? wrap_pi(s.heading_rad - g.heading_rad) : a == 1 ? s.pitch_rad - g.pitch_rad : s.roll_rad - g.roll_rad;
  };

  // 1. Chordal mean projected onto SO(3); with it the sums of the differences before the
  // rotation, which the rotation does not change. Partial sums per block, added in order.
  std::vector<Eigen::Matrix3d> block_sum(chunks, Eigen::Matrix3d::Zero());
  std::vector<Eigen::Vector3d> block_before(chunks, Eigen::Vector3d::Zero());
  detail::parallel_ranges(chunks, [&](std::size_t begin, std::size_t end) {
    for (std::size_t c = begin; c < end; ++c) {
      for (Epoch& e : blocks[c]) {
        e.q_g = attitude::quaternion_ll_to_bf(attitude::to_paper(gnss[e.k]));
        attitude::MarineAttitude s = e.sensor;
        if (std::isnan(s.heading_rad)) s.heading_rad = gnss[e.k].heading_rad;
        block_sum[c] += attitude::rotation_ll_to_bf(attitude::to_paper(s)) * e.r_g().transpose();
        for (int a = 0; a < 3; ++a) {
          const double d = before(e, a);
          if (!std::isnan(d)) block_before[c][a] += d;
        }
      }
    }
  }, 1);
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  Eigen::Vector3d sum_before = Eigen::Vector3d::Zero();
  for (std::size_t c = 0; c < chunks; ++c) {
    sum += block_sum[c];
    sum_before += block_before[c];
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(sum, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d fix = Eigen::Matrix3d::Identity();
  fix(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  Eigen::Matrix3d r_hat = svd.matrixU() * fix * svd.matrixV().transpose();

  // 2. Newton steps on so(3) for the per-angle weighted fit (misalignment.hpp).
  // Epoch k's Jacobian and residuals at r_hat (NaN where the sensor lacks the angle), formed
  // where they are used, never kept.
  const auto linearised = [&](std::size_t k, Eigen::Matrix3d& j) {
    const Eigen::Matrix3d m = r_hat * epoch(k).r_g();
    j = angle_jacobian(m);
    return residual(epoch(k).sensor, attitude::to_marine(attitude::paper_angles_from_rotation(m)));
  };
  // What one pass at r_hat gives: per angle a the unweighted normal-equation sums over the epochs
  // that have the angle, A_a = sum J_a^T J_a and b_a = sum J_a^T r_a (J_a row a of the epoch's
  // Jacobian), with the count n_a, the residuals' sum of squares ss_a and their sum. The weights
  // are constants per angle, so H = sum_a w_a A_a and g = sum_a w_a b_a come after the pass, with
  // w_a from that same pass's residuals. Partial sums per chunk of kChunk epochs, added in order.
  struct Sums {
    Eigen::Matrix3d jj[3] = {Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero()};
    Eigen::Vector3d jr[3] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    Eigen::Vector3d ss = Eigen::Vector3d::Zero(), count = Eigen::Vector3d::Zero(), sum_r = Eigen::Vector3d::Zero();
  };
  std::vector<Sums> part(chunks);
  auto linearise = [&] {
    detail::parallel_ranges(chunks, [&](std::size_t begin, std::size_t end) {
      for (std::size_t c = begin; c < end; ++c) {
        Sums p;
        Eigen::Matrix3d j;
        for (std::size_t k = c * kChunk; k < std::min(n, (c + 1) * kChunk); ++k) {
          const Eigen::Vector3d r = linearised(k, j);
          for (int a = 0; a < 3; ++a) {
            if (std::isnan(r[a])) continue;
            p.jj[a] += j.row(a).transpose() * j.row(a);
            p.jr[a] += j.row(a).transpose() * r[a];
            p.ss[a] += r[a] * r[a];
            p.count[a] += 1.0;
            p.sum_r[a] += r[a];
          }
        }
        part[c] = p;
      }
    }, 1);
    Sums t;
    for (const Sums& p : part) {
      for (int a = 0; a < 3; ++a) {
        t.jj[a] += p.jj[a];
        t.jr[a] += p.jr[a];
      }
      t.ss += p.ss;
      t.count += p.count;
      t.sum_r += p.sum_r;
    }
    return t;
  };
  Eigen::Vector3d weight = Eigen::Vector3d::Zero();
  Eigen::Matrix3d h;
  // The weights from a pass's residuals, and H and g with them (returned).
  auto weigh = [&](const Sums& t) {
    h.setZero();
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (int a = 0; a < 3; ++a) {
      weight[a] = (t.count[a] >= 3.0 && t.ss[a] > 0.0) ? t.count[a] / t.ss[a] : 0.0;
      h += weight[a] * t.jj[a];
      g += weight[a] * t.jr[a];
    }
    return g;
  };
  // Each pass linearises at r_hat; a step below the tolerance is not taken, so that the last
  // pass is the one at the final r_hat.
  Sums last;
  for (est.iterations = 1;; ++est.iterations) {
    last = linearise();
    const Eigen::Vector3d g = weigh(last);
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(h);
    if (!lu.isInvertible()) {
      est.why = "the rotation is not observable from these epochs (no heading and no motion?)";
      return est;
    }
    // Newton's step on L = sum_a (n_a / 2) ln ss_a (misalignment.hpp), with its Hessian
    // H_L = H - sum_a (2 w_a^2 / n_a) b_a b_a^T, where H_L >= H / 2 (H_L - H / 2 positive
    // definite): then H_L^-1 <= 2 H^-1 and H <= 2 H_L, so |delta|_H <= 2 |H^-1 g|_H, at most twice
    // the re-weighted step in H's metric. H's step otherwise.
    Eigen::Matrix3d newton = h;
    for (int a = 0; a < 3; ++a) {
      if (weight[a] != 0.0) newton -= (2.0 * weight[a] * weight[a] / last.count[a]) * last.jr[a] * last.jr[a].transpose();
    }
    const bool bounded = Eigen::LLT<Eigen::Matrix3d>(newton - 0.5 * h).info() == Eigen::Success;
    const Eigen::Vector3d delta = bounded ? Eigen::Vector3d(newton.llt().solve(g)) : Eigen::Vector3d(lu.solve(g));
    if (delta.norm() < kTolerance || est.iterations == kMaxIterations) break;
    r_hat = so3_exp(delta) * r_hat;
  }
  std::vector<Sums>().swap(part);
  // The means of the explained spread (the population std about them, per angle, over the
  // epochs that have the angle), before and after the rotation.
  Eigen::Vector3d mean_before = Eigen::Vector3d::Zero(), mean_after = Eigen::Vector3d::Zero();
  for (int a = 0; a < 3; ++a) {
    if (last.count[a] == 0.0) continue;
    mean_before[a] = sum_before[a] / last.count[a];
    mean_after[a] = last.sum_r[a] / last.count[a];
  }
  // The scores g_k = J_k^T W r_k at the final r_hat and weights, one vector per component (the
  // form the truncation lags read), and the spreads' sums of squares about the means, per chunk.
  std::vector<double> score_c[3] = {std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
  std::vector<Eigen::Vector3d> var_before(chunks, Eigen::Vector3d::Zero()), var_after(chunks, Eigen::Vector3d::Zero());
  detail::parallel_ranges(chunks, [&](std::size_t begin, std::size_t end) {
    Eigen::Matrix3d j;
    for (std::size_t c = begin; c < end; ++c) {
      for (std::size_t k = c * kChunk; k < std::min(n, (c + 1) * kChunk); ++k) {
        const Eigen::Vector3d r = linearised(k, j);
        Eigen::Vector3d g = Eigen::Vector3d::Zero();
        for (int a = 0; a < 3; ++a) {
          if (std::isnan(r[a])) continue;
          const double db = before(epoch(k), a) - mean_before[a], da = r[a] - mean_after[a];
          var_before[c][a] += db * db;
          var_after[c][a] += da * da;
          if (weight[a] != 0.0) g += weight[a] * j.row(a).transpose() * r[a];
        }
        for (int s = 0; s < 3; ++s) score_c[s][k] = g[s];
      }
    }
  }, 1);
  std::vector<std::vector<Epoch>>().swap(blocks);
  Eigen::Vector3d vb = Eigen::Vector3d::Zero(), va = Eigen::Vector3d::Zero();
  for (std::size_t c = 0; c < chunks; ++c) {
    vb += var_before[c];
    va += var_after[c];
  }
  for (int a = 0; a < 3; ++a) {
    if (last.count[a] == 0.0) continue;
    est.std_before_rad[a] = std::sqrt(vb[a] / last.count[a]);
    est.std_after_rad[a] = std::sqrt(va[a] / last.count[a]);
  }

  // 3. HAC sandwich.
  // The three components' truncation lags, one thread each where there are threads.
  std::size_t lags[3] = {};
  detail::parallel_ranges(3, [&](std::size_t begin, std::size_t end) {
    for (std::size_t c = begin; c < end; ++c) lags[c] = effective_sample_size(score_c[c], index).truncation_lag;
  }, 1);
  const std::size_t bandwidth = std::max({lags[0], lags[1], lags[2]});
  // S = sum_i g_i g_i^T + sum_{0 < lag <= L} w_lag (G_lag + G_lag^T), G_lag = sum_i g_i g_{i+lag}^T.
  const Eigen::Matrix3d s = hac_covariance({score_c[0], score_c[1], score_c[2]}, index, bandwidth);
  for (std::vector<double>& c : score_c) std::vector<double>().swap(c);
  const Eigen::Matrix3d h_inv = h.inverse();
  const Eigen::Matrix3d cov_delta = h_inv * s * h_inv;
  // The mounting angles' own Jacobian: wrapping heading to (-pi, pi] does not change its derivative.
  const Eigen::Matrix3d g_angles = angle_jacobian(r_hat);

  est.ok = true;
  est.bandwidth = bandwidth;
  est.rotation = r_hat;
  est.angles = mounting_angles(r_hat);
  est.covariance_rad2 = g_angles * cov_delta * g_angles.transpose();
  est.sd_rad = est.covariance_rad2.diagonal().cwiseSqrt();

  return est;
}

}  // namespace attcal::calibration
