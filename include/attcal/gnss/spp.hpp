// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Single-point positioning: an epoch's code pseudoranges and the broadcast ephemerides give the
/// receiver's position and one receiver clock per satellite system, by iterated weighted least
/// squares.
///
/// Model, per satellite s of system S with the pseudorange P of its first available code in
/// spp_codes(S):
///   P = |R3(w tau) x_s - x| + c dt_S - c (dt_s - T_s) + I_s + T_trop + e
/// x_s and dt_s at emission from P (emission.hpp), R3(w tau) the Earth's rotation during the
/// flight tau = |x_s - x| / c, T_s the signal's group delay (ephemeris_store.hpp), I_s the
/// Klobuchar delay scaled to the carrier, T_trop Saastamoinen (atmosphere.hpp). Unknowns: x
/// (ECEF, m) and c dt_S for each system with a satellite in the solution.
///
/// Weights: var(e) = a^2 + a^2 / sin^2(el) (receiver, a = code_sigma_m) + URA^2 (the broadcast
/// accuracy; GLONASS glonass_ephemeris_sigma_m) + (iono_residual_fraction I)^2 +
/// (tropo_zenith_sigma_m / sin el)^2.
///
/// Least squares: x from the previous epoch (or the header's approximate position, or the
/// Earth's centre) is refined by Gauss-Newton steps N dx = A^T W v, N = A^T W A, until the
/// position moves less than 0.1 mm (at most max_iterations). Elevations, the mask and the
/// atmospheric delays apply once the position is more than 6000 km from the Earth's centre (one
/// step from the centre gets there). The covariance of the unknowns is N^-1 (the a-priori
/// weights, not rescaled).
///
/// Integrity: the weighted sum of squared residuals Omega = v^T W v is tested against the
/// chi-square quantile of probability 1 - false_alarm_probability with n - p degrees of freedom.
/// When the test fails and n - p >= 2, each satellite in turn is left out (RAIM fault
/// exclusion); the solution with the least Omega is kept if it passes. Otherwise the epoch has no
/// valid solution. Neither has an epoch whose GDOP exceeds max_gdop.
///
/// DOPs from the unweighted geometry in the local ENU frame, Q = (H^T H)^-1 over (e, n, u, one
/// clock per system): PDOP = sqrt(Qee + Qnn + Quu), HDOP = sqrt(Qee + Qnn), VDOP = sqrt(Quu),
/// TDOP = sqrt(Q of the reference clock: GPS when present, else the first system in the
/// solution), GDOP = sqrt(PDOP^2 + TDOP^2).

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "attcal/core/angle.hpp"
#include "attcal/gnss/ephemeris_store.hpp"
#include "attcal/gnss/observation.hpp"

namespace attcal::gnss {

struct SppOptions {
  double elevation_mask_rad = deg_to_rad(15.0);  ///< [0, pi/2)
  /// Systems used (index system_index()); GPS, GLONASS, Galileo, BeiDou, QZSS by default.
  std::array<bool, kSystemCount> systems{true, true, true, true, true, false, false};
  bool ionosphere = true;   ///< Klobuchar (needs the GPS coefficients in the navigation data)
  bool troposphere = true;  ///< Saastamoinen
  double code_sigma_m = 0.3;               ///< a of the elevation-dependent receiver noise, m (> 0)
  double glonass_ephemeris_sigma_m = 3.0;  ///< GLONASS broadcast orbit and clock, m (RINEX gives no URA)
  double iono_residual_fraction = 0.5;     ///< of the Klobuchar delay left uncorrected (1 sigma)
  double tropo_zenith_sigma_m = 0.1;       ///< zenith error of the standard troposphere, m
  double false_alarm_probability = 1e-3;   ///< of the chi-square test, (0, 1)
  bool raim = true;                        ///< try leaving out one satellite when the test fails
  /// Epochs whose GDOP exceeds this have no valid solution ("weak geometry"): the position error
  /// grows with the DOP, and a near-degenerate geometry also hides single faults from the test.
  /// RTKLIB's default (its maxgdop). > 0.
  double max_gdop = 30.0;
  int max_iterations = 10;                 ///< Gauss-Newton steps, >= 1

  /// Empty when the options are valid, else what is wrong.
  std::string validate() const;
};

/// What became of one satellite of the epoch.
enum class SppUse {
  used,
  excluded_by_raim,
  below_elevation_mask,
  system_not_used,
  no_pseudorange,       ///< no code of spp_codes() with a value
  no_ephemeris,         ///< none, unhealthy or outside its fit interval (see `detail`)
  no_group_delay,
  no_frequency,         ///< a GLONASS satellite without its frequency number
};
std::string_view to_string(SppUse u);

struct SppSatellite {
  SatelliteId sat;
  SppUse use = SppUse::used;
  std::string code;              ///< the pseudorange used
  double elevation_rad = 0.0, azimuth_rad = 0.0;
  double iono_m = 0.0, tropo_m = 0.0;
  double residual_m = 0.0;       ///< observed - computed at the solution
  double sigma_m = 0.0;          ///< its a-priori standard deviation
  NoEphemeris no_ephemeris = NoEphemeris::none;
};

struct Dops {
  double gdop = 0.0, pdop = 0.0, hdop = 0.0, vdop = 0.0, tdop = 0.0;
};

struct SppSolution {
  bool valid = false;
  std::string status;  ///< "ok", or why there is no valid solution
  Time tag;            ///< the epoch's time tag, GPST
  Time time;           ///< tag - the reference system's receiver clock: the solution's GPST
  Eigen::Vector3d position_ecef_m = Eigen::Vector3d::Zero();     ///< WGS84 ECEF, m
  Eigen::Matrix3d covariance_ecef_m2 = Eigen::Matrix3d::Zero();  ///< of the position, ECEF, m^2
  std::array<std::optional<double>, kSystemCount> receiver_clock_s{};  ///< dt_S, s
  std::optional<System> reference_system;  ///< the clock of `time` and TDOP
  Dops dops;
  int satellites_used = 0;
  int unknowns = 0;
  double wssr = 0.0;            ///< Omega
  double chi2_threshold = 0.0;  ///< the test's quantile for n - p
  std::optional<SatelliteId> raim_excluded;
  int iterations = 0;
  std::vector<SppSatellite> satellites;  ///< every satellite record of the epoch
};

class SinglePointPositioning {
 public:
  /// `store` (and its navigation data) must outlive this object. Throws InputError when the
  /// options are invalid.
  explicit SinglePointPositioning(const EphemerisStore& store, SppOptions options = {});

  /// The solution of an observation epoch (flag 0 or 1), from `start` (ECEF, m) when given, or
  /// from the Earth's centre.
  SppSolution solve(const ObsHeader& header, const ObsEpoch& epoch,
                    const std::optional<Eigen::Vector3d>& start = std::nullopt) const;

  const SppOptions& options() const { return options_; }

 private:
  const EphemerisStore& store_;
  SppOptions options_;
};

}  // namespace attcal::gnss
