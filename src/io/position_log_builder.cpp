// SPDX-License-Identifier: MIT
#include "position_log_builder.hpp"

#include <chrono>
#include <cmath>

#include "attcal/core/error.hpp"
#include "position_covariance.hpp"

namespace attcal::io::detail {
namespace {

// WGS84 semi-axes (metres) widened by 100 km: radii outside are not positions near the Earth.
constexpr double kMinRadius2 = (6'356'752.314 - 100'000.0) * (6'356'752.314 - 100'000.0);
constexpr double kMaxRadius2 = (6'378'137.0 + 100'000.0) * (6'378'137.0 + 100'000.0);
// Largest covariance term accepted, m^2 (10 km standard deviation): beyond it the floor of a
// millimetre is lost in round-off, and the position is of no use anyway.
constexpr double kMaxCovarianceM2 = 1e8;

bool valid_date(int y, int m, int d) {
  namespace chr = std::chrono;
  if (m < 1 || m > 12 || d < 1 || d > 31) return false;
  return chr::year_month_day{chr::year{y} / chr::month{static_cast<unsigned>(m)} / chr::day{static_cast<unsigned>(d)}}.ok();
}

}  // namespace

PositionLogBuilder::PositionLogBuilder(const std::string& source, const PositionReadOptions& options)
    : options_(options), floor_m2_(options.sigma_floor_m * options.sigma_floor_m) {
  log_.source = source;
  if (!(options.sigma_floor_m > 0.0) || !std::isfinite(options.sigma_floor_m)) {
    throw InputError(source, 0, "sigma floor must be a positive number of metres");
  }
  if (!(options.assumed_sigma_m >= 0.0) || !std::isfinite(options.assumed_sigma_m)) {
    throw InputError(source, 0, "assumed sigma must be a non-negative number of metres");
  }
  if (options.has_date && !valid_date(options.year, options.month, options.day)) {
    throw InputError(source, 0, "the given date is not a calendar date");
  }
  if (options.enu_origin_ecef_m && !options.enu_origin_ecef_m->allFinite()) {
    throw InputError(source, 0, "the given e/n/u origin is not finite");
  }
}

bool PositionLogBuilder::condition(const Eigen::Vector3d& ecef_m, Eigen::Matrix3d& cov, std::size_t line) {
  const double r2 = ecef_m.squaredNorm();
  if (!(r2 >= kMinRadius2 && r2 <= kMaxRadius2)) {
    reject("position out of range", line);
    return false;
  }
  if (!cov.allFinite() || !(cov.cwiseAbs().maxCoeff() <= kMaxCovarianceM2)) {
    reject("covariance out of range", line);
    return false;
  }
  const CovarianceFloor floored = floor_covariance(cov, floor_m2_);
  if (floored.variances_floored) ++log_.variances_floored;
  if (floored.eigenvalues_floored) ++log_.covariances_repaired;
  return true;
}

void PositionLogBuilder::push(const Time& gpst, const Eigen::Vector3d& ecef_m, const Eigen::Matrix3d& cov_ecef,
                              PositionQuality quality, int satellites, std::size_t line,
                              const std::optional<geodesy::Geodetic>& geodetic) {
  ++log_.data_lines;
  PositionRecord& r = log_.records.emplace_back();
  r.time = gpst;
  r.ecef_m = ecef_m;
  r.cov_ecef_m2 = cov_ecef;
  r.quality = quality;
  r.satellites = satellites;
  r.line = line;
  r.geodetic = geodetic;
}

void PositionLogBuilder::add(const Time& gpst, const Eigen::Vector3d& ecef_m, Eigen::Matrix3d cov,
                             const Eigen::Matrix3d& ecef_from_frame, PositionQuality quality, int satellites,
                             std::size_t line, const std::optional<geodesy::Geodetic>& geodetic) {
  if (!condition(ecef_m, cov, line)) return;
  const Eigen::Matrix3d rotated = ecef_from_frame * cov * ecef_from_frame.transpose();
  push(gpst, ecef_m, 0.5 * (rotated + rotated.transpose()), quality, satellites, line, geodetic);
}

void PositionLogBuilder::add_geodetic(const Time& gpst, const geodesy::Geodetic& position, const Eigen::Matrix3d& cov_enu,
                                      PositionQuality quality, int satellites, std::size_t line) {
  const geodesy::EcefAndEnu at = geodesy::ecef_and_enu_from_geodetic(position);
  add(gpst, at.ecef_m, cov_enu, at.ecef_from_enu, quality, satellites, line, position);
}

void PositionLogBuilder::add_ecef(const Time& gpst, const Eigen::Vector3d& ecef_m, Eigen::Matrix3d cov_ecef,
                                  PositionQuality quality, int satellites, std::size_t line,
                                  const std::optional<geodesy::Geodetic>& geodetic) {
  if (!condition(ecef_m, cov_ecef, line)) return;
  push(gpst, ecef_m, cov_ecef, quality, satellites, line, geodetic);
}

}  // namespace attcal::io::detail
