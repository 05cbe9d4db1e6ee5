// SPDX-License-Identifier: MIT
#pragma once
/// @file
/// Double differences of code and carrier phase between antenna 1 and every other antenna of
/// one epoch, and their covariance.
///
/// Per signal (system, band, tracking attribute) and observable kind (code or phase), a
/// reference satellite r is chosen: the one of highest elevation at antenna 1 among those
/// observed by antenna 1 and by the most other antennas; an antenna that lacks it takes its own
/// r_a, the highest at antenna 1 of the satellites it shares with antenna 1. For antenna a
/// (a = 2..N) and satellite s != r_a observed by antennas 1 and a, with y_k^s the
/// undifferenced observation of antenna k (metres; phase as wavelength times cycles):
///   DD_a^s = (y_a^s - y_1^s) - (y_a^r - y_1^r)                                          (1)
/// The receiver clocks cancel in the first (between-receiver) difference, the satellite clocks
/// and hardware delays in the second. For baselines of tens of metres the ionospheric and
/// tropospheric delays cancel as well (below a millimetre); for longer baselines the
/// troposphere enters as each observation's modelled delay (added to its range in the computed
/// DD) and the ionosphere is the baseline filter's business (baseline_filter.hpp).
///
/// Geometry: with rho_k^s the range from antenna k at its own true reception instant to the
/// satellite at emission (emission.hpp), plus its modelled delay, the computed value is DD of
/// rho as (1), and its
/// derivative with respect to the baseline b_a = x_a - x_1 (ECEF, m) is
///   d DD_a^s / d b_a = -(e_a^s - e_a^r)                                                 (2)
/// with e_a^s the unit vector from antenna a to satellite s (ECEF).
///
/// Covariance. Undifferenced observations are independent with variance
///   v_k^s = a^2 + b^2 / sin^2(el_k^s)                                                   (3)
/// (the elevation-dependent model of RTKLIB 2.4.3's manual, appendix E.6; a and b per kind).
/// Writing (1) as D y with D the matrix of +-1 differencing coefficients, Cov = D Sigma D^T,
/// whose elements for DD_a^s (reference r_a) and DD_b^t (reference r_b) of the same signal and
/// kind are
///   Cov = delta_ab (delta_st v_a^s + v_a^r)
///         + delta_st v_1^s - delta_{s r_b} v_1^s - delta_{r_a t} v_1^{r_a} + delta_{r_a r_b} v_1^{r_a}   (4)
/// which for a common reference is delta_ab (delta_st v_a^s + v_a^r) + delta_st v_1^s + v_1^r
/// (the shared antenna 1 couples all baselines, the shared reference satellite all
/// satellites); DDs of different signals or kinds are uncorrelated.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "attcal/gnss/satellite.hpp"

namespace attcal::gnss {

/// One tracked signal: RINEX band digit and tracking attribute of a system ("L1C" is band '1',
/// attribute 'C'); its code is "C" + band + attribute, its phase "L" + band + attribute.
struct SignalId {
  System system = System::gps;
  char band = ' ';
  char attribute = ' ';

  friend constexpr auto operator<=>(const SignalId&, const SignalId&) = default;
};
/// "G1C".
std::string to_string(const SignalId& s);

/// One signal of one satellite at one antenna, with the geometry at that antenna.
struct UndifferencedObservation {
  SatelliteId sat;
  SignalId signal;
  double wavelength_m = 0.0;   ///< c / carrier frequency, m
  double code_m = 0.0;         ///< pseudorange, m; NaN when not observed
  double phase_cycles = 0.0;   ///< carrier phase, cycles; NaN when not observed
  double doppler_hz = 0.0;     ///< Doppler, Hz (RINEX sign: positive approaching); NaN when not observed
  int lli = 0;                 ///< RINEX loss-of-lock indicator of the phase
  double elevation_rad = 0.0;  ///< at the antenna
  double range_m = 0.0;        ///< geometric range at the true reception instant, m
  /// Modelled non-dispersive path delay (the troposphere), m; the computed DD is that of
  /// range_m + delay_m (0: not modelled).
  double delay_m = 0.0;
  Eigen::Vector3d unit_ecef = Eigen::Vector3d::Zero();  ///< antenna -> satellite, unit, ECEF
};

/// One antenna's observations of one epoch (any order).
struct AntennaObservations {
  std::vector<UndifferencedObservation> observations;
};

/// The a and b (m) of (3) for code and for phase. Defaults: RTKLIB 2.4.3's (err = 0.003 m for
/// phase, code 100 times the phase, its eratio).
struct DdWeighting {
  double phase_a_m = 0.003, phase_b_m = 0.003;
  double code_a_m = 0.3, code_b_m = 0.3;
};

/// (3): a^2 + b^2 / sin^2(el), m^2; el in radians, (0, pi/2].
double undifferenced_variance_m2(double a_m, double b_m, double elevation_rad);

enum class DdKind { code, phase };

struct DoubleDifference {
  int antenna = 1;           ///< index of antenna a in the epoch's list (1..N-1; 0 is antenna 1)
  SignalId signal;
  DdKind kind = DdKind::phase;
  SatelliteId sat, reference;
  double wavelength_m = 0.0;  ///< of the signal of satellite s, m
  /// Of the reference's signal, m: wavelength_m but on GLONASS's FDMA signals (R1, R2), whose
  /// carrier differs by satellite; a phase DD is then (1) of the between-receiver differences in
  /// metres, lambda_s (phi_a^s - phi_1^s) - lambda_r (phi_a^r - phi_1^r).
  double reference_wavelength_m = 0.0;
  double observed_m = 0.0;    ///< (1) of the observations, m (phase: wavelength x cycles)
  double computed_m = 0.0;    ///< (1) of the ranges, m
  Eigen::Vector3d design = Eigen::Vector3d::Zero();  ///< (2), d DD / d b_a, unitless (ECEF)
  /// Indices in the epoch's lists of the four observations of (1): y_a^s, y_1^s, y_a^r, y_1^r.
  int index_a_s = -1, index_1_s = -1, index_a_r = -1, index_1_r = -1;
};

struct DoubleDifferences {
  std::vector<DoubleDifference> dd;
  Eigen::MatrixXd covariance_m2;  ///< (4), of dd in order, m^2
  /// Observations with no partner: a satellite and signal antenna a has but antenna 1 lacks,
  /// or antenna 1 has and no other antenna.
  int unpaired = 0;
};

/// The double differences (1)-(4) of one epoch: antennas[0] is antenna 1. Observations whose
/// value is NaN do not take part in that kind.
DoubleDifferences form_double_differences(const std::vector<AntennaObservations>& antennas,
                                          const DdWeighting& weighting = {});

}  // namespace attcal::gnss
