// SPDX-License-Identifier: MIT
#include <algorithm>
#include <cassert>
#include <vector>

#include "attcal/calibration/autocorrelation.hpp"
#include "parallel_ranges.hpp"

namespace attcal::calibration {

Eigen::Matrix3d hac_covariance(const std::array<std::span<const double>, 3>& psi, std::span<const std::int64_t> index,
                               std::size_t bandwidth) {
  const std::size_t n = index.size();
  assert(psi[0].size() == n && psi[1].size() == n && psi[2].size() == n);
  const auto at = [&psi](std::size_t j) { return Eigen::Vector3d(psi[0][j], psi[1][j], psi[2][j]); };
  const auto limit = static_cast<std::int64_t>(bandwidth);
  const double per_step = 1.0 / static_cast<double>(bandwidth + 1);
  // Blocks of epochs whose windows are formed afresh, their sums on every core, added in order.
  constexpr std::size_t kBlock = 65536;
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<Eigen::Matrix3d> part(blocks, Eigen::Matrix3d::Zero());
  detail::parallel_ranges(blocks, [&](std::size_t begin, std::size_t end) {
    for (std::size_t b = begin; b < end; ++b) {
      const std::size_t first = b * kBlock, last = std::min(n, first + kBlock);
      // The window of epoch i: j in [i + 1, next), index_j - index_i <= L; p and q its sums.
      Eigen::Vector3d p = Eigen::Vector3d::Zero(), q = Eigen::Vector3d::Zero();
      std::size_t next = first + 1;
      const auto take_up_to = [&](std::size_t i) {
        for (; next < n && index[next] - index[i] <= limit; ++next) {
          p += at(next);
          q += static_cast<double>(index[next] - index[i]) * at(next);
        }
      };
      take_up_to(first);
      Eigen::Matrix3d s = Eigen::Matrix3d::Zero(), cross = Eigen::Matrix3d::Zero();
      for (std::size_t i = first; i < last; ++i) {
        const Eigen::Vector3d g = at(i);
        s.noalias() += g * g.transpose();
        cross.noalias() += g * (p - per_step * q).transpose();
        if (i + 1 == n) break;
        // To epoch i + 1's window: i + 1 leaves it, the distances shrink by the step, and the
        // epochs within L of i + 1 join. An emptied window restarts from zero, not from the
        // rounding its sums kept.
        const double step = static_cast<double>(index[i + 1] - index[i]);
        if (next > i + 2) {
          p -= at(i + 1);
          q -= step * at(i + 1);
          q -= step * p;
        } else {
          next = i + 2;
          p.setZero();
          q.setZero();
        }
        take_up_to(i + 1);
      }
      part[b] = s + cross + cross.transpose();
    }
  }, 1);
  Eigen::Matrix3d total = Eigen::Matrix3d::Zero();
  for (const Eigen::Matrix3d& m : part) total += m;
  return total;
}

}  // namespace attcal::calibration
