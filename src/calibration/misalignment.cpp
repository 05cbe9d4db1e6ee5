// SPDX-License-Identifier: MIT
#include "attcal/calibration/misalignment.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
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
constexpr std::size_t kUBlock = 65536;  // epochs whose HAC neighbour sums u_i are held at once (1.5 MiB)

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
// paper_angles_from_rotation's p = atan2(m12, hypot(m10, m11)), h = atan2(-m10, m11),
// r = atan2(-m02, m22) with dR = [delta]x R, whose rows are
//   dR_0 = -dz R_1 + dy R_2,   dR_1 = dz R_0 - dx R_2,   dR_2 = -dy R_0 + dx R_1.
// At pitch +-90 deg (hypot(m10, m11) below paper_angles_from_rotation's 1e-12) heading and roll
// are not differentiable; their rows are 0 there.
Eigen::Matrix3d angle_jacobian(const Eigen::Matrix3d& m) {
  const double c = std::hypot(m(1, 0), m(1, 1));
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
  MisalignmentEstimate est;
  // An epoch used: R_g as a unit quaternion (a third of the matrix's memory, the matrix formed
  // where it is used), and the epoch's place in the inputs; its grid index is in `index`.
  struct Epoch {
    Eigen::Quaterniond q_g;
    std::size_t k;
    Eigen::Matrix3d r_g() const { return q_g.toRotationMatrix(); }
  };
  // The sensor's angles at an epoch.
  auto sensor_angles = [&](const Epoch& e) {
    const AlignedSample& a = *sensor[e.k];
    return attitude::MarineAttitude{a.heading_rad, a.pitch_rad, a.roll_rad};
  };
  auto usable = [&](std::size_t k) {
    return sensor[k] && !std::isnan(sensor[k]->pitch_rad) && !std::isnan(sensor[k]->roll_rad);
  };
  std::vector<Epoch> epochs;
  std::vector<std::int64_t> index;
  std::size_t usable_epochs = 0;
  for (std::size_t k = 0; k < gnss.size(); ++k) usable_epochs += usable(k) ? 1 : 0;
  epochs.reserve(usable_epochs);  // exactly: the largest vectors here, never grown by doubling
  index.reserve(usable_epochs);
  for (std::size_t k = 0; k < gnss.size(); ++k) {
    if (!usable(k)) continue;
    epochs.push_back({attitude::quaternion_ll_to_bf(attitude::to_paper(gnss[k])), k});
    index.push_back(grid_index[k]);
  }
  est.epochs = epochs.size();
  if (epochs.size() < kMinEpochs) {
    est.why = "fewer than 10 epochs with the sensor's pitch and roll";
    return est;
  }

  // 1. Chordal mean projected onto SO(3).
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (const Epoch& e : epochs) {
    attitude::MarineAttitude s = sensor_angles(e);
    if (std::isnan(s.heading_rad)) s.heading_rad = gnss[e.k].heading_rad;
    sum += attitude::rotation_ll_to_bf(attitude::to_paper(s)) * e.r_g().transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(sum, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d fix = Eigen::Matrix3d::Identity();
  fix(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  Eigen::Matrix3d r_hat = svd.matrixU() * fix * svd.matrixV().transpose();

  // 2. Gauss-Newton on so(3), per-angle weights from the residuals.
  const std::size_t n = epochs.size();
  std::vector<Eigen::Vector3d> r(n);
  // What one pass at r_hat gives: the residuals r, and per angle a the unweighted normal-equation
  // sums over the epochs that have the angle, sum J_a^T J_a and sum J_a^T r_a (J_a row a of the
  // epoch's Jacobian), with the count and the residuals' sum of squares. The weights are
  // constants per angle, so H = sum_a w_a sum J_a^T J_a and g = sum_a w_a sum J_a^T r_a come
  // after the pass, with w_a from that same pass's residuals. Partial sums per chunk of kChunk
  // epochs, added in order.
  struct Sums {
    Eigen::Matrix3d jj[3] = {Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero()};
    Eigen::Vector3d jr[3] = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    Eigen::Vector3d ss = Eigen::Vector3d::Zero(), count = Eigen::Vector3d::Zero();
  };
  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  std::vector<Sums> part(chunks);
  auto linearise = [&] {
    detail::parallel_ranges(chunks, [&](std::size_t begin, std::size_t end) {
      for (std::size_t c = begin; c < end; ++c) {
        Sums p;
        for (std::size_t k = c * kChunk; k < std::min(n, (c + 1) * kChunk); ++k) {
          const Eigen::Matrix3d m = r_hat * epochs[k].r_g();
          r[k] = residual(sensor_angles(epochs[k]), attitude::to_marine(attitude::paper_angles_from_rotation(m)));
          const Eigen::Matrix3d j = angle_jacobian(m);
          for (int a = 0; a < 3; ++a) {
            if (std::isnan(r[k][a])) continue;
            p.jj[a] += j.row(a).transpose() * j.row(a);
            p.jr[a] += j.row(a).transpose() * r[k][a];
            p.ss[a] += r[k][a] * r[k][a];
            p.count[a] += 1.0;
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
  for (int it = 0; it < kMaxIterations; ++it) {
    const Eigen::Vector3d g = weigh(linearise());
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(h);
    if (!lu.isInvertible()) {
      est.why = "the rotation is not observable from these epochs (no heading and no motion?)";
      return est;
    }
    const Eigen::Vector3d delta = lu.solve(g);
    r_hat = so3_exp(delta) * r_hat;
    est.iterations = it + 1;
    if (delta.norm() < kTolerance) break;
  }
  weigh(linearise());
  std::vector<Sums>().swap(part);
  // Explained spread over the same epochs: the means, then the spreads about them (here, before
  // the scores, so that the residuals and epochs are released before the sandwich).
  for (int a = 0; a < 3; ++a) {
    const auto before = [&](std::size_t k) {
      const attitude::MarineAttitude& gk = gnss[epochs[k].k];
      const attitude::MarineAttitude sk = sensor_angles(epochs[k]);
      return a == 0 ? wrap_pi(sk.heading_rad - gk.heading_rad) : a == 1 ? sk.pitch_rad - gk.pitch_rad : sk.roll_rad - gk.roll_rad;
    };
    double mb = 0.0, ma = 0.0;
    std::size_t count = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (std::isnan(r[k][a])) continue;
      mb += before(k);
      ma += r[k][a];
      ++count;
    }
    if (count == 0) continue;
    mb /= static_cast<double>(count);
    ma /= static_cast<double>(count);
    double vb = 0.0, va = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      if (std::isnan(r[k][a])) continue;
      const double db = before(k) - mb, da = r[k][a] - ma;
      vb += db * db;
      va += da * da;
    }
    est.std_before_rad[a] = std::sqrt(vb / static_cast<double>(count));
    est.std_after_rad[a] = std::sqrt(va / static_cast<double>(count));
  }
  // The scores g_k = J_k^T W r_k at the final r_hat and weights, one vector per component (the
  // form the truncation lags read).
  std::vector<double> score_c[3] = {std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
  const auto score = [&score_c](std::size_t k) { return Eigen::Vector3d(score_c[0][k], score_c[1][k], score_c[2][k]); };
  detail::parallel_ranges(n, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      const Eigen::Matrix3d j = angle_jacobian(r_hat * epochs[k].r_g());
      Eigen::Vector3d g = Eigen::Vector3d::Zero();
      for (int a = 0; a < 3; ++a) {
        if (std::isnan(r[k][a]) || weight[a] == 0.0) continue;
        g += weight[a] * j.row(a).transpose() * r[k][a];
      }
      for (int c = 0; c < 3; ++c) score_c[c][k] = g[c];
    }
  });
  std::vector<Eigen::Vector3d>().swap(r);
  std::vector<Epoch>().swap(epochs);

  // 3. HAC sandwich.
  // The three components' truncation lags, one thread each where there are threads.
  std::size_t lags[3] = {};
  detail::parallel_ranges(3, [&](std::size_t begin, std::size_t end) {
    for (std::size_t c = begin; c < end; ++c) lags[c] = effective_sample_size(score_c[c], index).truncation_lag;
  }, 1);
  const std::size_t bandwidth = std::max({lags[0], lags[1], lags[2]});
  // S = sum_i g_i g_i^T + sum_{0 < lag <= L} w_lag (G_lag + G_lag^T), G_lag = sum_i g_i g_{i+lag}^T,
  // summed as sum_i (g_i g_i^T + g_i u_i^T + u_i g_i^T) with u_i = sum_j w_{lag(i, j)} g_j over the
  // epochs j within L grid steps after i: the neighbours weighted first, one outer product an epoch.
  std::vector<double> bartlett(bandwidth + 1);
  for (std::size_t lag = 1; lag <= bandwidth; ++lag) {
    bartlett[lag] = 1.0 - static_cast<double>(lag) / static_cast<double>(bandwidth + 1);
  }
  // The u_i of a block of epochs on both cores (each its own), then summed in order: a block's
  // u_i at a time, not every epoch's.
  std::vector<Eigen::Vector3d> u(std::min(n, kUBlock));
  Eigen::Matrix3d s = Eigen::Matrix3d::Zero(), cross = Eigen::Matrix3d::Zero();
  for (std::size_t first = 0; first < n; first += kUBlock) {
    const std::size_t block = std::min(kUBlock, n - first);
    detail::parallel_ranges(block, [&](std::size_t begin, std::size_t end) {
      for (std::size_t b = begin; b < end; ++b) {
        const std::size_t i = first + b;
        Eigen::Vector3d weighted = Eigen::Vector3d::Zero();
        for (std::size_t j = i + 1; j < n && index[j] - index[i] <= static_cast<std::int64_t>(bandwidth); ++j) {
          weighted += bartlett[static_cast<std::size_t>(index[j] - index[i])] * score(j);
        }
        u[b] = weighted;
      }
    });
    for (std::size_t b = 0; b < block; ++b) {
      const Eigen::Vector3d g = score(first + b);
      s += g * g.transpose();
      cross += g * u[b].transpose();
    }
  }
  std::vector<Eigen::Vector3d>().swap(u);
  s += cross + cross.transpose();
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
