// SPDX-License-Identifier: MIT
// Solves one epoch with the installed library: Table 1's antennas at heading 30 degrees (marine),
// pitch 1, roll 2, noise-free, so the adjustment must return that attitude exactly.
#include <attcal/attitude/conventions.hpp>
#include <attcal/attitude/gauss_helmert.hpp>
#include <attcal/core/angle.hpp>
#include <attcal/core/version.hpp>
#include <cmath>
#include <cstdio>

int main() {
  using namespace attcal;
  using namespace attcal::attitude;
  Eigen::Matrix3d bf;
  bf << 0.1993, 15.0519, 14.8971, 14.3875, 0.1483, 14.2538, -0.0024, -0.1075, 0.8699;
  const MarineAttitude truth{deg_to_rad(30.0), deg_to_rad(1.0), deg_to_rad(2.0)};
  EpochObservations obs;
  obs.bf_m = bf;
  obs.ll_m = rotation_ll_to_bf(to_paper(truth)).transpose() * bf;
  obs.cov_ll_m2 = 1e-6 * Eigen::MatrixXd::Identity(9, 9);
  obs.cov_bf_m2 = 1e-6 * Eigen::MatrixXd::Identity(9, 9);
  const GaussHelmertSolution s = solve_gauss_helmert(obs);
  const MarineAttitude got = to_marine(s.angles);
  const double error_arcsec = rad_to_arcsec(std::abs(wrap_pi(got.heading_rad - truth.heading_rad)) +
                                            std::abs(got.pitch_rad - truth.pitch_rad) +
                                            std::abs(got.roll_rad - truth.roll_rad));
  std::printf("%s: heading %.6f deg, error %.2e arcsec\n", version_line().c_str(), rad_to_deg(got.heading_rad),
              error_arcsec);
  return s.ok() && error_arcsec < 1e-6 ? 0 : 1;
}
