// SPDX-License-Identifier: MIT
#include "attcal/trial/solve_epoch.hpp"

#include <cmath>
#include <utility>

#include "attcal/calibration/correction_uncertainty.hpp"
#include "attcal/trial/epoch_observations.hpp"

namespace attcal::trial {
namespace {

bool good_enough(const io::PositionRecord* r, io::PositionQuality min_quality) {
  return r != nullptr && static_cast<int>(r->quality) <= static_cast<int>(min_quality);
}

attitude::EpochAttitude rejected(const GnssEpoch& epoch, std::string_view why, int antennas) {
  attitude::EpochAttitude out;
  out.time = epoch.time;
  out.status = std::string(why);
  out.antennas = antennas;
  return out;
}

}  // namespace

attitude::EpochAttitude solve_epoch(const GnssEpoch& epoch, const AntennaGeometry& geometry,
                                    const SolveOptions& options, FinalAdjustment* adjusted) {
  if (epoch.antenna[0] == nullptr) return rejected(epoch, kAntenna1Missing, 0);
  if (!good_enough(epoch.antenna[0], options.min_quality)) return rejected(epoch, kAntenna1BelowQuality, 0);

  std::vector<std::size_t> use;
  for (std::size_t a = 0; a < epoch.antenna.size(); ++a) {
    if (good_enough(epoch.antenna[a], options.min_quality)) use.push_back(a);
  }
  std::string excluded;
  while (true) {
    const int n = static_cast<int>(use.size());
    if (n < 3) return rejected(epoch, kTooFewAntennas, n);
    geodesy::Geodetic antenna1;
    const attitude::EpochObservations observations =
        epoch_observations(epoch, use, geometry, options.covariance, adjusted != nullptr ? &antenna1 : nullptr);
    attitude::GaussHelmertSolution s = attitude::solve_gauss_helmert(observations, options.adjustment);
    // A rejection names its reason; an adjustment that stopped without converging (maximum
    // iterations, a non-finite iterate) has rejection none, so it must not take that text ("ok").
    if (s.rejection != attitude::Rejection::none) return rejected(epoch, attitude::to_string(s.rejection), n);
    if (s.termination != attitude::Termination::converged) return rejected(epoch, kNotConverged, n);
    // Data snooping names antenna index k of `use` (0 = antenna 1, the origin): remove it and
    // adjust again, once. Antenna 1 cannot be removed: it defines the frame.
    const bool outlier = s.outlier && s.outlier->rejected;
    if (options.exclude_outliers && outlier && s.outlier->antenna == 0) return rejected(epoch, kAntenna1Outlier, n);
    if (options.exclude_outliers && outlier && excluded.empty() && n > 3) {
      const auto k = static_cast<std::size_t>(s.outlier->antenna);
      excluded = geometry.names[use[k]];
      use.erase(use.begin() + static_cast<std::ptrdiff_t>(k));
      continue;
    }
    attitude::EpochAttitude out;
    out.time = epoch.time;
    out.solved = true;
    out.status = std::string(kStatusOk);
    out.attitude = attitude::to_marine(s.angles);
    const Eigen::Matrix3d turn_h = Eigen::Vector3d(-1.0, 1.0, 1.0).asDiagonal();
    out.covariance_rad2 = turn_h * s.covariance_rad2 * turn_h;
    out.sigma0 = std::sqrt(s.variance_factor);
    out.global_test_passed = s.global_test.passed;
    out.antennas = n;
    out.excluded_antenna = excluded;
    if (adjusted != nullptr) {
      *adjusted = {calibration::survey_sensitivity(std::move(s.bf_sensitivity)), std::move(use), antenna1};
    }
    return out;
  }
}

}  // namespace attcal::trial
